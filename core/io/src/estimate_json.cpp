#include "radbias/io/estimate_json.h"

namespace radbias::io {

nlohmann::json estimate_json(const Estimate& estimate) {
  using nlohmann::json;
  const BiasSolution& solution = estimate.solution;
  // One channel's biases into `entry`, after whatever it holds.
  const auto add_biases = [&estimate](const RadarEstimate& radar, json* entry) {
    (*entry)["range_offset_m"] = radar.bias.range_offset_m;
    (*entry)["range_gain"] = radar.bias.range_gain;
    (*entry)["azimuth_offset_rad"] = radar.bias.azimuth_offset_rad;
    (*entry)["std_range_offset_m"] = radar.std.range_offset_m;
    (*entry)["std_range_gain"] = radar.std.range_gain;
    (*entry)["std_azimuth_offset_rad"] = radar.std.azimuth_offset_rad;
    if (estimate.estimate_elevation) {
      (*entry)["elevation_offset_rad"] = radar.bias.elevation_offset_rad;
      (*entry)["std_elevation_offset_rad"] = radar.std.elevation_offset_rad;
    }
    if (estimate.estimate_time) {
      (*entry)["time_offset_s"] = radar.bias.time_offset_s;
      (*entry)["std_time_offset_s"] = radar.std.time_offset_s;
    }
  };
  // A radar with separate channels is one entry: its SSR / Mode S channel
  // in the keys of any radar, `"channels": "separate"`, and its PSR
  // channel's keys in `psr` (interfaces.md section 5).
  json radars = json::array();
  for (const RadarEstimate& radar : estimate.radars) {
    if (radar.channel == Channel::kPsr && !radars.empty() && radars.back()["id"] == radar.id) {
      json psr = json::object();
      add_biases(radar, &psr);
      radars.back()["psr"] = std::move(psr);
      continue;
    }
    json entry = {{"id", radar.id}};
    add_biases(radar, &entry);
    if (radar.channel != Channel::kWhole) entry["channels"] = "separate";
    radars.push_back(std::move(entry));
  }
  json covariance = json::array();
  for (int row = 0; row < solution.covariance.rows(); ++row) {
    json values = json::array();
    for (int col = 0; col < solution.covariance.cols(); ++col) {
      values.push_back(solution.covariance(row, col));
    }
    covariance.push_back(std::move(values));
  }
  nlohmann::json out = {
      {"method", to_string(estimate.method)},
      {"deg_kind", to_string(estimate.deg_kind)},
      {"pruned", estimate.pruned},
      {"observations_total", estimate.observations_total},
      {"observations_used", estimate.observations_used},
      {"deg", estimate.deg},
      {"deg_all_observations", estimate.deg_all},
      {"chi_square_normalised", solution.chi_square_normalised},
      {"covariance_kind", to_string(solution.covariance_kind)},
      {"iterations", estimate.iterations},
      {"converged", estimate.converged},

      {"clusters", solution.clusters},
      {"cluster_bucket_s", solution.cluster_bucket_s},
      {"plots",
       {{"total", estimate.sync.plots},
        {"paired", estimate.sync.plots_paired},
        {"in_likelihood", estimate.plots_used},
        {"segments_undetermined", estimate.segments_undetermined},
        {"unpaired", estimate.sync.plots - estimate.sync.plots_paired},
        {"unknown_target", estimate.sync.unknown_target},
        {"out_of_order", estimate.sync.out_of_order},
        {"no_height", estimate.sync.no_height},
        {"manoeuvre_restarts", estimate.sync.manoeuvre_restarts},
        {"observations_discarded", estimate.sync.observations_discarded}}},
      {"radars", std::move(radars)},
      {"covariance", std::move(covariance)},
  };
  if (estimate.adsb) {
    out["adsb"] = {{"reports_offered", estimate.adsb->reports_offered},
                   {"reports_used", estimate.adsb->reports_used},
                   {"reports_unusable", estimate.adsb->reports_unusable},
                   {"addresses_rejected", estimate.adsb->addresses_rejected}};
  }
  if (estimate.estimate_time) {
    // A radar id as an integer, or "mean".
    const std::string& reference = estimate.time_reference;
    out["time_reference"] =
        reference == "mean" || reference == "adsb" ? json(reference) : json(std::stoi(reference));
  }
  return out;
}

}  // namespace radbias::io
