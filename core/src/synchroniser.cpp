#include "radbias/synchroniser.h"

#include <algorithm>
#include <utility>

namespace radbias {

Synchroniser::Synchroniser(std::vector<RadarModel> radars, const BiasLayout& layout,
                           const SyncOptions& options)
    : radars_(std::move(radars)), layout_(layout), options_(options) {}

void Synchroniser::set_correction(std::vector<RadarBias> correction) {
  correction_ = std::move(correction);
}

void Synchroniser::settle(TrackState* track, bool manoeuvre, std::vector<Observation>* out) {
  if (manoeuvre) {
    counters_.observations_discarded += static_cast<int>(track->pending.size());
  } else {
    counters_.observations += static_cast<int>(track->pending.size());
    out->insert(out->end(), track->pending.begin(), track->pending.end());
  }
  track->pending.clear();
}

void Synchroniser::add_plot(int radar_index, const Plot& measured, std::vector<Observation>* out,
                            int plot_index) {
  ++counters_.plots;
  if (measured.target_id == 0) {
    ++counters_.unknown_target;  // association is by identity only, never guessed
    return;
  }
  Plot plot = measured;
  double gain = 0.0;
  if (!correction_.empty()) {
    plot.measurement = remove_bias(measured.measurement, correction_[radar_index]);
    plot.time_s = correct_time(measured.time_s, correction_[radar_index]);
    gain = correction_[radar_index].range_gain;
  }
  const RadarModel& radar = radars_[radar_index];
  const double t = plot.time_s;
  // One conversion of the plot (with its Jacobian) serves every pairing and
  // the track update below.
  const MeasuredSide side = measured_side(radar, plot.measurement, gain);
  if (!side.position_m.allFinite()) {
    ++counters_.no_height;  // a 2D plot is placed by its height alone
    return;
  }
  bool paired = false;
  std::vector<RadarTrack>& of_target = tracks_[plot.target_id];
  for (RadarTrack& other_track : of_target) {
    const int other = other_track.radar_index;
    if (other == radar_index) continue;
    TrackState& track = other_track.state;
    const double horizon_s = options_.max_prediction_scans * radars_[other].radar().scan_period_s;
    const double age_s = t - track.filter.last_time_s();
    if (track.filter.plot_count() < options_.min_track_plots || age_s < 0.0 || age_s > horizon_s) {
      continue;
    }
    const TrackPrediction prediction = track.filter.predict(t);
    const double other_gain = correction_.empty() ? 0.0 : correction_[other].range_gain;
    track.pending.push_back(make_observation(
        side, radar_index, radars_[other], other, prediction.position_ecef_m,
        prediction.covariance_m2, plot.target_id, t, other_gain, prediction.altitude_column));
    track.pending.back().plot_index = plot_index;
    set_time_columns(layout_, prediction.velocity_ecef_mps, &track.pending.back());
    paired = true;
  }
  if (paired) ++counters_.plots_paired;

  // The state of a new track is built only when there is none yet.
  auto it = std::lower_bound(
      of_target.begin(), of_target.end(), radar_index,
      [](const RadarTrack& track, int radar) { return track.radar_index < radar; });
  const bool inserted = it == of_target.end() || it->radar_index != radar_index;
  if (inserted) {
    it = of_target.insert(
        it,
        RadarTrack{radar_index, TrackState{ConstantVelocityTrack(options_.acceleration_psd_m2ps3,
                                                                 options_.initial_speed_sigma_mps),
                                           {},
                                           {}}});
    ++track_count_;
  }
  TrackState& track = it->state;
  if (!inserted && t < track.filter.last_time_s()) {
    ++counters_.out_of_order;
    return;
  }
  const Eigen::Vector3d& position = side.position_m;
  const Eigen::Matrix3d& covariance = side.covariance_m2;  // position_covariance(m)
  bool manoeuvre = false;
  // From the third plot on the filter predicts from an estimated velocity.
  if (track.filter.plot_count() >= 2) {
    track.recent_innovations.push_back(track.filter.whitened_innovation(t, position, covariance));
    if (static_cast<int>(track.recent_innovations.size()) > options_.gate_window) {
      track.recent_innovations.erase(track.recent_innovations.begin());
    }
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& w : track.recent_innovations) sum += w;
    const auto window = static_cast<double>(track.recent_innovations.size());
    manoeuvre = track.recent_innovations.back().squaredNorm() > options_.gate_chi_square ||
                sum.squaredNorm() / window > options_.gate_chi_square;
  }
  settle(&track, manoeuvre, out);
  if (manoeuvre) {
    ++counters_.manoeuvre_restarts;
    track.filter =
        ConstantVelocityTrack(options_.acceleration_psd_m2ps3, options_.initial_speed_sigma_mps);
    track.recent_innovations.clear();
  }
  track.filter.update(t, position, covariance, side.altitude_column);
}

namespace {

// The tracks of (radar index, target) pairs, in that order.
template <typename Tracks, typename Keep>
std::vector<std::pair<int, std::uint32_t>> keys_in_order(const Tracks& tracks, Keep keep) {
  std::vector<std::pair<int, std::uint32_t>> keys;
  for (const auto& [target, of_target] : tracks) {
    for (const auto& track : of_target) {
      if (keep(track)) keys.emplace_back(track.radar_index, target);
    }
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace

void Synchroniser::flush(std::vector<Observation>* out) {
  for (const auto& [radar_index, target] : keys_in_order(
           tracks_, [](const RadarTrack& track) { return !track.state.pending.empty(); })) {
    for (RadarTrack& track : tracks_.at(target)) {
      if (track.radar_index == radar_index) settle(&track.state, false, out);
    }
  }
}

int Synchroniser::forget_tracks(const std::vector<double>& oldest_s,
                                std::vector<Observation>* out) {
  auto old = [&](const RadarTrack& track) {
    return track.radar_index < static_cast<int>(oldest_s.size()) &&
           track.state.filter.last_time_s() < oldest_s[track.radar_index];
  };
  const auto forgotten = keys_in_order(tracks_, old);
  for (const auto& key : forgotten) {
    const int radar_index = key.first;
    const std::uint32_t target = key.second;
    std::vector<RadarTrack>& of_target = tracks_.at(target);
    const auto it = std::find_if(of_target.begin(), of_target.end(), [&](const RadarTrack& track) {
      return track.radar_index == radar_index;
    });
    settle(&it->state, false, out);
    of_target.erase(it);
    if (of_target.empty()) tracks_.erase(target);
  }
  const int count = static_cast<int>(forgotten.size());
  track_count_ -= count;
  counters_.tracks_forgotten += count;
  return count;
}

}  // namespace radbias
