// JSON files and outputs: truth.json and the estimate of `radbias estimate`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::io {

// {"radars": [{"id": 1, "range_offset_m": ..., "range_gain": ...,
//              "azimuth_offset_rad": ..., "elevation_offset_rad": ...}]}
nlohmann::json truth_json(const Scenario& scenario);

struct TruthEntry {
  std::uint16_t id = 0;
  RadarBias bias;
};
Result<std::vector<TruthEntry>> read_truth_json(const std::string& path);

Result<bool> write_text_file(const std::string& path, const std::string& text);

}  // namespace radbias::io
