#include "radbias/asterix/adsb_reports.h"

#include <cmath>

#include "radbias/asterix/plots.h"
#include "radbias/asterix/time_of_day.h"
#include "radbias/geodesy.h"

namespace radbias::asterix {
namespace {

constexpr double kSecondsPerMinute = 60.0;

}  // namespace

AdsbCounters& AdsbCounters::operator+=(const AdsbCounters& o) {
  reports += o.reports;
  adsb_reports += o.adsb_reports;
  without_position += o.without_position;
  without_source += o.without_source;
  without_time += o.without_time;
  without_address += o.without_address;
  not_icao_address += o.not_icao_address;
  bad_position += o.bad_position;
  without_geometric_height += o.without_geometric_height;
  without_nacp += o.without_nacp;
  return *this;
}

std::optional<AdsbReport> adsb_from_report(const Cat021Report& report, AdsbCounters& counters) {
  ++counters.reports;
  const std::optional<Wgs84Position>& position =
      report.position_high_resolution ? report.position_high_resolution : report.position;
  if (!position) {
    ++counters.without_position;
    return std::nullopt;
  }
  if (!report.source) {
    ++counters.without_source;
    return std::nullopt;
  }
  if (!std::isfinite(report.time_utc_s)) {
    ++counters.without_time;
    return std::nullopt;
  }
  if (!report.target_address) {
    ++counters.without_address;
    return std::nullopt;
  }
  if (report.descriptor && report.descriptor->address_type != 0) {
    ++counters.not_icao_address;
    return std::nullopt;
  }
  // I021/131 reaches +-360 deg on the wire: only +-90 and +-180 are positions.
  if (std::abs(position->latitude_deg) > 90.0 || std::abs(position->longitude_deg) > 180.0) {
    ++counters.bad_position;
    return std::nullopt;
  }
  AdsbReport a;
  a.time_s = report.time_utc_s;
  a.address = *report.target_address & 0xFFFFFFu;
  a.source_id = report.source->radar_id();
  a.position.latitude_rad = deg_to_rad(position->latitude_deg);
  a.position.longitude_rad = deg_to_rad(position->longitude_deg);
  if (report.geometric_height_ft && *report.geometric_height_ft != kGeometricHeightAboveRangeFt) {
    a.position.height_m = *report.geometric_height_ft * kMetresPerFoot;
  } else {
    a.position.height_m = kNaN;
    ++counters.without_geometric_height;
  }
  if (report.flight_level) a.pressure_altitude_m = *report.flight_level * kMetresPerFlightLevel;
  if (report.quality) {
    if (report.quality->nacp) a.nacp = *report.quality->nacp;
    // Edition 0.23's figure of merit is a NUCp, as MOPS version 0's field.
    const bool nucp = report.edition == Cat021Edition::k0_23 ||
                      (report.mops_version && report.mops_version->version == 0);
    if (!nucp) a.nic = report.quality->nucp_nic;
  }
  if (a.nacp < 0) ++counters.without_nacp;
  if (report.ground_vector && !report.ground_vector->range_exceeded) {
    const double speed_mps = report.ground_vector->ground_speed_nm_s * kMetresPerNauticalMile;
    const double track_rad = deg_to_rad(report.ground_vector->track_angle_deg);
    a.east_mps = speed_mps * std::sin(track_rad);
    a.north_mps = speed_mps * std::cos(track_rad);
  }
  if (report.geometric_vertical_rate && !report.geometric_vertical_rate->range_exceeded) {
    a.up_mps = report.geometric_vertical_rate->rate_ft_min * kMetresPerFoot / kSecondsPerMinute;
  }
  ++counters.adsb_reports;
  return a;
}

Cat021Report report_from_adsb(const AdsbReport& a) {
  Cat021Report r;
  r.source = DataSource{static_cast<std::uint8_t>(a.source_id >> 8),
                        static_cast<std::uint8_t>(a.source_id & 0xFF)};
  r.descriptor = AdsbDescriptor{};  // ATP 0: a 24-bit ICAO address
  r.time_of_applicability_position_s = time_of_day_from_utc(a.time_s);
  r.time_utc_s = a.time_s;
  r.position_high_resolution =
      Wgs84Position{rad_to_deg(a.position.latitude_rad), rad_to_deg(a.position.longitude_rad)};
  r.target_address = a.address & 0xFFFFFFu;
  if (std::isfinite(a.position.height_m)) {
    r.geometric_height_ft = a.position.height_m / kMetresPerFoot;
  }
  if (a.nic >= 0 || a.nacp >= 0) {
    AdsbQuality q;
    q.nucp_nic = static_cast<std::uint8_t>(a.nic >= 0 ? a.nic : 0);
    if (a.nacp >= 0) {
      q.nic_baro = 0;
      q.sil = 0;
      q.nacp = static_cast<std::uint8_t>(a.nacp);
    }
    r.quality = q;
  }
  r.mops_version = MopsVersion{false, 2, 2};
  if (std::isfinite(a.pressure_altitude_m)) {
    r.flight_level = a.pressure_altitude_m / kMetresPerFlightLevel;
  }
  if (std::isfinite(a.east_mps) && std::isfinite(a.north_mps)) {
    double track_deg = rad_to_deg(std::atan2(a.east_mps, a.north_mps));
    if (track_deg < 0.0) track_deg += 360.0;
    r.ground_vector = GroundVector{
        false, std::hypot(a.east_mps, a.north_mps) / kMetresPerNauticalMile, track_deg};
  }
  if (std::isfinite(a.up_mps)) {
    r.geometric_vertical_rate = VerticalRate{false, a.up_mps / kMetresPerFoot * kSecondsPerMinute};
  }
  return r;
}

}  // namespace radbias::asterix
