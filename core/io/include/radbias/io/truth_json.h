// truth.json: the true biases of a simulation (interfaces.md section 2),
// written by `radbias simulate` beside its plots; read back by the tests
// that hold estimates to the truth.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::io {

// {"radars": [{"id": 1, "range_offset_m": ..., "range_gain": ...,
//              "azimuth_offset_rad": ..., "elevation_offset_rad": ...}]},
// and "time_offset_s" for a radar whose clock is off; a radar with separate
// channels has "channels": "separate" and its PSR channel's biases in "psr".
nlohmann::json truth_json(const Scenario& scenario);

struct TruthEntry {
  std::uint16_t id = 0;
  RadarBias bias;
};

// Reads what truth_json wrote; errors read "PATH: radars[I]: reason" (or
// "PATH:LINE: invalid JSON: ..."), a key's number finite.
Result<std::vector<TruthEntry>> read_truth_json(const std::string& path);

}  // namespace radbias::io
