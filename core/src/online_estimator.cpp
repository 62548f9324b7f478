#include "radbias/online_estimator.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>
#include <utility>

#include "radbias/normal_equations.h"
#include "radbias/solved_radars.h"
#include "radbias/wls_window.h"

namespace radbias {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A re-fed synchroniser gets the plots of this many scans of the slowest
// radar: enough for every live track to pass min_track_plots again.
constexpr double kHistoryScans = 8.0;

// A track is forgotten when its radar has not plotted its target for this
// many of its scans (of released measurement time, which trails the newest
// plot by the reorder window): its predictions reach max_prediction_scans
// (1 by default) beyond its last plot, so by then it forms nothing more; the
// margin keeps a target that is missed for a scan or three (a fade, a blind
// sector) on its track instead of waiting min_track_plots scans for a new one.
constexpr double kForgetScans = 5.0;

RadarBias no_information() { return {kInfinity, kInfinity, kInfinity, kInfinity}; }

}  // namespace

std::int64_t OnlineCounters::plots_rejected() const {
  std::int64_t total = 0;
  for (const std::int64_t count : rejected) total += count;
  return total;
}

bool same_radar_model(const Radar& a, const Radar& b) {
  constexpr double kAngleToleranceRad = 1e-10;  // 0.6 mm on the earth's surface
  constexpr double kHeightToleranceM = 1e-4;
  constexpr double kRelativeTolerance = 1e-9;
  auto close = [](double x, double y) {
    return std::abs(x - y) <= kRelativeTolerance * std::max(std::abs(x), std::abs(y));
  };
  return std::abs(a.site.latitude_rad - b.site.latitude_rad) <= kAngleToleranceRad &&
         std::abs(a.site.longitude_rad - b.site.longitude_rad) <= kAngleToleranceRad &&
         std::abs(a.site.height_m - b.site.height_m) <= kHeightToleranceM &&
         close(a.noise.sigma_range_m, b.noise.sigma_range_m) && a.is_2d() == b.is_2d() &&
         (a.is_2d() ? close(a.noise.sigma_altitude_m, b.noise.sigma_altitude_m)
                    : close(a.noise.sigma_elevation_rad, b.noise.sigma_elevation_rad)) &&
         close(a.noise.sigma_azimuth_rad, b.noise.sigma_azimuth_rad) &&
         close(a.scan_period_s, b.scan_period_s);
}

OnlineEstimatorOptions deployed_service_options() {
  OnlineEstimatorOptions o;
  o.estimator.method = EstimationMethod::kMl;
  o.estimator.deg_kind = DegKind::kScaled;
  o.estimator.wls.cluster_bucket_s = 120.0;
  o.ml_segment_s = 300.0;
  o.min_deg = 1e-3;
  o.min_observations = 300;
  o.require_cluster_covariance = true;
  o.solve_period_s = 10.0;
  o.solve_every_observations = 2000;
  o.stale_after_s = 30.0;
  o.reorder_window_s = 2.0;
  o.window_s = 3600.0;
  o.time_backwards_tolerance_s = 2.0;
  o.duplicate_memory = 4096;
  o.hold_plots_for_sites = true;  // sites.learn_from_dds: true
  o.pending_site_plots = 20000;
  return o;
}

