// Simulation scenarios, YAML; the schema is documented in scenarios/README.md.
#pragma once

#include <string>

#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::io {

// Reads a scenario through yaml_reader.h; every error reads
// "FILE:LINE: reason" (scenarios/README.md).
Result<Scenario> read_scenario_yaml(const std::string& path);

// An upper bound of the number of plots simulate() makes of a scenario: per
// radar and target, simulate()'s own cap of 2 T / scan_period_s + 16 beam
// crossings, T being the part of [0, duration_s) in which the target can be
// flying (the lengths of its legs over its speed; turns only shorten a path).
double scenario_plot_bound(const Scenario& scenario);

// An upper bound of the number of ADS-B reports simulate_adsb() makes of a
// scenario: per equipped target, duration_s / interval_s + 1.
double scenario_adsb_report_bound(const Scenario& scenario);

// read_scenario_yaml refuses a scenario whose bound (either bound) is above this: its plots
// (about 64 bytes each) would not fit in memory, and a run would end killed
// rather than with a message.
inline constexpr double kMaxScenarioPlots = 2e7;

// The reader's other limits on sizes: duration_s at most this ...
inline constexpr double kMaxScenarioDuration_s = 1e9;
// ... and every radar's scan_period_s at least this (scan_phase_s must be in
// [0, scan_period_s)), so that the simulator's scan counts fit in integers.
inline constexpr double kMinScenarioScanPeriod_s = 1e-3;
// ... and an ADS-B fault at most this far (metres) on each axis.
inline constexpr double kMaxAdsbFault_m = 1e6;

}  // namespace radbias::io
