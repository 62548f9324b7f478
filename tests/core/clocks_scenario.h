// The scenario of the clock and ADS-B tests (scenarios/three-radar-clocks.yaml)
// and its plots for a seed.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <numeric>
#include <vector>

#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias::testing {

inline Scenario clocks_scenario() {
  auto scenario = io::read_scenario_yaml("scenarios/three-radar-clocks.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return *scenario;
}

// The plots of a simulation, without their truth.
inline std::vector<Plot> plots_from(const std::vector<SimulatedPlot>& simulated) {
  std::vector<Plot> plots;
  plots.reserve(simulated.size());
  for (const SimulatedPlot& p : simulated) plots.push_back(p.plot);
  return plots;
}

inline std::vector<Plot> plots_of(const Scenario& scenario, std::uint64_t seed) {
  return plots_from(simulate(scenario, seed));
}

// The true time offsets at time 0 against the mean of all radars.
inline std::vector<double> true_offsets_about_mean(const Scenario& scenario) {
  std::vector<double> offsets;
  for (const SimulatedRadar& r : scenario.radars) offsets.push_back(r.bias.time_offset_s);
  const double mean =
      std::accumulate(offsets.begin(), offsets.end(), 0.0) / static_cast<double>(offsets.size());
  for (double& dt : offsets) dt -= mean;
  return offsets;
}

}  // namespace radbias::testing
