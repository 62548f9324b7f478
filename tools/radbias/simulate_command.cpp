// `radbias simulate --scenario S.yaml [--seed N] --out DIR [--asterix OUT.pcap]
// [--time-origin UTC_SECONDS]` (interfaces.md section 3): the plots, sites and
// true biases of one simulated run, the ADS-B reports of its equipped
// targets (adsb.csv, when there are any), and optionally all of it as a radar
// network would send it (CAT048 reports, a CAT034 north marker per radar and
// scan, CAT021 ADS-B reports, in a pcap).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "../common/seed.h"
#include "commands.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/pcap_writer.h"
#include "radbias/asterix/time_of_day.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/dataset.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias::tools {
namespace {

struct SimulateOptions {
  std::string scenario_path;
  std::string seed_text;  // empty: the scenario's seed
  std::string out_dir;
  std::string asterix_path;    // empty: no ASTERIX capture
  double time_origin_s = 0.0;  // UTC epoch seconds of scenario time 0
  bool allow_3d = false;       // --asterix of 3D radars, whose plots it cannot estimate
};

int fail(const std::string& message) {
  std::cerr << "radbias simulate: " << message << "\n";
  return 1;
}

// One north marker per radar per scan: the beam points north at
// scan_phase_s + k scan_period_s (simulator.h), within [0, duration_s).
std::vector<asterix::Cat034Message> north_markers(const Scenario& scenario, double time_origin_s) {
  std::vector<asterix::Cat034Message> markers;
  for (const SimulatedRadar& radar : scenario.radars) {
    const double period_s = radar.radar.scan_period_s;
    if (!(period_s > 0.0)) continue;
    const asterix::DataSource source{static_cast<std::uint8_t>(radar.radar.id >> 8),
                                     static_cast<std::uint8_t>(radar.radar.id & 0xFF)};
    double first_s = std::fmod(radar.scan_phase_s, period_s);
    if (first_s < 0.0) first_s += period_s;
    for (double t = first_s; t < scenario.duration_s; t += period_s) {
      const double utc_s = time_origin_s + t;
      asterix::Cat034Message marker =
          asterix::north_marker(source, asterix::time_of_day_from_utc(utc_s), period_s);
      marker.time_utc_s = utc_s;
      markers.push_back(marker);
    }
  }
  return markers;
}

// Whether `radbias estimate` can read the capture of this network: CAT048
// carries no elevation, so the plots of a 3D radar (a site with
// sigma_elevation_rad) decode without one, and the run's sites file refuses
// them. Checked before the simulation, which the national scenarios make long.
Result<bool> check_capture_radars(const SimulateOptions& options,
                                  const std::vector<Radar>& radars) {
  if (options.allow_3d) return true;
  for (const Radar& radar : radars) {
    if (!radar.is_2d()) {
      return Result<bool>::failure(
          options.asterix_path + ": radar " + std::to_string(radar.id) +
          " is 3D (sigma_elevation_rad) and CAT048 carries no elevation: `radbias estimate` "
          "could not use its plots from the capture. Simulate a 2D network (e.g. "
          "scenarios/three-radar-2d.yaml), or give --allow-3d to write the capture anyway "
          "(for its CAT021 ADS-B reports, or to feed a gateway)");
    }
  }
  return true;
}

// A radar whose clock is early stamps plots before scenario time 0, which a
// pcap cannot date before the Unix epoch.
Result<bool> check_capture_times(const SimulateOptions& options, const std::vector<Plot>& plots) {
  const auto earliest = std::min_element(
      plots.begin(), plots.end(), [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
  if (earliest != plots.end() && earliest->time_s < 0.0) {
    return Result<bool>::failure(
        options.asterix_path + ": radar " + std::to_string(earliest->radar_id) + " stamps a plot " +
        std::to_string(-earliest->time_s) +
        " s before the Unix epoch (its clock is early): give --time-origin, e.g. "
        "--time-origin 1700000000");
  }
  return true;
}

int run_simulate(const SimulateOptions& options) {
  if (!std::isfinite(options.time_origin_s) || options.time_origin_s < 0.0) {
    return fail("--time-origin must be UTC seconds since the Unix epoch, 0 or more");
  }
  const Result<Scenario> scenario = io::read_scenario_yaml(options.scenario_path);
  if (!scenario) return fail(scenario.error());
  const Result<std::uint64_t> seed = parse_seed("--seed", options.seed_text, scenario->seed);
  if (!seed) return fail(seed.error());
  const std::vector<Radar> radars = scenario_radars(*scenario);
  // What would make the capture unusable is refused before anything is written.
  if (!options.asterix_path.empty()) {
    if (auto usable = check_capture_radars(options, radars); !usable) return fail(usable.error());
  }
  const std::vector<SimulatedPlot> simulated = simulate(*scenario, *seed);
  std::vector<AdsbReport> adsb = simulate_adsb(*scenario, *seed);
  for (AdsbReport& report : adsb) report.time_s += options.time_origin_s;
  const bool equipped = std::any_of(scenario->targets.begin(), scenario->targets.end(),
                                    [](const SimulatedTarget& t) { return t.adsb.has_value(); });

  std::vector<Plot> plots;
  plots.reserve(simulated.size());
  for (const SimulatedPlot& plot : simulated) {
    plots.push_back(plot.plot);
    plots.back().time_s += options.time_origin_s;
  }
  if (!options.asterix_path.empty()) {
    if (auto usable = check_capture_times(options, plots); !usable) return fail(usable.error());
  }
  // The capture first, so that a path it cannot be written to leaves no
  // dataset behind; and removed again when the dataset cannot be written.
  // The output folder is made before it: the capture may be written there.
  if (!options.asterix_path.empty()) {
    std::error_code made;
    std::filesystem::create_directories(options.out_dir, made);
    if (made) return fail(options.out_dir + ": " + made.message());
    if (auto written = asterix::write_asterix_pcap(
            options.asterix_path, plots, north_markers(*scenario, options.time_origin_s), adsb);
        !written) {
      return fail(options.asterix_path + ": " + written.error());
    }
  }
  auto fail_without_capture = [&](const std::string& message) {
    if (!options.asterix_path.empty()) {
      std::error_code ignored;
      std::filesystem::remove(options.asterix_path, ignored);
    }
    return fail(message);
  };
  if (auto written = io::write_dataset(options.out_dir, radars, plots, &*scenario); !written) {
    return fail_without_capture(written.error());
  }
  const std::filesystem::path out(options.out_dir);

  // Written even when no equipped target flew inside the run: the scenario
  // asked for ADS-B, and an empty file says none came.
  if (equipped) {
    if (auto written = io::write_adsb_csv((out / "adsb.csv").string(), adsb); !written) {
      return fail_without_capture(written.error());
    }
  }

  std::map<std::uint16_t, std::size_t> plots_per_radar;
  for (const SimulatedRadar& radar : scenario->radars) plots_per_radar[radar.radar.id] = 0;
  for (const Plot& plot : plots) ++plots_per_radar[plot.radar_id];
  std::ostringstream summary;
  summary << "radbias simulate: " << scenario->name << " seed " << *seed << ": " << plots.size()
          << " plots (";
  const char* separator = "";
  for (const auto& [radar_id, count] : plots_per_radar) {
    summary << separator << "radar " << radar_id << ": " << count;
    separator = ", ";
  }
  summary << ")";
  if (equipped) {
    std::set<std::uint32_t> aircraft;
    for (const AdsbReport& report : adsb) aircraft.insert(report.address);
    summary << ", " << adsb.size() << " ADS-B reports (" << aircraft.size() << " aircraft)";
  }
  summary << " -> " << options.out_dir;
  if (!options.asterix_path.empty()) summary << ", ASTERIX " << options.asterix_path;
  std::cerr << summary.str() << "\n";
  return 0;
}

}  // namespace

Command add_simulate_command(CLI::App& app) {
  auto options = std::make_shared<SimulateOptions>();
  CLI::App* command = app.add_subcommand("simulate", "simulate plots of a scenario");
  command->add_option("--scenario", options->scenario_path, "scenario YAML file")->required();
  command->add_option("--seed", options->seed_text, "random seed (default: the scenario's seed)");
  command->add_option("--out", options->out_dir, "output directory")->required();
  command->add_option("--asterix", options->asterix_path,
                      "also write the plots as ASTERIX CAT048 reports, with a CAT034 north "
                      "marker per radar and scan and the ADS-B reports as CAT021, in this pcap");
  command
      ->add_option("--time-origin", options->time_origin_s,
                   "UTC seconds since the Unix epoch added to every plot and ADS-B time (CSV "
                   "and ASTERIX): the date and time of day of scenario time 0")
      ->capture_default_str();
  command->add_flag("--allow-3d", options->allow_3d,
                    "--asterix of a scenario with 3D radars: write the capture although "
                    "`radbias estimate` cannot use their plots from it (CAT048 has no elevation)");
  return [options] { return run_simulate(*options); };
}

}  // namespace radbias::tools
