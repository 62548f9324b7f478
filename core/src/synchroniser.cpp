#include "radbias/synchroniser.h"

#include <utility>

namespace radbias {

Synchroniser::Synchroniser(std::vector<RadarModel> radars, const BiasLayout& layout,
                           const SyncOptions& options)
    : radars_(std::move(radars)), layout_(layout), options_(options) {}

void Synchroniser::set_correction(std::vector<RadarBias> correction) {
  correction_ = std::move(correction);
}

void Synchroniser::add_plot(int radar_index, const Plot& measured, std::vector<Observation>* out) {
  Plot plot = measured;
  double gain = 0.0;
  if (!correction_.empty()) {
    plot.measurement = remove_bias(measured.measurement, correction_[radar_index]);
    gain = correction_[radar_index].range_gain;
  }
  ++counters_.plots;
  if (plot.target_id == 0) {
    ++counters_.unknown_target;  // association is by identity only, never guessed
    return;
  }
  const RadarModel& radar = radars_[radar_index];
  const double t = plot.time_s;
  bool paired = false;
  for (int other = 0; other < static_cast<int>(radars_.size()); ++other) {
    if (other == radar_index) continue;
    const auto it = tracks_.find({other, plot.target_id});
    if (it == tracks_.end()) continue;
    const ConstantVelocityTrack& track = it->second;
    const double horizon_s = options_.max_prediction_scans * radars_[other].radar().scan_period_s;
    const double age_s = t - track.last_time_s();
    if (track.plot_count() < options_.min_track_plots || age_s < 0.0 || age_s > horizon_s) {
      continue;
    }
    const TrackPrediction prediction = track.predict(t);
    const Polar predicted = radars_[other].measure(prediction.position_ecef_m);
    const double other_gain = correction_.empty() ? 0.0 : correction_[other].range_gain;
    out->push_back(make_observation(radar, radar_index, plot.measurement, radars_[other], other,
                                    predicted, prediction.covariance_m2, plot.target_id, t, gain,
                                    other_gain));
    ++counters_.observations;
    paired = true;
  }
  if (paired) ++counters_.plots_paired;

  auto [it, inserted] = tracks_.try_emplace(
      {radar_index, plot.target_id},
      ConstantVelocityTrack(options_.acceleration_psd_m2ps3, options_.initial_speed_sigma_mps));
  ConstantVelocityTrack& track = it->second;
  if (!inserted && t < track.last_time_s()) {
    ++counters_.out_of_order;
    return;
  }
  track.update(t, radar.position_ecef(plot.measurement),
               radar.position_covariance(plot.measurement));
}

}  // namespace radbias
