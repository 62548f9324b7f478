// Fuzzes the scenario YAML reader (core/io/src/scenario_yaml.cpp) and, for
// the scenarios it accepts that are small enough, the simulator. Any input
// must either be read or fail with a message naming the file; a scenario the
// reader accepts must simulate without crashing, undefined behaviour or a
// runaway allocation, into time-ordered plots of its own radars and targets
// inside [0, duration_s).
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <set>
#include <string>

#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

// The simulation runs only below this bound of plots, to keep each
// execution in milliseconds (the reader's own limit is far larger).
constexpr double kMaxSimulatedPlots = 20000;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // read_scenario_yaml reads a file; one per process (libFuzzer's -jobs).
  static const std::string path =
      "/tmp/radbias_fuzz_scenario_" + std::to_string(::getpid()) + ".yaml";
  {
    std::FILE* file = std::fopen(path.c_str(), "wb");
    check(file != nullptr);
    check(std::fwrite(data, 1, size, file) == size);
    check(std::fclose(file) == 0);
  }
  const auto result = radbias::io::read_scenario_yaml(path);
  ::unlink(path.c_str());
  if (!result) {
    check(result.error().rfind(path, 0) == 0);
    return 0;
  }
  const radbias::Scenario& scenario = *result;
  check(scenario.duration_s > 0.0 && scenario.duration_s <= radbias::io::kMaxScenarioDuration_s);
  check(!scenario.radars.empty() && !scenario.targets.empty());
  check(radbias::io::scenario_plot_bound(scenario) <= radbias::io::kMaxScenarioPlots);
  std::set<std::uint16_t> radar_ids;
  for (const radbias::SimulatedRadar& radar : scenario.radars) {
    radar_ids.insert(radar.radar.id);
    check(radar.radar.scan_period_s >= radbias::io::kMinScenarioScanPeriod_s);
    check(radar.scan_phase_s >= 0.0 && radar.scan_phase_s < radar.radar.scan_period_s);
  }
  std::set<std::uint32_t> target_ids;
  for (const radbias::SimulatedTarget& target : scenario.targets) {
    check(target.waypoints.size() >= 2 && target.speed_mps > 0.0);
    target_ids.insert(target.id);
  }
  check(radar_ids.size() == scenario.radars.size());
  check(target_ids.size() == scenario.targets.size());

  if (!(radbias::io::scenario_plot_bound(scenario) <= kMaxSimulatedPlots)) return 0;
  const auto plots = radbias::simulate(scenario, scenario.seed);
  check(plots.size() <= radbias::io::scenario_plot_bound(scenario));
  double previous_time_s = 0.0;
  for (const radbias::SimulatedPlot& simulated : plots) {
    const radbias::Plot& plot = simulated.plot;
    check(plot.time_s >= previous_time_s && plot.time_s < scenario.duration_s);
    check(radar_ids.count(plot.radar_id) == 1 && target_ids.count(plot.target_id) == 1);
    check(std::isfinite(simulated.truth.range_m) && std::isfinite(simulated.truth.azimuth_rad) &&
          std::isfinite(simulated.truth.elevation_rad));
    previous_time_s = plot.time_s;
  }
  return 0;
}
