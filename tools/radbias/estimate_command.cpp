// radbias estimate: CSV + YAML readers -> the core chain -> JSON on stdout.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "../common/asterix_counters.h"
#include "commands.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/radar_sites.h"
#include "radbias/channels.h"
#include "radbias/estimate_phase.h"
#include "radbias/estimator.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/estimate_json.h"
#include "radbias/io/memory_advice.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/plausibility.h"

namespace radbias::tools {
namespace {

// A radar id written in decimal, 1..65535.
std::optional<std::uint16_t> parse_radar_id(const std::string& text) {
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != text.size() || value < 1 || value > 65535) return std::nullopt;
  return static_cast<std::uint16_t>(value);
}

// The CPU and wall seconds of each phase of the command, on stderr with
// --phases, one line each: `phase NAME CPU_S WALL_S`. First "start", the
// process up to the command (the loader, static initialisation, the
// command line; CPU only: the process cannot know when it was started, its
// wall time is nan), then "read", the estimator's phases (phase_name,
// estimate_phase.h) and "write" as each ends.
class PhaseClock {
 public:
  explicit PhaseClock(bool enabled) : enabled_(enabled) {
    if (!enabled_) return;
    cpu_s_ = cpu_seconds();
    wall_s_ = wall_seconds();
    std::fprintf(stderr, "phase start %.6f nan\n", cpu_s_);
  }
  void mark(const char* phase) {
    if (!enabled_) return;
    const double cpu_s = cpu_seconds();
    const double wall_s = wall_seconds();
    std::fprintf(stderr, "phase %s %.6f %.6f\n", phase, cpu_s - cpu_s_, wall_s - wall_s_);
    cpu_s_ = cpu_s;
    wall_s_ = wall_s;
  }

