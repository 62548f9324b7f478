#include "radbias/io/truth_json.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace radbias::io {

nlohmann::json truth_json(const Scenario& scenario) {
  nlohmann::json radars = nlohmann::json::array();
  for (const SimulatedRadar& simulated : scenario.radars) {
    nlohmann::json entry = {
        {"id", simulated.radar.id},
        {"range_offset_m", simulated.bias.range_offset_m},
        {"range_gain", simulated.bias.range_gain},
        {"azimuth_offset_rad", simulated.bias.azimuth_offset_rad},
        {"elevation_offset_rad", simulated.bias.elevation_offset_rad},
    };
    // Only a radar whose clock is off has the key (absolute: reported
    // minus true time).
    if (simulated.bias.time_offset_s != 0.0) {
      entry["time_offset_s"] = simulated.bias.time_offset_s;
    }
    // A radar with separate channels: the keys above are its SSR / Mode S
    // channel's, `psr` its PSR channel's (whose clock is the radar's).
    if (simulated.radar.separate_channels) {
      entry["channels"] = "separate";
      entry["psr"] = {{"range_offset_m", simulated.psr_bias.range_offset_m},
                      {"range_gain", simulated.psr_bias.range_gain},
                      {"azimuth_offset_rad", simulated.psr_bias.azimuth_offset_rad},
                      {"elevation_offset_rad", simulated.psr_bias.elevation_offset_rad}};
    }
    radars.push_back(std::move(entry));
  }
  return nlohmann::json{{"radars", std::move(radars)}};
}

namespace {

// 1-based line of a byte offset, for parse errors that only give the offset.
std::size_t line_of_byte(const std::string& text, std::size_t byte) {
  const std::size_t end = std::min(byte, text.size());
  std::size_t line = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') ++line;
  }
  return line;
}

// Reads entry[key] as a finite number; on failure sets *error.
bool read_truth_number(const nlohmann::json& entry, const char* key, const std::string& where,
                       double* value, std::string* error) {
  const auto it = entry.find(key);
  if (it == entry.end()) {
    *error = where + "missing key '" + key + "'";
    return false;
  }
  if (!it->is_number() || !std::isfinite(it->get<double>())) {
    *error = where + key + " must be a finite number (got " + it->dump() + ")";
    return false;
  }
  *value = it->get<double>();
  return true;
}

}  // namespace

Result<std::vector<TruthEntry>> read_truth_json(const std::string& path) {
  using R = Result<std::vector<TruthEntry>>;
  std::ifstream file(path, std::ios::binary);
  if (!file) return R::failure(path + ": cannot open file");
  std::ostringstream contents_stream;
  contents_stream << file.rdbuf();
  if (file.bad()) return R::failure(path + ": cannot read file");
  const std::string contents = std::move(contents_stream).str();

  try {
    nlohmann::json root;
    try {
      root = nlohmann::json::parse(contents);
    } catch (const nlohmann::json::parse_error& e) {
      return R::failure(path + ":" + std::to_string(line_of_byte(contents, e.byte)) +
                        ": invalid JSON: " + e.what());
    }
    if (!root.is_object() || !root.contains("radars")) {
      return R::failure(path + ": missing key 'radars'");
    }
    const nlohmann::json& radars = root["radars"];
    if (!radars.is_array()) return R::failure(path + ": radars must be an array");

    std::vector<TruthEntry> entries;
    std::set<std::uint16_t> seen_ids;
    for (std::size_t i = 0; i < radars.size(); ++i) {
      const nlohmann::json& entry = radars[i];
      const std::string where = path + ": radars[" + std::to_string(i) + "]: ";
      if (!entry.is_object()) return R::failure(where + "expected an object");
      const auto id = entry.find("id");
      if (id == entry.end()) return R::failure(where + "missing key 'id'");
      if (!id->is_number_integer() || id->get<std::int64_t>() < 1 ||
          id->get<std::int64_t>() > 65535) {
        return R::failure(where + "id must be an integer in 1..65535 (got " + id->dump() + ")");
      }
      TruthEntry truth;
      truth.id = static_cast<std::uint16_t>(id->get<std::int64_t>());
      if (!seen_ids.insert(truth.id).second) {
        return R::failure(where + "duplicate id " + std::to_string(truth.id));
      }
      std::string error;
      if (!read_truth_number(entry, "range_offset_m", where, &truth.bias.range_offset_m, &error) ||
          !read_truth_number(entry, "range_gain", where, &truth.bias.range_gain, &error) ||
          !read_truth_number(entry, "azimuth_offset_rad", where, &truth.bias.azimuth_offset_rad,
                             &error)) {
        return R::failure(error);
      }
      // Optional: interfaces.md shows truth files of 3-component biases.
      if (entry.contains("elevation_offset_rad") &&
          !read_truth_number(entry, "elevation_offset_rad", where, &truth.bias.elevation_offset_rad,
                             &error)) {
        return R::failure(error);
      }
      if (entry.contains("time_offset_s") &&
          !read_truth_number(entry, "time_offset_s", where, &truth.bias.time_offset_s, &error)) {
        return R::failure(error);
      }
      entries.push_back(truth);
    }
    return entries;
  } catch (const std::exception& e) {
    return R::failure(path + ": " + e.what());
  }
}

}  // namespace radbias::io
