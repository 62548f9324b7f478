// One run of `radbias montecarlo` (montecarlo_command.cpp): the scenario
// simulated with one seed and estimated by every estimator of the table,
// offline (estimate_biases) or as the service runs (OnlineEstimator with
// deployed_service_options()); and what each estimate leaves for the
// statistics (montecarlo_report.h).
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/observability.h"
#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::tools {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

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

// One estimator configuration of the table: a method on all observations or
// on the pruned set, or the service's own estimator (online).
struct Variant {
  EstimationMethod method = EstimationMethod::kWls;
  bool pruned = false;
  bool online = false;
  std::string method_name() const { return online ? "online" : to_string(method); }
  std::string name() const { return method_name() + (pruned ? " pruned" : " all"); }
};

// "wls,iterated,ml,online" -> the estimators, in the order given, each once
// (online: the service's estimator, Variant::online).
Result<std::vector<Variant>> parse_methods(const std::string& text);

// The biases in the order of the table: per radar (drb, drg, da[, dt]), SI
// units; dt with --time-offset.
inline constexpr int kMaxParametersPerRadar = 4;
inline int parameters_per_radar(const MonteCarloArgs& args) { return args.time_offset ? 4 : 3; }
// Component k of that order.
double component(const RadarBias& bias, int k);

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

// The run of `seed`: the scenario simulated (with its ADS-B if
// args.use_adsb) and estimated by every variant, in their order.
RunRecord run_one(const Scenario& scenario, const std::vector<Radar>& radars, std::uint64_t seed,
                  const std::vector<Variant>& variants, const MonteCarloArgs& args, DegKind deg);

}  // namespace radbias::tools
