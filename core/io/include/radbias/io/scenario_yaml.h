// Simulation scenarios, YAML; the schema is documented in scenarios/README.md.
#pragma once

#include <string>

#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::io {

Result<Scenario> read_scenario_yaml(const std::string& path);

}  // namespace radbias::io
