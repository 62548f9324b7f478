#include "radbias/idl/wire.h"

#include <cmath>
#include <cstdlib>
#include <limits>

#include "radbias/geodesy.h"

namespace radbias::wire {
namespace {

// Floor division: midnight at or before a negative time too.
std::int64_t floor_div(std::int64_t a, std::int64_t b) {
  const std::int64_t q = a / b;
  return (a % b != 0 && (a < 0) != (b < 0)) ? q - 1 : q;
}

// Nanoseconds of seconds, or nothing when they do not fit an int64.
bool seconds_to_ns(double seconds, std::int64_t* ns) {
  const double value = std::round(seconds * 1e9);
  // 2^63 is exactly representable; anything at or beyond it overflows.
  if (!std::isfinite(value) || value >= 9.2233720368547758e18 || value < -9.2233720368547758e18) {
    return false;
  }
  *ns = static_cast<std::int64_t>(value);
  return true;
}

}  // namespace

MeasurementEpoch MeasurementEpoch::day_of(std::int64_t time_ns) {
  return MeasurementEpoch(floor_div(time_ns, kDayNs) * kDayNs);
}

double MeasurementEpoch::seconds_since(std::int64_t time_ns) const {
  // The difference is exact in int64 (both are valid times); a double holds
  // it exactly up to 2^53 ns (104 days) and to a few ns for years beyond.
  return static_cast<double>(time_ns - epoch_ns_) * 1e-9;
}

std::int64_t MeasurementEpoch::time_ns(double seconds) const {
  std::int64_t offset_ns = 0;
  if (!seconds_to_ns(seconds, &offset_ns)) return 0;
  return epoch_ns_ + offset_ns;
}

Result<std::int64_t> file_seconds_to_ns(double time_s) {
  std::int64_t ns = 0;
  if (!seconds_to_ns(time_s, &ns)) {
    return Result<std::int64_t>::failure("time " + std::to_string(time_s) +
                                         " s does not fit int64 nanoseconds");
  }
  return ns;
}

Radar radar_from_site(const RadarSite& site) {
  Radar radar;
  radar.id = site.radar_id();
  radar.name = site.name().to_string();
  radar.site = {deg_to_rad(site.latitude_deg()), deg_to_rad(site.longitude_deg()), site.height_m()};
  // A 2D site has sigma_elevation_rad NaN; its plots' height noise is not on
  // the wire (RadarSite is @final) and takes the default sigma_altitude_m.
  radar.noise.sigma_range_m = site.sigma_range_m();
  radar.noise.sigma_elevation_rad = site.sigma_elevation_rad();
  radar.noise.sigma_azimuth_rad = site.sigma_azimuth_rad();
  radar.scan_period_s = site.scan_period_s();
  return radar;
}

RadarSite site_from_radar(const Radar& radar) {
  RadarSite site;
  site.radar_id(radar.id);
  site.name(radar.name);  // bounded: the wire keeps the first 64 characters
  site.latitude_deg(rad_to_deg(radar.site.latitude_rad));
  site.longitude_deg(rad_to_deg(radar.site.longitude_rad));
  site.height_m(radar.site.height_m);
  site.sigma_range_m(radar.noise.sigma_range_m);
  site.sigma_elevation_rad(radar.noise.sigma_elevation_rad);
  site.sigma_azimuth_rad(radar.noise.sigma_azimuth_rad);
  site.scan_period_s(radar.scan_period_s);
  return site;
}

Radar radar_from_site(const v2::RadarSite& site) {
  RadarSite v1;
  v1.radar_id(site.radar_id());
  v1.name(site.name());
  v1.latitude_deg(site.latitude_deg());
  v1.longitude_deg(site.longitude_deg());
  v1.height_m(site.height_m());
  v1.sigma_range_m(site.sigma_range_m());
  v1.sigma_elevation_rad(site.sigma_elevation_rad());
  v1.sigma_azimuth_rad(site.sigma_azimuth_rad());
  v1.scan_period_s(site.scan_period_s());
  Radar radar = radar_from_site(v1);
  radar.separate_channels = site.separate_channels();
  return radar;
}

v2::RadarSite site_v2_from_radar(const Radar& radar) {
  const RadarSite v1 = site_from_radar(radar);
  v2::RadarSite site;
  site.radar_id(v1.radar_id());
  site.name(v1.name());
  site.latitude_deg(v1.latitude_deg());
  site.longitude_deg(v1.longitude_deg());
  site.height_m(v1.height_m());
  site.sigma_range_m(v1.sigma_range_m());
  site.sigma_elevation_rad(v1.sigma_elevation_rad());
  site.sigma_azimuth_rad(v1.sigma_azimuth_rad());
  site.scan_period_s(v1.scan_period_s());
  site.separate_channels(radar.separate_channels);
  return site;
}

std::uint8_t detection_to_wire(Detection detection) { return static_cast<std::uint8_t>(detection); }

Detection detection_from_wire(std::uint8_t detection) {
  return detection <= static_cast<std::uint8_t>(Detection::kCombined)
             ? static_cast<Detection>(detection)
             : Detection::kUnknown;
}

Plot plot_from_wire(const RadarPlot& plot, const MeasurementEpoch& epoch) {
  Plot core;
  core.time_s = epoch.seconds_since(plot.time_ns());
  core.radar_id = plot.radar_id();
  core.target_id = plot.target_address();
  core.measurement = {plot.range_m(), plot.elevation_rad(), plot.azimuth_rad(), plot.altitude_m()};
  return core;
}

RadarPlot plot_to_wire(const Plot& plot, std::uint64_t sequence_number, std::int64_t time_ns) {
  RadarPlot wire;
  wire.radar_id(plot.radar_id);
  wire.sequence_number(sequence_number);
  wire.time_ns(time_ns);
  wire.target_address(plot.target_id);
  wire.range_m(plot.measurement.range_m);
  wire.elevation_rad(plot.measurement.elevation_rad);
  wire.azimuth_rad(plot.measurement.azimuth_rad);
  wire.altitude_m(plot.measurement.altitude_m);
  return wire;
}

RadarPlot plot_v1_of(const v2::RadarPlot& plot) {
  RadarPlot v1;
  v1.radar_id(plot.radar_id());
  v1.sequence_number(plot.sequence_number());
  v1.time_ns(plot.time_ns());
  v1.target_address(plot.target_address());
  v1.range_m(plot.range_m());
  v1.elevation_rad(plot.elevation_rad());
  v1.azimuth_rad(plot.azimuth_rad());
  v1.altitude_m(plot.altitude_m());
  return v1;
}

Plot plot_from_wire(const v2::RadarPlot& plot, const MeasurementEpoch& epoch) {
  Plot core = plot_from_wire(plot_v1_of(plot), epoch);
  core.detection = detection_from_wire(plot.detection());
  return core;
}

v2::RadarPlot plot_to_wire_v2(const Plot& plot, std::uint64_t sequence_number,
                              std::int64_t time_ns) {
  const RadarPlot v1 = plot_to_wire(plot, sequence_number, time_ns);
  v2::RadarPlot wire;
  wire.radar_id(v1.radar_id());
  wire.sequence_number(v1.sequence_number());
  wire.time_ns(v1.time_ns());
  wire.target_address(v1.target_address());
  wire.range_m(v1.range_m());
  wire.elevation_rad(v1.elevation_rad());
  wire.azimuth_rad(v1.azimuth_rad());
  wire.altitude_m(v1.altitude_m());
  wire.detection(detection_to_wire(plot.detection));
  return wire;
}

AdsbTargetReport adsb_to_wire(const AdsbReport& report, std::int64_t time_ns) {
  AdsbTargetReport wire;
  wire.address(report.address);
  wire.source_id(report.source_id);
  wire.time_ns(time_ns);
  wire.latitude_deg(rad_to_deg(report.position.latitude_rad));
  wire.longitude_deg(rad_to_deg(report.position.longitude_rad));
  wire.height_m(report.position.height_m);
  wire.pressure_altitude_m(report.pressure_altitude_m);
  wire.nacp(static_cast<std::int16_t>(report.nacp));
  wire.nic(static_cast<std::int16_t>(report.nic));
  wire.east_mps(report.east_mps);
  wire.north_mps(report.north_mps);
  wire.up_mps(report.up_mps);
  return wire;
}

AdsbReport adsb_from_wire(const AdsbTargetReport& wire, const MeasurementEpoch& epoch) {
  AdsbReport report;
  report.time_s = epoch.seconds_since(wire.time_ns());
  report.address = wire.address();
  report.source_id = wire.source_id();
  report.position.latitude_rad = deg_to_rad(wire.latitude_deg());
  report.position.longitude_rad = deg_to_rad(wire.longitude_deg());
  report.position.height_m = wire.height_m();
  report.pressure_altitude_m = wire.pressure_altitude_m();
  report.nacp = wire.nacp();
  report.nic = wire.nic();
  report.east_mps = wire.east_mps();
  report.north_mps = wire.north_mps();
  report.up_mps = wire.up_mps();
  return report;
}

EstimateStatus status_to_wire(BiasStatus status) {
  switch (status) {
    case BiasStatus::kConverging:
      return CONVERGING;
    case BiasStatus::kValid:
      return VALID;
    case BiasStatus::kUnobservable:
      return UNOBSERVABLE;
    case BiasStatus::kStale:
      return STALE;
  }
  return CONVERGING;
}

std::string status_name(EstimateStatus status) {
  switch (status) {
    case CONVERGING:
      return "CONVERGING";
    case VALID:
      return "VALID";
    case UNOBSERVABLE:
      return "UNOBSERVABLE";
    case STALE:
      return "STALE";
  }
  return "status " + std::to_string(static_cast<int>(status));
}

BiasEstimate estimate_to_wire(const RadarEstimateState& radar, const OnlineEstimate& estimate,
                              const MeasurementEpoch& epoch) {
  BiasEstimate wire;
  wire.radar_id(radar.radar_id);
  wire.time_ns(std::isnan(radar.newest_observation_time_s)
                   ? 0
                   : epoch.time_ns(radar.newest_observation_time_s));
  wire.range_offset_m(radar.bias.range_offset_m);
  wire.range_gain(radar.bias.range_gain);
  wire.azimuth_offset_rad(radar.bias.azimuth_offset_rad);
  wire.elevation_offset_rad(radar.bias.elevation_offset_rad);
  wire.std_range_offset_m(radar.std.range_offset_m);
  wire.std_range_gain(radar.std.range_gain);
  wire.std_azimuth_offset_rad(radar.std.azimuth_offset_rad);
  wire.std_elevation_offset_rad(radar.std.elevation_offset_rad);
  wire.observability(radar.has_solution ? estimate.deg : 0.0);
  wire.observations_used(static_cast<std::uint32_t>(radar.observations_used));
  wire.observations_pruned(static_cast<std::uint32_t>(radar.observations_pruned));
  wire.status(status_to_wire(radar.status));
  return wire;
}

v2::BiasEstimate estimate_to_wire_v2(const RadarEstimateState& radar,
                                     const OnlineEstimate& estimate,
                                     const MeasurementEpoch& epoch) {
  const BiasEstimate v1 = estimate_to_wire(radar, estimate, epoch);
  v2::BiasEstimate wire;
  wire.radar_id(v1.radar_id());
  wire.time_ns(v1.time_ns());
  wire.range_offset_m(v1.range_offset_m());
  wire.range_gain(v1.range_gain());
  wire.azimuth_offset_rad(v1.azimuth_offset_rad());
  wire.elevation_offset_rad(v1.elevation_offset_rad());
  wire.std_range_offset_m(v1.std_range_offset_m());
  wire.std_range_gain(v1.std_range_gain());
  wire.std_azimuth_offset_rad(v1.std_azimuth_offset_rad());
  wire.std_elevation_offset_rad(v1.std_elevation_offset_rad());
  wire.observability(v1.observability());
  wire.observations_used(v1.observations_used());
  wire.observations_pruned(v1.observations_pruned());
  wire.status(v1.status());
  const bool timed = !estimate.time_reference.empty();
  wire.time_offset_s(timed && radar.has_solution ? radar.bias.time_offset_s : 0.0);
  wire.std_time_offset_s(!timed               ? 0.0
                         : radar.has_solution ? radar.std.time_offset_s
                                              : std::numeric_limits<double>::infinity());
  wire.time_reference(estimate.time_reference);  // bounded: 16 characters
  return wire;
}

v2::ChannelBiasEstimate channel_estimate_to_wire(const RadarEstimateState& radar,
                                                 const OnlineEstimate& estimate,
                                                 const MeasurementEpoch& epoch) {
  const v2::BiasEstimate v2 = estimate_to_wire_v2(radar, estimate, epoch);
  v2::ChannelBiasEstimate wire;
  wire.radar_id(v2.radar_id());
  wire.channel(static_cast<std::uint8_t>(radar.channel));
  wire.time_ns(v2.time_ns());
  wire.range_offset_m(v2.range_offset_m());
  wire.range_gain(v2.range_gain());
  wire.azimuth_offset_rad(v2.azimuth_offset_rad());
  wire.elevation_offset_rad(v2.elevation_offset_rad());
  wire.std_range_offset_m(v2.std_range_offset_m());
  wire.std_range_gain(v2.std_range_gain());
  wire.std_azimuth_offset_rad(v2.std_azimuth_offset_rad());
  wire.std_elevation_offset_rad(v2.std_elevation_offset_rad());
  wire.observability(v2.observability());
  wire.observations_used(v2.observations_used());
  wire.observations_pruned(v2.observations_pruned());
  wire.status(v2.status());
  wire.time_offset_s(v2.time_offset_s());
  wire.std_time_offset_s(v2.std_time_offset_s());
  wire.time_reference(v2.time_reference());
  return wire;
}

std::optional<Channel> channel_from_wire(std::uint8_t channel) {
  if (channel == static_cast<std::uint8_t>(Channel::kSsr)) return Channel::kSsr;
  if (channel == static_cast<std::uint8_t>(Channel::kPsr)) return Channel::kPsr;
  return std::nullopt;
}

RadarBias bias_of(const v2::ChannelBiasEstimate& estimate) {
  return {estimate.range_offset_m(), estimate.range_gain(), estimate.azimuth_offset_rad(),
          estimate.elevation_offset_rad(), estimate.time_offset_s()};
}

RadarBias bias_of(const BiasEstimate& estimate) {
  return {estimate.range_offset_m(), estimate.range_gain(), estimate.azimuth_offset_rad(),
          estimate.elevation_offset_rad()};
}

RadarBias bias_of(const v2::BiasEstimate& estimate) {
  return {estimate.range_offset_m(), estimate.range_gain(), estimate.azimuth_offset_rad(),
          estimate.elevation_offset_rad(), estimate.time_offset_s()};
}

namespace {

// correct_plot of either version: the estimate's radar, status and biases.
Result<RadarPlot> correct_with(const RadarPlot& plot, std::uint16_t radar_id, EstimateStatus status,
                               const RadarBias& bias, bool accept_stale) {
  auto fail = [](const std::string& why) { return Result<RadarPlot>::failure(why); };
  if (plot.radar_id() != radar_id) {
    return fail("the estimate is of radar " + std::to_string(radar_id) + ", the plot of radar " +
                std::to_string(plot.radar_id()));
  }
  const bool usable = status == VALID || (accept_stale && status == STALE);
  if (!usable) {
    return fail("the estimate of radar " + std::to_string(radar_id) + " is " + status_name(status) +
                ", not a correction to apply");
  }
  std::int64_t time_offset_ns = 0;
  if (!std::isfinite(bias.range_offset_m) || !std::isfinite(bias.range_gain) ||
      !std::isfinite(bias.azimuth_offset_rad) || !std::isfinite(bias.elevation_offset_rad) ||
      bias.range_gain <= -1.0) {
    return fail("the estimate of radar " + std::to_string(radar_id) + " has non-finite biases");
  }
  // A clock error beyond a day is no clock error to correct (and would not fit).
  if (!seconds_to_ns(bias.time_offset_s, &time_offset_ns) ||
      std::abs(time_offset_ns) > MeasurementEpoch::kDayNs) {
    return fail("the estimate of radar " + std::to_string(radar_id) + " has a time offset of " +
                std::to_string(bias.time_offset_s) + " s, not a clock error to correct");
  }
  std::int64_t time_ns = 0;  // the core's correct_time, in nanoseconds
  if (__builtin_sub_overflow(plot.time_ns(), time_offset_ns, &time_ns)) {
    return fail("the plot's time " + std::to_string(plot.time_ns()) +
                " ns leaves int64 nanoseconds when corrected");
  }
  // One correction formula in the project: the core's remove_bias.
  const Polar corrected =
      remove_bias({plot.range_m(), plot.elevation_rad(), plot.azimuth_rad()}, bias);
  RadarPlot out = plot;
  out.range_m(corrected.range_m);
  out.elevation_rad(corrected.elevation_rad);  // NaN - de stays NaN
  out.azimuth_rad(corrected.azimuth_rad);
  out.time_ns(time_ns);
  return out;
}

}  // namespace

Result<RadarPlot> correct_plot(const RadarPlot& plot, const BiasEstimate& estimate,
                               bool accept_stale) {
  return correct_with(plot, estimate.radar_id(), estimate.status(), bias_of(estimate),
                      accept_stale);
}

Result<RadarPlot> correct_plot(const RadarPlot& plot, const v2::BiasEstimate& estimate,
                               bool accept_stale) {
  return correct_with(plot, estimate.radar_id(), estimate.status(), bias_of(estimate),
                      accept_stale);
}

}  // namespace radbias::wire
