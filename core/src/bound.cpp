#include "radbias/bound.h"

#include <optional>

#include "radbias/channels.h"
#include "radbias/ml_estimator.h"

namespace radbias {

Result<BiasBound> cramer_rao_bound(const Scenario& scenario,
                                   const std::vector<SimulatedPlot>& plots,
                                   const EstimatorOptions& options,
                                   const std::vector<AdsbReport>& adsb) {
  // The sensors: a radar with separate channels is two (channels.h).
  const std::vector<Radar> radars = channel_sensors(scenario_radars(scenario));
  const std::vector<RadarBias> true_biases = sensor_biases(scenario);
  const auto made = make_layout(radars, options);
  if (!made) return Result<BiasBound>::failure(made.error());
  BiasLayout layout = *made;
  // Noise-free ADS-B of the sound transponders, at the true positions.
  std::vector<AdsbReport> sound;
  for (const AdsbReport& report : adsb) {
    for (const SimulatedTarget& target : scenario.targets) {
      if (!target.adsb || !target.adsb->fault_enu_m.isZero()) continue;
      const std::uint32_t address = target.adsb->address != 0 ? target.adsb->address : target.id;
      Eigen::Vector3d truth;
      if (address != report.address || !target_position_ecef(target, report.time_s, &truth)) {
        continue;
      }
      AdsbReport exact = report;
      exact.position = ecef_to_geodetic(truth);
      sound.push_back(exact);
    }
  }
  AdsbUse use;
  const std::vector<AdsbMeasurement> measurements = adsb_measurements(sound, options.adsb, &use);
  const bool referenced = !measurements.empty();
  if (referenced) layout.time_gauge = -1;  // absolute
  std::vector<RadarModel> models(radars.begin(), radars.end());
  const SensorIndex sensors(radars);

  // Noise-free plots: the true measurement under the true bias, at the
  // simulated times; the information is evaluated at the true biases.
  Eigen::VectorXd truth = Eigen::VectorXd::Zero(layout.size());
  for (int i = 0; i < layout.radar_count; ++i) layout.set_bias(true_biases[i], i, &truth);
  std::vector<IndexedPlot> noise_free;
  for (const SimulatedPlot& p : plots) {
    const std::optional<int> sensor = sensors.of(p.plot);
    if (!sensor) return Result<BiasBound>::failure(sensors.why_not(p.plot));
    const int i = *sensor;
    IndexedPlot exact{i, p.plot};
    exact.plot.measurement = apply_bias(p.truth, true_biases[i]);
    noise_free.push_back(exact);
  }
  MlOptions ml;
  ml.knot_spacing_s = options.trajectory.knot_spacing_s;
  const auto information = ml_information(models, noise_free, layout, truth, ml, measurements);
  if (!information) return Result<BiasBound>::failure(information.error());

  BiasBound bound;
  // S^-1 itself: the chi-square of noise-free plots says nothing about noise.
  bound.covariance = information->covariance / std::max(1.0, information->chi_square_normalised);
  // The truth and the bound against the estimate's time reference.
  if (referenced) {
    // Absolute: the truth as it is.
  } else if (layout.estimate_time && !options.time_reference) {
    refer_time_offsets_to_mean(layout, &truth, &bound.covariance);
  } else if (layout.estimate_time) {
    const double held = layout.bias(truth, layout.time_gauge).time_offset_s;
    for (int i = 0; i < layout.radar_count; ++i) {
      truth(layout.offset(i) + layout.time_column()) -= held;
    }
  }
  const Eigen::VectorXd sd = bound.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < layout.radar_count; ++i) {
    RadarEstimate r;
    r.id = radars[i].id;
    r.channel = radars[i].channel;
    r.bias = true_biases[i];
    r.bias.time_offset_s = layout.estimate_time ? layout.bias(truth, i).time_offset_s : 0.0;
    r.std = layout.bias(sd, i);
    bound.radars.push_back(r);
  }
  return bound;
}

}  // namespace radbias
