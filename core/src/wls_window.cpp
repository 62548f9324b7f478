#include "radbias/wls_window.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "radbias/normal_equations.h"
#include "radbias/observability.h"
#include "radbias/pruning.h"
#include "radbias/solver.h"

namespace radbias {

WlsWindowSolve solve_wls_window(std::span<const Observation> window,
                                const std::vector<bool>& solved, const EstimatorOptions& options) {
  const int n = static_cast<int>(solved.size());
  WlsWindowSolve out;
  out.radars.resize(n);
  for (WlsWindowRadar& radar : out.radars) {
    radar.newest_observation_time_s = std::numeric_limits<double>::quiet_NaN();
  }
  // The solved radars in a compact layout of their own.
  std::vector<int> compact(n, -1);
  std::vector<int> original;
  for (int i = 0; i < n; ++i) {
    if (solved[i]) {
      compact[i] = static_cast<int>(original.size());
      original.push_back(i);
    }
  }
  if (original.size() < 2) {
    out.message = "no two radars have common observations yet";
    return out;
  }
  const BiasLayout layout{static_cast<int>(original.size()), options.estimate_elevation};
  std::vector<Observation> compacted;
  const bool all_in = static_cast<int>(original.size()) == n;
  if (!all_in) {
    for (const Observation& o : window) {
      if (!solved[o.radar_a] || !solved[o.radar_b]) continue;
      Observation c = o;
      c.radar_a = compact[o.radar_a];
      c.radar_b = compact[o.radar_b];
      compacted.push_back(std::move(c));
    }
  }
  const std::span<const Observation> taken =
      all_in ? window : std::span<const Observation>(compacted);

  std::vector<bool> used;
  const DegKind kind = options.deg_kind;
  if (options.prune) {
    const PruneResult pruned = prune_observations(taken, layout, kind);
    used = pruned.kept;
    out.deg = pruned.deg_after;
    out.observations_pruned = pruned.dropped;
  }
  const Result<WlsSolution> solution = solve_wls(taken, used, layout, options.wls);
  // Without pruning, Deg is that of the solve's own normal matrix: no second
  // pass over the window (which costs as much as the solve's).
  if (!options.prune) {
    if (solution) {
      out.deg = observability(solution->normal, kind);
    } else {
      NormalEquations normal(layout);
      for (const Observation& o : taken) normal.add(o);
      out.deg = observability(normal.a(), kind);
    }
  }
  if (!solution) {
    out.message = solution.error();
    return out;
  }
  out.covariance_kind = solution->covariance_kind;
  out.clusters = solution->clusters;
  out.observations_used = solution->observations;

  for (std::size_t k = 0; k < taken.size(); ++k) {
    const Observation& o = taken[k];
    const bool kept = used.empty() || used[k];
    for (const int c : {o.radar_a, o.radar_b}) {
      WlsWindowRadar& radar = out.radars[original[c]];
      if (kept) {
        ++radar.observations_used;
        const double newest = radar.newest_observation_time_s;
        radar.newest_observation_time_s =
            std::isnan(newest) ? o.time_s : std::max(newest, o.time_s);
      } else {
        ++radar.observations_pruned;
      }
    }
  }
  const Eigen::VectorXd& x = solution->x;
  const Eigen::VectorXd sd = solution->covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  const bool elevation = options.estimate_elevation;
  for (int c = 0; c < layout.radar_count; ++c) {
    WlsWindowRadar& radar = out.radars[original[c]];
    const int o = layout.offset(c);
    radar.has_solution = true;
    radar.bias = {x(o), x(o + 1), x(o + 2), elevation ? x(o + 3) : 0.0};
    radar.std = {sd(o), sd(o + 1), sd(o + 2), elevation ? sd(o + 3) : 0.0};
  }
  return out;
}

}  // namespace radbias
