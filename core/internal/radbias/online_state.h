// The field list of the online estimator's state (OnlineEstimator::State,
// online_estimator.h) and of every type in it: each type names its fields
// once, in order, as `fields(visitor, value)`, calling
//   visitor(name, field)                    for a number, string, list, optional,
//                                           fixed-size matrix or a type with a list
//   visitor.enumerated(name, field, last)   for an enum ranging over [0, last]
//   visitor.named_counts(name, counts, name_of)         counts indexed by an enum
//   visitor.named_counts_by_key(name, map, name_of)     the same per key
//   visitor.since(version, fields)          fields added in snapshot format `version`
// The snapshot file (core/io/include/radbias/io/snapshot.h) writes and reads
// the state through this list and nothing else, so a new field is one line
// here. Pure: the visitor does the bytes.
#pragma once

#include <concepts>
#include <type_traits>

#include "radbias/online_estimator.h"

namespace radbias {

// T is U or const U: one list serves the writer (const) and the reader.
template <class T, class U>
concept FieldsOf = std::same_as<std::remove_const_t<T>, U>;

template <class V, FieldsOf<GeodeticPoint> T>
void fields(V& v, T& point) {
  v("latitude_rad", point.latitude_rad);
  v("longitude_rad", point.longitude_rad);
  v("height_m", point.height_m);
}

template <class V, FieldsOf<RadarNoise> T>
void fields(V& v, T& noise) {
  v("sigma_range_m", noise.sigma_range_m);
  v("sigma_elevation_rad", noise.sigma_elevation_rad);
  v("sigma_azimuth_rad", noise.sigma_azimuth_rad);
  v("sigma_altitude_m", noise.sigma_altitude_m);
}

template <class V, FieldsOf<Radar> T>
void fields(V& v, T& radar) {
  v("radar id", radar.id);
  v("radar name", radar.name);
  v("site", radar.site);
  v("noise", radar.noise);
  v("scan_period_s", radar.scan_period_s);
  // Snapshot format 6 (core/io/include/radbias/io/snapshot.h): the channels.
  v.since(6, [&] {
    v("a radar's separate-channels flag", radar.separate_channels);
    v.enumerated("radar channel", radar.channel, Channel::kPsr);
  });
}

template <class V, FieldsOf<Polar> T>
void fields(V& v, T& polar) {
  v("range_m", polar.range_m);
  v("elevation_rad", polar.elevation_rad);
  v("azimuth_rad", polar.azimuth_rad);
  v("altitude_m", polar.altitude_m);
}

template <class V, FieldsOf<Plot> T>
void fields(V& v, T& plot) {
  v("plot time_s", plot.time_s);
  v("plot radar_id", plot.radar_id);
  v("plot target_id", plot.target_id);
  v("measurement", plot.measurement);
  v.since(6, [&] { v.enumerated("plot detection", plot.detection, Detection::kCombined); });
}

template <class V, FieldsOf<Observation> T>
void fields(V& v, T& o) {
  v("radar_a", o.radar_a);
  v("radar_b", o.radar_b);
  v("target_id", o.target_id);
  v("plot_index", o.plot_index);
  v("observation time_s", o.time_s);
  v("z_m", o.z_m);
  v("h_a", o.h_a);
  v("h_b", o.h_b);
  v("weight", o.weight);
  v("altitude_column", o.altitude_column);
}

template <class V, FieldsOf<AdsbMeasurement> T>
void fields(V& v, T& m) {
  v("ADS-B time_s", m.time_s);
  v("ADS-B address", m.target_id);
  v("position_ecef_m", m.position_ecef_m);
  v("ADS-B weight", m.weight);
}

template <class V, FieldsOf<RadarBias> T>
void fields(V& v, T& b) {
  v("range_offset_m", b.range_offset_m);
  v("range_gain", b.range_gain);
  v("azimuth_offset_rad", b.azimuth_offset_rad);
  v("elevation_offset_rad", b.elevation_offset_rad);
  v("time_offset_s", b.time_offset_s);
}

template <class V, FieldsOf<RadarEstimateState> T>
void fields(V& v, T& r) {
  v("estimate radar_id", r.radar_id);
  v.enumerated("status", r.status, BiasStatus::kStale);
  v.since(6, [&] { v.enumerated("estimate channel", r.channel, Channel::kPsr); });
  v("a has-solution flag", r.has_solution);
  v("bias", r.bias);
  v("std", r.std);
  v("observations_used", r.observations_used);
  v("observations_pruned", r.observations_pruned);
  v("observations_held", r.observations_held);
  v("newest_observation_time_s", r.newest_observation_time_s);
  v("last_heard_time_s", r.last_heard_time_s);
}

template <class V, FieldsOf<OnlineEstimate> T>
void fields(V& v, T& e) {
  v("sequence", e.sequence);
  v("solves", e.solves);
  v("estimate clock_s", e.clock_s);
  v.enumerated("Deg kind", e.deg_kind, DegKind::kScaled);
  v("deg", e.deg);
  v.enumerated("covariance kind", e.covariance_kind, CovarianceKind::kInverseFisher);
  v("clusters", e.clusters);
  v("observations_used", e.observations_used);
  v("observations_pruned", e.observations_pruned);
  v("the feed-silent flag", e.feed_silent);
  v("message", e.message);
  v("radars", e.radars);
  v("time_reference", e.time_reference);
  v("adsb_used", e.adsb_used);
  v("adsb_addresses_rejected", e.adsb_addresses_rejected);
}

template <class V, FieldsOf<OnlineCounters> T>
void fields(V& v, T& c) {
  // Rejections by name: a reason added (or moved) later does not shift the
  // others; a reason this build no longer has is dropped, one it added starts at 0.
  auto name_of = [](int i) { return to_string(static_cast<PlotRejection>(i)); };
  v("plots_received", c.plots_received);
  v("plots_accepted", c.plots_accepted);
  v.named_counts("rejected", c.rejected, name_of);
  v.named_counts_by_key("rejected_by_radar", c.rejected_by_radar, name_of);
  v("plots_paired", c.plots_paired);
  v("unknown_target", c.unknown_target);
  v("out_of_order", c.out_of_order);
  v("no_height", c.no_height);
  v("observations_formed", c.observations_formed);
  v("observations_evicted", c.observations_evicted);
  v("resets", c.resets);
  v("tracks_forgotten", c.tracks_forgotten);
  auto adsb_name_of = [](int i) { return to_string(static_cast<AdsbRejection>(i)); };
  v("adsb_received", c.adsb_received);
  v("adsb_accepted", c.adsb_accepted);
  v.named_counts("adsb_rejected", c.adsb_rejected, adsb_name_of);
}

template <class V, FieldsOf<OnlineEstimator::State> T>
void fields(V& v, T& s) {
  v("radars", s.radars);
  v("last_heard_s", s.last_heard_s);
  v("a radar's full-set flag", s.full_set);
  v("the clock flag", s.clock_started);
  v("clock_s", s.clock_s);
  v("the released flag", s.released_any);
  v("released_s", s.released_s);
  v("next_solve_s", s.next_solve_s);
  v("observations_since_solve", s.observations_since_solve);
  v("the changed flag", s.observations_changed);
  v("the silent flag", s.silent);
  v("estimate", s.estimate);
  v("counters", s.counters);
  v("observations", s.observations);
  v("recent_plots", s.recent_plots);
  v("buffered_plots", s.buffered_plots);
  v("window_plots", s.window_plots);
  v("window_adsb", s.window_adsb);
  v("adsb_rejected", s.adsb_rejected);
}

}  // namespace radbias
