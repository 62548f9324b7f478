// The offline estimation chain: plots -> synchronise -> observe -> accumulate
// -> solve (+ Deg, + prune). `radbias estimate` is a thin shell over this.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/observability.h"
#include "radbias/result.h"
#include "radbias/solver.h"
#include "radbias/synchroniser.h"

namespace radbias {

enum class EstimationMethod { kWls };
std::string to_string(EstimationMethod method);

struct EstimatorOptions {
  EstimationMethod method = EstimationMethod::kWls;
  bool estimate_elevation = false;
  bool prune = false;
  DegKind deg_kind = DegKind::kRaw;
  SyncOptions sync;
  WlsOptions wls;
};

struct RadarEstimate {
  std::uint16_t id = 0;
  RadarBias bias;  // estimate, SI
  RadarBias std;   // reported standard deviations, SI (elevation 0 if not estimated)
};

struct Estimate {
  EstimationMethod method = EstimationMethod::kWls;
  DegKind deg_kind = DegKind::kRaw;
  bool estimate_elevation = false;
  bool pruned = false;  // the pruning pass ran
  SyncCounters sync;
  int observations_total = 0;
  int observations_used = 0;
  double deg = 0.0;      // Deg of the used set, of deg_kind
  double deg_all = 0.0;  // Deg of all observations, of deg_kind
  WlsSolution solution;
  std::vector<RadarEstimate> radars;  // in the order of the radar list
};

// Forms every observation of the plots (sorted by time; radar ids must be in
// `radars`).
Result<std::vector<Observation>> form_observations(const std::vector<Radar>& radars,
                                                   const std::vector<Plot>& plots,
                                                   const BiasLayout& layout,
                                                   const SyncOptions& options,
                                                   SyncCounters* counters);

Result<Estimate> estimate_biases(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                 const EstimatorOptions& options);

}  // namespace radbias