Result<bool> check_options(const OnlineEstimatorOptions& options) {
  auto fail = [](const std::string& why) { return Result<bool>::failure(why); };
  if (options.estimator.method == EstimationMethod::kIterated) {
    return fail(
        "method: the online estimator runs ml or wls (iterated re-synchronises every plot at "
        "every step)");
  }
  if (options.estimator.estimate_time && options.estimator.method != EstimationMethod::kMl) {
    return fail("time_offset: the online estimator estimates time offsets with method ml only");
  }
  if (options.estimator.estimate_time && options.estimator.time_reference) {
    return fail(
        "time offsets online are against the mean of the solved radars (no time_reference radar)");
  }
  if (options.estimator.method == EstimationMethod::kMl && options.estimator.prune) {
    return fail(
        "prune: the pruning pass chooses among wls's observations; ml weighs every plot by its "
        "own noise and has none to prune (method: wls to prune)");
  }
  if (!(options.ml_segment_s > 0.0) || !std::isfinite(options.ml_segment_s)) {
    return fail("ml_segment_s must be finite and > 0");
  }
  if (!(options.ml_relinearise_sigma > 0.0) || !std::isfinite(options.ml_relinearise_sigma)) {
    return fail("ml_relinearise_sigma must be finite and > 0");
  }
  if (!(options.estimator.trajectory.knot_spacing_s > 0.0) ||
      !std::isfinite(options.estimator.trajectory.knot_spacing_s)) {
    return fail("knot_spacing_s must be finite and > 0");
  }
  if (options.threads < 0) return fail("threads must be >= 0 (0: one per core)");
  if (!(options.estimator.wls.cluster_bucket_s >= 0.0)) {
    return fail("cluster_bucket_s must be >= 0 (0: automatic)");
  }
  if (options.min_observations < 1) return fail("min_observations must be >= 1");
  if (!(options.min_deg >= 0.0 && options.min_deg <= 1.0)) return fail("min_deg must be in [0, 1]");
  if (!(options.solve_period_s >= 0.0) || !std::isfinite(options.solve_period_s)) {
    return fail("solve_period_s must be finite and >= 0");
  }
  if (options.solve_every_observations < 0) return fail("solve_every_observations must be >= 0");
  if (options.solve_period_s == 0.0 && options.solve_every_observations == 0) {
    return fail("solve_period_s and solve_every_observations are both 0: nothing would be solved");
  }
  if (!(options.stale_after_s > 0.0)) return fail("stale_after_s must be > 0");
  if (!(options.reorder_window_s >= 0.0) || !std::isfinite(options.reorder_window_s)) {
    return fail("reorder_window_s must be finite and >= 0");
  }
  if (!(options.window_s >= 0.0)) return fail("window_s must be >= 0");
  if (options.max_observations < 0) return fail("max_observations must be >= 0");
  if (!std::isfinite(options.time_backwards_tolerance_s)) {
    return fail("time_backwards_tolerance_s must be finite (< 0: reorder_window_s)");
  }
  if (options.duplicate_memory < 1) return fail("duplicate_memory must be >= 1");
  if (auto limits = check_limits(options.limits); !limits) return fail(limits.error());
  if (options.pending_site_plots < 1) return fail("pending_site_plots must be >= 1");
  return true;
}

OnlineEstimator::OnlineEstimator(const OnlineEstimatorOptions& options)
    : options_(options),
      schedule_(options.solve_period_s, options.solve_every_observations),
      // A negative tolerance means the reorder window: what the reorder
      // buffer could still have put in order.
      admission_(options.time_backwards_tolerance_s < 0.0 ? options.reorder_window_s
                                                          : options.time_backwards_tolerance_s,
                 options.duplicate_memory) {
  estimate_.deg_kind = options_.estimator.deg_kind;
  estimate_.time_reference = options_.estimator.estimate_time ? "mean" : "";
  if (is_ml()) {
    MlWindowOptions window;
    window.ml.knot_spacing_s = options_.estimator.trajectory.knot_spacing_s;
    window.ml.max_iterations = options_.estimator.iteration.max_iterations;
    window.ml.step_tolerance_sigma = options_.estimator.iteration.step_tolerance_sigma;
    window.ml.threads = options_.threads;
    window.segment_s = options_.ml_segment_s;
    window.relinearise_sigma = options_.ml_relinearise_sigma;
    window.ml.max_step = options_.limits;
    window.require_well_conditioned_start = true;
    ml_window_.emplace(window);
  }
  rebuild_synchroniser();
}

int OnlineEstimator::observations_held() const {
  if (ml_window_) return static_cast<int>(ml_window_->plots_held());
  return static_cast<int>(observations_.size() - evicted_);
}

int OnlineEstimator::radar_index(std::uint16_t radar_id) const {
  for (int i = 0; i < static_cast<int>(radars_.size()); ++i) {
    if (radars_[i].id == radar_id) return i;
  }
  return -1;
}

