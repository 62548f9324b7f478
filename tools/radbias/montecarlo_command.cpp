// `radbias montecarlo --scenario S.yaml --runs N` (interfaces.md section 3):
// the paper's Table 1 for a scenario. Run r simulates the scenario with seed
// seed0 + r and estimates the biases with every requested method, on all
// observations and on the pruned set; the table gives the mean and spread of
// each bias over the runs beside the truth and the Cramer-Rao bound.
//
// Runs are independent and deterministic, so they are spread over threads and
// stored by run index: the result does not depend on the number of threads.
// This file holds the command: its options and their checks, the truth and
// the Cramer-Rao bound, the runs spread over threads; one run is
// montecarlo_run.h, the statistics and the table montecarlo_report.h.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "../common/seed.h"
#include "commands.h"
#include "montecarlo_report.h"
#include "montecarlo_run.h"
#include "radbias/bound.h"
#include "radbias/channels.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/text_file.h"
#include "radbias/simulator.h"

namespace radbias::tools {
namespace {

int fail(const std::string& message) {
  std::cerr << "radbias montecarlo: " << message << "\n";
  return 1;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The progress of the runs on stderr, redrawn in place; only on a terminal,
// where a carriage return means something.
class ProgressBar {
 public:
  explicit ProgressBar(int total) : total_(total), enabled_(isatty(STDERR_FILENO) == 1) {}

  void draw(int done, double elapsed_s) const {
    if (!enabled_) return;
    constexpr int kWidth = 40;
    const int filled = total_ > 0 ? done * kWidth / total_ : kWidth;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(kWidth, '.');
    const double eta_s = done > 0 ? elapsed_s * (total_ - done) / done : 0.0;
    std::fprintf(stderr, "\r[%s] %d/%d runs, %.0f s, about %.0f s left ", bar.c_str(), done, total_,
                 elapsed_s, eta_s);
    std::fflush(stderr);
  }
  void finish() const {
    if (enabled_) std::fprintf(stderr, "\n");
  }

 private:
  int total_;
  bool enabled_;
};

int run_montecarlo(const MonteCarloArgs& given) {
  MonteCarloArgs args = given;
  if (args.time_reference != "mean") {
    std::uint16_t id = 0;
    const std::string& text = args.time_reference;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), id);
    if (error != std::errc() || end != text.data() + text.size() || id == 0) {
      return fail("--time-reference: expected a radar id (1..65535) or mean, got '" + text + "'");
    }
    args.time_reference_id = id;
  }
  const Result<Scenario> scenario = io::read_scenario_yaml(args.scenario_path);
  if (!scenario) return fail(scenario.error());
  const Result<std::uint64_t> seed0_parsed = parse_seed("--seed0", args.seed0_text, scenario->seed);
  if (!seed0_parsed) return fail(seed0_parsed.error());
  const std::uint64_t seed0 = *seed0_parsed;
  const auto methods = parse_methods(args.methods_text);
  if (!methods) return fail(methods.error());
  args.use_adsb = !args.no_adsb && std::any_of(scenario->targets.begin(), scenario->targets.end(),
                                               [](const SimulatedTarget& t) { return t.adsb; });
  if (args.use_adsb && std::any_of(methods->begin(), methods->end(), [](const Variant& v) {
        return v.online || v.method != EstimationMethod::kMl;
      })) {
    return fail("the scenario has ADS-B, which only ml takes: --methods ml, or --no-adsb");
  }
  if (std::any_of(scenario->radars.begin(), scenario->radars.end(),
                  [](const SimulatedRadar& r) { return r.radar.separate_channels; }) &&
      std::any_of(methods->begin(), methods->end(), [](const Variant& v) { return v.online; })) {
    return fail(
        "the scenario has a radar with channels: separate, which montecarlo's online variant "
        "does not take yet (the service's estimator does: docs/interfaces.md section 6): "
        "--methods wls,iterated,ml");
  }
  if (args.time_offset) {
    if (std::any_of(methods->begin(), methods->end(), [](const Variant& v) { return v.online; })) {
      return fail("--time-offset: the online estimator does not estimate time offsets yet");
    }
    if (args.time_reference_id && std::none_of(scenario->radars.begin(), scenario->radars.end(),
                                               [&](const SimulatedRadar& r) {
                                                 return r.radar.id == *args.time_reference_id;
                                               })) {
      return fail("--time-reference: radar " + args.time_reference + " is not in the scenario");
    }
  }
  const DegKind deg = *deg_kind_from_string(args.deg);  // CLI11 checked the name
  // Fail on an unwritable output now rather than after the runs.
  if (!args.json_path.empty()) {
    if (auto written = io::write_text_file(args.json_path, ""); !written) {
      return fail(written.error());
    }
  }

  Report report;
  report.scenario = &*scenario;
  report.args = &args;
  report.seed0 = seed0;
  report.deg = deg;
  for (const Variant& variant : *methods) {
    report.variants.push_back(variant);
    // The service's estimator runs as configured, without a pruned twin.
    if (!args.no_prune && !args.time_offset && !args.use_adsb && !variant.online)
      report.variants.push_back({variant.method, true});
  }
  report.per_radar = parameters_per_radar(args);
  // The true time offsets against the estimate's reference.
  double reference_time_s = 0.0;
  for (const SimulatedRadar& radar : scenario->radars) {
    if (args.use_adsb) {
      break;  // against ADS-B the time offsets are absolute
    } else if (!args.time_reference_id) {
      reference_time_s += radar.bias.time_offset_s / static_cast<double>(scenario->radars.size());
    } else if (radar.radar.id == *args.time_reference_id) {
      reference_time_s = radar.bias.time_offset_s;
    }
  }
  // Per sensor: a radar with separate channels is its SSR then its PSR
  // channel (core/include/radbias/channels.h).
  const std::vector<Radar> radars = scenario_radars(*scenario);
  const std::vector<Radar> sensors = channel_sensors(radars);
  const std::vector<RadarBias> sensor_truth = sensor_biases(*scenario);
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    report.radar_ids.push_back(sensors[i].id);
    report.channels.push_back(sensors[i].channel);
    RadarBias truth = sensor_truth[i];
    truth.time_offset_s -= reference_time_s;
    for (int k = 0; k < report.per_radar; ++k) report.truth.push_back(component(truth, k));
  }

