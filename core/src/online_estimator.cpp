#include "radbias/online_estimator.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <span>
#include <utility>

#include "radbias/channels.h"
#include "radbias/feed_admission.h"
#include "radbias/ml_window.h"
#include "radbias/normal_equations.h"
#include "radbias/reorder_buffer.h"
#include "radbias/solve_schedule.h"
#include "radbias/solved_radars.h"
#include "radbias/window_solve.h"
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

// The coordination behind OnlineEstimator's interface: the windows, the
// reorder buffer, the schedule and each radar's feed admission are the
// library's internals (core/internal/radbias/, docs/architecture.md).
class OnlineEstimator::Coordinator {
 public:
  explicit Coordinator(const OnlineEstimatorOptions& options);

  Result<RadarChange> set_radar(const Radar& radar);
  std::optional<PlotRejection> add_plot(const Plot& plot, double latest_plausible_s);
  std::optional<AdsbRejection> add_adsb(const AdsbReport& report, double latest_plausible_s);
  void flush_silent();
  bool mark_radar_silent(std::uint16_t radar_id);
  const OnlineEstimate& estimate() const { return estimate_; }
  const OnlineCounters& counters() const { return counters_; }
  std::vector<Radar> radars() const;
  int observations_held() const;
  int adsb_held() const { return ml_window_ ? static_cast<int>(ml_window_->adsb_held()) : 0; }
  int plots_pending_site() const { return pending_count_; }
  std::vector<std::uint16_t> radars_waiting_for_site() const;
  int give_up_site(std::uint16_t radar_id);
  int live_tracks() const { return wls_window_ ? wls_window_->tracks() : 0; }
  int duplicate_memory_size() const;
  const OnlineEstimatorOptions& options() const { return options_; }
  State export_state() const;
  Result<bool> restore(const State& state);

 private:
  // What the estimator knows of one radar, in the order radars came.
  struct RadarRecord {
    Radar radar;
    RadarModel model;  // of radar
    // Newest accepted plot, or the measurement time at which the radar
    // became known; NaN while the clock has not started.
    double last_heard_s = 0.0;
    // In the last solution with at least min_observations.
    bool enough_observations = false;
    bool marked_silent = false;  // by mark_radar_silent, until its next plot
    // The accepted estimate (status, solution, counts): estimate_.radars
    // is its copy, made by publish().
    RadarEstimateState estimate;
  };

  // add_plot without the count of plots received.
  std::optional<PlotRejection> admit(const Plot& plot, double latest_plausible_s);
  // Holds a plot of an unknown radar, or rejects it (hold_plots_for_sites).
  std::optional<PlotRejection> hold_for_site(const Plot& plot, double latest_plausible_s);
  std::optional<PlotRejection> reject(const Plot& plot, PlotRejection why);
  // The oldest held plot of a radar that may still get its site, or +inf.
  double oldest_pending_s() const;
  // Moves plots not newer than `until_s` from the reorder buffer to the
  // window, in time order.
  void release(double until_s);
  void feed(const BufferedPlot& buffered);
  // The radars changed: the wls window's synchroniser is made anew over
  // them, its tracks re-formed from the recent plots.
  void radars_changed();
  // The record of a sensor at `index` takes a new model: what was formed
  // with the old one is dropped, its estimate with it.
  void replace_model(int index, const Radar& sensor);
  // Appends a new sensor's record.
  void add_record(const Radar& sensor);
  void evict();
  // Forgets the tracks whose newest plot is older than kForgetScans of their
  // radar's scans before the released time; runs once per scan of the
  // slowest radar.
  void forget_tracks();
  // Solves when the observations changed since the last solution, then
  // recomputes every status. `scheduled` updates (a period or a count came
  // due) also evict: when eviction happens depends on the plots alone.
  void update(bool scheduled);
  // Solves into a candidate, and takes it unless it is rejected (counted in
  // solves_rejected; the last accepted estimate stays).
  void solve();
  // Rejects the candidate if a solved radar is outside options_.limits, or
  // its standard deviation beyond a tenth of them.
  void reject_implausible(WindowSolve* candidate) const;
  void refresh_statuses();
  // estimate_.radars and its clock from the records.
  void publish();
  bool is_ml() const { return options_.estimator.method == EstimationMethod::kMl; }
  // The first sensor of a radar id, or -1.
  int radar_index(std::uint16_t radar_id) const;
  // The sensor of a plot of a known radar (channels.h), or -1 for a plot
  // of a radar whose channels are separate that has no detection type.
  int sensor_of(const Plot& plot) const;
  std::vector<RadarModel> models() const;

