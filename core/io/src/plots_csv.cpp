#include "radbias/io/plots_csv.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>
#include <unordered_set>

#include "csv_fields.h"
#include "number_text.h"
#include "radbias/geodesy.h"
#include "radbias/io/text_file.h"

namespace radbias::io {
namespace {

constexpr std::string_view kHeader = "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad";
constexpr std::string_view kAltitudeColumn = "altitude_m";
constexpr std::string_view kDetectionColumn = "detection";
constexpr std::size_t kRequiredFields = 6;
// The required fields and the optional altitude_m and detection after them.
constexpr std::size_t kKnownFields = 8;

// The optional columns the header has: altitude_m seventh, detection after
// the required fields or after altitude_m. Index 0: absent.
struct OptionalColumns {
  std::size_t altitude = 0;
  std::size_t detection = 0;
};

// The detection column's values (I048/020 TYP, interfaces.md section 4).
bool parse_detection(std::string_view text, Detection* detection) {
  for (const Detection d : {Detection::kPsr, Detection::kSsr, Detection::kCombined}) {
    if (text == to_string(d)) {
      *detection = d;
      return true;
    }
  }
  if (text.empty()) {
    *detection = Detection::kUnknown;
    return true;
  }
  return false;
}

using csv::FieldError;
using csv::parse_finite;
using csv::parse_integer;
using csv::parse_optional;
using csv::quoted;
using csv::split_fields;
using csv::trim;

// What the reader knows of a radar id from the sites: 2D radars may leave
// elevation_rad empty.
struct KnownRadars {
  std::unordered_set<std::uint16_t> ids;
  std::unordered_set<std::uint16_t> ids_2d;
};

bool parse_row(std::string_view line, const KnownRadars& known, const OptionalColumns& columns,
               Plot* plot, std::string_view* time_text, FieldError* error) {
  std::array<std::string_view, kKnownFields> fields;
  const std::size_t field_count = split_fields(line, &fields);
  if (field_count < kRequiredFields) {
    error->reason = "expected at least " + std::to_string(kRequiredFields) + " fields, got " +
                    std::to_string(field_count) + " (" + quoted(line) + ")";
    return false;
  }
  std::int64_t radar_id = 0;
  std::int64_t target_id = 0;
  Polar& m = plot->measurement;
  if (!parse_time("time_s", fields[0], &plot->time_s, error) ||
      !parse_integer("radar_id", fields[1], 1, 65535, &radar_id, error) ||
      !parse_integer("target_id", fields[2], 0, 4294967295LL, &target_id, error) ||
      !parse_finite("range_m", fields[3], &m.range_m, error) ||
      !parse_optional("elevation_rad", fields[4], &m.elevation_rad, error) ||
      !parse_finite("azimuth_rad", fields[5], &m.azimuth_rad, error) ||
      (columns.altitude != 0 && field_count > columns.altitude &&
       !parse_optional("altitude_m", fields[columns.altitude], &m.altitude_m, error))) {
    return false;
  }
  if (columns.detection != 0 && field_count > columns.detection &&
      !parse_detection(fields[columns.detection], &plot->detection)) {
    error->reason = "detection must be psr, ssr, combined or empty (got " +
                    quoted(fields[columns.detection]) + ")";
    return false;
  }
  plot->radar_id = static_cast<std::uint16_t>(radar_id);
  plot->target_id = static_cast<std::uint32_t>(target_id);
  *time_text = fields[0];

  if (m.range_m < 0.0) {
    error->reason = "range_m is negative (" + quoted(fields[3]) + ")";
    return false;
  }
  const std::uint16_t id = plot->radar_id;
  if (std::isnan(m.elevation_rad) && !known.ids.empty() && !known.ids_2d.contains(id) &&
      known.ids.contains(id)) {
    error->reason = "elevation_rad is empty, but radar " + std::to_string(id) +
                    " is 3D (its site has sigma_elevation_rad)";
    return false;
  }
  if (std::abs(m.elevation_rad) > kPi / 2.0) {
    error->reason = "elevation_rad is outside [-pi/2, pi/2] (" + quoted(fields[4]) + ")";
    return false;
  }
  // 2 * kPi is the double nearest 2 pi, so "6.283185307179586" is rejected:
  // the same direction must have one representation (0).
  if (m.azimuth_rad < 0.0 || m.azimuth_rad >= 2.0 * kPi) {
    error->reason = "azimuth_rad is outside [0, 2 pi) (" + quoted(fields[5]) + ")";
    return false;
  }
  if (!known.ids.empty() && !known.ids.contains(plot->radar_id)) {
    error->reason = "radar_id is not a known radar (" + quoted(fields[1]) + ")";
    return false;
  }
  return true;
}

// Whether the column after the required ones is altitude_m, and where
// detection is (other columns may follow and are not read).
OptionalColumns optional_columns(std::string_view header) {
  OptionalColumns columns;
  if (header.size() <= kHeader.size()) return columns;
  std::array<std::string_view, kKnownFields> names;
  const std::size_t count = split_fields(header, &names);
  std::size_t next = kRequiredFields;
  if (count > next && names[next] == kAltitudeColumn) columns.altitude = next++;
  if (count > next && names[next] == kDetectionColumn) columns.detection = next;
  return columns;
}

}  // namespace

Result<std::vector<Plot>> read_plots_csv(const std::string& path,
                                         const std::vector<Radar>& known_radars) {
  const auto contents = csv::read_whole_file(path);
  if (!contents) return Result<std::vector<Plot>>::failure(contents.error());
  return parse_plots_csv(contents->view(), path, known_radars);
}

Result<std::vector<Plot>> parse_plots_csv(std::string_view contents, const std::string& path,
                                          const std::vector<Radar>& known_radars) {
  KnownRadars known;
  for (const Radar& radar : known_radars) {
    known.ids.insert(radar.id);
    if (radar.is_2d()) known.ids_2d.insert(radar.id);
  }
  OptionalColumns columns;
  return csv::read_rows<Plot>(
      contents, path, kHeader,
      [&columns](std::string_view header) { columns = optional_columns(header); },
      [&](std::string_view line, Plot* plot, std::string_view* time_text, FieldError* error) {
        return parse_row(line, known, columns, plot, time_text, error);
      });
}

Result<bool> write_plots_csv(const std::string& path, const std::vector<Plot>& plots) {
  std::string text;
  // About 80 characters per row keeps reallocation rare for large recordings.
  text.reserve(kHeader.size() + 1 + plots.size() * 80);
  text += kHeader;
  // The altitude column only where some plot has one: recordings of 3D
  // radars keep the six columns they always had.
  const bool with_altitude = std::any_of(plots.begin(), plots.end(), [](const Plot& plot) {
    return !std::isnan(plot.measurement.altitude_m);
  });
  if (with_altitude) {
    text += ',';
    text += kAltitudeColumn;
  }
  // The detection column only where some plot's detection is known: files
  // of radars that are one sensor keep the columns they always had.
  const bool with_detection = std::any_of(plots.begin(), plots.end(), [](const Plot& plot) {
    return plot.detection != Detection::kUnknown;
  });
  if (with_detection) {
    text += ',';
    text += kDetectionColumn;
  }
  text += '\n';
  for (const Plot& plot : plots) {
    text += shortest_text(plot.time_s);
    text += ',';
    text += std::to_string(plot.radar_id);
    text += ',';
    text += std::to_string(plot.target_id);
    text += ',';
    text += shortest_text(plot.measurement.range_m);
    text += ',';
    text += optional_number_text(plot.measurement.elevation_rad);
    text += ',';
    text += shortest_text(plot.measurement.azimuth_rad);
    if (with_altitude) {
      text += ',';
      text += optional_number_text(plot.measurement.altitude_m);
    }
    if (with_detection) {
      text += ',';
      if (plot.detection != Detection::kUnknown) text += to_string(plot.detection);
    }
    text += '\n';
  }
  return write_text_file(path, text);
}

}  // namespace radbias::io
