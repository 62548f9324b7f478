#include "radbias/io/sites_yaml.h"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string_view>
#include <system_error>

#include "number_text.h"
#include "radbias/geodesy.h"
#include "radbias/io/json_output.h"
#include "radbias/io/yaml_keys.h"

namespace radbias::io {
namespace {

// The DDS RadarSite type bounds the name (interfaces.md section 1); a longer
// name would be cut on the wire, so it is refused at the file.
constexpr std::size_t kMaxNameChars = 64;

bool latitude_in_range(double lat_deg) { return lat_deg >= -90.0 && lat_deg <= 90.0; }
bool longitude_in_range(double lon_deg) { return lon_deg >= -180.0 && lon_deg < 360.0; }

// "WHERE:LINE: " where the node has a position, "WHERE: " otherwise.
std::string location(const std::string& where, const YAML::Mark& mark) {
  if (mark.is_null()) return where + ": ";
  return where + ":" + std::to_string(mark.line + 1) + ": ";
}

std::string location(const std::string& where, const YAML::Node& node) {
  return location(where, node.Mark());
}

std::string kind_of(const YAML::Node& node) {
  if (node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  // A long scalar is a file of something else (a CSV passed as sites): its
  // beginning says which, the rest would bury the message.
  constexpr std::size_t kMaxShown = 60;
  const std::string& text = node.Scalar();
  if (text.size() > kMaxShown) return "'" + text.substr(0, kMaxShown) + "...'";
  return "'" + text + "'";
}

// A number read from a scalar, or the reason it is not one. from_chars keeps
// the reading locale-independent and exact for what write_sites_yaml writes.
struct ParsedNumber {
  std::optional<double> value;
  std::string reason;  // set when value is empty
};

ParsedNumber parse_yaml_number(std::string_view text) {
  // YAML's own spellings of the non-finite values, refused like "nan" and "inf".
  static constexpr std::string_view kNonFinite[] = {".nan",  ".NaN",  ".NAN",  ".inf",
                                                    ".Inf",  ".INF",  "+.inf", "+.Inf",
                                                    "+.INF", "-.inf", "-.Inf", "-.INF"};
  for (std::string_view spelling : kNonFinite) {
    if (text == spelling) return {std::nullopt, "must be a finite number"};
  }
  // YAML allows an explicit plus sign; from_chars does not.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range && ptr == end) return {std::nullopt, "is out of range"};
  if (ec != std::errc() || ptr != end) return {std::nullopt, "must be a number"};
  if (!std::isfinite(value)) return {std::nullopt, "must be a finite number"};
  return {value, ""};
}

// Reads map[key] as a finite number. On failure returns false and sets *error
// to a full message with the line of the offending value (or of the mapping,
// when the key is missing).
bool read_number(const YAML::Node& map, const char* key, const std::string& where,
                 const std::string& prefix, double* value, std::string* error) {
  const YAML::Node node = map[key];
  if (!node.IsDefined()) {
    *error = location(where, map) + prefix + "missing key '" + key + "'";
    return false;
  }
  if (!node.IsScalar()) {
    *error = location(where, node) + prefix + key + " must be a number (got " + kind_of(node) + ")";
    return false;
  }
  const ParsedNumber parsed = parse_yaml_number(node.Scalar());
  if (!parsed.value) {
    *error =
        location(where, node) + prefix + key + " " + parsed.reason + " (got " + node.Scalar() + ")";
    return false;
  }
  *value = *parsed.value;
  return true;
}

// Radar ids are SAC << 8 | SIC, so operators may write them in hex (0x0102).
std::optional<std::int64_t> parse_id(std::string_view text) {
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text.remove_prefix(2);
    base = 16;
  }
  std::int64_t value = 0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value, base);
  if (ec != std::errc() || ptr != end) return std::nullopt;
  return value;
}

Result<Radar> parse_radar_unguarded(const YAML::Node& node, const std::string& where,
                                    const std::set<std::string>& more_keys) {
  using R = Result<Radar>;
  if (!node.IsMap()) {
    return R::failure(location(where, node) + "radar: expected a mapping (got " + kind_of(node) +
                      ")");
  }
  Radar radar;
  const YAML::Node id_node = node["id"];
  if (!id_node.IsDefined()) return R::failure(location(where, node) + "radar: missing key 'id'");
  const std::optional<std::int64_t> id =
      id_node.IsScalar() ? parse_id(id_node.Scalar()) : std::nullopt;
  if (!id || *id < 1 || *id > 65535) {
    return R::failure(location(where, id_node) + "radar: id must be an integer in 1..65535 (got " +
                      kind_of(id_node) + ")");
  }
  radar.id = static_cast<std::uint16_t>(*id);
  const std::string prefix = "radar " + std::to_string(radar.id) + ": ";
  std::set<std::string> known = {"id",
                                 "name",
                                 "lat_deg",
                                 "lon_deg",
                                 "height_m",
                                 "sigma_range_m",
                                 "sigma_elevation_rad",
                                 "sigma_azimuth_rad",
                                 "sigma_altitude_m",
                                 "scan_period_s"};
  known.insert(more_keys.begin(), more_keys.end());
  if (const auto problem = check_keys(node, known)) {
    return R::failure(location(where, problem->key) + prefix + problem->message);
  }

  const YAML::Node name_node = node["name"];
  if (name_node.IsDefined() && !name_node.IsNull()) {
    if (!name_node.IsScalar()) {
      return R::failure(location(where, name_node) + prefix + "name must be a string (got " +
                        kind_of(name_node) + ")");
    }
    radar.name = name_node.Scalar();
    if (radar.name.size() > kMaxNameChars) {
      return R::failure(location(where, name_node) + prefix + "name must be at most " +
                        std::to_string(kMaxNameChars) + " characters (got " +
                        std::to_string(radar.name.size()) + ")");
    }
  }

  std::string error;
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  if (!read_number(node, "lat_deg", where, prefix, &lat_deg, &error)) return R::failure(error);
  if (!latitude_in_range(lat_deg)) {
    return R::failure(location(where, node["lat_deg"]) + prefix +
                      "lat_deg must be in [-90, 90] (got " + node["lat_deg"].Scalar() + ")");
  }
  if (!read_number(node, "lon_deg", where, prefix, &lon_deg, &error)) return R::failure(error);
  if (!longitude_in_range(lon_deg)) {
    return R::failure(location(where, node["lon_deg"]) + prefix +
                      "lon_deg must be in [-180, 360) (got " + node["lon_deg"].Scalar() + ")");
  }
  radar.site.latitude_rad = deg_to_rad(lat_deg);
  radar.site.longitude_rad = deg_to_rad(lon_deg);
  if (!read_number(node, "height_m", where, prefix, &radar.site.height_m, &error)) {
    return R::failure(error);
  }

  struct PositiveKey {
    const char* key;
    double* value;
    bool required;
  };
  // A radar without sigma_elevation_rad is 2D: it measures no elevation, and
  // its plots' heights (Mode C) have the noise sigma_altitude_m.
  const bool is_2d = !node["sigma_elevation_rad"].IsDefined();
  if (is_2d) radar.noise.sigma_elevation_rad = std::numeric_limits<double>::quiet_NaN();
  const PositiveKey positive_keys[] = {
      {"sigma_range_m", &radar.noise.sigma_range_m, true},
      {"sigma_elevation_rad", &radar.noise.sigma_elevation_rad, !is_2d},
      {"sigma_azimuth_rad", &radar.noise.sigma_azimuth_rad, true},
      {"sigma_altitude_m", &radar.noise.sigma_altitude_m, false},
      {"scan_period_s", &radar.scan_period_s, true},
  };
  for (const PositiveKey& entry : positive_keys) {
    if (!entry.required && !node[entry.key].IsDefined()) continue;
    if (!read_number(node, entry.key, where, prefix, entry.value, &error)) {
      return R::failure(error);
    }
    if (!(*entry.value > 0.0)) {
      return R::failure(location(where, node[entry.key]) + prefix + entry.key +
                        " must be positive (got " + node[entry.key].Scalar() + ")");
    }
  }
  return radar;
}

// Shortest round-trip text, written so that YAML readers see a float, not an
// integer or a string.
std::string yaml_number(double value) {
  if (std::isnan(value)) return ".nan";
  if (std::isinf(value)) return value > 0.0 ? ".inf" : "-.inf";
  std::string text = shortest_text(value);
  if (text.find_first_of(".e") == std::string::npos) text += ".0";
  return text;
}

// Radar holds radians and the file degrees. rad_to_deg then deg_to_rad can be
// off by an ulp, so search the degree values next to rad_to_deg(angle_rad) for
// one that reads back to exactly angle_rad, preferring the shortest text
// (45.4 rather than 45.39999999999999).
std::string degrees_text(double angle_rad) {
  const double center_deg = rad_to_deg(angle_rad);
  if (!std::isfinite(center_deg)) return yaml_number(center_deg);
  constexpr int kMaxUlps = 8;
  std::string best;
  double below_deg = center_deg;
  double above_deg = center_deg;
  for (int step = 0; step <= kMaxUlps; ++step) {
    for (double candidate_deg : {below_deg, above_deg}) {
      if (deg_to_rad(candidate_deg) != angle_rad) continue;
      std::string text = yaml_number(candidate_deg);
      if (best.empty() || text.size() < best.size()) best = std::move(text);
    }
    below_deg = std::nextafter(below_deg, -INFINITY);
    above_deg = std::nextafter(above_deg, INFINITY);
  }
  return best.empty() ? yaml_number(center_deg) : best;
}

// A YAML double-quoted scalar, so that any name (": ", "#", leading spaces)
// reads back unchanged.
std::string yaml_quoted(const std::string& text) {
  static constexpr char kHex[] = "0123456789ABCDEF";
  std::string quoted = "\"";
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (byte < 0x20 || byte == 0x7F) {
      quoted += "\\x";
      quoted += kHex[byte >> 4];
      quoted += kHex[byte & 0xF];
    } else {
      quoted += c;
    }
  }
  quoted += '"';
  return quoted;
}

}  // namespace