  OnlineEstimatorOptions options_;
  std::vector<RadarRecord> radars_;
  SensorIndex sensor_index_{std::vector<Radar>{}};  // of radars_, made by radars_changed
  double max_scan_period_s_ = 0.0;                  // of radars_
  // The checks of each radar's own feed (time backwards, duplicates).
  FeedAdmission admission_;
  ReorderBuffer reorder_;
  std::deque<BufferedPlot> recent_;  // released plots of the last few scans
  // Exactly one: the window of the method.
  std::optional<MlWindow> ml_window_;
  std::optional<WlsWindow> wls_window_;
  SolveSchedule schedule_;
  double next_forget_s_ = 0.0;  // released time at which forget_tracks runs next
  bool clock_started_ = false;
  double clock_s_ = 0.0;  // newest accepted plot
  bool observations_changed_ = false;
  bool silent_ = false;
  // The last accepted estimate's global part; its radars are the records'.
  OnlineEstimate estimate_;
  // Counted where they happen; the window's part plot by plot in feed.
  OnlineCounters counters_;
  // Plots waiting for their radar's site, per radar id, in time order.
  std::map<std::uint16_t, std::deque<Plot>> pending_;
  int pending_count_ = 0;
  // Radars that reached a bound without their site: rejected at once.
  std::set<std::uint16_t> siteless_;
};

std::int64_t OnlineCounters::plots_rejected() const {
  std::int64_t total = 0;
  for (const std::int64_t count : rejected) total += count;
  return total;
}

std::int64_t OnlineCounters::adsb_rejected_total() const {
  std::int64_t total = 0;
  for (const std::int64_t count : adsb_rejected) total += count;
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
  if (!(options.ml_relinearise_shift_m >= 0.0) || !std::isfinite(options.ml_relinearise_shift_m)) {
    return fail("ml_relinearise_shift_m must be finite and >= 0");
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
  const AdsbOptions& adsb = options.estimator.adsb;
  if (!(adsb.reject_z > 0.0) || !std::isfinite(adsb.reject_z)) {
    return fail("adsb.reject_z must be finite and > 0");
  }
  if (!(adsb.sigma_horizontal_m >= 0.0) || !std::isfinite(adsb.sigma_horizontal_m)) {
    return fail("adsb.sigma_horizontal_m must be finite and >= 0 (0: from each report's NACp)");
  }
  if (!(adsb.sigma_vertical_m > 0.0) || !std::isfinite(adsb.sigma_vertical_m)) {
    return fail("adsb.sigma_vertical_m must be finite and > 0");
  }
  if (options.pending_site_plots < 1) return fail("pending_site_plots must be >= 1");
  return true;
}

OnlineEstimator::Coordinator::Coordinator(const OnlineEstimatorOptions& options)
    : options_(options),
      // A negative tolerance means the reorder window: what the reorder
      // buffer could still have put in order.
      admission_(options.time_backwards_tolerance_s < 0.0 ? options.reorder_window_s
                                                          : options.time_backwards_tolerance_s,
                 options.duplicate_memory),
      schedule_(options.solve_period_s, options.solve_every_observations) {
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
    window.relinearise_shift_m = options_.ml_relinearise_shift_m;
    window.ml.max_step = options_.limits;
    window.require_well_conditioned_start = true;
    ml_window_.emplace(window);
  } else {
    wls_window_.emplace(options_.estimator);
  }
  radars_changed();
}

// ---- The radars ---------------------------------------------------------------

std::vector<Radar> OnlineEstimator::Coordinator::radars() const {
  std::vector<Radar> radars;
  radars.reserve(radars_.size());
  for (const RadarRecord& record : radars_) radars.push_back(record.radar);
  return radars;
}

std::vector<RadarModel> OnlineEstimator::Coordinator::models() const {
  std::vector<RadarModel> models;
  models.reserve(radars_.size());
  for (const RadarRecord& record : radars_) models.push_back(record.model);
  return models;
}

int OnlineEstimator::Coordinator::radar_index(std::uint16_t radar_id) const {
  for (int i = 0; i < static_cast<int>(radars_.size()); ++i) {
    if (radars_[i].radar.id == radar_id) return i;
  }
  return -1;
}