Result<OnlineEstimator::RadarChange> OnlineEstimator::set_radar(const Radar& radar) {
  if (auto checked = check_radar(radar); !checked) {
    return Result<RadarChange>::failure(checked.error());
  }
  const int index = radar_index(radar.id);
  RadarChange change = RadarChange::kAdded;
  if (index >= 0) {
    const bool same = same_radar_model(radars_[index], radar);
    radars_[index].name = radar.name;  // a name is a label, not part of the model
    if (same) return RadarChange::kUnchanged;
    // Observations of this radar were formed with the old site or noise; the
    // others stay valid. Its buffered and recent plots are measurements, which
    // the new site places anew when they are (re-)fed.
    radars_[index] = radar;
    erase_evicted();
    std::erase_if(observations_, [index](const Observation& o) {
      return o.radar_a == index || o.radar_b == index;
    });
    if (ml_window_) {
      ml_window_->drop_radar(index);
      ml_window_->reset_linearisations();  // every segment saw the old model through x
    }
    // Its accepted estimate was of the old model: it has none now (a solve
    // that is rejected must not leave it standing).
    RadarEstimateState& state = estimate_.radars[index];
    state.has_solution = false;
    state.bias = {};
    state.std = no_information();
    ++counters_.resets;
    change = RadarChange::kReplaced;
  } else {
    radars_.push_back(radar);
    last_heard_s_.push_back(clock_started_ ? clock_s_ : kNaN);
    full_set_.push_back(false);
    radar_silent_.push_back(false);
    RadarEstimateState state;
    state.radar_id = radar.id;
    state.bias = {};
    state.std = no_information();
    state.newest_observation_time_s = kNaN;
    estimate_.radars.push_back(state);
  }
  rebuild_synchroniser();
  observations_changed_ = true;
  update(/*scheduled=*/false);
  siteless_.erase(radar.id);
  if (const auto it = pending_.find(radar.id); it != pending_.end()) {
    // Its plots that came first, in time order; those not admitted yet
    // still hold the release back (oldest_pending_s), so none is late.
    std::deque<Plot>& held = it->second;
    while (!held.empty()) {
      const Plot plot = held.front();
      held.pop_front();
      --pending_count_;
      admit(plot, kInfinity);
    }
    pending_.erase(radar.id);
  }
  return change;
}

void OnlineEstimator::rebuild_synchroniser() {
  models_.clear();
  models_.reserve(radars_.size());
  max_scan_period_s_ = 0.0;
  for (const Radar& radar : radars_) {
    models_.emplace_back(radar);
    max_scan_period_s_ = std::max(max_scan_period_s_, radar.scan_period_s);
  }
  layout_ = BiasLayout{static_cast<int>(radars_.size()), options_.estimator.estimate_elevation,
                       options_.estimator.estimate_time, 0};
  synchroniser_.emplace(models_, layout_, options_.estimator.sync);
  // The observations of the re-feed exist already (a new radar has no plots
  // yet); only the tracks are wanted, and its plots were counted when they
  // were fed first (feed counts, the re-feed does not).
  std::vector<Observation> discarded;
  for (const BufferedPlot& buffered : recent_) {
    if (is_ml()) break;  // ml keeps no tracks
    synchroniser_->add_plot(buffered.radar_index, buffered.plot, &discarded);
  }
}

int OnlineEstimator::duplicate_memory_size() const { return admission_.size(); }

std::optional<PlotRejection> OnlineEstimator::add_plot(const Plot& plot,
                                                       double latest_plausible_s) {
  ++counters_.plots_received;
  return admit(plot, latest_plausible_s);
}

std::optional<PlotRejection> OnlineEstimator::reject(const Plot& plot, PlotRejection why) {
  ++counters_.rejected[static_cast<int>(why)];
  ++counters_.rejected_by_radar[plot.radar_id][static_cast<int>(why)];
  return why;
}

std::optional<PlotRejection> OnlineEstimator::hold_for_site(const Plot& plot,
                                                            double latest_plausible_s) {
  if (!options_.hold_plots_for_sites || siteless_.contains(plot.radar_id) ||
      !std::isfinite(plot.time_s)) {
    return reject(plot, PlotRejection::kUnknownRadar);
  }
  if (plot.time_s > latest_plausible_s) return reject(plot, PlotRejection::kFuture);
  // In time order (they come nearly so: the place is found from the back),
  // so that a radar's oldest held plot is its first.
  std::deque<Plot>& held = pending_[plot.radar_id];
  const auto later = std::upper_bound(held.rbegin(), held.rend(), plot.time_s,
                                      [](double t, const Plot& p) { return t >= p.time_s; });
  held.insert(later.base(), plot);
  ++pending_count_;
  while (pending_count_ > options_.pending_site_plots) {
    // The radar that has waited longest gives way.
    auto longest = pending_.begin();
    for (auto it = pending_.begin(); it != pending_.end(); ++it) {
      if (it->second.front().time_s < longest->second.front().time_s) longest = it;
    }
    const std::uint16_t id = longest->first;
    give_up_site(id);
    if (id == plot.radar_id) return PlotRejection::kUnknownRadar;  // counted with the others
  }
  return std::nullopt;
}

std::vector<std::uint16_t> OnlineEstimator::radars_waiting_for_site() const {
  std::vector<std::uint16_t> ids;
  for (const auto& [id, held] : pending_) ids.push_back(id);
  return ids;
}

