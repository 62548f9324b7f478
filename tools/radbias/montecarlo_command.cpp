// `radbias montecarlo --scenario S.yaml --runs N` (interfaces.md section 3):
// the paper's Table 1 for a scenario. Run r simulates the scenario with seed
// seed0 + r and estimates the biases with every requested method, on all
// observations and on the pruned set; the table gives the mean and spread of
// each bias over the runs beside the truth and the Cramer-Rao bound.
//
// Runs are independent and deterministic, so they are spread over threads and
// stored by run index: the result does not depend on the number of threads.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "../common/seed.h"
#include "commands.h"
#include "radbias/bound.h"
#include "radbias/estimator.h"
#include "radbias/io/memory_advice.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/text_file.h"
#include "radbias/monte_carlo.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"

namespace radbias::tools {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct MonteCarloArgs {
  std::string scenario_path;
  int runs = 0;
  std::string seed0_text;  // empty: the scenario's seed
  std::string methods_text = "wls,iterated,ml";
  std::string deg = "raw";
  int threads = 0;  // 0: one per hardware thread
  std::string json_path;
  bool no_prune = false;
  double cluster_s = 0.0;  // automatic, as radbias estimate
  double knot_spacing_s = 10.0;
  bool time_offset = false;                        // also estimate each radar's time offset
  std::string time_reference = "mean";             // a radar id or mean
  std::optional<std::uint16_t> time_reference_id;  // parsed from time_reference
  bool no_adsb = false;                            // leave the scenario's ADS-B out
  bool use_adsb = false;  // the scenario has ADS-B and ml takes it (set by run_montecarlo)
};

int fail(const std::string& message) {
  std::cerr << "radbias montecarlo: " << message << "\n";
  return 1;
}

// One estimator configuration of the table: a method on all observations or
// on the pruned set, or the service's own estimator (online).
struct Variant {
  EstimationMethod method = EstimationMethod::kWls;
  bool pruned = false;
  bool online = false;
  std::string method_name() const { return online ? "online" : to_string(method); }
  std::string name() const { return method_name() + (pruned ? " pruned" : " all"); }
};

// The biases in the order of the table: per radar (drb, drg, da[, dt]), SI
// units; dt with --time-offset.
constexpr int kMaxParametersPerRadar = 4;
const char* const kParameterKeys[kMaxParametersPerRadar] = {"range_offset_m", "range_gain",
                                                            "azimuth_offset_rad", "time_offset_s"};
// Units for people: drb in m, drg in %, da in mrad (method.md section 2), dt in ms.
const char* const kParameterLabels[kMaxParametersPerRadar] = {"drb", "drg", "da", "dt"};
const char* const kParameterUnits[kMaxParametersPerRadar] = {"m", "%", "mrad", "ms"};
const double kDisplayScale[kMaxParametersPerRadar] = {1.0, 100.0, 1000.0, 1000.0};

int parameters_per_radar(const MonteCarloArgs& args) { return args.time_offset ? 4 : 3; }

double component(const RadarBias& bias, int k) {
  switch (k) {
    case 0:
      return bias.range_offset_m;
    case 1:
      return bias.range_gain;
    case 2:
      return bias.azimuth_offset_rad;
    default:
      return bias.time_offset_s;
  }
}

// What one estimate of one run leaves for the statistics.
struct Outcome {
  bool ok = false;
  std::string error;
  std::vector<double> value;  // per parameter, SI
  std::vector<double> std;    // reported standard deviation, SI
  double deg = kNaN;
  double deg_all = kNaN;
  int observations_used = 0;
  int observations_total = 0;
  int iterations = 0;
  bool converged = false;
  std::string covariance_kind;
  double seconds = 0.0;  // time of the estimate (one thread)
};

struct RunRecord {
  std::uint64_t seed = 0;
  int plots = 0;
  double simulate_seconds = 0.0;
  std::vector<Outcome> outcomes;  // per variant
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EstimatorOptions options_for(const Variant& variant, const MonteCarloArgs& args, DegKind deg) {
  EstimatorOptions options;
  options.advise_buffer = io::advise_huge_pages;
  options.method = variant.method;
  options.prune = variant.pruned;
  options.deg_kind = deg;
  options.wls.cluster_bucket_s = args.cluster_s;
  options.trajectory.knot_spacing_s = args.knot_spacing_s;
  options.estimate_time = args.time_offset;
  options.time_reference = args.time_reference_id;
  return options;
}

// estimate_biases, with an exception (not expected of the core) turned into
// a failed run: counted like any failure instead of taking every other run
// down with the process.
Result<Estimate> estimate_guarded(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                  const EstimatorOptions& options,
                                  const std::vector<AdsbReport>& adsb) {
  try {
    return estimate_biases(radars, plots, options, adsb);
  } catch (const std::exception& error) {
    return Result<Estimate>::failure(std::string("exception: ") + error.what());
  }
}

// The service's estimator in process, as radbias-service runs it with the
// shipped configuration (deploy/radbias-service.yaml): ml on a window of an
// hour, solved every 10 s of measurement time and every 2000 plots, plots
// in time order. Its outcome is the estimate after the last plot (the feed
// then flushed); it converged if every radar was VALID before the flush.
Outcome estimate_online(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                        const MonteCarloArgs& args, DegKind deg) {
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kMl;
  options.estimator.deg_kind = deg;
  options.estimator.wls.cluster_bucket_s = args.cluster_s;
  options.estimator.trajectory.knot_spacing_s = args.knot_spacing_s;
  options.window_s = 3600.0;
  options.solve_every_observations = 2000;
  options.threads = 1;  // the runs are spread over the threads already
  Outcome outcome;
  try {
    OnlineEstimator estimator(options);
    for (const Radar& radar : radars) {
      if (auto added = estimator.set_radar(radar); !added) {
        outcome.error = added.error();
        return outcome;
      }
    }
    for (const Plot& plot : plots) estimator.add_plot(plot);
    outcome.converged = true;
    for (const RadarEstimateState& state : estimator.estimate().radars) {
      outcome.converged = outcome.converged && state.status == BiasStatus::kValid;
    }
    estimator.flush_silent();
    const OnlineEstimate& estimate = estimator.estimate();
    for (const RadarEstimateState& state : estimate.radars) {
      if (!state.has_solution) {
        outcome.error = estimate.message.empty() ? "a radar has no solution" : estimate.message;
        return outcome;
      }
      for (int k = 0; k < parameters_per_radar(args); ++k) {
        outcome.value.push_back(component(state.bias, k));
        outcome.std.push_back(component(state.std, k));
      }
    }
    outcome.ok = true;
    outcome.deg = estimate.deg;
    outcome.deg_all = estimate.deg;
    outcome.observations_used = estimate.observations_used;
    outcome.observations_total = estimator.observations_held();
    outcome.iterations = estimate.solves;
    outcome.covariance_kind = to_string(estimate.covariance_kind);
  } catch (const std::exception& error) {
    outcome.error = std::string("exception: ") + error.what();
  }
  return outcome;
}

RunRecord run_one(const Scenario& scenario, const std::vector<Radar>& radars, std::uint64_t seed,
                  const std::vector<Variant>& variants, const MonteCarloArgs& args, DegKind deg) {
  RunRecord record;
  record.seed = seed;
  const auto simulate_start = std::chrono::steady_clock::now();
  const std::vector<SimulatedPlot> simulated = simulate(scenario, seed);
  std::vector<Plot> plots;
  plots.reserve(simulated.size());
  for (const SimulatedPlot& p : simulated) plots.push_back(p.plot);
  record.plots = static_cast<int>(plots.size());
  const std::vector<AdsbReport> adsb =
      args.use_adsb ? simulate_adsb(scenario, seed) : std::vector<AdsbReport>{};
  record.simulate_seconds = seconds_since(simulate_start);

  for (const Variant& variant : variants) {
    Outcome outcome;
    const auto start = std::chrono::steady_clock::now();
    if (variant.online) {
      outcome = estimate_online(radars, plots, args, deg);
      outcome.seconds = seconds_since(start);
      record.outcomes.push_back(std::move(outcome));
      continue;
    }
    const Result<Estimate> estimate =
        estimate_guarded(radars, plots, options_for(variant, args, deg), adsb);
    outcome.seconds = seconds_since(start);
    if (!estimate) {
      outcome.error = estimate.error();
    } else {
      outcome.ok = true;
      for (const RadarEstimate& radar : estimate->radars) {
        for (int k = 0; k < parameters_per_radar(args); ++k) {
          outcome.value.push_back(component(radar.bias, k));
          outcome.std.push_back(component(radar.std, k));
        }
      }
      outcome.deg = estimate->deg;
      outcome.deg_all = estimate->deg_all;
      outcome.observations_used = estimate->observations_used;
      outcome.observations_total = estimate->observations_total;
      outcome.iterations = estimate->iterations;
      outcome.converged = estimate->converged;
      outcome.covariance_kind = to_string(estimate->solution.covariance_kind);
    }
    record.outcomes.push_back(std::move(outcome));
  }
  return record;
}

struct VariantStats {
  int ok = 0;
  int failures = 0;
  int not_converged = 0;
  std::map<std::string, int> errors;            // message -> count
  std::map<std::string, int> covariance_kinds;  // kind -> count
  Moments deg;
  Moments deg_all;
  double observations_used_mean = kNaN;
  double observations_total_mean = kNaN;
  double iterations_mean = kNaN;
  double seconds_total = 0.0;
  std::vector<ParameterStats> parameters;
};

VariantStats aggregate(const std::vector<RunRecord>& records, std::size_t variant,
                       const std::vector<double>& truth, const std::vector<double>& crlb_std) {
  VariantStats stats;
  std::vector<double> deg, deg_all, used, total, iterations;
  const std::size_t parameters = truth.size();
  std::vector<std::vector<double>> values(parameters), stds(parameters);
  for (const RunRecord& record : records) {
    const Outcome& o = record.outcomes[variant];
    stats.seconds_total += o.seconds;
    if (!o.ok) {
      ++stats.failures;
      ++stats.errors[o.error];
      continue;
    }
    ++stats.ok;
    if (!o.converged) ++stats.not_converged;
    ++stats.covariance_kinds[o.covariance_kind];
    deg.push_back(o.deg);
    deg_all.push_back(o.deg_all);
    used.push_back(o.observations_used);
    total.push_back(o.observations_total);
    iterations.push_back(o.iterations);
    for (std::size_t k = 0; k < parameters; ++k) {
      values[k].push_back(o.value[k]);
      stds[k].push_back(o.std[k]);
    }
  }
  stats.deg = moments_of(deg);
  stats.deg_all = moments_of(deg_all);
  stats.observations_used_mean = moments_of(used).mean;
  stats.observations_total_mean = moments_of(total).mean;
  stats.iterations_mean = moments_of(iterations).mean;
  for (std::size_t k = 0; k < parameters; ++k) {
    stats.parameters.push_back(parameter_stats(values[k], stds[k], truth[k], crlb_std[k]));
  }
  return stats;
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

std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string general(double value) {
  if (!std::isfinite(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Decimals of a "mean / std" cell per parameter kind (in display units):
// drb in m to 0.1, drg in % to 1e-4, da in mrad to 1e-3.
const int kDecimals[kMaxParametersPerRadar] = {1, 4, 3, 2};

struct Report {
  const Scenario* scenario = nullptr;
  const MonteCarloArgs* args = nullptr;
  int per_radar = 3;  // parameters per radar
  std::uint64_t seed0 = 0;
  int threads = 0;
  DegKind deg = DegKind::kRaw;
  double wall_s = 0.0;
  std::vector<Variant> variants;
  std::vector<VariantStats> stats;
  std::vector<std::uint16_t> radar_ids;
  std::vector<double> truth;     // per parameter, SI
  std::vector<double> crlb_std;  // per parameter, SI; NaN if the bound failed
  std::optional<BiasBound> bound;
  std::string bound_error;
  double simulate_seconds_total = 0.0;
};

std::string parameter_label(const Report& report, std::size_t k) {
  const std::size_t radar = k / report.per_radar;
  const int kind = static_cast<int>(k % report.per_radar);
  return std::string(kParameterLabels[kind]) + std::to_string(report.radar_ids[radar]) + " " +
         kParameterUnits[kind];
}

double display(const Report& report, double si, std::size_t k) {
  return si * kDisplayScale[k % static_cast<std::size_t>(report.per_radar)];
}

void print_table(const Report& report) {
  const Scenario& scenario = *report.scenario;
  const std::size_t parameters = report.truth.size();
  const int runs = report.args->runs;
  std::printf("radbias montecarlo: %s, %d runs (seeds %llu..%llu), Deg %s, %d threads, %.1f s\n",
              scenario.name.c_str(), runs, static_cast<unsigned long long>(report.seed0),
              static_cast<unsigned long long>(report.seed0 + static_cast<std::uint64_t>(runs) - 1),
              to_string(report.deg).c_str(), report.threads, report.wall_s);
  std::printf("\nmean / standard deviation over the runs (drb in m, drg in %%, da in mrad%s)\n",
              report.per_radar == 4 ? ", dt in ms" : "");
  constexpr int kCell = 20;
  std::printf("%-16s", "method, set");
  for (std::size_t k = 0; k < parameters; ++k) {
    std::printf("%*s", kCell, parameter_label(report, k).c_str());
  }
  std::printf("\n%-16s", "truth");
  for (std::size_t k = 0; k < parameters; ++k) {
    std::printf(
        "%*s", kCell,
        number(display(report, report.truth[k], k), kDecimals[k % report.per_radar]).c_str());
  }
  std::printf("\n");
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    std::printf("%-16s", report.variants[v].name().c_str());
    for (std::size_t k = 0; k < parameters; ++k) {
      const ParameterStats& p = report.stats[v].parameters[k];
      const int decimals = kDecimals[k % report.per_radar];
      const std::string cell = number(display(report, p.estimate.mean, k), decimals) + " / " +
                               number(display(report, p.estimate.std, k), decimals + 1);
      std::printf("%*s", kCell, cell.c_str());
    }
    std::printf("\n");
  }
  std::printf("%-16s", "CRLB std");
  for (std::size_t k = 0; k < parameters; ++k) {
    std::printf("%*s", kCell,
                number(display(report, report.crlb_std[k], k), kDecimals[k % report.per_radar] + 1)
                    .c_str());
  }
  std::printf("\n");
  if (!report.bound) std::printf("(the Cramer-Rao bound failed: %s)\n", report.bound_error.c_str());

  struct Row {
    const char* name;
    double ParameterStats::*field;
    bool scaled;  // in display units (otherwise a ratio)
  };
  const Row rows[] = {
      {"RMSE", &ParameterStats::rmse, true},
      {"reported std", &ParameterStats::reported_std_mean, true},
      {"reported/spread", &ParameterStats::reported_over_spread, false},
      {"spread/CRLB", &ParameterStats::spread_over_crlb, false},
      {"within 2 rep. std", &ParameterStats::coverage_2sigma, false},
  };
  for (const Row& row : rows) {
    std::printf("\n%s\n%-16s", row.name, "method, set");
    for (std::size_t k = 0; k < parameters; ++k) {
      std::printf("%*s", kCell, parameter_label(report, k).c_str());
    }
    std::printf("\n");
    for (std::size_t v = 0; v < report.variants.size(); ++v) {
      std::printf("%-16s", report.variants[v].name().c_str());
      for (std::size_t k = 0; k < parameters; ++k) {
        const double value = report.stats[v].parameters[k].*row.field;
        const std::string cell =
            row.scaled ? number(display(report, value, k), kDecimals[k % report.per_radar] + 1)
                       : number(value, 3);
        std::printf("%*s", kCell, cell.c_str());
      }
      std::printf("\n");
    }
  }

  std::printf("\n%-16s %8s %8s %10s %10s %10s %10s %10s %8s %10s\n", "method, set", "ok", "failed",
              "Deg mean", "Deg min", "Deg max", "Deg(all)", "obs used", "iter", "estimate s");
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    const VariantStats& s = report.stats[v];
    std::printf("%-16s %8d %8d %10s %10s %10s %10s %10s %8s %10.1f\n",
                report.variants[v].name().c_str(), s.ok, s.failures, general(s.deg.mean).c_str(),
                general(s.deg.min).c_str(), general(s.deg.max).c_str(),
                general(s.deg_all.mean).c_str(), number(s.observations_used_mean, 0).c_str(),
                number(s.iterations_mean, 1).c_str(), s.seconds_total);
  }
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    const VariantStats& s = report.stats[v];
    if (s.not_converged > 0) {
      std::printf("%s: %d runs did not converge (included above)\n",
                  report.variants[v].name().c_str(), s.not_converged);
    }
    for (const auto& [message, count] : s.errors) {
      std::printf("%s: %d runs failed: %s\n", report.variants[v].name().c_str(), count,
                  message.c_str());
    }
    std::string kinds;
    for (const auto& [kind, count] : s.covariance_kinds) {
      kinds += (kinds.empty() ? "" : ", ") + kind + " " + std::to_string(count);
    }
    std::printf("%s: covariance %s\n", report.variants[v].name().c_str(), kinds.c_str());
  }
  std::printf("simulation %.1f s, estimates in the last column, summed over the threads\n",
              report.simulate_seconds_total);
}

nlohmann::json moments_json(const Moments& m) {
  return {{"mean", m.mean}, {"std", m.std}, {"min", m.min}, {"max", m.max}};
}

nlohmann::json report_json(const Report& report, const std::vector<RunRecord>& records) {
  using nlohmann::json;
  const std::size_t parameters = report.truth.size();
  json truth = json::array();
  json crlb = json::array();
  for (std::size_t radar = 0; radar < report.radar_ids.size(); ++radar) {
    json entry = {{"id", report.radar_ids[radar]}};
    json bound_entry = {{"id", report.radar_ids[radar]}};
    for (int k = 0; k < report.per_radar; ++k) {
      const std::size_t index = radar * report.per_radar + static_cast<std::size_t>(k);
      entry[kParameterKeys[k]] = report.truth[index];
      bound_entry[std::string("std_") + kParameterKeys[k]] =
          report.bound ? component(report.bound->radars[radar].std, k) : kNaN;
    }
    truth.push_back(std::move(entry));
    crlb.push_back(std::move(bound_entry));
  }
  json results = json::array();
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    const VariantStats& s = report.stats[v];
    json parameter_stats = json::array();
    for (std::size_t k = 0; k < parameters; ++k) {
      const ParameterStats& p = s.parameters[k];
      parameter_stats.push_back({
          {"radar_id", report.radar_ids[k / report.per_radar]},
          {"name", kParameterKeys[k % report.per_radar]},
          {"truth", p.truth},
          {"mean", p.estimate.mean},
          {"std", p.estimate.std},
          {"bias", p.estimate.mean - p.truth},
          {"rmse", p.rmse},
          {"reported_std_mean", p.reported_std_mean},
          {"reported_over_spread", p.reported_over_spread},
          {"crlb_std", p.crlb_std},
          {"spread_over_crlb", p.spread_over_crlb},
          {"coverage_2sigma", p.coverage_2sigma},
      });
    }
    // Per-run values for histograms: null where the run failed.
    json per_run = {{"seed", json::array()},       {"ok", json::array()},
                    {"deg", json::array()},        {"observations_used", json::array()},
                    {"estimate_s", json::array()}, {"error", json::array()}};
    std::vector<json> value_columns(parameters, json::array());
    std::vector<json> std_columns(parameters, json::array());
    for (const RunRecord& record : records) {
      const Outcome& o = record.outcomes[v];
      per_run["seed"].push_back(record.seed);
      per_run["ok"].push_back(o.ok);
      per_run["deg"].push_back(o.ok ? json(o.deg) : json(nullptr));
      per_run["observations_used"].push_back(o.ok ? json(o.observations_used) : json(nullptr));
      per_run["estimate_s"].push_back(o.seconds);
      per_run["error"].push_back(o.ok ? json(nullptr) : json(o.error));
      for (std::size_t k = 0; k < parameters; ++k) {
        value_columns[k].push_back(o.ok ? json(o.value[k]) : json(nullptr));
        std_columns[k].push_back(o.ok ? json(o.std[k]) : json(nullptr));
      }
    }
    json per_run_radars = json::array();
    for (std::size_t radar = 0; radar < report.radar_ids.size(); ++radar) {
      json entry = {{"id", report.radar_ids[radar]}};
      for (int k = 0; k < report.per_radar; ++k) {
        const std::size_t index = radar * report.per_radar + static_cast<std::size_t>(k);
        entry[kParameterKeys[k]] = std::move(value_columns[index]);
        entry[std::string("std_") + kParameterKeys[k]] = std::move(std_columns[index]);
      }
      per_run_radars.push_back(std::move(entry));
    }
    per_run["radars"] = std::move(per_run_radars);
    json errors = json::array();
    for (const auto& [message, count] : s.errors) {
      errors.push_back({{"message", message}, {"count", count}});
    }
    results.push_back({
        {"method", report.variants[v].method_name()},
        {"set", report.variants[v].pruned ? "pruned" : "all"},
        {"runs_ok", s.ok},
        {"failures", s.failures},
        {"errors", std::move(errors)},
        {"not_converged", s.not_converged},
        {"covariance_kinds", s.covariance_kinds},
        {"deg", moments_json(s.deg)},
        {"deg_all_observations", moments_json(s.deg_all)},
        {"observations_used_mean", s.observations_used_mean},
        {"observations_total_mean", s.observations_total_mean},
        {"iterations_mean", s.iterations_mean},
        {"estimate_seconds_total", s.seconds_total},
        {"parameters", std::move(parameter_stats)},
        {"per_run", std::move(per_run)},
    });
  }
  json plots = json::array();
  for (const RunRecord& record : records) plots.push_back(record.plots);
  return {
      {"scenario", report.scenario->name},
      {"scenario_file", report.args->scenario_path},
      {"runs", report.args->runs},
      {"seed0", report.seed0},
      {"deg_kind", to_string(report.deg)},
      {"cluster_bucket_s", report.args->cluster_s},
      {"knot_spacing_s", report.args->knot_spacing_s},
      {"time_offsets", report.args->time_offset},
      {"time_reference", !report.args->time_offset ? json(nullptr)
                         : report.args->use_adsb   ? json("adsb")
                                                   : json(report.args->time_reference)},
      {"adsb", report.args->use_adsb},
      {"no_adsb", report.args->no_adsb},
      {"threads", report.threads},
      {"wall_time_s", report.wall_s},
      {"simulate_seconds_total", report.simulate_seconds_total},
      {"truth", {{"radars", std::move(truth)}}},
      {"crlb",
       {{"ok", report.bound.has_value()},
        {"error", report.bound_error},
        {"seed", report.seed0},
        {"radars", std::move(crlb)}}},
      {"plots_per_run", std::move(plots)},
      {"results", std::move(results)},
  };
}

// "wls,iterated,ml,online" -> the estimators, in the order given, each once
// (online: the service's estimator, Variant::online).
Result<std::vector<Variant>> parse_methods(const std::string& text) {
  using R = Result<std::vector<Variant>>;
  std::vector<Variant> methods;
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) {
    Variant variant;
    if (name == "online") {
      variant.method = EstimationMethod::kMl;
      variant.online = true;
    } else if (const auto method = estimation_method_from_string(name)) {
      variant.method = *method;
    } else {
      return R::failure("--methods: unknown method '" + name +
                        "' (known: wls, iterated, ml, online)");
    }
    if (std::any_of(methods.begin(), methods.end(),
                    [&](const Variant& v) { return v.name() == variant.name(); })) {
      return R::failure("--methods: '" + name + "' is listed twice");
    }
    methods.push_back(variant);
  }
  if (methods.empty() || text.back() == ',') {
    return R::failure(
        "--methods: expected a comma-separated list of wls, iterated, ml, online (got '" + text +
        "')");
  }
  return methods;
}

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
  for (const SimulatedRadar& radar : scenario->radars) {
    report.radar_ids.push_back(radar.radar.id);
    RadarBias truth = radar.bias;
    truth.time_offset_s -= reference_time_s;
    for (int k = 0; k < report.per_radar; ++k) report.truth.push_back(component(truth, k));
  }
  const std::vector<Radar> radars = scenario_radars(*scenario);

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