 private:
  static double cpu_seconds() {
    timespec t{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
    return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
  }
  static double wall_seconds() {
    return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
  }
  bool enabled_ = false;
  double cpu_s_ = 0.0;
  double wall_s_ = 0.0;
};

struct EstimateArgs {
  std::string sites_path;
  double site_mismatch_m = asterix::kDefaultSiteMismatchM;
  std::string plots_path;
  // ml by default: it attains the Cramer-Rao bound, its covariance is
  // honest, and it does not depend on track synchronisation through turns.
  std::string method = "ml";
  std::string deg = "raw";
  bool prune = false;
  bool elevation = false;
  bool time_offset = false;
  std::string time_reference = "mean";
  std::string adsb_path;  // CSV or ASTERIX; empty: the CAT021 of an ASTERIX --plots
  bool no_adsb = false;
  double adsb_sigma_vertical_m = 15.0;
  bool table = false;
  bool accept_damaged = false;  // estimate on what precedes a capture's damage
  double cluster_s = 0.0;       // automatic
  double knot_spacing_s = 10.0;
  bool phases = false;                 // the time of each phase on stderr
  std::string cat021_edition = "2.6";  // of an ASTERIX file's CAT021 (decoder.h)
};

void print_table(const Estimate& estimate) {
  const bool likelihood = estimate.method == EstimationMethod::kMl;
  std::printf("method %s%s, %d of %d observations, Deg(%s) %.3g, covariance %s over %d %s\n",
              to_string(estimate.method).c_str(), estimate.pruned ? " pruned" : "",
              estimate.observations_used, estimate.observations_total,
              to_string(estimate.deg_kind).c_str(), estimate.deg,
              to_string(estimate.solution.covariance_kind).c_str(),
              likelihood ? estimate.plots_used : estimate.solution.clusters,
              likelihood ? "plots" : "clusters");
  std::printf("%-6s %12s %10s %12s %10s %12s %10s", "radar", "drb m", "+-", "drg %", "+-",
              "da mrad", "+-");
  if (estimate.estimate_time) std::printf(" %10s %8s", "dt ms", "+-");
  std::printf("\n");
  for (const RadarEstimate& r : estimate.radars) {
    // A radar with separate channels: one line per channel ("12 psr").
    const std::string name =
        std::to_string(r.id) + (r.channel == Channel::kWhole ? "" : " " + to_string(r.channel));
    std::printf("%-6s %12.2f %10.2f %12.5f %10.5f %12.4f %10.4f", name.c_str(),
                r.bias.range_offset_m, r.std.range_offset_m, 100.0 * r.bias.range_gain,
                100.0 * r.std.range_gain, 1e3 * r.bias.azimuth_offset_rad,
                1e3 * r.std.azimuth_offset_rad);
    if (estimate.estimate_time) {
      std::printf(" %10.2f %8.2f", 1e3 * r.bias.time_offset_s, 1e3 * r.std.time_offset_s);
    }
    std::printf("\n");
  }
  if (estimate.adsb) {
    std::printf("ADS-B: %d of %d reports used, %zu aircraft left out\n",
                estimate.adsb->reports_used, estimate.adsb->reports_offered,
                estimate.adsb->addresses_rejected.size());
  }
  if (estimate.estimate_time) {
    const std::string reference = estimate.time_reference == "mean" ? "the mean of all radars"
                                  : estimate.time_reference == "adsb"
                                      ? "ADS-B (absolute)"
                                      : "radar " + estimate.time_reference;
    std::printf("time offsets against %s\n", reference.c_str());
  }
}

// An ASTERIX recording's plots and ADS-B reports, and the radars: those of
// the sites file, with the radars it lacks that sent their position
// (I034/120). Its plots must all be of these radars, as a CSV's must of the
// sites file's (interfaces.md section 3: an unknown radar is refused, never
// left out unseen).
struct AsterixInput {
  std::vector<Plot> plots;
  std::vector<AdsbReport> adsb;
  std::vector<Radar> radars;
};

// A damaged capture (cut short, a bad record) is refused unless
// accept_damaged: then its packets before the damage are used, with a warning.
Result<bool> check_damage(const std::string& path, const asterix::AsterixPlots& read,
                          bool accept_damaged) {
  if (read.capture_damage.empty()) return true;
  if (!accept_damaged) {
    return Result<bool>::failure(path + ": capture " + read.capture_damage +
                                 "; --accept-damaged estimates on the packets before it");
  }
  std::cerr << "radbias estimate: warning: " << path << ": capture " << read.capture_damage
            << "; estimating on the " << read.capture.packets << " packets before it\n";
  return true;
}

Result<AsterixInput> read_asterix_of_sites(const std::string& path, const std::string& sites_path,
                                           const std::vector<Radar>& sites, bool accept_damaged,
                                           double site_mismatch_m,
                                           const asterix::AsterixReadOptions& options) {
  const auto read = asterix::read_asterix_plots(path, options);
  if (!read) return Result<AsterixInput>::failure(path + ": " + read.error());
  if (auto intact = check_damage(path, *read, accept_damaged); !intact) {
    return Result<AsterixInput>::failure(intact.error());
  }
  std::set<std::uint16_t> with_plots;
  for (const Plot& plot : read->plots) with_plots.insert(plot.radar_id);
  asterix::CompletedSites completed = asterix::complete_sites(
      sites, asterix::reported_sites(read->service_messages), with_plots, site_mismatch_m);
  for (const std::string& warning : completed.warnings) {
    std::cerr << "radbias estimate: warning: " << path << ": " << warning << "\n";
  }
  const std::vector<Radar>& radars = completed.radars;
  std::map<std::uint16_t, std::size_t> unknown;  // radar id -> its plots
  for (const Plot& plot : read->plots) {
    const bool known = std::any_of(radars.begin(), radars.end(),
                                   [&](const Radar& r) { return r.id == plot.radar_id; });
    if (!known) ++unknown[plot.radar_id];
  }
  if (!unknown.empty()) {
    std::string listed;
    for (const auto& [id, count] : unknown) {
      listed += (listed.empty() ? "" : ", ") + std::to_string(id) + " (SAC " +
                std::to_string(id >> 8) + " SIC " + std::to_string(id & 0xFF) + ": " +
                std::to_string(count) + " plots)";
    }
    return Result<AsterixInput>::failure(path + ": radars not in the sites file " + sites_path +
                                         ": " + listed +
                                         "; add their sites to it (interfaces.md section 2)");
  }
  return AsterixInput{read->plots, read->adsb_reports, std::move(completed.radars)};
}

// The ADS-B reports of --adsb: the ADS-B CSV, or the CAT021 of an ASTERIX file.
Result<std::vector<AdsbReport>> read_adsb_file(const std::string& path, bool accept_damaged,
                                               const asterix::AsterixReadOptions& options) {
  if (!asterix::looks_like_asterix(path)) return io::read_adsb_csv(path);
  const auto read = asterix::read_asterix_plots(path, options);
  if (!read) return Result<std::vector<AdsbReport>>::failure(path + ": " + read.error());
  if (auto intact = check_damage(path, *read, accept_damaged); !intact) {
    return Result<std::vector<AdsbReport>>::failure(intact.error());
  }
  return read->adsb_reports;
}

// What is wrong with an estimate that was computed but should not be taken as
// it stands: the iteration stopped before its step tolerance, or a radar's
// bias is beyond the plausibility limits the service publishes under
// (interfaces.md section 3). One line each, empty when nothing is.
std::vector<std::string> estimate_warnings(const Estimate& estimate) {
  std::vector<std::string> warnings;
  if (!estimate.converged) {
    warnings.push_back(to_string(estimate.method) + " did not converge in " +
                       std::to_string(estimate.iterations) +
                       " iterations: the estimate is its last accepted point");
  }
  const PlausibilityLimits limits;
  const EstimatedComponents estimated{estimate.estimate_elevation, estimate.estimate_time};
  for (const RadarEstimate& r : estimate.radars) {
    const std::string why = implausible_component(r.bias, limits, estimated);
    if (!why.empty()) {
      warnings.push_back(sensor_name(r.id, r.channel) + ": " + why +
                         " (implausible: check its site and the plots' radar ids)");
    }
  }
  return warnings;
}

int run_estimate(const EstimateArgs& args) {
  auto fail = [](const std::string& message) {
    std::cerr << "radbias estimate: " << message << "\n";
    return 1;
  };
  PhaseClock clock(args.phases);
  auto radars = io::read_sites_yaml(args.sites_path);
  if (!radars) return fail(radars.error());
  std::vector<Plot> plots;
  std::vector<AdsbReport> adsb;
  asterix::AsterixReadOptions asterix_options;
  asterix_options.decode.cat021_edition = *asterix::parse_cat021_edition(args.cat021_edition);
  if (asterix::looks_like_asterix(args.plots_path)) {
    auto input = read_asterix_of_sites(args.plots_path, args.sites_path, *radars,
                                       args.accept_damaged, args.site_mismatch_m, asterix_options);
    if (!input) return fail(input.error());
    *radars = std::move(input->radars);
    plots = std::move(input->plots);
    adsb = std::move(input->adsb);
  } else {
    auto read = io::read_plots_csv(args.plots_path, *radars);
    if (!read) return fail(read.error());
    plots = std::move(read.value());
  }
  if (!args.adsb_path.empty()) {
    if (args.no_adsb) return fail("--adsb and --no-adsb contradict each other");
    auto read = read_adsb_file(args.adsb_path, args.accept_damaged, asterix_options);
    if (!read) return fail(read.error());
    adsb = std::move(read.value());
  }
  if (args.no_adsb) adsb.clear();
  clock.mark("read");

  EstimatorOptions options;
  options.advise_buffer = io::advise_huge_pages;
  options.prune = args.prune;
  options.estimate_elevation = args.elevation;
  options.estimate_time = args.time_offset;
  if (args.time_reference != "mean") {
    const auto id = parse_radar_id(args.time_reference);
    if (!id) {
      return fail("--time-reference: expected a radar id (1..65535) or mean, got '" +
                  args.time_reference + "'");
    }
    options.time_reference = *id;
  }
  options.deg_kind = *deg_kind_from_string(args.deg);  // CLI11 checked the name
  options.wls.cluster_bucket_s = args.cluster_s;
  options.method = *estimation_method_from_string(args.method);  // CLI11 checked the name
  options.trajectory.knot_spacing_s = args.knot_spacing_s;
  options.adsb.sigma_vertical_m = args.adsb_sigma_vertical_m;
  if (args.phases) {
    options.phase_done = [&clock](EstimatePhase phase) { clock.mark(phase_name(phase)); };
  }
  const auto estimate = estimate_biases(*radars, plots, options, adsb);
  if (!estimate) return fail(args.plots_path + ": " + estimate.error());
  if (args.table) {
    print_table(*estimate);
  } else {
    std::cout << io::estimate_json(*estimate).dump(2) << "\n";
  }
  std::cout.flush();
  clock.mark("write");
  const std::vector<std::string> warnings = estimate_warnings(*estimate);
  for (const std::string& warning : warnings) {
    std::cerr << "radbias estimate: warning: " << warning << "\n";
  }
  return warnings.empty() ? 0 : 3;
}

}  // namespace

Command add_estimate_command(CLI::App& app) {
  auto args = std::make_shared<EstimateArgs>();
  CLI::App* sub = app.add_subcommand(
      "estimate", "estimate radar biases from recorded plots; prints JSON (SI units)");
  sub->add_option("--sites", args->sites_path, "radar sites YAML")->required();
  sub->add_option("--plots", args->plots_path,
                  "plots CSV, or an ASTERIX recording (pcap, pcapng, raw)")
      ->required();
  sub->add_option("--site-mismatch-m", args->site_mismatch_m,
                  "ASTERIX: warn when a sites-file position is further than this from the "
                  "radar's own I034/120")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--cat021-edition", args->cat021_edition,
                  "ASTERIX: the edition of the CAT021 records (ADS-B), which they do not say: "
                  "2.1 ... 2.6 (one UAP) or 0.23")
      ->check(CLI::Validator(cat021_edition_error, "EDITION"))
      ->capture_default_str();
  sub->add_flag("--prune", args->prune, "run the paper's greedy pruning pass before solving");
  sub->add_option("--method", args->method,
                  "wls: single-pass weighted least squares; iterated: Gauss-Newton with "
                  "re-synchronisation; ml: maximum likelihood on the raw plots")
      ->check(CLI::IsMember({"wls", "iterated", "ml"}))
      ->capture_default_str();
  sub->add_option("--knot-s", args->knot_spacing_s,
                  "ml: knot spacing of each target's trajectory spline, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--deg", args->deg, "observability measure: raw (SI units) or scaled")
      ->check(CLI::IsMember({"raw", "scaled"}))
      ->capture_default_str();
  sub->add_flag("--elevation", args->elevation, "also estimate each radar's elevation offset");
  sub->add_flag("--time-offset", args->time_offset,
                "also estimate each radar's time offset (reported minus true time, s)");
  sub->add_option("--time-reference", args->time_reference,
                  "what the time offsets are relative to: a radar id (its offset is 0) or mean")
      ->capture_default_str();
  sub->add_option("--cluster-s", args->cluster_s,
                  "time bucket of the cluster jackknife covariance, seconds (0: 120 s, "
                  "shortened towards 30 s for short recordings)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--adsb", args->adsb_path,
                  "ADS-B reports as an absolute reference (ml): the ADS-B CSV or an ASTERIX "
                  "file's CAT021; by default those of an ASTERIX --plots");
  sub->add_flag("--no-adsb", args->no_adsb, "leave ADS-B reports out");
  sub->add_option("--adsb-sigma-vertical-m", args->adsb_sigma_vertical_m,
                  "noise of ADS-B geometric heights, metres")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_flag("--table", args->table, "print a table for people (drg in %, da in mrad)");
  sub->add_flag("--accept-damaged", args->accept_damaged,
                "a damaged capture (cut short): estimate on the packets before the damage, with "
                "a warning, instead of refusing it");
  sub->add_flag("--phases", args->phases,
                "print the CPU and wall seconds of each phase on stderr (phase NAME CPU_S WALL_S)");
  return [args] { return run_estimate(*args); };
}

}  // namespace radbias::tools
