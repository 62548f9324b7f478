// The table of `radbias montecarlo` (montecarlo_command.cpp): the runs'
// outcomes (montecarlo_run.h) gathered per variant into the statistics of
// the paper's Table 1 (mean and spread of each bias beside the truth and the
// Cramer-Rao bound, RMSE, reported sigma against the spread, coverage, Deg),
// printed for people and written as JSON with every per-run value.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "montecarlo_run.h"
#include "radbias/bound.h"
#include "radbias/monte_carlo.h"
#include "radbias/observability.h"
#include "radbias/simulator.h"

namespace radbias::tools {

// The JSON keys of the parameters, in the order of montecarlo_run.h.
extern const char* const kParameterKeys[kMaxParametersPerRadar];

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

// The statistics of variant `variant` over the runs; truth and crlb_std per
// parameter, SI (crlb_std NaN where the bound failed).
VariantStats aggregate(const std::vector<RunRecord>& records, std::size_t variant,
                       const std::vector<double>& truth, const std::vector<double>& crlb_std);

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
  std::vector<std::uint16_t> radar_ids;  // per sensor (channels.h)
  std::vector<Channel> channels;         // per sensor: kWhole, or a separate radar's channel
  std::vector<double> truth;             // per parameter, SI
  std::vector<double> crlb_std;          // per parameter, SI; NaN if the bound failed
  std::optional<BiasBound> bound;
  std::string bound_error;
  double simulate_seconds_total = 0.0;
};

// The tables on stdout: drb in m, drg in %, da in mrad, dt in ms.
void print_table(const Report& report);

// Every statistic and per-run value, SI (interfaces.md, section 3).
nlohmann::json report_json(const Report& report, const std::vector<RunRecord>& records);

}  // namespace radbias::tools
