// The scenario of the clock and ADS-B tests (scenarios/three-radar-clocks.yaml)
// and its plots for a seed.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias::testing {

inline Scenario clocks_scenario() {
  auto scenario = io::read_scenario_yaml("scenarios/three-radar-clocks.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return *scenario;
}

inline std::vector<Plot> plots_of(const Scenario& scenario, std::uint64_t seed) {
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(scenario, seed)) plots.push_back(p.plot);
  return plots;
}

}  // namespace radbias::testing
