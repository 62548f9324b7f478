#include "radbias/io/plots_csv.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string_view>
#include <system_error>
#include <unordered_set>

#include "number_text.h"
#include "radbias/geodesy.h"
#include "radbias/io/json_output.h"

namespace radbias::io {
namespace {

constexpr std::string_view kHeader = "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad";
constexpr std::string_view kAltitudeColumn = "altitude_m";
constexpr std::size_t kRequiredFields = 6;
// The required fields and the optional altitude_m after them.
constexpr std::size_t kKnownFields = 7;
// Offending text is quoted in messages; a binary file must not flood them.
constexpr std::size_t kMaxQuotedChars = 40;

std::string quoted(std::string_view text) {
  if (text.size() <= kMaxQuotedChars) return std::string(text);
  return std::string(text.substr(0, kMaxQuotedChars)) + "...";
}

std::string_view trim(std::string_view text) {
  const auto is_space = [](char c) { return c == ' ' || c == '\t'; };
  while (!text.empty() && is_space(text.front())) text.remove_prefix(1);
  while (!text.empty() && is_space(text.back())) text.remove_suffix(1);
  return text;
}

// A field that failed to parse or validate; the caller adds "PATH:LINE: ".
struct FieldError {
  std::string reason;
};

// Parses the whole of `text` as a finite double. std::from_chars is used
// because it is locale-independent and reads back exactly what to_chars wrote.
bool parse_finite(std::string_view column, std::string_view text, double* value,
                  FieldError* error) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  if (ec == std::errc::result_out_of_range && ptr == end) {
    error->reason = std::string(column) + " is out of range (" + quoted(text) + ")";
    return false;
  }
  if (ec != std::errc() || ptr != end) {
    error->reason = std::string(column) + " is not a number (" + quoted(text) + ")";
    return false;
  }
  if (!std::isfinite(*value)) {
    error->reason = std::string(column) + " is not a finite number (" + quoted(text) + ")";
    return false;
  }
  return true;
}

// Parses the whole of `text` as an integer in [min_value, max_value].
bool parse_integer(std::string_view column, std::string_view text, std::int64_t min_value,
                   std::int64_t max_value, std::int64_t* value, FieldError* error) {
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  const bool out_of_range = (ec == std::errc::result_out_of_range && ptr == end) ||
                            (ec == std::errc() && (*value < min_value || *value > max_value));
  if (out_of_range) {
    error->reason = std::string(column) + " must be an integer in " + std::to_string(min_value) +
                    ".." + std::to_string(max_value) + " (" + quoted(text) + ")";
    return false;
  }
  if (ec != std::errc() || ptr != end) {
    error->reason = std::string(column) + " is not an integer (" + quoted(text) + ")";
    return false;
  }
  return true;
}

// Splits a row at commas (quoting is not part of the format) into the
// first kKnownFields fields; returns the number of fields in the row.
// Fixed storage: this runs once per row of recordings of millions.
std::size_t split_fields(std::string_view line,
                         std::array<std::string_view, kKnownFields>* fields) {
  std::size_t count = 0;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string_view field =
        comma == std::string_view::npos ? line.substr(start) : line.substr(start, comma - start);
    if (count < kKnownFields) (*fields)[count] = trim(field);
    ++count;
    if (comma == std::string_view::npos) return count;
    start = comma + 1;
  }
}

// What the reader knows of a radar id from the sites: 2D radars may leave
// elevation_rad empty.
struct KnownRadars {
  std::unordered_set<std::uint16_t> ids;
  std::unordered_set<std::uint16_t> ids_2d;
};