int OnlineEstimator::give_up_site(std::uint16_t radar_id) {
  if (radar_index(radar_id) >= 0) return 0;
  siteless_.insert(radar_id);
  const auto it = pending_.find(radar_id);
  if (it == pending_.end()) return 0;
  const int count = static_cast<int>(it->second.size());
  for (const Plot& p : it->second) reject(p, PlotRejection::kUnknownRadar);
  pending_count_ -= count;
  pending_.erase(it);
  return count;
}

double OnlineEstimator::oldest_pending_s() const {
  double oldest_s = kInfinity;
  for (const auto& [id, held] : pending_) {
    if (!held.empty()) oldest_s = std::min(oldest_s, held.front().time_s);
  }
  return oldest_s;
}

std::optional<PlotRejection> OnlineEstimator::admit(const Plot& plot, double latest_plausible_s) {
  const int index = radar_index(plot.radar_id);
  if (index < 0) return hold_for_site(plot, latest_plausible_s);
  const bool radar_is_2d = radars_[index].is_2d();
  if (const auto bad = check_plot(plot, radar_is_2d)) return reject(plot, *bad);
  if (plot.time_s > latest_plausible_s) return reject(plot, PlotRejection::kFuture);
  if (const auto bad = admission_.check(index, plot, radar_is_2d)) return reject(plot, *bad);
  if (reorder_.is_late(plot.time_s)) return reject(plot, PlotRejection::kLate);
  ++counters_.plots_accepted;
  admission_.accept(index, plot, radar_is_2d);

  if (!clock_started_) {
    clock_started_ = true;
    clock_s_ = plot.time_s;
    for (double& heard : last_heard_s_) heard = plot.time_s;  // known radars start listening now
  }
  clock_s_ = std::max(clock_s_, plot.time_s);
  last_heard_s_[index] = std::max(last_heard_s_[index], plot.time_s);
  reorder_.push(plot, index);

  const bool resumed = silent_ || radar_silent_[index];
  silent_ = false;
  radar_silent_[index] = false;
  const int formed_before = schedule_.observations_since_solve();
  const bool had_released = reorder_.released_any();
  // Plots held for a site that may still come are older than this: the
  // release waits for them.
  release(std::min(clock_s_ - options_.reorder_window_s, oldest_pending_s()));
  const bool released_any = reorder_.released_any();
  const double released_s = reorder_.released_s();
  if (released_any && released_s >= next_forget_s_) forget_tracks();

  if (schedule_.due(released_any, released_s, released_any && !had_released,
                    schedule_.observations_since_solve() > formed_before)) {
    update(/*scheduled=*/true);
  } else if (resumed) {
    update(/*scheduled=*/false);  // the statuses the silence overrode come back
  }
  return std::nullopt;
}

void OnlineEstimator::release(double until_s) {
  reorder_.release(until_s, [this](const BufferedPlot& buffered) { feed(buffered); });
}

void OnlineEstimator::feed(const BufferedPlot& buffered) {
  int formed = 0;
  if (ml_window_) {
    // ml takes the plots themselves: no tracks, no pairs. What the
    // synchroniser would count, the window counts.
    switch (ml_window_->add(models_[buffered.radar_index], buffered.radar_index, buffered.plot)) {
      case MlWindowAdd::kHeld:
        formed = 1;
        ++counters_.plots_paired;
        break;
      case MlWindowAdd::kUnknownTarget:
        ++counters_.unknown_target;
        break;
      case MlWindowAdd::kNoHeight:
        ++counters_.no_height;
        break;
    }
  } else {
    const std::size_t before = observations_.size();
    const SyncCounters counted = synchroniser_->counters();
    synchroniser_->add_plot(buffered.radar_index, buffered.plot, &observations_);
    formed = static_cast<int>(observations_.size() - before);
    // Counted here, plot by plot: a rebuilt synchroniser's re-feed is not.
    const SyncCounters& now = synchroniser_->counters();
    counters_.plots_paired += now.plots_paired - counted.plots_paired;
    counters_.unknown_target += now.unknown_target - counted.unknown_target;
    counters_.out_of_order += now.out_of_order - counted.out_of_order;
    counters_.no_height += now.no_height - counted.no_height;
  }
  counters_.observations_formed += formed;
  schedule_.count(formed);
  if (formed > 0) observations_changed_ = true;
  recent_.push_back(buffered);
  const double history_s = kHistoryScans * max_scan_period_s_;
  while (!recent_.empty() && recent_.front().plot.time_s < buffered.plot.time_s - history_s) {
    recent_.pop_front();
  }
}

