#include "radbias/wls_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "radbias/normal_equations.h"
#include "radbias/observability.h"
#include "radbias/pruning.h"
#include "radbias/solver.h"

namespace radbias {

WindowSolve solve_wls_window(std::span<const Observation> window, const std::vector<bool>& solved,
                             const EstimatorOptions& options) {
  const int n = static_cast<int>(solved.size());
  WindowSolve out;
  out.radars.resize(n);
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
      WindowRadarSolve& radar = out.radars[original[c]];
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
    WindowRadarSolve& radar = out.radars[original[c]];
    const int o = layout.offset(c);
    radar.has_solution = true;
    radar.bias = {x(o), x(o + 1), x(o + 2), elevation ? x(o + 3) : 0.0};
    radar.std = {sd(o), sd(o + 1), sd(o + 2), elevation ? sd(o + 3) : 0.0};
  }
  return out;
}

WlsWindow::WlsWindow(EstimatorOptions options) : options_(std::move(options)) {}

void WlsWindow::set_radars(std::vector<RadarModel> radars, const std::deque<BufferedPlot>& recent) {
  const BiasLayout layout{static_cast<int>(radars.size()), options_.estimate_elevation,
                          options_.estimate_time, 0};
  synchroniser_.emplace(std::move(radars), layout, options_.sync);
  // Only the tracks are wanted: the re-fed plots' observations are in the
  // window already (a new radar has no plots yet), and their counts were
  // taken when they were fed first.
  std::vector<Observation> discarded;
  for (const BufferedPlot& buffered : recent) {
    synchroniser_->add_plot(buffered.radar_index, buffered.plot, &discarded);
  }
}

int WlsWindow::add(const BufferedPlot& released, SyncCounters* counted) {
  const std::size_t before = observations_.size();
  const SyncCounters was = synchroniser_->counters();
  synchroniser_->add_plot(released.radar_index, released.plot, &observations_);
  const SyncCounters& now = synchroniser_->counters();
  counted->plots += now.plots - was.plots;
  counted->plots_paired += now.plots_paired - was.plots_paired;
  counted->unknown_target += now.unknown_target - was.unknown_target;
  counted->out_of_order += now.out_of_order - was.out_of_order;
  counted->no_height += now.no_height - was.no_height;
  counted->observations += now.observations - was.observations;
  counted->manoeuvre_restarts += now.manoeuvre_restarts - was.manoeuvre_restarts;
  counted->observations_discarded += now.observations_discarded - was.observations_discarded;
  return static_cast<int>(observations_.size() - before);
}

int WlsWindow::flush() {
  const std::size_t before = observations_.size();
  synchroniser_->flush(&observations_);
  return static_cast<int>(observations_.size() - before);
}

WlsWindow::Forgotten WlsWindow::forget_tracks(const std::vector<double>& oldest_s) {
  const std::size_t before = observations_.size();
  Forgotten forgotten;
  forgotten.tracks = synchroniser_->forget_tracks(oldest_s, &observations_);
  forgotten.observations = static_cast<int>(observations_.size() - before);
  return forgotten;
}

std::int64_t WlsWindow::evict_before(double oldest_s) {
  const std::span<const Observation> now = observations();
  std::size_t drop = 0;
  while (drop < now.size() && now[drop].time_s < oldest_s) ++drop;
  evicted_ += drop;
  if (drop > 0 && 2 * evicted_ >= observations_.size() - evicted_) erase_evicted();
  return static_cast<std::int64_t>(drop);
}

std::int64_t WlsWindow::evict_to(std::int64_t max_observations) {
  const std::size_t held = observations().size();
  const std::size_t cap = static_cast<std::size_t>(std::max<std::int64_t>(max_observations, 0));
  if (held <= cap) return 0;
  const std::size_t drop = held - cap;
  evicted_ += drop;
  if (2 * evicted_ >= observations_.size() - evicted_) erase_evicted();
  return static_cast<std::int64_t>(drop);
}

std::int64_t WlsWindow::drop_radar(int radar_index) {
  erase_evicted();
  return static_cast<std::int64_t>(
      std::erase_if(observations_, [radar_index](const Observation& o) {
        return o.radar_a == radar_index || o.radar_b == radar_index;
      }));
}

std::vector<std::vector<int>> WlsWindow::pair_counts(int radar_count) const {
  std::vector<std::vector<int>> count(radar_count, std::vector<int>(radar_count, 0));
  for (const Observation& o : observations()) {
    ++count[o.radar_a][o.radar_b];
    ++count[o.radar_b][o.radar_a];
  }
  return count;
}

WindowSolve WlsWindow::solve(const std::vector<bool>& solved) const {
  return solve_wls_window(observations(), solved, options_);
}

void WlsWindow::restore(std::vector<Observation> observations) {
  observations_ = std::move(observations);
  evicted_ = 0;
}

void WlsWindow::erase_evicted() {
  observations_.erase(observations_.begin(), observations_.begin() + static_cast<long>(evicted_));
  evicted_ = 0;
}

}  // namespace radbias
