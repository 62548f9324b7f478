// The scenario and the base simulation of radbias-throughput (traffic.h).
#include "traffic.h"

#include <chrono>
#include <iostream>
#include <random>
#include <string>

#include "run_control.h"

namespace radbias::tools::throughput {

radbias::Scenario make_scenario(const Args& args) {
  constexpr double kEarthRadiusM = 6'371'000.0;
  const double centre_lat_rad = radbias::deg_to_rad(45.0);
  const double centre_lon_rad = radbias::deg_to_rad(16.8);
  auto offset = [&](double east_m, double north_m) {
    return radbias::Waypoint{centre_lat_rad + north_m / kEarthRadiusM,
                             centre_lon_rad + east_m / (kEarthRadiusM * std::cos(centre_lat_rad))};
  };
  std::mt19937_64 random(args.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  radbias::Scenario scenario;
  scenario.name = "throughput";
  scenario.duration_s = args.base_duration_s;
  scenario.seed = args.seed;
  for (int i = 0; i < args.radars; ++i) {
    const double angle_rad = 2.0 * radbias::kPi * i / args.radars;
    const radbias::Waypoint site = offset(60e3 * std::sin(angle_rad), 60e3 * std::cos(angle_rad));
    radbias::SimulatedRadar radar;
    radar.radar.id = static_cast<std::uint16_t>(i + 1);
    radar.radar.name = "radar-" + std::to_string(i + 1);
    radar.radar.site = {site.latitude_rad, site.longitude_rad, 100.0};
    radar.radar.noise = {100.0, 0.0087, 0.0087};
    radar.radar.scan_period_s = args.scan_period_s;
    radar.scan_phase_s = args.scan_period_s * unit(random);
    radar.max_range_m = 400e3;
    radar.min_elevation_rad = 0.0;
    radar.bias = {500.0 + 1000.0 * unit(random), 0.002 + 0.004 * unit(random),
                  0.005 + 0.01 * unit(random), 0.0};
    scenario.radars.push_back(radar);
  }
  for (int i = 0; i < args.targets; ++i) {
    radbias::SimulatedTarget target;
    target.id = static_cast<std::uint32_t>(i + 1);
    target.speed_mps = 200.0 + 80.0 * unit(random);
    target.altitude_m = 6000.0 + 5000.0 * unit(random);
    const double heading_rad = 2.0 * radbias::kPi * unit(random);
    const double half_m = 0.5 * target.speed_mps * args.base_duration_s * 1.05;
    const double east_m = 80e3 * (unit(random) - 0.5);
    const double north_m = 80e3 * (unit(random) - 0.5);
    target.waypoints = {
        offset(east_m - half_m * std::sin(heading_rad), north_m - half_m * std::cos(heading_rad)),
        offset(east_m + half_m * std::sin(heading_rad), north_m + half_m * std::cos(heading_rad))};
    scenario.targets.push_back(target);
  }
  return scenario;
}

std::optional<PlotSource> simulate_traffic(const Args& args, const radbias::Scenario& scenario) {
  const Clock::time_point start = Clock::now();
  std::vector<radbias::Plot> base;
  for (const radbias::SimulatedPlot& p : radbias::simulate(scenario, args.seed)) {
    base.push_back(p.plot);
  }
  if (base.empty()) return std::nullopt;
  std::cerr << "radbias-throughput: simulated " << base.size() << " plots of " << args.radars
            << " radars and " << args.targets << " targets over " << args.base_duration_s << " s ("
            << std::lround(static_cast<double>(base.size()) / args.base_duration_s)
            << " plots per measurement second) in "
            << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
  return PlotSource(std::move(base), args.base_duration_s);
}

}  // namespace radbias::tools::throughput