// An empty field is NaN ("none"); anything else must be a finite number.
bool parse_optional(std::string_view column, std::string_view text, double* value,
                    FieldError* error) {
  if (text.empty()) {
    *value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  return parse_finite(column, text, value, error);
}

bool parse_row(std::string_view line, const KnownRadars& known, bool has_altitude, Plot* plot,
               std::string_view* time_text, FieldError* error) {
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
  if (!parse_finite("time_s", fields[0], &plot->time_s, error) ||
      !parse_integer("radar_id", fields[1], 1, 65535, &radar_id, error) ||
      !parse_integer("target_id", fields[2], 0, 4294967295LL, &target_id, error) ||
      !parse_finite("range_m", fields[3], &m.range_m, error) ||
      !parse_optional("elevation_rad", fields[4], &m.elevation_rad, error) ||
      !parse_finite("azimuth_rad", fields[5], &m.azimuth_rad, error) ||
      (has_altitude && field_count > kRequiredFields &&
       !parse_optional("altitude_m", fields[6], &m.altitude_m, error))) {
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
  if (std::isnan(m.elevation_rad) && !known.ids.empty() && known.ids_2d.count(id) == 0 &&
      known.ids.count(id) != 0) {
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
  if (!known.ids.empty() && known.ids.count(plot->radar_id) == 0) {
    error->reason = "radar_id is not a known radar (" + quoted(fields[1]) + ")";
    return false;
  }
  return true;
}

bool is_header(std::string_view line) {
  if (line.substr(0, kHeader.size()) != kHeader) return false;
  return line.size() == kHeader.size() || line[kHeader.size()] == ',';
}

// Which column of a header that is not ours differs first, for the message:
// "column 2 is 'radar', expected 'radar_id'".
std::string first_difference(std::string_view line) {
  std::string_view expected = kHeader;
  for (int column = 1;; ++column) {
    const std::size_t e = expected.find(',');
    const std::size_t g = line.find(',');
    const std::string_view want = expected.substr(0, e);
    const std::string_view got = trim(line.substr(0, g));
    if (got != want) {
      return "column " + std::to_string(column) + " is " +
             (got.empty() ? std::string("missing") : "'" + quoted(got) + "'") + ", expected '" +
             std::string(want) + "'";
    }
    if (e == std::string_view::npos) return "the header differs";
    expected.remove_prefix(e + 1);
    line = g == std::string_view::npos ? std::string_view() : line.substr(g + 1);
  }
}

// Whether the column after the required ones is altitude_m (other columns
// may follow the required ones and are not read).
bool has_altitude_column(std::string_view header) {
  if (header.size() <= kHeader.size()) return false;
  std::string_view rest = header.substr(kHeader.size() + 1);
  const std::size_t comma = rest.find(',');
  return trim(rest.substr(0, comma)) == kAltitudeColumn;
}

}  // namespace

Result<std::vector<Plot>> read_plots_csv(const std::string& path,
                                         const std::vector<Radar>& known_radars) {
  using R = Result<std::vector<Plot>>;
  std::ifstream file(path, std::ios::binary);
  if (!file) return R::failure(path + ": cannot open file");
  // Read at the size the file has (no doubling of a string stream); a
  // stream without a size (a pipe), or what was appended since, is read on.
  std::string contents;
  file.seekg(0, std::ios::end);
  const std::streamoff size = file.tellg();
  file.seekg(0, std::ios::beg);
  if (size > 0 && file) {
    contents.resize(static_cast<std::size_t>(size));
    file.read(contents.data(), size);
    contents.resize(static_cast<std::size_t>(file.gcount()));
  }
  file.clear(file.rdstate() & std::ios::badbit);
  if (!file.bad() && file.peek() != std::char_traits<char>::eof()) {
    std::ostringstream rest;
    rest << file.rdbuf();
    contents += rest.view();
  }
  if (file.bad()) return R::failure(path + ": cannot read file");
  return parse_plots_csv(contents, path, known_radars);
}

Result<std::vector<Plot>> parse_plots_csv(std::string_view contents, const std::string& path,
                                          const std::vector<Radar>& known_radars) {
  using R = Result<std::vector<Plot>>;
  KnownRadars known;
  for (const Radar& radar : known_radars) {
    known.ids.insert(radar.id);
    if (radar.is_2d()) known.ids_2d.insert(radar.id);
  }
  bool has_altitude = false;

  std::vector<Plot> plots;
  // One plot per line at most (after the header).
  plots.reserve(static_cast<std::size_t>(std::count(contents.begin(), contents.end(), '\n')) + 1);
  std::string_view rest = contents;
  std::size_t line_number = 0;
  bool have_header = false;
  double previous_time_s = 0.0;
  std::string_view previous_time_text;
  while (!rest.empty()) {
    const std::size_t newline = rest.find('\n');
    std::string_view line = rest.substr(0, newline);
    rest.remove_prefix(newline == std::string_view::npos ? rest.size() : newline + 1);
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    // Built only for a message: a string per row would cost more than its parse.
    const auto where = [&] { return path + ":" + std::to_string(line_number) + ": "; };

    if (!have_header) {
      // Spreadsheet exports often start with a UTF-8 byte order mark.
      if (line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);
      if (!is_header(line)) {
        return R::failure(where() + "expected the header '" + std::string(kHeader) + "': " +
                          first_difference(line));
      }
      have_header = true;
      has_altitude = has_altitude_column(line);
      continue;
    }
    if (line.empty()) continue;

    Plot plot;
    std::string_view time_text;
    FieldError error;
    if (!parse_row(line, known, has_altitude, &plot, &time_text, &error)) {
      return R::failure(where() + error.reason);
    }
    if (!plots.empty() && plot.time_s < previous_time_s) {
      return R::failure(where() + "time_s decreases (" + quoted(time_text) + " after " +
                        quoted(previous_time_text) + ")");
    }
    previous_time_s = plot.time_s;
    previous_time_text = time_text;
    plots.push_back(plot);
  }
  if (!have_header) {
    return R::failure(path + ": empty file, expected the header '" + std::string(kHeader) + "'");
  }
  return plots;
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
  text += '\n';
  // NaN ("none") is an empty field.
  const auto optional_text = [](double value) {
    return std::isnan(value) ? std::string() : shortest_text(value);
  };
  for (const Plot& plot : plots) {
    text += shortest_text(plot.time_s);
    text += ',';
    text += std::to_string(plot.radar_id);
    text += ',';
    text += std::to_string(plot.target_id);
    text += ',';
    text += shortest_text(plot.measurement.range_m);
    text += ',';
    text += optional_text(plot.measurement.elevation_rad);
    text += ',';
    text += shortest_text(plot.measurement.azimuth_rad);
    if (with_altitude) {
      text += ',';
      text += optional_text(plot.measurement.altitude_m);
    }
    text += '\n';
  }
  return write_text_file(path, text);
}

}  // namespace radbias::io