void OnlineEstimator::forget_tracks() {
  std::vector<double> oldest_s;
  oldest_s.reserve(radars_.size());
  for (const Radar& radar : radars_) {
    const double scans = std::max(kForgetScans, options_.estimator.sync.max_prediction_scans + 1.0);
    oldest_s.push_back(reorder_.released_s() - scans * radar.scan_period_s);
  }
  const std::size_t before = observations_.size();
  counters_.tracks_forgotten += synchroniser_->forget_tracks(oldest_s, &observations_);
  const std::size_t released = observations_.size() - before;
  counters_.observations_formed += static_cast<std::int64_t>(released);
  if (released > 0) observations_changed_ = true;
  // Once per scan of the slowest radar: a track outlives its horizon by at
  // most that, and the walk over the tracks stays rare.
  next_forget_s_ = reorder_.released_s() + max_scan_period_s_;
}

void OnlineEstimator::flush_silent() {
  release(kInfinity);
  // Observations held for their track's next plot (the manoeuvre gate):
  // nothing will contradict them now.
  const std::size_t before = observations_.size();
  synchroniser_->flush(&observations_);
  counters_.observations_formed += static_cast<std::int64_t>(observations_.size() - before);
  if (observations_.size() > before) observations_changed_ = true;
  silent_ = true;
  update(/*scheduled=*/false);
}

void OnlineEstimator::erase_evicted() {
  observations_.erase(observations_.begin(), observations_.begin() + static_cast<long>(evicted_));
  evicted_ = 0;
}

void OnlineEstimator::evict() {
  if (ml_window_) {
    std::int64_t dropped = 0;
    if (options_.window_s > 0.0 && reorder_.released_any()) {
      dropped += ml_window_->evict_before(reorder_.released_s() - options_.window_s);
    }
    if (options_.max_observations > 0) dropped += ml_window_->evict_to(options_.max_observations);
    counters_.observations_evicted += dropped;
    if (dropped > 0) observations_changed_ = true;
    return;
  }
  const std::span<const Observation> now = held();
  std::size_t drop = 0;
  if (options_.window_s > 0.0 && reorder_.released_any()) {
    const double oldest_s = reorder_.released_s() - options_.window_s;
    while (drop < now.size() && now[drop].time_s < oldest_s) ++drop;
  }
  if (options_.max_observations > 0) {
    const std::size_t cap = static_cast<std::size_t>(options_.max_observations);
    if (now.size() - drop > cap) drop = now.size() - cap;
  }
  if (drop == 0) return;
  evicted_ += drop;
  if (2 * evicted_ >= observations_.size() - evicted_) erase_evicted();
  counters_.observations_evicted += static_cast<std::int64_t>(drop);
  observations_changed_ = true;
}

void OnlineEstimator::update(bool scheduled) {
  // Evictions follow the schedule only, so that when they happen depends on
  // the plots alone, not on when the caller's wall clock flushed.
  if (scheduled) evict();
  const std::vector<RadarEstimateState> before = estimate_.radars;
  const bool silent_before = estimate_.feed_silent;
  bool solved = false;
  if (observations_changed_) {
    solve();
    observations_changed_ = false;
    solved = true;
  }
  refresh_statuses();
  estimate_.clock_s = clock_s_;
  bool changed =
      solved || estimate_.feed_silent != silent_before || before.size() != estimate_.radars.size();
  for (std::size_t i = 0; !changed && i < before.size(); ++i) {
    changed = before[i].status != estimate_.radars[i].status;
  }
  if (changed) ++estimate_.sequence;
}

