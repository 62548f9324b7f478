// `radbias simulate --scenario S.yaml [--seed N] --out DIR` (interfaces.md
// section 3): the plots, sites and true biases of one simulated run.
#include <charconv>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "commands.h"
#include "radbias/io/json_output.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/simulator.h"

namespace radbias::tools {
namespace {

struct SimulateOptions {
  std::string scenario_path;
  std::string seed_text;  // empty: the scenario's seed
  std::string out_dir;
};

int fail(const std::string& message) {
  std::cerr << "radbias simulate: " << message << "\n";
  return 1;
}

int run_simulate(const SimulateOptions& options) {
  const Result<Scenario> scenario = io::read_scenario_yaml(options.scenario_path);
  if (!scenario) return fail(scenario.error());
  std::uint64_t seed = scenario->seed;
  if (!options.seed_text.empty()) {
    // Parsed here, not by CLI11, which wraps "-4" and saturates 2^64 silently.
    const std::string& text = options.seed_text;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
    if (error != std::errc() || end != text.data() + text.size()) {
      return fail("--seed must be an integer in 0..2^64-1 (got '" + text + "')");
    }
  }
  const std::vector<SimulatedPlot> simulated = simulate(*scenario, seed);

  std::error_code error;
  std::filesystem::create_directories(options.out_dir, error);
  if (error) return fail(options.out_dir + ": cannot create directory: " + error.message());
  const std::filesystem::path out(options.out_dir);

  std::vector<Plot> plots;
  plots.reserve(simulated.size());
  for (const SimulatedPlot& plot : simulated) plots.push_back(plot.plot);
  if (auto written = io::write_plots_csv((out / "plots.csv").string(), plots); !written) {
    return fail(written.error());
  }
  if (auto written =
          io::write_sites_yaml((out / "sites.yaml").string(), scenario_radars(*scenario));
      !written) {
    return fail(written.error());
  }
  if (auto written = io::write_text_file((out / "truth.json").string(),
                                         io::truth_json(*scenario).dump(2) + "\n");
      !written) {
    return fail(written.error());
  }

  std::map<std::uint16_t, std::size_t> plots_per_radar;
  for (const SimulatedRadar& radar : scenario->radars) plots_per_radar[radar.radar.id] = 0;
  for (const Plot& plot : plots) ++plots_per_radar[plot.radar_id];
  std::ostringstream summary;
  summary << "radbias simulate: " << scenario->name << " seed " << seed << ": " << plots.size()
          << " plots (";
  const char* separator = "";
  for (const auto& [radar_id, count] : plots_per_radar) {
    summary << separator << "radar " << radar_id << ": " << count;
    separator = ", ";
  }
  summary << ") -> " << options.out_dir;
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
  return [options] { return run_simulate(*options); };
}

}  // namespace radbias::tools