Result<OnlineEstimator::RadarChange> OnlineEstimator::Coordinator::set_radar(const Radar& radar) {
  if (auto checked = check_radar(radar); !checked) {
    return Result<RadarChange>::failure(checked.error());
  }
  if (radar.channel != Channel::kWhole) {
    return Result<RadarChange>::failure(sensor_name(radar.id, radar.channel) +
                                        ": a channel is set with its radar, not on its own");
  }
  // The radar's sensors: itself, or its SSR then its PSR channel.
  const std::vector<Radar> sensors = channel_sensors({radar});
  std::vector<int> known;
  for (int i = 0; i < static_cast<int>(radars_.size()); ++i) {
    if (radars_[i].radar.id == radar.id) known.push_back(i);
  }
  RadarChange change = RadarChange::kAdded;
  if (known.size() > sensors.size()) {
    return Result<RadarChange>::failure(
        "radar " + std::to_string(radar.id) +
        ": its channels are separate in the running estimate and cannot become one sensor again "
        "(restart the estimate without its state to change that)");
  }
  if (!known.empty() && known.size() < sensors.size()) {
    // One sensor that now has separate channels: the SSR channel takes its
    // place, the PSR channel comes after the others. What was formed of the
    // one sensor mixed both channels' biases: it is dropped.
    replace_model(known.front(), sensors.front());
    add_record(sensors.back());
    ++counters_.resets;
    change = RadarChange::kReplaced;
  } else if (!known.empty()) {
    bool same = true;
    for (std::size_t k = 0; k < known.size(); ++k) {
      RadarRecord& record = radars_[known[k]];
      record.radar.name = radar.name;  // a name is a label, not part of the model
      same = same && same_radar_model(record.radar, sensors[k]);
    }
    if (same) return RadarChange::kUnchanged;
    for (std::size_t k = 0; k < known.size(); ++k) replace_model(known[k], sensors[k]);
    ++counters_.resets;
    change = RadarChange::kReplaced;
  } else {
    for (const Radar& sensor : sensors) add_record(sensor);
  }
  radars_changed();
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

void OnlineEstimator::Coordinator::replace_model(int index, const Radar& sensor) {
  RadarRecord& record = radars_[index];
  // Observations of this sensor were formed with the old site or noise; the
  // others stay valid. Its buffered and recent plots are measurements, which
  // the new site places anew when they are (re-)fed.
  record.radar = sensor;
  record.model = RadarModel(sensor);
  record.estimate.channel = sensor.channel;
  if (wls_window_) wls_window_->drop_radar(index);
  if (ml_window_) {
    ml_window_->drop_radar(index);
    ml_window_->reset_linearisations();  // every segment saw the old model through x
  }
  // Its accepted estimate was of the old model: it has none now (a solve
  // that is rejected must not leave it standing).
  record.estimate.has_solution = false;
  record.estimate.bias = {};
  record.estimate.std = no_information();
}

void OnlineEstimator::Coordinator::add_record(const Radar& sensor) {
  RadarRecord record;
  record.radar = sensor;
  record.model = RadarModel(sensor);
  record.last_heard_s = clock_started_ ? clock_s_ : kNaN;
  record.estimate.radar_id = sensor.id;
  record.estimate.channel = sensor.channel;
  record.estimate.bias = {};
  record.estimate.std = no_information();
  record.estimate.newest_observation_time_s = kNaN;
  radars_.push_back(std::move(record));
}

int OnlineEstimator::Coordinator::sensor_of(const Plot& plot) const {
  return sensor_index_.of(plot).value_or(-1);
}

void OnlineEstimator::Coordinator::radars_changed() {
  // A radar whose channels became separate: its held plots go to the
  // channel of their detection (those of none leave; they were admitted
  // while the radar was one sensor).
  sensor_index_ = SensorIndex(radars());
  std::deque<BufferedPlot> recent;
  for (BufferedPlot& buffered : recent_) {
    buffered.radar_index = sensor_of(buffered.plot);
    if (buffered.radar_index >= 0) recent.push_back(buffered);
  }
  recent_ = std::move(recent);
  std::vector<Plot> buffered = reorder_.plots();
  std::erase_if(buffered, [this](const Plot& plot) { return sensor_of(plot) < 0; });
  reorder_.restore(reorder_.released_any(), reorder_.released_s(), buffered,
                   [this](const Plot& plot) { return sensor_of(plot); });
  max_scan_period_s_ = 0.0;
  for (const RadarRecord& record : radars_) {
    max_scan_period_s_ = std::max(max_scan_period_s_, record.radar.scan_period_s);
  }
  if (wls_window_) wls_window_->set_radars(models(), recent_);
}

bool OnlineEstimator::Coordinator::mark_radar_silent(std::uint16_t radar_id) {
  if (radar_index(radar_id) < 0) return false;
  bool marked = false;
  std::vector<BiasStatus> before;
  for (const RadarRecord& record : radars_) before.push_back(record.estimate.status);
  for (RadarRecord& record : radars_) {
    if (record.radar.id != radar_id || record.marked_silent) continue;
    record.marked_silent = true;
    marked = true;
  }
  if (!marked) return true;
  // Only the statuses change: a solve here would happen at a wall-clock
  // moment and make the estimate depend on when the caller noticed.
  refresh_statuses();
  for (std::size_t i = 0; i < radars_.size(); ++i) {
    if (radars_[i].radar.id == radar_id && radars_[i].estimate.status != before[i]) {
      ++estimate_.sequence;
      break;
    }
  }
  return true;
}

// ---- Plot intake ---------------------------------------------------------------

int OnlineEstimator::Coordinator::observations_held() const {
  if (ml_window_) return static_cast<int>(ml_window_->plots_held());
  return static_cast<int>(wls_window_->observations().size());
}

int OnlineEstimator::Coordinator::duplicate_memory_size() const { return admission_.size(); }

std::optional<PlotRejection> OnlineEstimator::Coordinator::add_plot(const Plot& plot,
                                                                    double latest_plausible_s) {
  ++counters_.plots_received;
  return admit(plot, latest_plausible_s);
}

std::optional<PlotRejection> OnlineEstimator::Coordinator::reject(const Plot& plot,
                                                                  PlotRejection why) {
  ++counters_.rejected[static_cast<int>(why)];
  ++counters_.rejected_by_radar[plot.radar_id][static_cast<int>(why)];
  return why;
}

std::optional<PlotRejection> OnlineEstimator::Coordinator::hold_for_site(
    const Plot& plot, double latest_plausible_s) {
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

std::vector<std::uint16_t> OnlineEstimator::Coordinator::radars_waiting_for_site() const {
  std::vector<std::uint16_t> ids;
  for (const auto& [id, held] : pending_) ids.push_back(id);
  return ids;
}

int OnlineEstimator::Coordinator::give_up_site(std::uint16_t radar_id) {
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

double OnlineEstimator::Coordinator::oldest_pending_s() const {
  double oldest_s = kInfinity;
  for (const auto& [id, held] : pending_) {
    if (!held.empty()) oldest_s = std::min(oldest_s, held.front().time_s);
  }
  return oldest_s;
}

std::optional<PlotRejection> OnlineEstimator::Coordinator::admit(const Plot& plot,
                                                                 double latest_plausible_s) {
  const int first = radar_index(plot.radar_id);
  if (first < 0) return hold_for_site(plot, latest_plausible_s);
  const bool radar_is_2d = radars_[first].radar.is_2d();
  if (const auto bad = check_plot(plot, radar_is_2d)) return reject(plot, *bad);
  // Its radar's sensor, or the channel of its detection.
  const int index = sensor_of(plot);
  if (index < 0) return reject(plot, PlotRejection::kUnknownDetection);
  if (plot.time_s > latest_plausible_s) return reject(plot, PlotRejection::kFuture);
  if (const auto bad = admission_.check(index, plot, radar_is_2d)) return reject(plot, *bad);
  if (reorder_.is_late(plot.time_s)) return reject(plot, PlotRejection::kLate);
  ++counters_.plots_accepted;
  admission_.accept(index, plot, radar_is_2d);

  if (!clock_started_) {
    clock_started_ = true;
    clock_s_ = plot.time_s;
    // Known radars start listening now.
    for (RadarRecord& record : radars_) record.last_heard_s = plot.time_s;
  }
  clock_s_ = std::max(clock_s_, plot.time_s);
  RadarRecord& record = radars_[index];
  record.last_heard_s = std::max(record.last_heard_s, plot.time_s);
  reorder_.push(plot, index);

  const bool resumed = silent_ || record.marked_silent;
  silent_ = false;
  record.marked_silent = false;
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

std::optional<AdsbRejection> OnlineEstimator::Coordinator::add_adsb(const AdsbReport& report,
                                                                    double latest_plausible_s) {
  ++counters_.adsb_received;
  auto reject = [this](AdsbRejection why) {
    ++counters_.adsb_rejected[static_cast<int>(why)];
    return why;
  };
  if (!ml_window_) return reject(AdsbRejection::kMethodWls);
  if (const auto bad = check_adsb(report)) return reject(*bad);
  if (report.time_s > latest_plausible_s) return reject(AdsbRejection::kFuture);
  // The conversion of the offline estimate: its noise, and its rule of
  // what is unusable.
  AdsbUse use;
  const std::vector<AdsbMeasurement> measurement =
      adsb_measurements(std::span<const AdsbReport>(&report, 1), options_.estimator.adsb, &use);
  if (measurement.empty()) return reject(AdsbRejection::kUnusable);
  if (options_.window_s > 0.0 && reorder_.released_any() &&
      ml_window_->is_evicted(report.time_s, reorder_.released_s() - options_.window_s)) {
    return reject(AdsbRejection::kLate);
  }
  if (ml_window_->add_adsb(measurement.front()) == MlWindowAdsbAdd::kDuplicate) {
    return reject(AdsbRejection::kDuplicate);
  }
  ++counters_.adsb_accepted;
  // The next scheduled solve takes it; a report alone does not make one due.
  observations_changed_ = true;
  return std::nullopt;
}

void OnlineEstimator::Coordinator::flush_silent() {
  release(kInfinity);
  // Observations held for their track's next plot (the manoeuvre gate):
  // nothing will contradict them now.
  if (wls_window_) {
    const int released = wls_window_->flush();
    counters_.observations_formed += released;
    if (released > 0) observations_changed_ = true;
  }
  silent_ = true;
  update(/*scheduled=*/false);
}

// ---- The window ----------------------------------------------------------------

void OnlineEstimator::Coordinator::release(double until_s) {
  reorder_.release(until_s, [this](const BufferedPlot& buffered) { feed(buffered); });
}

void OnlineEstimator::Coordinator::feed(const BufferedPlot& buffered) {
  int formed = 0;
  if (ml_window_) {
    // ml takes the plots themselves: no tracks, no pairs. What the
    // synchroniser would count, the window counts.
    switch (
        ml_window_->add(radars_[buffered.radar_index].model, buffered.radar_index, buffered.plot)) {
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
    // Counted here, plot by plot: a re-fed synchroniser's plots are not.
    SyncCounters counted;
    formed = wls_window_->add(buffered, &counted);
    counters_.plots_paired += counted.plots_paired;
    counters_.unknown_target += counted.unknown_target;
    counters_.out_of_order += counted.out_of_order;
    counters_.no_height += counted.no_height;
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

void OnlineEstimator::Coordinator::forget_tracks() {
  if (wls_window_) {
    std::vector<double> oldest_s;
    oldest_s.reserve(radars_.size());
    for (const RadarRecord& record : radars_) {
      const double scans =
          std::max(kForgetScans, options_.estimator.sync.max_prediction_scans + 1.0);
      oldest_s.push_back(reorder_.released_s() - scans * record.radar.scan_period_s);
    }
    const WlsWindow::Forgotten forgotten = wls_window_->forget_tracks(oldest_s);
    counters_.tracks_forgotten += forgotten.tracks;
    counters_.observations_formed += forgotten.observations;
    if (forgotten.observations > 0) observations_changed_ = true;
  }
  // Once per scan of the slowest radar: a track outlives its horizon by at
  // most that, and the walk over the tracks stays rare.
  next_forget_s_ = reorder_.released_s() + max_scan_period_s_;
}

void OnlineEstimator::Coordinator::evict() {
  std::int64_t dropped = 0;
  if (options_.window_s > 0.0 && reorder_.released_any()) {
    const double oldest_s = reorder_.released_s() - options_.window_s;
    dropped +=
        ml_window_ ? ml_window_->evict_before(oldest_s) : wls_window_->evict_before(oldest_s);
  }
  if (options_.max_observations > 0) {
    dropped += ml_window_ ? ml_window_->evict_to(options_.max_observations)
                          : wls_window_->evict_to(options_.max_observations);
  }
  counters_.observations_evicted += dropped;
  if (dropped > 0) observations_changed_ = true;
}

// ---- Solves and statuses -------------------------------------------------------

void OnlineEstimator::Coordinator::update(bool scheduled) {
  // Evictions follow the schedule only, so that when they happen depends on
  // the plots alone, not on when the caller's wall clock flushed.
  if (scheduled) evict();
  std::vector<BiasStatus> before;
  before.reserve(radars_.size());
  for (const RadarRecord& record : radars_) before.push_back(record.estimate.status);
  const bool silent_before = estimate_.feed_silent;
  bool solved = false;
  if (observations_changed_) {
    solve();
    observations_changed_ = false;
    solved = true;
  }
  refresh_statuses();
  estimate_.clock_s = clock_s_;
  bool changed = solved || estimate_.feed_silent != silent_before;
  for (std::size_t i = 0; !changed && i < before.size(); ++i) {
    changed = before[i] != radars_[i].estimate.status;
  }
  if (changed) ++estimate_.sequence;
}

void OnlineEstimator::Coordinator::solve() {
  const int n = static_cast<int>(radars_.size());
  ++estimate_.solves;
  // ml starts from the last accepted solution (never a rejected one): a
  // solve then re-linearises only what changed.
  const BiasLayout layout{n, options_.estimator.estimate_elevation,
                          options_.estimator.estimate_time, 0};
  Eigen::VectorXd x_start = Eigen::VectorXd::Zero(layout.size());
  for (int i = 0; i < n && is_ml(); ++i) {
    const RadarEstimateState& state = radars_[i].estimate;
    if (state.has_solution) layout.set_bias(state.bias, i, &x_start);
  }
  const std::vector<std::vector<int>> pair_count =
      ml_window_ ? ml_window_->pair_counts(n) : wls_window_->pair_counts(n);
  // ml: a radar needs min_observations of its own plots in segments that
  // another radar also plots (wls: observations it takes part in).
  const SolvedRadars chosen = choose_solved_radars(pair_count, options_.min_observations);
  for (int i = 0; i < n; ++i) {
    RadarRecord& record = radars_[i];
    record.enough_observations = chosen.full[i];
    record.estimate.observations_held = 0;
    for (int j = 0; j < n; ++j) record.estimate.observations_held += pair_count[i][j];
    // ml: and the other radars' plots in segments that i plots, so that the
    // count means what wls's does (the observations the radar takes part in).
    for (int j = 0; j < n && ml_window_; ++j) {
      record.estimate.observations_held += pair_count[j][i];
    }
  }
  // The solve writes a candidate; it replaces the estimate only if accepted.
  WindowSolve candidate =
      ml_window_ ? ml_window_->solve_window(models(), chosen.solved, options_.estimator, x_start)
                 : wls_window_->solve(chosen.solved);
  for (WindowRadarSolve& radar : candidate.radars) {
    if (radar.has_solution) radar.bias = with_angles_in_range(radar.bias);
  }
  // What the window refuses, whether or not this solve is taken.
  if (ml_window_) estimate_.adsb_addresses_rejected = candidate.adsb_rejected;
  if (!candidate.rejection) reject_implausible(&candidate);
  if (!candidate.rejection) {
    for (int i = 0; i < n; ++i) {
      const WindowRadarSolve& solved = candidate.radars[i];
      RadarEstimateState& state = radars_[i].estimate;
      state.has_solution = solved.has_solution;
      state.bias = solved.has_solution ? solved.bias : RadarBias{};
      state.std = solved.has_solution ? solved.std : no_information();
      state.observations_used = solved.observations_used;
      state.observations_pruned = solved.observations_pruned;
      state.newest_observation_time_s = solved.newest_observation_time_s;
    }
    estimate_.deg = candidate.deg;
    estimate_.clusters = candidate.clusters;
    estimate_.covariance_kind = candidate.covariance_kind;
    estimate_.observations_used = candidate.observations_used;
    estimate_.observations_pruned = candidate.observations_pruned;
    estimate_.adsb_used = candidate.adsb_used;
    if (options_.estimator.estimate_time) {
      estimate_.time_reference = candidate.time_absolute ? "adsb" : "mean";
    }
    estimate_.message = std::move(candidate.message);
    return;
  }
  const SolveRejection reason = *candidate.rejection;
  ++counters_.solves_rejected[static_cast<int>(reason)];
  if (reason == SolveRejection::kIllConditioned) {
    // Not yet enough information: a radar without an accepted estimate is
    // still CONVERGING, not UNOBSERVABLE.
    for (RadarRecord& record : radars_) {
      if (!record.estimate.has_solution) record.enough_observations = false;
    }
  }
  estimate_.message = "solve rejected (" + to_string(reason) + "): " + candidate.rejection_detail +
                      "; the last accepted estimate stands";
  // A step that was taken went where the stored linearisations no longer
  // describe the estimate that stands: the next solve forms them again.
  if (ml_window_ && reason != SolveRejection::kIllConditioned) {
    ml_window_->reset_linearisations();
  }
}

void OnlineEstimator::Coordinator::reject_implausible(WindowSolve* candidate) const {
  const EstimatedComponents estimated{options_.estimator.estimate_elevation,
                                      options_.estimator.estimate_time};
  for (std::size_t i = 0; i < candidate->radars.size(); ++i) {
    const WindowRadarSolve& radar = candidate->radars[i];
    if (!radar.has_solution) continue;
    const std::string id = sensor_name(radars_[i].radar.id, radars_[i].radar.channel) + ": ";
    if (const std::string bad = implausible_component(radar.bias, options_.limits, estimated);
        !bad.empty()) {
      candidate->rejection = SolveRejection::kImplausible;
      candidate->rejection_detail = id + bad;
      return;
    }
    if (const std::string weak =
            implausible_component(radar.std, options_.limits, estimated, kWellConditionedFraction);
        !weak.empty()) {
      candidate->rejection = SolveRejection::kIllConditioned;
      candidate->rejection_detail = id + "standard deviation of " + weak;
      return;
    }
  }
}

void OnlineEstimator::Coordinator::refresh_statuses() {
  estimate_.feed_silent = silent_;
  const StatusRules rules{options_.stale_after_s, options_.min_deg,
                          options_.require_cluster_covariance};
  for (RadarRecord& record : radars_) {
    RadarEstimateState& state = record.estimate;
    state.last_heard_time_s = record.last_heard_s;
    RadarStatusFacts facts;
    facts.marked_silent = silent_ || record.marked_silent;
    facts.heard_age_s = clock_started_ ? clock_s_ - record.last_heard_s : kNaN;
    facts.enough_observations = record.enough_observations;
    facts.has_solution = state.has_solution;
    state.status = bias_status(facts, estimate_.covariance_kind, estimate_.deg, rules);
  }
  publish();
}

void OnlineEstimator::Coordinator::publish() {
  estimate_.radars.resize(radars_.size());
  for (std::size_t i = 0; i < radars_.size(); ++i) estimate_.radars[i] = radars_[i].estimate;
}

// ---- Snapshot and restore ------------------------------------------------------

Result<bool> OnlineEstimator::State::check() const {
  auto fail = [](const std::string& why) { return Result<bool>::failure(why); };
  const std::size_t n = radars.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (auto checked = check_radar(radars[i]); !checked) return fail(checked.error());
    // A radar id twice only as its two channels: the SSR one, then the PSR one.
    const Radar& radar = radars[i];
    const auto same_id = std::count_if(radars.begin(), radars.end(),
                                       [&radar](const Radar& r) { return r.id == radar.id; });
    const bool whole = radar.channel == Channel::kWhole;
    if ((whole && same_id != 1) || (!whole && (same_id != 2 || !radar.separate_channels))) {
      return fail("radar " + std::to_string(radar.id) + " appears twice");
    }
    if (!whole) {
      const Channel other = radar.channel == Channel::kSsr ? Channel::kPsr : Channel::kSsr;
      const auto partner = std::find_if(radars.begin(), radars.end(), [&](const Radar& r) {
        return r.id == radar.id && r.channel == other && r.separate_channels;
      });
      if (partner == radars.end() || (radar.channel == Channel::kSsr) != (&radar < &*partner)) {
        return fail(sensor_name(radar.id, radar.channel) +
                    ": a radar's channels are its SSR then its PSR channel");
      }
    }
  }
  if (last_heard_s.size() != n || full_set.size() != n || estimate.radars.size() != n) {
    return fail("per-radar lists do not match the " + std::to_string(n) + " radars");
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (estimate.radars[i].radar_id != radars[i].id ||
        estimate.radars[i].channel != radars[i].channel) {
      return fail("estimate of " +
                  sensor_name(estimate.radars[i].radar_id, estimate.radars[i].channel) + " where " +
                  sensor_name(radars[i].id, radars[i].channel) + " was expected");
    }
  }
  const int count = static_cast<int>(n);
  for (const Observation& o : observations) {
    if (o.radar_a < 0 || o.radar_a >= count || o.radar_b < 0 || o.radar_b >= count ||
        o.radar_a == o.radar_b) {
      return fail("an observation names a radar index outside 0.." + std::to_string(count - 1));
    }
    if (!std::isfinite(o.time_s)) return fail("an observation has a non-finite time");
  }
  for (const double t : {clock_s, released_s, next_solve_s}) {
    if (!std::isfinite(t)) return fail("a clock is not finite");
  }
  for (const AdsbMeasurement& m : window_adsb) {
    if (!std::isfinite(m.time_s) || !m.position_ecef_m.allFinite() || !m.weight.allFinite() ||
        m.target_id == 0) {
      return fail("a held ADS-B measurement is not valid");
    }
  }
  const SensorIndex sensors(radars);
  for (const auto* plots : {&recent_plots, &buffered_plots}) {
    for (const Plot& plot : *plots) {
      const std::optional<int> sensor = sensors.of(plot);
      if (!sensor || check_plot(plot, radars[*sensor].is_2d()) ||
          (plots == &buffered_plots && released_any && plot.time_s < released_s)) {
        return fail("a held plot of radar " + std::to_string(plot.radar_id) + " is not valid");
      }
    }
  }
  return true;
}

OnlineEstimator::State OnlineEstimator::Coordinator::export_state() const {
  State state;
  state.estimate = estimate_;
  state.estimate.radars.clear();
  for (const RadarRecord& record : radars_) {
    state.radars.push_back(record.radar);
    state.estimate.radars.push_back(record.estimate);
    state.last_heard_s.push_back(record.last_heard_s);
    state.full_set.push_back(record.enough_observations);
  }
  if (wls_window_) {
    const std::span<const Observation> held = wls_window_->observations();
    state.observations.assign(held.begin(), held.end());
  }
  if (ml_window_) {
    for (const IndexedPlot& p : ml_window_->plots()) state.window_plots.push_back(p.plot);
    state.window_adsb = ml_window_->adsb();
    state.adsb_rejected = ml_window_->adsb_rejected();
  }
  for (const BufferedPlot& buffered : recent_) state.recent_plots.push_back(buffered.plot);
  state.buffered_plots = reorder_.plots();
  state.counters = counters_;
  state.clock_started = clock_started_;
  state.clock_s = clock_s_;
  state.released_any = reorder_.released_any();
  state.released_s = reorder_.released_s();
  state.next_solve_s = schedule_.next_solve_s();
  state.observations_since_solve = schedule_.observations_since_solve();
  state.observations_changed = observations_changed_;
  state.silent = silent_;
  return state;
}

Result<bool> OnlineEstimator::Coordinator::restore(const State& state) {
  auto fail = [](const std::string& why) { return Result<bool>::failure("snapshot: " + why); };
  if (!radars_.empty() || counters_.plots_received != 0) {
    return fail("restore needs an estimator that has seen no radar and no plot");
  }
  if (auto checked = state.check(); !checked) return fail(checked.error());

  const std::size_t n = state.radars.size();
  for (std::size_t i = 0; i < n; ++i) {
    RadarRecord record;
    record.radar = state.radars[i];
    record.model = RadarModel(record.radar);
    record.last_heard_s = state.last_heard_s[i];
    record.enough_observations = state.full_set[i];
    record.estimate = state.estimate.radars[i];
    // A snapshot of an older version may hold an angle 2 pi away.
    record.estimate.bias = with_angles_in_range(record.estimate.bias);
    radars_.push_back(std::move(record));
  }
  if (wls_window_) wls_window_->restore(state.observations);
  estimate_ = state.estimate;
  estimate_.deg_kind = options_.estimator.deg_kind;
  // The restored offsets keep what they were against: absolute if ADS-B
  // made them so (its measurements are restored with the window).
  estimate_.time_reference = !options_.estimator.estimate_time         ? ""
                             : state.estimate.time_reference == "adsb" ? "adsb"
                                                                       : "mean";
  clock_started_ = state.clock_started;
  clock_s_ = state.clock_s;
  schedule_.restore(state.next_solve_s, state.observations_since_solve);
  observations_changed_ = state.observations_changed;
  silent_ = state.silent;
  // A new synchroniser whose tracks are re-fed from the recent plots; what
  // the old ones counted becomes the base of the counters.
  recent_.clear();
  for (const Plot& plot : state.recent_plots) {
    recent_.push_back(BufferedPlot{plot, sensor_of(plot), 0});
  }
  radars_changed();
  counters_ = state.counters;
  reorder_.restore(state.released_any, state.released_s, state.buffered_plots,
                   [this](const Plot& plot) { return sensor_of(plot); });
  // ml: the window's plots go back into their segments; their systems are
  // formed again at the next solve.
  for (const Plot& plot : state.window_plots) {
    if (!ml_window_) break;
    const int index = sensor_of(plot);
    if (index < 0 || check_plot(plot, radars_[index].radar.is_2d())) continue;
    ml_window_->add(radars_[index].model, index, plot);
  }
  if (ml_window_) {
    for (const AdsbMeasurement& m : state.window_adsb) ml_window_->add_adsb(m);
    ml_window_->set_adsb_rejected(state.adsb_rejected);
  }
  next_forget_s_ = reorder_.released_s() + max_scan_period_s_;
  publish();
  return true;
}

// ---- The interface -------------------------------------------------------------

OnlineEstimator::OnlineEstimator(const OnlineEstimatorOptions& options)
    : coordinator_(std::make_unique<Coordinator>(options)) {}
OnlineEstimator::~OnlineEstimator() = default;
OnlineEstimator::OnlineEstimator(const OnlineEstimator& other)
    : coordinator_(std::make_unique<Coordinator>(*other.coordinator_)) {}
OnlineEstimator& OnlineEstimator::operator=(const OnlineEstimator& other) {
  if (this != &other) coordinator_ = std::make_unique<Coordinator>(*other.coordinator_);
  return *this;
}
OnlineEstimator::OnlineEstimator(OnlineEstimator&& other) noexcept = default;
OnlineEstimator& OnlineEstimator::operator=(OnlineEstimator&& other) noexcept = default;

Result<OnlineEstimator::RadarChange> OnlineEstimator::set_radar(const Radar& radar) {
  return coordinator_->set_radar(radar);
}
std::optional<PlotRejection> OnlineEstimator::add_plot(const Plot& plot,
                                                       double latest_plausible_s) {
  return coordinator_->add_plot(plot, latest_plausible_s);
}
std::optional<AdsbRejection> OnlineEstimator::add_adsb(const AdsbReport& report,
                                                       double latest_plausible_s) {
  return coordinator_->add_adsb(report, latest_plausible_s);
}
void OnlineEstimator::flush_silent() { coordinator_->flush_silent(); }
bool OnlineEstimator::mark_radar_silent(std::uint16_t radar_id) {
  return coordinator_->mark_radar_silent(radar_id);
}
const OnlineEstimate& OnlineEstimator::estimate() const { return coordinator_->estimate(); }
const OnlineCounters& OnlineEstimator::counters() const { return coordinator_->counters(); }
std::vector<Radar> OnlineEstimator::radars() const { return coordinator_->radars(); }
int OnlineEstimator::observations_held() const { return coordinator_->observations_held(); }
int OnlineEstimator::adsb_held() const { return coordinator_->adsb_held(); }
int OnlineEstimator::plots_pending_site() const { return coordinator_->plots_pending_site(); }
std::vector<std::uint16_t> OnlineEstimator::radars_waiting_for_site() const {
  return coordinator_->radars_waiting_for_site();
}
int OnlineEstimator::give_up_site(std::uint16_t radar_id) {
  return coordinator_->give_up_site(radar_id);
}
int OnlineEstimator::live_tracks() const { return coordinator_->live_tracks(); }
int OnlineEstimator::duplicate_memory_size() const { return coordinator_->duplicate_memory_size(); }
const OnlineEstimatorOptions& OnlineEstimator::options() const { return coordinator_->options(); }
OnlineEstimator::State OnlineEstimator::export_state() const {
  return coordinator_->export_state();
}
Result<bool> OnlineEstimator::restore(const State& state) { return coordinator_->restore(state); }

}  // namespace radbias
