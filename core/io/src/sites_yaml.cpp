#include "radbias/io/sites_yaml.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>

#include "number_text.h"
#include "radbias/geodesy.h"
#include "radbias/io/text_file.h"
#include "radbias/io/yaml_reader.h"

namespace radbias::io {
namespace {

// The DDS RadarSite type bounds the name (interfaces.md section 1); a longer
// name would be cut on the wire, so it is refused at the file.
constexpr std::size_t kMaxNameChars = 64;

bool latitude_in_range(double lat_deg) { return lat_deg >= -90.0 && lat_deg <= 90.0; }
bool longitude_in_range(double lon_deg) { return lon_deg >= -180.0 && lon_deg < 360.0; }

// Throws YamlError at the first problem of the radar mapping `node`.
Radar read_radar(const YamlReader& reader, const YAML::Node& node,
                 const std::set<std::string>& more_keys) {
  if (!node.IsMap()) {
    reader.fail(node, "radar: expected a mapping (got " + YamlReader::kind_of(node) + ")");
  }
  Radar radar;
  // Radar ids are SAC << 8 | SIC, so operators may write them in hex (0x0102).
  radar.id = static_cast<std::uint16_t>(
      reader.integer(reader.required(node, "id", "radar: "), "radar: id", 1, 65535, true));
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
                                 "scan_period_s",
                                 "channels"};
  known.insert(more_keys.begin(), more_keys.end());
  reader.check_keys(node, known, prefix);

  const YAML::Node name_node = node["name"];
  if (name_node.IsDefined() && !name_node.IsNull()) {
    radar.name = reader.text(name_node, prefix + "name");
    if (radar.name.size() > kMaxNameChars) {
      reader.fail(name_node, prefix + "name must be at most " + std::to_string(kMaxNameChars) +
                                 " characters (got " + std::to_string(radar.name.size()) + ")");
    }
  }

  const auto number = [&](const char* key) {
    return reader.number(reader.required(node, key, prefix), prefix + key);
  };
  const double lat_deg = number("lat_deg");
  if (!latitude_in_range(lat_deg)) {
    reader.fail(node["lat_deg"],
                prefix + "lat_deg must be in [-90, 90] (got " + node["lat_deg"].Scalar() + ")");
  }
  const double lon_deg = number("lon_deg");
  if (!longitude_in_range(lon_deg)) {
    reader.fail(node["lon_deg"],
                prefix + "lon_deg must be in [-180, 360) (got " + node["lon_deg"].Scalar() + ")");
  }
  radar.site.latitude_rad = deg_to_rad(lat_deg);
  radar.site.longitude_rad = deg_to_rad(lon_deg);
  radar.site.height_m = number("height_m");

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
    *entry.value = reader.positive(reader.required(node, entry.key, prefix), prefix + entry.key);
  }
  // A combined radar's PSR and SSR / Mode S channels estimated apart
  // (core/include/radbias/channels.h); `combined`, the default, is one sensor.
  const YAML::Node channels = node["channels"];
  if (channels.IsDefined()) {
    const std::string text = channels.IsScalar() ? channels.Scalar() : std::string();
    if (!channels.IsScalar() || (text != "separate" && text != "combined")) {
      reader.fail(channels, prefix + "channels must be 'separate' or 'combined' (got '" +
                                (channels.IsScalar() ? text : YamlReader::kind_of(channels)) +
                                "')");
    }
    radar.separate_channels = text == "separate";
  }
  return radar;
}

std::vector<Radar> read_sites(const YamlReader& reader, const YAML::Node& root) {
  if (!root.IsMap()) {
    reader.fail(root,
                "expected a mapping with a 'radars' list (got " + YamlReader::kind_of(root) + ")");
  }
  const YAML::Node list = root["radars"];
  if (!list.IsDefined()) reader.fail(root, "missing key 'radars'");
  reader.check_keys(root, {"radars"}, "");
  if (!list.IsSequence()) {
    reader.fail(list, "radars must be a list (got " + YamlReader::kind_of(list) + ")");
  }
  if (list.size() == 0) reader.fail(list, "radars is empty");

  std::vector<Radar> radars;
  std::map<std::uint16_t, int> first_line_of_id;
  for (const YAML::Node& item : list) {
    Radar radar = read_radar(reader, item, {});
    const int line = item.Mark().line + 1;
    const auto [it, inserted] = first_line_of_id.emplace(radar.id, line);
    if (!inserted) {
      reader.fail(item["id"], "radar " + std::to_string(radar.id) +
                                  ": duplicate id (first at line " + std::to_string(it->second) +
                                  ")");
    }
    radars.push_back(std::move(radar));
  }
  return radars;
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
  return parse_yaml<Radar>(YamlReader(where), node,
                           [&more_keys](const YamlReader& reader, const YAML::Node& radar) {
                             return read_radar(reader, radar, more_keys);
                           });
}

Result<std::vector<Radar>> read_sites_yaml(const std::string& path) {
  return read_yaml_file<std::vector<Radar>>(path, read_sites);
}

Result<std::vector<Radar>> parse_sites_yaml(const std::string& text, const std::string& path) {
  return read_yaml_text<std::vector<Radar>>(text, path, read_sites);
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
    if (radar.separate_channels) text += "    channels: separate\n";
  }
  return write_text_file(path, text);
}

}  // namespace radbias::io
