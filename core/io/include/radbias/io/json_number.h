// A double in the project's JSON outputs (the live view's /api/state,
// radbias-echo's lines, the reports of the tools).
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>

namespace radbias::io {

// JSON has no NaN or infinity: null stands for "no value" (a standard
// deviation without a solution is +inf on the wire).
inline nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

}  // namespace radbias::io
