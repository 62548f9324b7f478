#include "radbias/asterix/plots.h"

#include <cmath>

#include "radbias/asterix/time_of_day.h"
#include "radbias/geodesy.h"

namespace radbias::asterix {

PlotCounters& PlotCounters::operator+=(const PlotCounters& o) {
  reports += o.reports;
  plots += o.plots;
  without_position += o.without_position;
  without_source += o.without_source;
  without_time += o.without_time;
  without_mode_s += o.without_mode_s;
  without_mode_c += o.without_mode_c;
  return *this;
}

Detection detection_of_typ(std::uint8_t typ) {
  switch (typ) {
    case 1:  // single PSR detection
      return Detection::kPsr;
    case 2:  // single SSR detection
    case 4:  // single Mode S all-call
    case 5:  // single Mode S roll-call
      return Detection::kSsr;
    case 3:  // SSR + PSR detection
    case 6:  // Mode S all-call + PSR
    case 7:  // Mode S roll-call + PSR
      return Detection::kCombined;
    default:  // 0: no detection
      return Detection::kUnknown;
  }
}

std::uint8_t typ_of_detection(Detection detection, bool mode_s) {
  switch (detection) {
    case Detection::kPsr:
      return 1;
    case Detection::kCombined:
      return mode_s ? 7 : 3;
    case Detection::kSsr:
    case Detection::kUnknown:
      break;
  }
  return mode_s ? 5 : 2;  // single Mode S roll-call, or single SSR detection
}

std::uint32_t local_target_id(std::uint16_t radar_id, std::optional<std::uint16_t> track_number) {
  if (!track_number) return 0;
  return kLocalTargetIdBase + (static_cast<std::uint32_t>(radar_id) << 12) +
         (*track_number & 0x0FFFu);
}

std::optional<Plot> plot_from_report(const Cat048Report& report, PlotCounters& counters) {
  ++counters.reports;
  if (!report.position) {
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
  Plot plot;
  plot.radar_id = report.source->radar_id();
  plot.time_s = report.time_utc_s;
  if (report.aircraft_address) {
    plot.target_id = *report.aircraft_address & 0xFFFFFFu;
  } else {
    ++counters.without_mode_s;
    plot.target_id = local_target_id(plot.radar_id, report.track_number);
  }
  plot.measurement.range_m = report.position->rho_nm * kMetresPerNauticalMile;
  // THETA < 360 deg on the wire, so this is already in [0, 2 pi).
  plot.measurement.azimuth_rad = deg_to_rad(report.position->theta_deg);
  plot.measurement.elevation_rad = kNaN;
  if (report.descriptor) plot.detection = detection_of_typ(report.descriptor->typ);
  const auto& fl = report.flight_level;
  if (fl && !fl->not_validated && !fl->garbled) {
    plot.measurement.altitude_m = fl->flight_level * kMetresPerFlightLevel;
  } else {
    plot.measurement.altitude_m = kNaN;
    ++counters.without_mode_c;
  }
  ++counters.plots;
  return plot;
}

Cat048Report report_from_plot(const Plot& plot) {
  Cat048Report r;
  r.source = DataSource{static_cast<std::uint8_t>(plot.radar_id >> 8),
                        static_cast<std::uint8_t>(plot.radar_id & 0xFF)};
  r.time_of_day_s = time_of_day_from_utc(plot.time_s);
  r.time_utc_s = plot.time_s;
  const bool has_address = plot.target_id != 0 && plot.target_id < kLocalTargetIdBase;
  TargetReportDescriptor d;
  d.typ = typ_of_detection(plot.detection, has_address);
  r.descriptor = d;
  r.position = MeasuredPolar{plot.measurement.range_m / kMetresPerNauticalMile,
                             rad_to_deg(wrap_azimuth(plot.measurement.azimuth_rad))};
  if (std::isfinite(plot.measurement.altitude_m)) {
    r.flight_level = FlightLevel{plot.measurement.altitude_m / kMetresPerFlightLevel, false, false};
  }
  if (has_address) {
    r.aircraft_address = plot.target_id;
  } else if (plot.target_id >= kLocalTargetIdBase) {
    r.track_number = static_cast<std::uint16_t>(plot.target_id & 0x0FFF);
  }
  return r;
}

}  // namespace radbias::asterix
