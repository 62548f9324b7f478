#include "radbias/estimator.h"

#include <cmath>
#include <unordered_map>

#include "radbias/normal_equations.h"
#include "radbias/pruning.h"

namespace radbias {

std::string to_string(EstimationMethod method) {
  switch (method) {
    case EstimationMethod::kWls:
      return "wls";
  }
  return "unknown";
}

Result<std::vector<Observation>> form_observations(const std::vector<Radar>& radars,
                                                   const std::vector<Plot>& plots,
                                                   const BiasLayout& layout,
                                                   const SyncOptions& options,
                                                   SyncCounters* counters) {
  std::unordered_map<std::uint16_t, int> index_of;
  std::vector<RadarModel> models;
  for (const Radar& radar : radars) {
    index_of.emplace(radar.id, static_cast<int>(models.size()));
    models.emplace_back(radar);
  }
  Synchroniser synchroniser(std::move(models), layout, options);
  std::vector<Observation> observations;
  for (const Plot& plot : plots) {
    const auto it = index_of.find(plot.radar_id);
    if (it == index_of.end()) {
      return Result<std::vector<Observation>>::failure("plot of unknown radar " +
                                                       std::to_string(plot.radar_id));
    }
    synchroniser.add_plot(it->second, plot, &observations);
  }
  if (counters != nullptr) *counters = synchroniser.counters();
  return observations;
}

Result<Estimate> estimate_biases(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                 const EstimatorOptions& options) {
  const BiasLayout layout{static_cast<int>(radars.size()), options.estimate_elevation};
  Estimate estimate;
  estimate.method = options.method;
  estimate.deg_kind = options.deg_kind;
  estimate.estimate_elevation = options.estimate_elevation;
  estimate.pruned = options.prune;

  auto observations = form_observations(radars, plots, layout, options.sync, &estimate.sync);
  if (!observations) return Result<Estimate>::failure(observations.error());
  estimate.observations_total = static_cast<int>(observations->size());
  if (observations->empty()) {
    return Result<Estimate>::failure(
        "no observations: no two radars saw the same target within a scan period");
  }

  std::vector<bool> used;
  if (options.prune) {
    const PruneResult pruned = prune_observations(*observations, layout, options.deg_kind);
    used = pruned.kept;
    estimate.deg_all = pruned.deg_before;
    estimate.deg = pruned.deg_after;
  } else {
    NormalEquations normal(layout);
    for (const Observation& obs : *observations) normal.add(obs);
    estimate.deg_all = observability(normal.a(), options.deg_kind);
    estimate.deg = estimate.deg_all;
  }

  auto solution = solve_wls(*observations, used, layout, options.wls);
  if (!solution) return Result<Estimate>::failure(solution.error());
  estimate.solution = std::move(solution.value());
  estimate.observations_used = estimate.solution.observations;

  const Eigen::VectorXd& x = estimate.solution.x;
  const Eigen::VectorXd sd = estimate.solution.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < layout.radar_count; ++i) {
    const int o = layout.offset(i);
    RadarEstimate radar;
    radar.id = radars[i].id;
    radar.bias = {x(o), x(o + 1), x(o + 2), options.estimate_elevation ? x(o + 3) : 0.0};
    radar.std = {sd(o), sd(o + 1), sd(o + 2), options.estimate_elevation ? sd(o + 3) : 0.0};
    estimate.radars.push_back(radar);
  }
  return estimate;
}

}  // namespace radbias