void OnlineEstimator::solve() {
  const int n = static_cast<int>(radars_.size());
  ++estimate_.solves;
  // ml starts from the last accepted solution (never a rejected one): a
  // solve then re-linearises only what changed.
  Eigen::VectorXd x_start = Eigen::VectorXd::Zero(layout_.size());
  for (int i = 0; i < n && is_ml(); ++i) {
    const RadarEstimateState& state = estimate_.radars[i];
    if (state.has_solution) layout_.set_bias(state.bias, i, &x_start);
  }
  std::vector<std::vector<int>> pair_count(n, std::vector<int>(n, 0));
  const std::span<const Observation> window = held();
  if (ml_window_) {
    pair_count = ml_window_->pair_counts(n);
  } else {
    for (const Observation& o : window) {
      ++pair_count[o.radar_a][o.radar_b];
      ++pair_count[o.radar_b][o.radar_a];
    }
  }
  // ml: a radar needs min_observations of its own plots in segments that
  // another radar also plots (wls: observations it takes part in).
  SolvedRadars chosen = choose_solved_radars(pair_count, options_.min_observations);
  full_set_ = std::move(chosen.full);
  const std::vector<bool> in = std::move(chosen.solved);

  for (int i = 0; i < n; ++i) {
    RadarEstimateState& state = estimate_.radars[i];
    state.observations_held = 0;
    for (int j = 0; j < n; ++j) state.observations_held += pair_count[i][j];
    // ml: and the other radars' plots in segments that i plots, so that the
    // count means what wls's does (the observations the radar takes part in).
    for (int j = 0; j < n && ml_window_; ++j) state.observations_held += pair_count[j][i];
  }
  // The solve writes a candidate; it replaces the estimate only if accepted.
  OnlineEstimate candidate = estimate_;
  for (RadarEstimateState& state : candidate.radars) {
    state.has_solution = false;
    state.bias = {};
    state.std = no_information();
    state.observations_used = 0;
    state.observations_pruned = 0;
    state.newest_observation_time_s = kNaN;
  }
  candidate.deg = 0.0;
  candidate.clusters = 0;
  candidate.covariance_kind = CovarianceKind::kInverseNormal;
  candidate.observations_used = 0;
  candidate.observations_pruned = 0;
  candidate.message.clear();
  std::optional<Rejected> rejected =
      ml_window_ ? solve_ml(in, x_start, &candidate) : solve_wls(window, in, &candidate);
  if (!rejected) rejected = implausible(candidate);
  if (!rejected) {
    estimate_ = std::move(candidate);
    return;
  }
  ++counters_.solves_rejected[static_cast<int>(rejected->reason)];
  if (rejected->reason == SolveRejection::kIllConditioned) {
    // Not yet enough information: a radar without an accepted estimate is
    // still CONVERGING, not UNOBSERVABLE.
    for (int i = 0; i < n; ++i) {
      if (!estimate_.radars[i].has_solution) full_set_[i] = false;
    }
  }
  estimate_.message = "solve rejected (" + to_string(rejected->reason) + "): " + rejected->detail +
                      "; the last accepted estimate stands";
  // A step that was taken went where the stored linearisations no longer
  // describe the estimate that stands: the next solve forms them again.
  if (ml_window_ && rejected->reason != SolveRejection::kIllConditioned) {
    ml_window_->reset_linearisations();
  }
}

std::optional<OnlineEstimator::Rejected> OnlineEstimator::implausible(
    const OnlineEstimate& candidate) const {
  const EstimatedComponents estimated{options_.estimator.estimate_elevation,
                                      options_.estimator.estimate_time};
  for (const RadarEstimateState& state : candidate.radars) {
    if (!state.has_solution) continue;
    const std::string id = "radar " + std::to_string(state.radar_id) + ": ";
    if (const std::string bad = implausible_component(state.bias, options_.limits, estimated);
        !bad.empty()) {
      return Rejected{SolveRejection::kImplausible, id + bad};
    }
    if (const std::string weak =
            implausible_component(state.std, options_.limits, estimated, kWellConditionedFraction);
        !weak.empty()) {
      return Rejected{SolveRejection::kIllConditioned, id + "standard deviation of " + weak};
    }
  }
  return std::nullopt;
}

std::optional<OnlineEstimator::Rejected> OnlineEstimator::solve_wls(
    std::span<const Observation> window, const std::vector<bool>& in,
    OnlineEstimate* candidate) const {
  const WlsWindowSolve w = solve_wls_window(window, in, options_.estimator);
  candidate->deg = w.deg;
  candidate->message = w.message;
  candidate->covariance_kind = w.covariance_kind;
  candidate->clusters = w.clusters;
  candidate->observations_used = w.observations_used;
  candidate->observations_pruned = w.observations_pruned;
  for (std::size_t i = 0; i < candidate->radars.size(); ++i) {
    const WlsWindowRadar& radar = w.radars[i];
    RadarEstimateState& state = candidate->radars[i];
    state.observations_used = radar.observations_used;
    state.observations_pruned = radar.observations_pruned;
    state.newest_observation_time_s = radar.newest_observation_time_s;
    if (!radar.has_solution) continue;
    state.has_solution = true;
    state.bias = with_angles_in_range(radar.bias);
    state.std = radar.std;
  }
  return std::nullopt;
}

