// The estimate as JSON (interfaces.md section 3, "Estimate JSON").
#pragma once

#include <nlohmann/json.hpp>

#include "radbias/estimator.h"

namespace radbias::io {

// SI units throughout, keys named with their unit. Besides the contract's
// keys it carries what a reader needs to judge the numbers: both Deg kinds,
// the chi-square, how the covariance was computed, the full covariance, and
// the counts of plots that formed no observation and why.
nlohmann::json estimate_json(const Estimate& estimate);

}  // namespace radbias::io
