#include "radbias/io/adsb_csv.h"

#include <array>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "csv_fields.h"
#include "number_text.h"
#include "radbias/geodesy.h"
#include "radbias/io/text_file.h"

namespace radbias::io {
namespace {

constexpr std::string_view kHeader =
    "time_s,address,source_id,lat_deg,lon_deg,height_m,pressure_altitude_m,nacp,nic,east_mps,"
    "north_mps,up_mps";
constexpr std::size_t kFields = 12;
constexpr std::int64_t kMaxAddress = (1 << 24) - 1;
constexpr std::int64_t kMaxCategory = 11;  // NACp and NIC: 0..11

using csv::FieldError;
using csv::parse_finite;
using csv::parse_integer;
using csv::parse_optional;
using csv::quoted;

// An empty field is -1 (unknown); anything else an integer in 0..11.
bool parse_category(std::string_view column, std::string_view text, int* value, FieldError* error) {
  if (text.empty()) {
    *value = -1;
    return true;
  }
  std::int64_t parsed = 0;
  if (!parse_integer(column, text, 0, kMaxCategory, &parsed, error)) return false;
  *value = static_cast<int>(parsed);
  return true;
}

bool parse_row(std::string_view line, AdsbReport* report, std::string_view* time_text,
               FieldError* error) {
  std::array<std::string_view, kFields> fields;
  const std::size_t field_count = csv::split_fields(line, &fields);
  if (field_count < kFields) {
    error->reason = "expected at least " + std::to_string(kFields) + " fields, got " +
                    std::to_string(field_count) + " (" + quoted(line) + ")";
    return false;
  }
  std::int64_t address = 0;
  std::int64_t source_id = 0;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  if (!parse_time("time_s", fields[0], &report->time_s, error) ||
      !parse_integer("address", fields[1], 0, kMaxAddress, &address, error) ||
      !parse_integer("source_id", fields[2], 0, 65535, &source_id, error) ||
      !parse_finite("lat_deg", fields[3], &lat_deg, error) ||
      !parse_finite("lon_deg", fields[4], &lon_deg, error) ||
      !parse_optional("height_m", fields[5], &report->position.height_m, error) ||
      !parse_optional("pressure_altitude_m", fields[6], &report->pressure_altitude_m, error) ||
      !parse_category("nacp", fields[7], &report->nacp, error) ||
      !parse_category("nic", fields[8], &report->nic, error) ||
      !parse_optional("east_mps", fields[9], &report->east_mps, error) ||
      !parse_optional("north_mps", fields[10], &report->north_mps, error) ||
      !parse_optional("up_mps", fields[11], &report->up_mps, error)) {
    return false;
  }
  if (std::abs(lat_deg) > 90.0) {
    error->reason = "lat_deg is outside [-90, 90] (" + quoted(fields[3]) + ")";
    return false;
  }
  if (std::abs(lon_deg) > 180.0) {
    error->reason = "lon_deg is outside [-180, 180] (" + quoted(fields[4]) + ")";
    return false;
  }
  report->address = static_cast<std::uint32_t>(address);
  report->source_id = static_cast<std::uint16_t>(source_id);
  report->position.latitude_rad = deg_to_rad(lat_deg);
  report->position.longitude_rad = deg_to_rad(lon_deg);
  *time_text = fields[0];
  return true;
}

}  // namespace

Result<std::vector<AdsbReport>> read_adsb_csv(const std::string& path) {
  const auto contents = csv::read_whole_file(path);
  if (!contents) return Result<std::vector<AdsbReport>>::failure(contents.error());
  return parse_adsb_csv(contents->view(), path);
}

Result<std::vector<AdsbReport>> parse_adsb_csv(std::string_view contents, const std::string& path) {
  return csv::read_rows<AdsbReport>(
      contents, path, kHeader, [](std::string_view) {}, parse_row);
}

Result<bool> write_adsb_csv(const std::string& path, const std::vector<AdsbReport>& reports) {
  std::string text;
  text.reserve(kHeader.size() + 1 + reports.size() * 140);
  text += kHeader;
  text += '\n';
  const auto category_text = [](int value) {
    return value < 0 ? std::string() : std::to_string(value);
  };
  for (const AdsbReport& r : reports) {
    text += shortest_text(r.time_s);
    text += ',';
    text += std::to_string(r.address);
    text += ',';
    text += std::to_string(r.source_id);
    text += ',';
    text += shortest_text(rad_to_deg(r.position.latitude_rad));
    text += ',';
    text += shortest_text(rad_to_deg(r.position.longitude_rad));
    text += ',';
    text += optional_number_text(r.position.height_m);
    text += ',';
    text += optional_number_text(r.pressure_altitude_m);
    text += ',';
    text += category_text(r.nacp);
    text += ',';
    text += category_text(r.nic);
    text += ',';
    text += optional_number_text(r.east_mps);
    text += ',';
    text += optional_number_text(r.north_mps);
    text += ',';
    text += optional_number_text(r.up_mps);
    text += '\n';
  }
  return write_text_file(path, text);
}

}  // namespace radbias::io