std::optional<OnlineEstimator::Rejected> OnlineEstimator::solve_ml(const std::vector<bool>& in,
                                                                   const Eigen::VectorXd& x_start,
                                                                   OnlineEstimate* candidate) {
  const int n = static_cast<int>(radars_.size());
  if (std::count(in.begin(), in.end(), true) < 2) {
    candidate->message = "no two radars have common plots yet";
    return std::nullopt;
  }
  auto solution = ml_window_->solve(models_, in, options_.estimator.estimate_elevation,
                                    options_.estimator.estimate_time, x_start);
  if (!solution) return Rejected{SolveRejection::kFailed, solution.error()};
  if (!solution->well_conditioned) {
    return Rejected{SolveRejection::kIllConditioned,
                    "the plots held do not yet place every solved radar's biases within a tenth "
                    "of the plausibility limits"};
  }
  if (!solution->converged) {
    return Rejected{SolveRejection::kNotConverged,
                    "no convergence in " + std::to_string(solution->iterations) + " steps"};
  }
  const int q = layout_.per_radar();
  std::vector<int> rows;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; in[i] && c < q; ++c) rows.push_back(layout_.offset(i) + c);
  }
  const int m = static_cast<int>(rows.size());
  Eigen::MatrixXd information(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) information(a, b) = solution->information(rows[a], rows[b]);
  }
  // The first solved radar's time offset is held: Deg of the rest.
  fix_time_gauge(BiasLayout{m / q, layout_.estimate_elevation, layout_.estimate_time, 0},
                 &information);
  candidate->deg = observability(information, options_.estimator.deg_kind);
  candidate->covariance_kind = CovarianceKind::kInverseFisher;
  candidate->clusters = solution->segments;
  candidate->observations_used = solution->observations_used;
  if (layout_.estimate_time) {
    // Against the mean of the solved radars' offsets (the window held the
    // first solved radar's): dt_i - mean, covariance L P L^T.
    std::vector<int> time_rows;
    for (int i = 0; i < n; ++i) {
      if (in[i]) time_rows.push_back(layout_.offset(i) + layout_.time_column());
    }
    Eigen::MatrixXd l = Eigen::MatrixXd::Identity(layout_.size(), layout_.size());
    for (const int a : time_rows) {
      for (const int b : time_rows) l(a, b) -= 1.0 / static_cast<double>(time_rows.size());
    }
    solution->x = l * solution->x;
    solution->covariance = l * solution->covariance * l.transpose();
  }
  const Eigen::VectorXd& x = solution->x;
  const Eigen::VectorXd sd = solution->covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < n; ++i) {
    if (!in[i]) continue;
    RadarEstimateState& state = candidate->radars[i];
    state.has_solution = true;
    state.bias = with_angles_in_range(layout_.bias(x, i));
    state.std = layout_.bias(sd, i);
    state.observations_used = solution->observations_used_by_radar[i];
    state.newest_observation_time_s = solution->newest_used_time_s[i];
  }
  return std::nullopt;
}

void OnlineEstimator::refresh_statuses() {
  estimate_.feed_silent = silent_;
  const StatusRules rules{options_.stale_after_s, options_.min_deg,
                          options_.require_cluster_covariance};
  for (std::size_t i = 0; i < radars_.size(); ++i) {
    RadarEstimateState& state = estimate_.radars[i];
    state.last_heard_time_s = last_heard_s_[i];
    RadarStatusFacts facts;
    facts.marked_silent = silent_ || radar_silent_[i];
    facts.heard_age_s = clock_started_ ? clock_s_ - last_heard_s_[i] : kNaN;
    facts.enough_observations = full_set_[i];
    facts.has_solution = state.has_solution;
    state.status = bias_status(facts, estimate_.covariance_kind, estimate_.deg, rules);
  }
}

// ---- Snapshot and restore; per-radar silence ---------------------------------

OnlineEstimator::State OnlineEstimator::export_state() const {
  State state;
  state.radars = radars_;
  state.observations.assign(held().begin(), held().end());
  if (ml_window_) {
    for (const IndexedPlot& p : ml_window_->plots()) state.window_plots.push_back(p.plot);
  }
  for (const BufferedPlot& buffered : recent_) state.recent_plots.push_back(buffered.plot);
  state.buffered_plots = reorder_.plots();
  state.estimate = estimate_;
  state.counters = counters_;
  state.clock_started = clock_started_;
  state.clock_s = clock_s_;
  state.released_any = reorder_.released_any();
  state.released_s = reorder_.released_s();
  state.next_solve_s = schedule_.next_solve_s();
  state.observations_since_solve = schedule_.observations_since_solve();
  state.observations_changed = observations_changed_;
  state.silent = silent_;
  state.last_heard_s = last_heard_s_;
  state.full_set = full_set_;
  return state;
}