  const unsigned hardware = std::max(1u, std::thread::hardware_concurrency());
  report.threads = args.threads > 0 ? args.threads : static_cast<int>(hardware);
  report.threads = std::min(report.threads, args.runs);

  const auto start = std::chrono::steady_clock::now();
  std::vector<RunRecord> records(static_cast<std::size_t>(args.runs));
  std::atomic<int> next_run{0};
  std::atomic<int> runs_done{0};
  auto worker = [&] {
    for (int run = next_run++; run < args.runs; run = next_run++) {
      records[static_cast<std::size_t>(run)] = run_one(
          *scenario, radars, seed0 + static_cast<std::uint64_t>(run), report.variants, args, deg);
      ++runs_done;
    }
  };
  std::vector<std::thread> workers;
  workers.reserve(static_cast<std::size_t>(report.threads));
  for (int t = 0; t < report.threads; ++t) workers.emplace_back(worker);

  // The bound of the first run's plot times and geometry (they are the same
  // for every seed: the seed changes the noise, not the timing).
  {
    const std::vector<SimulatedPlot> first = simulate(*scenario, seed0);
    EstimatorOptions options;
    options.trajectory.knot_spacing_s = args.knot_spacing_s;
    options.estimate_time = args.time_offset;
    options.time_reference = args.time_reference_id;
    Result<BiasBound> bound = cramer_rao_bound(
        *scenario, first, options,
        args.use_adsb ? simulate_adsb(*scenario, seed0) : std::vector<AdsbReport>{});
    if (bound) {
      report.bound = std::move(bound).value();
    } else {
      report.bound_error = bound.error();
    }
  }

  const ProgressBar progress(args.runs);
  while (runs_done.load() < args.runs) {
    progress.draw(runs_done.load(), seconds_since(start));
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
  }
  for (std::thread& thread : workers) thread.join();
  progress.draw(args.runs, seconds_since(start));
  progress.finish();
  report.wall_s = seconds_since(start);

  report.crlb_std.assign(report.truth.size(), kNaN);
  if (report.bound) {
    for (std::size_t radar = 0; radar < report.radar_ids.size(); ++radar) {
      for (int k = 0; k < report.per_radar; ++k) {
        report.crlb_std[radar * report.per_radar + static_cast<std::size_t>(k)] =
            component(report.bound->radars[radar].std, k);
      }
    }
  }
  for (const RunRecord& record : records) report.simulate_seconds_total += record.simulate_seconds;
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    report.stats.push_back(aggregate(records, v, report.truth, report.crlb_std));
  }

  print_table(report);
  if (!args.json_path.empty()) {
    if (auto written =
            io::write_text_file(args.json_path, report_json(report, records).dump(1) + "\n");
        !written) {
      return fail(written.error());
    }
  }
  return 0;
}

}  // namespace

Command add_montecarlo_command(CLI::App& app) {
  auto args = std::make_shared<MonteCarloArgs>();
  CLI::App* sub = app.add_subcommand(
      "montecarlo",
      "Monte-Carlo runs of a scenario: the paper's Table 1 for each method, all data and pruned, "
      "with RMSE, the Cramer-Rao bound and Deg statistics");
  sub->add_option("--scenario", args->scenario_path, "scenario YAML file")->required();
  sub->add_option("--runs", args->runs, "number of runs (run r uses seed seed0 + r)")
      ->required()
      ->check(CLI::Range(1, 10000000));
  sub->add_option("--seed0", args->seed0_text, "seed of the first run (default: the scenario's)");
  sub->add_option(
         "--methods", args->methods_text,
         "comma-separated estimators: wls, iterated, ml, and online (the service's estimator)")
      ->capture_default_str();
  sub->add_option("--deg", args->deg, "observability measure for Deg and pruning: raw or scaled")
      ->check(CLI::IsMember({"raw", "scaled"}))
      ->capture_default_str();
  sub->add_option("--threads", args->threads, "worker threads (default: one per hardware thread)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--json", args->json_path, "also write every statistic and per-run value (SI)");
  sub->add_flag("--no-prune", args->no_prune, "skip the pruned set");
  sub->add_flag("--no-adsb", args->no_adsb,
                "leave the scenario's ADS-B out (with it, only ml runs, against ADS-B)");
  sub->add_flag("--time-offset", args->time_offset,
                "also estimate each radar's time offset (pruning then is skipped)");
  sub->add_option("--time-reference", args->time_reference,
                  "with --time-offset: the reference of the time offsets, a radar id or mean")
      ->capture_default_str();
  sub->add_option("--cluster-s", args->cluster_s,
                  "time bucket of the cluster jackknife covariance, seconds (0: automatic)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--knot-s", args->knot_spacing_s,
                  "ml and the bound: knot spacing of each trajectory spline, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return [args] { return run_montecarlo(*args); };
}

}  // namespace radbias::tools