Result<Radar> parse_radar(const YAML::Node& node, const std::string& where,
                          const std::set<std::string>& more_keys) {
  // yaml-cpp throws on some malformed trees; a bad file must stay a value.
  try {
    return parse_radar_unguarded(node, where, more_keys);
  } catch (const YAML::Exception& e) {
    return Result<Radar>::failure(location(where, e.mark) + "radar: " + e.msg);
  } catch (const std::exception& e) {
    return Result<Radar>::failure(where + ": radar: " + e.what());
  }
}

Result<std::vector<Radar>> read_sites_yaml(const std::string& path) {
  using R = Result<std::vector<Radar>>;
  std::ifstream file(path, std::ios::binary);
  if (!file) return R::failure(path + ": cannot open file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) return R::failure(path + ": cannot read file");
  return parse_sites_yaml(contents.str(), path);
}

Result<std::vector<Radar>> parse_sites_yaml(const std::string& text, const std::string& path) {
  using R = Result<std::vector<Radar>>;
  try {
    YAML::Node root;
    try {
      root = YAML::Load(text);
    } catch (const YAML::Exception& e) {
      return R::failure(location(path, e.mark) + "invalid YAML: " + e.msg);
    }
    if (!root.IsMap()) {
      return R::failure(location(path, root) + "expected a mapping with a 'radars' list (got " +
                        kind_of(root) + ")");
    }
    const YAML::Node list = root["radars"];
    if (!list.IsDefined()) return R::failure(location(path, root) + "missing key 'radars'");
    if (!list.IsSequence()) {
      return R::failure(location(path, list) + "radars must be a list (got " + kind_of(list) + ")");
    }
    if (list.size() == 0) return R::failure(location(path, list) + "radars is empty");

    std::vector<Radar> radars;
    std::map<std::uint16_t, int> first_line_of_id;
    for (const YAML::Node& item : list) {
      Result<Radar> radar = parse_radar(item, path);
      if (!radar) return R::failure(radar.error());
      const int line = item.Mark().line + 1;
      const auto [it, inserted] = first_line_of_id.emplace(radar->id, line);
      if (!inserted) {
        return R::failure(location(path, item["id"]) + "radar " + std::to_string(radar->id) +
                          ": duplicate id (first at line " + std::to_string(it->second) + ")");
      }
      radars.push_back(std::move(radar).value());
    }
    return radars;
  } catch (const YAML::Exception& e) {
    return R::failure(location(path, e.mark) + e.msg);
  } catch (const std::exception& e) {
    return R::failure(path + ": " + e.what());
  }
}

Result<bool> write_sites_yaml(const std::string& path, const std::vector<Radar>& radars) {
  std::string text = "radars:\n";
  for (const Radar& radar : radars) {
    text += "  - id: " + std::to_string(radar.id) + "\n";
    if (!radar.name.empty()) text += "    name: " + yaml_quoted(radar.name) + "\n";
    text += "    lat_deg: " + degrees_text(radar.site.latitude_rad) + "\n";
    text += "    lon_deg: " + degrees_text(radar.site.longitude_rad) + "\n";
    text += "    height_m: " + yaml_number(radar.site.height_m) + "\n";
    text += "    sigma_range_m: " + yaml_number(radar.noise.sigma_range_m) + "\n";
    if (radar.is_2d()) {
      text += "    sigma_altitude_m: " + yaml_number(radar.noise.sigma_altitude_m) + "\n";
    } else {
      text += "    sigma_elevation_rad: " + yaml_number(radar.noise.sigma_elevation_rad) + "\n";
    }
    text += "    sigma_azimuth_rad: " + yaml_number(radar.noise.sigma_azimuth_rad) + "\n";
    text += "    scan_period_s: " + yaml_number(radar.scan_period_s) + "\n";
  }
  return write_text_file(path, text);
}

}  // namespace radbias::io