Result<bool> OnlineEstimator::restore(const State& state) {
  auto fail = [](const std::string& why) { return Result<bool>::failure("snapshot: " + why); };
  if (!radars_.empty() || counters_.plots_received != 0) {
    return fail("restore needs an estimator that has seen no radar and no plot");
  }
  const std::size_t n = state.radars.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (auto checked = check_radar(state.radars[i]); !checked) return fail(checked.error());
    for (std::size_t j = 0; j < i; ++j) {
      if (state.radars[j].id == state.radars[i].id) {
        return fail("radar " + std::to_string(state.radars[i].id) + " appears twice");
      }
    }
  }
  if (state.last_heard_s.size() != n || state.full_set.size() != n ||
      state.estimate.radars.size() != n) {
    return fail("per-radar lists do not match the " + std::to_string(n) + " radars");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (state.estimate.radars[i].radar_id != state.radars[i].id) {
      return fail("estimate of radar " + std::to_string(state.estimate.radars[i].radar_id) +
                  " where radar " + std::to_string(state.radars[i].id) + " was expected");
    }
  }
  const int count = static_cast<int>(n);
  for (const Observation& o : state.observations) {
    if (o.radar_a < 0 || o.radar_a >= count || o.radar_b < 0 || o.radar_b >= count ||
        o.radar_a == o.radar_b) {
      return fail("an observation names a radar index outside 0.." + std::to_string(count - 1));
    }
    if (!std::isfinite(o.time_s)) return fail("an observation has a non-finite time");
  }
  for (const double t : {state.clock_s, state.released_s, state.next_solve_s}) {
    if (!std::isfinite(t)) return fail("a clock is not finite");
  }
  std::vector<BufferedPlot> recent;
  for (const auto* plots : {&state.recent_plots, &state.buffered_plots}) {
    for (const Plot& plot : *plots) {
      int index = -1;
      for (std::size_t i = 0; i < n; ++i) {
        if (state.radars[i].id == plot.radar_id) index = static_cast<int>(i);
      }
      if (index < 0 || check_plot(plot, state.radars[index].is_2d()) ||
          (plots == &state.buffered_plots && state.released_any &&
           plot.time_s < state.released_s)) {
        return fail("a held plot of radar " + std::to_string(plot.radar_id) + " is not valid");
      }
      if (plots == &state.recent_plots) recent.push_back(BufferedPlot{plot, index, 0});
    }
  }

  radars_ = state.radars;
  observations_ = state.observations;
  evicted_ = 0;
  estimate_ = state.estimate;
  // A snapshot of an older version may hold an angle 2 pi away.
  for (RadarEstimateState& radar : estimate_.radars) radar.bias = with_angles_in_range(radar.bias);
  estimate_.deg_kind = options_.estimator.deg_kind;
  estimate_.time_reference = options_.estimator.estimate_time ? "mean" : "";
  clock_started_ = state.clock_started;
  clock_s_ = state.clock_s;
  schedule_.restore(state.next_solve_s, state.observations_since_solve);
  observations_changed_ = state.observations_changed;
  silent_ = state.silent;
  last_heard_s_ = state.last_heard_s;
  full_set_ = state.full_set;
  radar_silent_.assign(n, false);
  // A new synchroniser whose tracks are re-fed from the recent plots; what
  // the old ones counted becomes the base of the counters.
  recent_.assign(recent.begin(), recent.end());
  rebuild_synchroniser();
  counters_ = state.counters;
  reorder_.restore(state.released_any, state.released_s, state.buffered_plots,
                   [this](const Plot& plot) { return radar_index(plot.radar_id); });
  // ml: the window's plots go back into their segments; their systems are
  // formed again at the next solve.
  for (const Plot& plot : state.window_plots) {
    if (!ml_window_) break;
    const int index = radar_index(plot.radar_id);
    if (index < 0 || check_plot(plot, radars_[index].is_2d())) continue;
    ml_window_->add(models_[index], index, plot);
  }
  next_forget_s_ = reorder_.released_s() + max_scan_period_s_;
  return true;
}

bool OnlineEstimator::mark_radar_silent(std::uint16_t radar_id) {
  const int index = radar_index(radar_id);
  if (index < 0) return false;
  if (radar_silent_[index]) return true;
  radar_silent_[index] = true;
  // Only the statuses change: a solve here would happen at a wall-clock
  // moment and make the estimate depend on when the caller noticed.
  const BiasStatus before = estimate_.radars[index].status;
  refresh_statuses();
  if (estimate_.radars[index].status != before) ++estimate_.sequence;
  return true;
}

}  // namespace radbias
