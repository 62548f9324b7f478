#include "radbias/plot_admission.h"

#include <cmath>

#include "radbias/feed_admission.h"

namespace radbias {

std::string to_string(PlotRejection rejection) {
  switch (rejection) {
    case PlotRejection::kUnknownRadar:
      return "unknown radar";
    case PlotRejection::kNotFinite:
      return "not finite";
    case PlotRejection::kNoElevation:
      return "no elevation";
    case PlotRejection::kNegativeRange:
      return "negative range";
    case PlotRejection::kAzimuthOutOfRange:
      return "azimuth out of range";
    case PlotRejection::kElevationOutOfRange:
      return "elevation out of range";
    case PlotRejection::kLate:
      return "late";
    case PlotRejection::kTimeBackwards:
      return "time backwards";
    case PlotRejection::kFuture:
      return "future";
    case PlotRejection::kDuplicate:
      return "duplicate";
    case PlotRejection::kNoAltitude:
      return "no altitude";
    case PlotRejection::kUnknownDetection:
      return "unknown detection";
  }
  return "unknown";
}

Result<bool> check_radar(const Radar& radar) {
  const std::string who = "radar " + std::to_string(radar.id) + ": ";
  auto fail = [&](const std::string& why) { return Result<bool>::failure(who + why); };
  if (radar.id == 0) return fail("id 0 is not a radar id");
  const GeodeticPoint& s = radar.site;
  if (!std::isfinite(s.latitude_rad) || std::abs(s.latitude_rad) > kPi / 2) {
    return fail("latitude must be finite and within +-90 degrees");
  }
  if (!std::isfinite(s.longitude_rad) || !std::isfinite(s.height_m)) {
    return fail("longitude and height must be finite");
  }
  const RadarNoise& n = radar.noise;
  // A 2D radar's sigma_elevation_rad is NaN; its heights have sigma_altitude_m.
  const double sigma_middle = radar.is_2d() ? n.sigma_altitude_m : n.sigma_elevation_rad;
  for (const double sigma : {n.sigma_range_m, sigma_middle, n.sigma_azimuth_rad}) {
    if (!std::isfinite(sigma) || sigma <= 0.0) return fail("sigmas must be positive and finite");
  }
  if (!std::isfinite(radar.scan_period_s) || radar.scan_period_s <= 0.0) {
    return fail("scan period must be positive and finite");
  }
  return true;
}

std::optional<PlotRejection> check_plot(const Plot& plot, bool radar_is_2d) {
  const Polar& m = plot.measurement;
  // NaN is how a plot says "none"; a missing elevation or altitude is its own reason.
  if (!radar_is_2d && std::isnan(m.elevation_rad)) return PlotRejection::kNoElevation;
  if (radar_is_2d && std::isnan(m.altitude_m)) return PlotRejection::kNoAltitude;
  const double middle = radar_is_2d ? m.altitude_m : m.elevation_rad;
  if (!(std::abs(plot.time_s) <= kMaxAbsTimeS) || !std::isfinite(m.range_m) ||
      !std::isfinite(m.azimuth_rad) || !std::isfinite(middle)) {
    return PlotRejection::kNotFinite;
  }
  if (m.range_m < 0.0) return PlotRejection::kNegativeRange;
  if (m.azimuth_rad < 0.0 || m.azimuth_rad >= 2.0 * kPi) return PlotRejection::kAzimuthOutOfRange;
  if (!radar_is_2d && std::abs(m.elevation_rad) > kPi / 2) {
    return PlotRejection::kElevationOutOfRange;
  }
  return std::nullopt;
}

std::string to_string(AdsbRejection rejection) {
  switch (rejection) {
    case AdsbRejection::kNotFinite:
      return "not finite";
    case AdsbRejection::kOutOfRange:
      return "out of range";
    case AdsbRejection::kNoAddress:
      return "no address";
    case AdsbRejection::kUnusable:
      return "unusable";
    case AdsbRejection::kLate:
      return "late";
    case AdsbRejection::kFuture:
      return "future";
    case AdsbRejection::kDuplicate:
      return "duplicate";
    case AdsbRejection::kMethodWls:
      return "method wls";
  }
  return "unknown";
}

std::optional<AdsbRejection> check_adsb(const AdsbReport& report) {
  const GeodeticPoint& p = report.position;
  if (!std::isfinite(report.time_s) || !std::isfinite(p.latitude_rad) ||
      !std::isfinite(p.longitude_rad) || std::isinf(p.height_m)) {
    return AdsbRejection::kNotFinite;
  }
  if (std::abs(p.latitude_rad) > kPi / 2 || std::abs(p.longitude_rad) > kPi ||
      p.height_m < kAdsbMinHeightM || p.height_m > kAdsbMaxHeightM ||
      std::abs(report.time_s) > kMaxAbsTimeS) {
    return AdsbRejection::kOutOfRange;
  }
  if (report.address == 0 || report.address >= (1u << 24)) return AdsbRejection::kNoAddress;
  return std::nullopt;
}

std::optional<PlotRejection> FeedAdmission::check(int radar_index, const Plot& plot,
                                                  bool radar_is_2d) const {
  if (radar_index >= static_cast<int>(feeds_.size())) return std::nullopt;
  const Feed& feed = feeds_[radar_index];
  if (feed.any && plot.time_s < feed.newest_s - tolerance_s_) {
    return PlotRejection::kTimeBackwards;
  }
  if (feed.accepted.contains(key_of(plot, radar_is_2d))) return PlotRejection::kDuplicate;
  return std::nullopt;
}

void FeedAdmission::accept(int radar_index, const Plot& plot, bool radar_is_2d) {
  if (radar_index >= static_cast<int>(feeds_.size())) feeds_.resize(radar_index + 1);
  Feed& feed = feeds_[radar_index];
  feed.newest_s = feed.any ? std::max(feed.newest_s, plot.time_s) : plot.time_s;
  feed.any = true;
  feed.accepted.insert(key_of(plot, radar_is_2d));
  // A plot older than newest - tolerance is refused as time backwards before
  // the duplicate check, so only the last tolerance needs remembering.
  const double forget_before_s = feed.newest_s - tolerance_s_;
  while (!feed.accepted.empty() && (feed.accepted.begin()->time_s < forget_before_s ||
                                    feed.accepted.size() > static_cast<std::size_t>(memory_))) {
    feed.accepted.erase(feed.accepted.begin());
  }
}

int FeedAdmission::size() const {
  std::size_t size = 0;
  for (const Feed& feed : feeds_) size += feed.accepted.size();
  return static_cast<int>(size);
}

FeedAdmission::Key FeedAdmission::key_of(const Plot& plot, bool radar_is_2d) {
  // A 2D plot's elevation is NaN, which orders nothing: its height stands in.
  return {plot.time_s, plot.target_id, plot.measurement.range_m, plot.measurement.azimuth_rad,
          radar_is_2d ? plot.measurement.altitude_m : plot.measurement.elevation_rad};
}

}  // namespace radbias
