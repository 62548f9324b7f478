// A dataset directory (interfaces.md section 2): DIR/plots.csv and
// DIR/sites.yaml, and DIR/truth.json when the plots are a simulation whose
// true biases are known. `radbias simulate` and `radbias-replay --record`
// write it; `radbias estimate` reads it.
#pragma once

#include <string>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::io {

// Creates `dir` if needed and writes the three files (truth.json only with
// a scenario); the first failure names the file or directory.
Result<bool> write_dataset(const std::string& dir, const std::vector<Radar>& radars,
                           const std::vector<Plot>& plots, const Scenario* truth = nullptr);

}  // namespace radbias::io
