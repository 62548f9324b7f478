// Tests of the simulator (core/src/simulator.cpp) and of the scenario reader
// and shipped scenarios that feed it.
#include "radbias/simulator.h"

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "radbias/bound.h"
#include "radbias/estimator.h"
#include "radbias/geodesy.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/measurement.h"

namespace radbias {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

double wrap_difference(double angle_rad) { return wrap_azimuth(angle_rad + kPi) - kPi; }

SimulatedRadar make_radar(std::uint16_t id, double lat_deg, double lon_deg, double scan_phase_s,
                          const RadarBias& bias) {
  SimulatedRadar radar;
  radar.radar.id = id;
  radar.radar.name = "radar" + std::to_string(id);
  radar.radar.site = {deg_to_rad(lat_deg), deg_to_rad(lon_deg), 120.0};
  // Different sigmas per component, so that a swap of two would show.
  radar.radar.noise = {80.0, 0.002, 0.005};
  radar.radar.scan_period_s = 2.0;
  radar.bias = bias;
  radar.scan_phase_s = scan_phase_s;
  radar.max_range_m = 250000.0;
  radar.min_elevation_rad = 0.0;
  return radar;
}

SimulatedTarget make_target(std::uint32_t id, double speed_mps, double altitude_m,
                            const std::vector<std::pair<double, double>>& waypoints_deg,
                            double start_time_s = 0.0) {
  SimulatedTarget target;
  target.id = id;
  target.speed_mps = speed_mps;
  target.altitude_m = altitude_m;
  target.start_time_s = start_time_s;
  for (const auto& [lat_deg, lon_deg] : waypoints_deg) {
    target.waypoints.push_back({deg_to_rad(lat_deg), deg_to_rad(lon_deg)});
  }
  return target;
}

// Two radars 126 km apart and three targets over them for 600 s.
Scenario test_scenario() {
  Scenario scenario;
  scenario.name = "test";
  scenario.duration_s = 600.0;
  scenario.seed = 7;
  scenario.radars.push_back(make_radar(1, 45.0, 16.0, 0.0, {1000.0, 0.005, 0.0087, 0.0}));
  scenario.radars.push_back(make_radar(2, 45.0, 17.6, 0.7, {-400.0, -0.002, 0.014, 0.003}));
  scenario.targets.push_back(make_target(11, 250.0, 6000.0, {{45.0, 15.5}, {45.0, 18.0}}));
  scenario.targets.push_back(make_target(12, 220.0, 9000.0, {{45.9, 16.8}, {44.2, 16.8}}));
  scenario.targets.push_back(
      make_target(13, 260.0, 4000.0, {{44.4, 15.8}, {45.2, 16.6}, {45.6, 17.9}}, 30.0));
  return scenario;
}

const SimulatedRadar& radar_of(const Scenario& scenario, std::uint16_t id) {
  for (const SimulatedRadar& radar : scenario.radars) {
    if (radar.radar.id == id) return radar;
  }
  throw std::out_of_range("no radar " + std::to_string(id));
}

const SimulatedTarget& target_of(const Scenario& scenario, std::uint32_t id) {
  for (const SimulatedTarget& target : scenario.targets) {
    if (target.id == id) return target;
  }
  throw std::out_of_range("no target " + std::to_string(id));
}

// The plot times of each (radar, target) pair, in order.
std::map<std::pair<std::uint16_t, std::uint32_t>, std::vector<double>> times_by_pair(
    const std::vector<SimulatedPlot>& plots) {
  std::map<std::pair<std::uint16_t, std::uint32_t>, std::vector<double>> times;
  for (const SimulatedPlot& p : plots)
    times[{p.plot.radar_id, p.plot.target_id}].push_back(p.plot.time_s);
  return times;
}

// Sample mean and standard deviation.
struct Moments {
  double mean = 0.0;
  double std = 0.0;
  std::size_t count = 0;
};

Moments moments(const std::vector<double>& values) {
  Moments m;
  m.count = values.size();
  for (double v : values) m.mean += v;
  m.mean /= static_cast<double>(values.size());
  double sum_squares = 0.0;
  for (double v : values) sum_squares += (v - m.mean) * (v - m.mean);
  m.std = std::sqrt(sum_squares / static_cast<double>(values.size() - 1));
  return m;
}

// Residuals measured - apply_bias(truth) per component, of one radar, over
// several seeds.
struct Residuals {
  std::vector<double> range_m, elevation_rad, azimuth_rad;
};

Residuals residuals_of(const Scenario& scenario, std::uint16_t radar_id, int seeds) {
  Residuals residuals;
  const RadarBias& bias = radar_of(scenario, radar_id).bias;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const SimulatedPlot& p : simulate(scenario, static_cast<std::uint64_t>(seed))) {
      if (p.plot.radar_id != radar_id) continue;
      const Polar expected = apply_bias(p.truth, bias);
      residuals.range_m.push_back(p.plot.measurement.range_m - expected.range_m);
      residuals.elevation_rad.push_back(p.plot.measurement.elevation_rad - expected.elevation_rad);
      residuals.azimuth_rad.push_back(
          wrap_difference(p.plot.measurement.azimuth_rad - expected.azimuth_rad));
    }
  }
  return residuals;
}

// Checks that values are a sample of N(0, sigma^2): mean within 5 standard
// errors of 0, std within 5 standard errors of sigma, and the share within
// one sigma within 5 standard errors of 68.27 % (catches a non-Gaussian shape
// with the right variance, e.g. uniform noise).
void expect_normal_sample(const std::vector<double>& values, double sigma,
                          const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_GT(values.size(), 2000u);
  const Moments m = moments(values);
  const auto n = static_cast<double>(m.count);
  EXPECT_NEAR(m.mean, 0.0, 5.0 * sigma / std::sqrt(n));
  EXPECT_NEAR(m.std, sigma, 5.0 * sigma / std::sqrt(2.0 * n));
  double within = 0.0;
  for (double v : values) within += std::abs(v) <= sigma ? 1.0 : 0.0;
  const double p = 0.682689492;
  EXPECT_NEAR(within / n, p, 5.0 * std::sqrt(p * (1.0 - p) / n));
}

double correlation(const std::vector<double>& x, const std::vector<double>& y) {
  const Moments mx = moments(x);
  const Moments my = moments(y);
  double sum = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += (x[i] - mx.mean) * (y[i] - my.mean);
  return sum / static_cast<double>(x.size() - 1) / (mx.std * my.std);
}

TEST(SimulatorTest, NoiseResidualsAreGaussianWithTheConfiguredSigmas) {
  const Scenario scenario = test_scenario();
  for (const SimulatedRadar& radar : scenario.radars) {
    const Residuals r = residuals_of(scenario, radar.radar.id, 4);
    const std::string name = "radar " + std::to_string(radar.radar.id);
    expect_normal_sample(r.range_m, radar.radar.noise.sigma_range_m, name + " range");
    expect_normal_sample(r.elevation_rad, radar.radar.noise.sigma_elevation_rad,
                         name + " elevation");
    expect_normal_sample(r.azimuth_rad, radar.radar.noise.sigma_azimuth_rad, name + " azimuth");
    // Independent components.
    const double limit = 5.0 / std::sqrt(static_cast<double>(r.range_m.size()));
    EXPECT_LT(std::abs(correlation(r.range_m, r.elevation_rad)), limit);
    EXPECT_LT(std::abs(correlation(r.range_m, r.azimuth_rad)), limit);
    EXPECT_LT(std::abs(correlation(r.elevation_rad, r.azimuth_rad)), limit);
  }
}

TEST(SimulatorTest, NoiseIsWhiteAlongATrackAndAcrossPairs) {
  // Consecutive plots of one (radar, target) must not share noise.
  const Scenario scenario = test_scenario();
  std::map<std::pair<std::uint16_t, std::uint32_t>, std::vector<double>> range_noise_m;
  for (int seed = 1; seed <= 3; ++seed) {
    for (const SimulatedPlot& p : simulate(scenario, static_cast<std::uint64_t>(seed))) {
      const Polar expected = apply_bias(p.truth, radar_of(scenario, p.plot.radar_id).bias);
      range_noise_m[{p.plot.radar_id, p.plot.target_id}].push_back(p.plot.measurement.range_m -
                                                                   expected.range_m);
    }
  }
  std::vector<double> now;
  std::vector<double> next;
  for (const auto& [pair, noise] : range_noise_m) {
    for (std::size_t i = 0; i + 1 < noise.size(); ++i) {
      now.push_back(noise[i]);
      next.push_back(noise[i + 1]);
    }
  }
  ASSERT_GT(now.size(), 2000u);
  EXPECT_LT(std::abs(correlation(now, next)), 5.0 / std::sqrt(static_cast<double>(now.size())));

  // Nor may two pairs share a stream: the i-th plots of any two (radar,
  // target) pairs have uncorrelated noise.
  std::vector<double> first;
  std::vector<double> second;
  for (auto a = range_noise_m.begin(); a != range_noise_m.end(); ++a) {
    for (auto b = std::next(a); b != range_noise_m.end(); ++b) {
      const auto n = static_cast<std::ptrdiff_t>(std::min(a->second.size(), b->second.size()));
      first.insert(first.end(), a->second.begin(), a->second.begin() + n);
      second.insert(second.end(), b->second.begin(), b->second.begin() + n);
    }
  }
  ASSERT_GT(first.size(), 2000u);
  EXPECT_LT(std::abs(correlation(first, second)),
            5.0 / std::sqrt(static_cast<double>(first.size())));
}

TEST(SimulatorTest, BiasesAreApplied) {
  Scenario scenario = test_scenario();
  // Without noise the bias model must hold exactly.
  Scenario noiseless = scenario;
  for (SimulatedRadar& radar : noiseless.radars) radar.radar.noise = {0.0, 0.0, 0.0};
  for (const SimulatedPlot& p : simulate(noiseless, 1)) {
    const RadarBias& bias = radar_of(noiseless, p.plot.radar_id).bias;
    EXPECT_NEAR(p.plot.measurement.range_m,
                p.truth.range_m + bias.range_offset_m + bias.range_gain * p.truth.range_m, 1e-6);
    EXPECT_NEAR(wrap_difference(p.plot.measurement.azimuth_rad - p.truth.azimuth_rad),
                bias.azimuth_offset_rad, 1e-12);
    EXPECT_NEAR(p.plot.measurement.elevation_rad - p.truth.elevation_rad, bias.elevation_offset_rad,
                1e-12);
  }

  // With noise: a straight-line fit of measured - true range against the true
  // range recovers drb (intercept) and drg (slope); mean angle differences
  // recover da and de.
  for (const SimulatedRadar& radar : scenario.radars) {
    SCOPED_TRACE("radar " + std::to_string(radar.radar.id));
    std::vector<double> range_m, range_error_m, azimuth_error_rad, elevation_error_rad;
    for (int seed = 1; seed <= 3; ++seed) {
      for (const SimulatedPlot& p : simulate(scenario, static_cast<std::uint64_t>(seed))) {
        if (p.plot.radar_id != radar.radar.id) continue;
        range_m.push_back(p.truth.range_m);
        range_error_m.push_back(p.plot.measurement.range_m - p.truth.range_m);
        azimuth_error_rad.push_back(
            wrap_difference(p.plot.measurement.azimuth_rad - p.truth.azimuth_rad));
        elevation_error_rad.push_back(p.plot.measurement.elevation_rad - p.truth.elevation_rad);
      }
    }
    const Moments r = moments(range_m);
    const Moments e = moments(range_error_m);
    double covariance = 0.0;
    for (std::size_t i = 0; i < range_m.size(); ++i) {
      covariance += (range_m[i] - r.mean) * (range_error_m[i] - e.mean);
    }
    covariance /= static_cast<double>(range_m.size() - 1);
    const double slope = covariance / (r.std * r.std);
    const double intercept_m = e.mean - slope * r.mean;
    const auto n = static_cast<double>(range_m.size());
    const double sigma_r = radar.radar.noise.sigma_range_m;
    const double slope_std = sigma_r / (std::sqrt(n) * r.std);
    EXPECT_NEAR(slope, radar.bias.range_gain, 5.0 * slope_std);
    EXPECT_NEAR(intercept_m, radar.bias.range_offset_m,
                5.0 * sigma_r * std::sqrt(1.0 / n + r.mean * r.mean / (n * r.std * r.std)));
    EXPECT_NEAR(moments(azimuth_error_rad).mean, radar.bias.azimuth_offset_rad,
                5.0 * radar.radar.noise.sigma_azimuth_rad / std::sqrt(n));
    EXPECT_NEAR(moments(elevation_error_rad).mean, radar.bias.elevation_offset_rad,
                5.0 * radar.radar.noise.sigma_elevation_rad / std::sqrt(n));
  }
}

TEST(SimulatorTest, ABiasDriftIsAppliedAtEachPlotsTime) {
  Scenario noiseless = test_scenario();
  for (SimulatedRadar& radar : noiseless.radars) {
    radar.radar.noise = {0.0, 0.0, 0.0};
    radar.drift_per_hour = {36.0, 1e-4, 3.6e-3, -1.8e-3};  // per second: 0.01 m, ...
  }
  int plots = 0;
  for (const SimulatedPlot& p : simulate(noiseless, 1)) {
    const SimulatedRadar& radar = radar_of(noiseless, p.plot.radar_id);
    const double hours = p.plot.time_s / 3600.0;
    const RadarBias at = bias_at(radar, p.plot.time_s);
    EXPECT_DOUBLE_EQ(at.range_offset_m, radar.bias.range_offset_m + 36.0 * hours);
    EXPECT_DOUBLE_EQ(at.azimuth_offset_rad, radar.bias.azimuth_offset_rad + 3.6e-3 * hours);
    EXPECT_NEAR(p.plot.measurement.range_m,
                p.truth.range_m + at.range_offset_m + at.range_gain * p.truth.range_m, 1e-6);
    EXPECT_NEAR(wrap_difference(p.plot.measurement.azimuth_rad - p.truth.azimuth_rad),
                at.azimuth_offset_rad, 1e-12);
    EXPECT_NEAR(p.plot.measurement.elevation_rad - p.truth.elevation_rad, at.elevation_offset_rad,
                1e-12);
    ++plots;
  }
  EXPECT_GT(plots, 100);
}

TEST(SimulatorTest, TruthIsTheRadarsViewOfTheTarget) {
  const Scenario scenario = test_scenario();
  const std::vector<SimulatedPlot> plots = simulate(scenario, 3);
  ASSERT_FALSE(plots.empty());
  for (const SimulatedPlot& p : plots) {
    Eigen::Vector3d position_m;
    ASSERT_TRUE(
        target_position_ecef(target_of(scenario, p.plot.target_id), p.plot.time_s, &position_m));
    const Polar truth = RadarModel(radar_of(scenario, p.plot.radar_id).radar).measure(position_m);
    EXPECT_NEAR(p.truth.range_m, truth.range_m, 1e-6);
    EXPECT_NEAR(p.truth.elevation_rad, truth.elevation_rad, 1e-12);
    EXPECT_NEAR(wrap_difference(p.truth.azimuth_rad - truth.azimuth_rad), 0.0, 1e-12);
  }
}

// At every plot the beam, at 2 pi frac((t - phase) / T), points at the true
// azimuth; consecutive plots of a pair are on consecutive passes of the beam
// over the target: t2 - t1 = T (1 + (a2 - a1) / (2 pi)), with the azimuth
// step a2 - a1 wrapped to [-pi, pi). A lost pass adds T, a doubled one
// makes a gap of nearly 0.
void expect_scan_timing(const Scenario& scenario, const std::vector<SimulatedPlot>& plots) {
  for (const SimulatedPlot& p : plots) {
    const SimulatedRadar& radar = radar_of(scenario, p.plot.radar_id);
    const double turns = (p.plot.time_s - radar.scan_phase_s) / radar.radar.scan_period_s;
    const double beam_rad = kTwoPi * (turns - std::floor(turns));
    EXPECT_NEAR(wrap_difference(beam_rad - p.truth.azimuth_rad), 0.0, 1e-6)
        << "radar " << p.plot.radar_id << " target " << p.plot.target_id << " t " << p.plot.time_s;
  }
  std::map<std::pair<std::uint16_t, std::uint32_t>, const SimulatedPlot*> previous;
  for (const SimulatedPlot& p : plots) {
    const std::pair<std::uint16_t, std::uint32_t> pair{p.plot.radar_id, p.plot.target_id};
    const SimulatedPlot* before = previous[pair];
    previous[pair] = &p;
    if (before == nullptr) continue;
    const double period_s = radar_of(scenario, pair.first).radar.scan_period_s;
    const double step_rad = wrap_difference(p.truth.azimuth_rad - before->truth.azimuth_rad);
    EXPECT_NEAR(p.plot.time_s - before->plot.time_s, period_s * (1.0 + step_rad / kTwoPi), 1e-6)
        << "radar " << pair.first << " target " << pair.second << " t " << before->plot.time_s;
  }
}

TEST(SimulatorTest, PlotsAreTakenWhenTheBeamPassesTheTarget) {
  const Scenario scenario = test_scenario();
  expect_scan_timing(scenario, simulate(scenario, 1));
}

TEST(SimulatorTest, NoPlotIsLostOrDoubledWhenTheTargetCrossesNorth) {
  // Targets 30 km north of the radar crossing its north line both ways, and
  // one crossing south; a per-revolution search that ignores the wrap at north
  // loses a plot (gap of 2 T) or doubles one (gap of ~0) at the crossing.
  Scenario scenario;
  scenario.duration_s = 400.0;
  scenario.radars.push_back(make_radar(1, 45.0, 16.0, 0.3, {0.0, 0.0, 0.0, 0.0}));
  scenario.targets.push_back(make_target(1, 250.0, 6000.0, {{45.27, 15.6}, {45.27, 16.4}}));
  scenario.targets.push_back(make_target(2, 250.0, 6000.0, {{45.27, 16.4}, {45.27, 15.6}}));
  scenario.targets.push_back(make_target(3, 250.0, 6000.0, {{44.73, 16.4}, {44.73, 15.6}}));
  // Fast and close: a large azimuth rate at the crossing (5 km north).
  scenario.targets.push_back(make_target(4, 300.0, 3000.0, {{45.045, 15.9}, {45.045, 16.1}}));
  const std::vector<SimulatedPlot> plots = simulate(scenario, 1);
  expect_scan_timing(scenario, plots);
  const auto times = times_by_pair(plots);
  for (const SimulatedTarget& target : scenario.targets) {
    SCOPED_TRACE("target " + std::to_string(target.id));
    Eigen::Vector3d ignored;
    double arrival_s = 0.0;
    while (target_position_ecef(target, arrival_s, &ignored)) arrival_s += 0.01;
    const std::vector<double>& t = times.at({1, target.id});
    // One plot per scan over the flight, the first and last within a scan of
    // its ends.
    EXPECT_LT(t.front(), 2.1);
    EXPECT_GT(t.back(), arrival_s - 2.1);
    EXPECT_NEAR(static_cast<double>(t.size()), arrival_s / 2.0, 1.5);
  }
}

TEST(SimulatorTest, PlotsStayInsideCoverage) {
  Scenario scenario = test_scenario();
  scenario.radars[0].max_range_m = 60000.0;
  scenario.radars[1].min_elevation_rad = deg_to_rad(3.0);
  const std::vector<SimulatedPlot> plots = simulate(scenario, 1);
  std::map<std::uint16_t, int> count;
  for (const SimulatedPlot& p : plots) {
    const SimulatedRadar& radar = radar_of(scenario, p.plot.radar_id);
    EXPECT_LE(p.truth.range_m, radar.max_range_m);
    EXPECT_GE(p.truth.elevation_rad, radar.min_elevation_rad);
    ++count[p.plot.radar_id];
  }
  // Both radars still see part of the traffic, so the limits cut, not empty.
  EXPECT_GT(count[1], 50);
  EXPECT_GT(count[2], 50);
  // And they do cut: the full-coverage run has more plots of each radar.
  std::map<std::uint16_t, int> full_count;
  for (const SimulatedPlot& p : simulate(test_scenario(), 1)) ++full_count[p.plot.radar_id];
  EXPECT_GT(full_count[1], count[1] + 50);
  EXPECT_GT(full_count[2], count[2] + 50);
}

TEST(SimulatorTest, TargetOutOfCoverageGetsNoPlots) {
  Scenario scenario;
  scenario.duration_s = 600.0;
  scenario.radars.push_back(make_radar(1, 45.0, 16.0, 0.0, {}));
  // 330 km north: beyond max_range.
  scenario.targets.push_back(make_target(1, 250.0, 10000.0, {{48.0, 15.5}, {48.0, 16.5}}));
  // 110 km east at 200 m: within range but below the horizon.
  scenario.targets.push_back(make_target(2, 150.0, 200.0, {{44.8, 17.4}, {45.2, 17.4}}));
  // Control: a target that is seen.
  scenario.targets.push_back(make_target(3, 250.0, 6000.0, {{45.2, 15.5}, {45.2, 16.5}}));
  std::set<std::uint32_t> seen;
  for (const SimulatedPlot& p : simulate(scenario, 1)) seen.insert(p.plot.target_id);
  EXPECT_EQ(seen, std::set<std::uint32_t>{3});
}

// The scenario reader refuses such a radar; one built in code sees nothing
// (scan counts past 2^53) instead of overflowing a conversion, and the other
// radar's plots are unchanged.
TEST(SimulatorTest, AnAbsurdScanPhaseGivesThatRadarNoPlots) {
  Scenario scenario;
  scenario.duration_s = 600.0;
  scenario.radars.push_back(make_radar(1, 45.0, 16.0, 0.0, {}));
  scenario.radars.push_back(make_radar(2, 45.2, 16.2, 0.0, {}));
  scenario.targets.push_back(make_target(1, 250.0, 6000.0, {{45.2, 15.5}, {45.2, 16.5}}));
  const std::vector<SimulatedPlot> sane = simulate(scenario, 1);
  scenario.radars[1].scan_phase_s = 1e300;
  const std::vector<SimulatedPlot> absurd = simulate(scenario, 1);
  std::vector<Plot> radar_1;
  for (const SimulatedPlot& p : sane) {
    if (p.plot.radar_id == 1) radar_1.push_back(p.plot);
  }
  ASSERT_FALSE(radar_1.empty());
  ASSERT_LT(radar_1.size(), sane.size());  // radar 2 saw the target before
  ASSERT_EQ(absurd.size(), radar_1.size());
  for (std::size_t i = 0; i < absurd.size(); ++i) {
    EXPECT_EQ(absurd[i].plot.radar_id, 1);
    EXPECT_EQ(absurd[i].plot.time_s, radar_1[i].time_s);
  }
}

TEST(SimulatorTest, SameSeedSamePlotsOtherSeedOtherNoise) {
  const Scenario scenario = test_scenario();
  const std::vector<SimulatedPlot> a = simulate(scenario, 42);
  const std::vector<SimulatedPlot> b = simulate(scenario, 42);
  const std::vector<SimulatedPlot> c = simulate(scenario, 43);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());  // the seed changes noise, not timing
  std::size_t range_differs = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].plot.time_s, b[i].plot.time_s);
    EXPECT_EQ(a[i].plot.radar_id, b[i].plot.radar_id);
    EXPECT_EQ(a[i].plot.target_id, b[i].plot.target_id);
    EXPECT_EQ(a[i].plot.measurement.range_m, b[i].plot.measurement.range_m);
    EXPECT_EQ(a[i].plot.measurement.elevation_rad, b[i].plot.measurement.elevation_rad);
    EXPECT_EQ(a[i].plot.measurement.azimuth_rad, b[i].plot.measurement.azimuth_rad);
    EXPECT_EQ(a[i].plot.time_s, c[i].plot.time_s);
    if (a[i].plot.measurement.range_m != c[i].plot.measurement.range_m) ++range_differs;
  }
  EXPECT_EQ(range_differs, a.size());
}

TEST(SimulatorTest, AddingATargetLeavesTheOtherPlotsUnchanged) {
  // Each (radar, target) pair has its own random stream.
  const Scenario scenario = test_scenario();
  Scenario larger = scenario;
  larger.targets.insert(larger.targets.begin(),
                        make_target(99, 240.0, 7000.0, {{45.5, 15.8}, {44.5, 17.5}}));
  std::vector<SimulatedPlot> without_new;
  for (const SimulatedPlot& p : simulate(larger, 5)) {
    if (p.plot.target_id != 99) without_new.push_back(p);
  }
  const std::vector<SimulatedPlot> original = simulate(scenario, 5);
  ASSERT_EQ(without_new.size(), original.size());
  for (std::size_t i = 0; i < original.size(); ++i) {
    EXPECT_EQ(without_new[i].plot.measurement.range_m, original[i].plot.measurement.range_m);
    EXPECT_EQ(without_new[i].plot.measurement.azimuth_rad,
              original[i].plot.measurement.azimuth_rad);
  }
}

TEST(SimulatorTest, GoldenValuesPinTheRandomStream) {
  // Recorded data sets must stay reproducible: the stream (mt19937_64 seeded
  // by splitmix64 of seed, radar id and target id; Marsaglia polar normals;
  // draws range, elevation, azimuth) is part of the contract. If this fails
  // after an intended change of the stream, say so where the change is noted.
  Scenario scenario;
  scenario.duration_s = 10.0;
  scenario.radars.push_back(make_radar(1, 45.0, 16.0, 0.0, {}));
  scenario.targets.push_back(make_target(1, 250.0, 6000.0, {{45.2, 15.5}, {45.2, 16.5}}));
  const std::vector<SimulatedPlot> plots = simulate(scenario, 1);
  ASSERT_GE(plots.size(), 2u);
  const Polar noise0{
      plots[0].plot.measurement.range_m - plots[0].truth.range_m,
      plots[0].plot.measurement.elevation_rad - plots[0].truth.elevation_rad,
      wrap_difference(plots[0].plot.measurement.azimuth_rad - plots[0].truth.azimuth_rad)};
  const Polar noise1{
      plots[1].plot.measurement.range_m - plots[1].truth.range_m,
      plots[1].plot.measurement.elevation_rad - plots[1].truth.elevation_rad,
      wrap_difference(plots[1].plot.measurement.azimuth_rad - plots[1].truth.azimuth_rad)};
  EXPECT_NEAR(noise0.range_m, 40.066448462457629, 1e-6);
  EXPECT_NEAR(noise0.elevation_rad, 0.00060038076712412569, 1e-12);
  EXPECT_NEAR(noise0.azimuth_rad, 0.0049070300654285859, 1e-12);
  EXPECT_NEAR(noise1.range_m, -15.126958457767614, 1e-6);
}

// The geometry a fly-by turn must have (standard gravity, the turn rate
// omega = g tan(bank) / v): radius R = v / omega, tangent distance
// d = R tan(|dpsi| / 2) taken from each leg, arc length R |dpsi|.
struct TurnGeometry {
  double leg_in_m = 0.0;    // length of the incoming leg's geodesic
  double leg_out_m = 0.0;   // length of the outgoing leg's geodesic
  double change_rad = 0.0;  // signed heading change at the waypoint, > 0 clockwise
  double radius_m = 0.0;
  double tangent_m = 0.0;
  double entry_s = 0.0;  // time at which the turn starts
  double exit_s = 0.0;   // and ends
};

constexpr double kGravity_mps2 = 9.80665;

TurnGeometry turn_geometry(const SimulatedTarget& target) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  const Waypoint& a = target.waypoints[0];
  const Waypoint& w = target.waypoints[1];
  const Waypoint& b = target.waypoints[2];
  TurnGeometry g;
  double azimuth_a_deg = 0.0;
  double azimuth_in_deg = 0.0;
  double azimuth_out_deg = 0.0;
  double azimuth_b_deg = 0.0;
  wgs84.Inverse(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad), rad_to_deg(w.latitude_rad),
                rad_to_deg(w.longitude_rad), g.leg_in_m, azimuth_a_deg, azimuth_in_deg);
  wgs84.Inverse(rad_to_deg(w.latitude_rad), rad_to_deg(w.longitude_rad), rad_to_deg(b.latitude_rad),
                rad_to_deg(b.longitude_rad), g.leg_out_m, azimuth_out_deg, azimuth_b_deg);
  g.change_rad = wrap_difference(deg_to_rad(azimuth_out_deg - azimuth_in_deg));
  g.radius_m = target.speed_mps * target.speed_mps / (kGravity_mps2 * std::tan(target.bank_rad));
  g.tangent_m = g.radius_m * std::tan(std::abs(g.change_rad) / 2.0);
  g.entry_s = target.start_time_s + (g.leg_in_m - g.tangent_m) / target.speed_mps;
  g.exit_s = g.entry_s + g.radius_m * std::abs(g.change_rad) / target.speed_mps;
  return g;
}

// The last instant at which the target flies, by bisection (to 1e-7 s).
double arrival_time_s(const SimulatedTarget& target) {
  double flying_s = target.start_time_s;
  double landed_s = flying_s + 1.0;
  while (target_position_ecef(target, landed_s, nullptr)) landed_s += 1000.0;
  while (landed_s - flying_s > 1e-7) {
    const double middle_s = 0.5 * (flying_s + landed_s);
    (target_position_ecef(target, middle_s, nullptr) ? flying_s : landed_s) = middle_s;
  }
  return flying_s;
}

// The start time plus the shortened legs and the arc at the speed.
double expected_arrival_s(const SimulatedTarget& target, const TurnGeometry& g) {
  return target.start_time_s +
         (g.leg_in_m + g.leg_out_m - 2.0 * g.tangent_m + g.radius_m * std::abs(g.change_rad)) /
             target.speed_mps;
}

Eigen::Vector3d position_at(const SimulatedTarget& target, double time_s) {
  Eigen::Vector3d position_m;
  EXPECT_TRUE(target_position_ecef(target, time_s, &position_m)) << "t " << time_s;
  return position_m;
}

// The heading (rad, clockwise from north) of the velocity at time_s in one
// fixed ENU frame, so that a circle turns it at a constant rate and a
// geodesic near the frame's origin keeps it constant.
double heading_in(const SiteFrame& frame, const SimulatedTarget& target, double time_s) {
  const Eigen::Vector3d velocity =
      frame.enu_to_ecef().transpose() *
      (position_at(target, time_s + 0.05) - position_at(target, time_s - 0.05));
  return std::atan2(velocity.x(), velocity.y());
}

// Turns right and left, at the default bank and steeper, fast and slow.
std::vector<SimulatedTarget> turning_targets() {
  std::vector<SimulatedTarget> targets;
  targets.push_back(
      make_target(1, 250.0, 6000.0, {{45.0, 15.0}, {45.0, 16.0}, {44.4, 16.3}}, 10.0));
  targets.push_back(make_target(2, 230.0, 8000.0, {{45.0, 15.0}, {45.5, 15.8}, {45.6, 16.9}}));
  SimulatedTarget steep = make_target(3, 150.0, 4000.0, {{45.0, 16.0}, {45.3, 16.0}, {45.2, 15.6}});
  steep.bank_rad = deg_to_rad(45.0);
  targets.push_back(steep);
  SimulatedTarget gentle =
      make_target(4, 280.0, 9000.0, {{44.0, 15.0}, {44.8, 15.5}, {45.0, 17.5}});
  gentle.bank_rad = deg_to_rad(10.0);
  targets.push_back(gentle);
  return targets;
}

TEST(SimulatorTurnTest, SpeedAndAltitudeStayConstantThroughTheTurn) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  for (const SimulatedTarget& target : turning_targets()) {
    SCOPED_TRACE("target " + std::to_string(target.id));
    const TurnGeometry g = turn_geometry(target);
    const double step_s = 0.2;
    Eigen::Vector3d previous_m = position_at(target, g.entry_s - 30.0);
    for (double time_s = g.entry_s - 30.0 + step_s; time_s < g.exit_s + 30.0; time_s += step_s) {
      const Eigen::Vector3d position_m = position_at(target, time_s);
      const GeodeticPoint point = ecef_to_geodetic(position_m);
      const GeodeticPoint before = ecef_to_geodetic(previous_m);
      EXPECT_NEAR(point.height_m, target.altitude_m, 1e-3);
      double ground_m = 0.0;
      wgs84.Inverse(rad_to_deg(before.latitude_rad), rad_to_deg(before.longitude_rad),
                    rad_to_deg(point.latitude_rad), rad_to_deg(point.longitude_rad), ground_m);
      // The chord of 0.2 s of a turn is shorter than the arc by 1e-6; the
      // tangent-plane arc is exact to about 1e-5.
      EXPECT_NEAR(ground_m / step_s, target.speed_mps, 3e-5 * target.speed_mps) << "t " << time_s;
      previous_m = position_m;
    }
  }
}

TEST(SimulatorTurnTest, TurnRateIsGTanBankOverSpeed) {
  for (const SimulatedTarget& target : turning_targets()) {
    SCOPED_TRACE("target " + std::to_string(target.id));
    const TurnGeometry g = turn_geometry(target);
    const Waypoint& w = target.waypoints[1];
    const SiteFrame frame({w.latitude_rad, w.longitude_rad, 0.0});
    const double rate_radps = kGravity_mps2 * std::tan(target.bank_rad) / target.speed_mps;
    // A realistic rate: 0.3-6 deg/s over these speeds and banks.
    EXPECT_GT(rad_to_deg(rate_radps), 0.3);
    EXPECT_LT(rad_to_deg(rate_radps), 6.0);
    const double sign = g.change_rad > 0.0 ? 1.0 : -1.0;
    // Inside the turn (away from its ends by the finite-difference step).
    for (double time_s = g.entry_s + 1.0; time_s < g.exit_s - 1.0; time_s += 2.0) {
      const double rate = wrap_difference(heading_in(frame, target, time_s + 0.5) -
                                          heading_in(frame, target, time_s - 0.5));
      EXPECT_NEAR(rate, sign * rate_radps, 2e-3 * rate_radps) << "t " << time_s;
    }
    // On the legs, before and after it, the heading does not change.
    for (double time_s : {g.entry_s - 60.0, g.entry_s - 2.0, g.exit_s + 2.0, g.exit_s + 60.0}) {
      const double rate = wrap_difference(heading_in(frame, target, time_s + 0.5) -
                                          heading_in(frame, target, time_s - 0.5));
      EXPECT_LT(std::abs(rate), 1e-3 * rate_radps) << "t " << time_s;
    }
  }
}

TEST(SimulatorTurnTest, HeadingChangeEqualsTheLegHeadingChange) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  for (const SimulatedTarget& target : turning_targets()) {
    SCOPED_TRACE("target " + std::to_string(target.id));
    const TurnGeometry g = turn_geometry(target);
    const Waypoint& w = target.waypoints[1];
    const SiteFrame frame({w.latitude_rad, w.longitude_rad, 0.0});
    // In the frame of the waypoint the legs keep the geodesic azimuths they
    // have at the waypoint.
    double distance_m = 0.0;
    double in_deg = 0.0;
    double in_end_deg = 0.0;
    double out_deg = 0.0;
    double out_end_deg = 0.0;
    const Waypoint& a = target.waypoints[0];
    const Waypoint& b = target.waypoints[2];
    wgs84.Inverse(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad),
                  rad_to_deg(w.latitude_rad), rad_to_deg(w.longitude_rad), distance_m, in_deg,
                  in_end_deg);
    wgs84.Inverse(rad_to_deg(w.latitude_rad), rad_to_deg(w.longitude_rad),
                  rad_to_deg(b.latitude_rad), rad_to_deg(b.longitude_rad), distance_m, out_deg,
                  out_end_deg);
    const double before_rad = heading_in(frame, target, g.entry_s - 5.0);
    const double after_rad = heading_in(frame, target, g.exit_s + 5.0);
    EXPECT_NEAR(wrap_difference(before_rad - deg_to_rad(in_end_deg)), 0.0, 1e-5);
    EXPECT_NEAR(wrap_difference(after_rad - deg_to_rad(out_deg)), 0.0, 1e-5);
    EXPECT_NEAR(wrap_difference(after_rad - before_rad), g.change_rad, 2e-5);
    // A turn worth the name: these paths turn by 30-130 degrees.
    EXPECT_GT(std::abs(g.change_rad), deg_to_rad(30.0));
  }
  // Right turns (clockwise, heading increasing) and left turns are both here.
  EXPECT_GT(turn_geometry(turning_targets()[0]).change_rad, 0.0);
  EXPECT_LT(turn_geometry(turning_targets()[2]).change_rad, 0.0);
}

TEST(SimulatorTurnTest, PositionIsContinuousAndTheArcIsTangentToBothLegs) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  for (const SimulatedTarget& target : turning_targets()) {
    SCOPED_TRACE("target " + std::to_string(target.id));
    const TurnGeometry g = turn_geometry(target);
    // Every millisecond across each end of the arc the target moves v * 1 ms:
    // a jump of a millimetre where leg and arc meet would show.
    for (double end_s : {g.entry_s, g.exit_s}) {
      const double step_s = 1e-3;
      Eigen::Vector3d previous_m = position_at(target, end_s - 0.05);
      for (double time_s = end_s - 0.05 + step_s; time_s < end_s + 0.05; time_s += step_s) {
        const Eigen::Vector3d position_m = position_at(target, time_s);
        EXPECT_NEAR((position_m - previous_m).norm(),
                    target.speed_mps * step_s * (1.0 + target.altitude_m / 6.371e6), 1e-3)
            << "t " << time_s;
        previous_m = position_m;
      }
    }
    // The arc starts on the incoming leg d before the waypoint and ends on the
    // outgoing leg d after it: the legs are shortened, the waypoint is flown by.
    const Waypoint& a = target.waypoints[0];
    const Waypoint& w = target.waypoints[1];
    const Waypoint& b = target.waypoints[2];
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
    wgs84
        .InverseLine(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad),
                     rad_to_deg(w.latitude_rad), rad_to_deg(w.longitude_rad))
        .Position(g.leg_in_m - g.tangent_m, latitude_deg, longitude_deg);
    const Eigen::Vector3d entry_m =
        geodetic_to_ecef({deg_to_rad(latitude_deg), deg_to_rad(longitude_deg), target.altitude_m});
    wgs84
        .InverseLine(rad_to_deg(w.latitude_rad), rad_to_deg(w.longitude_rad),
                     rad_to_deg(b.latitude_rad), rad_to_deg(b.longitude_rad))
        .Position(g.tangent_m, latitude_deg, longitude_deg);
    const Eigen::Vector3d exit_m =
        geodetic_to_ecef({deg_to_rad(latitude_deg), deg_to_rad(longitude_deg), target.altitude_m});
    EXPECT_LT((position_at(target, g.entry_s) - entry_m).norm(), 1e-3);
    // The tangent-plane arc is R |dpsi| to 1e-5: the exit time is that close.
    EXPECT_LT((position_at(target, g.exit_s) - exit_m).norm(),
              1e-5 * g.radius_m * std::abs(g.change_rad) + 1e-3);
    // Closest approach to the waypoint: R (1 / cos(dpsi / 2) - 1) on the
    // ground, larger by h / (earth radius) at altitude h.
    const Eigen::Vector3d waypoint_m =
        geodetic_to_ecef({w.latitude_rad, w.longitude_rad, target.altitude_m});
    double closest_m = 1e300;
    for (double time_s = g.entry_s; time_s <= g.exit_s; time_s += 0.05) {
      closest_m = std::min(closest_m, (position_at(target, time_s) - waypoint_m).norm());
    }
    EXPECT_NEAR(closest_m,
                g.radius_m * (1.0 / std::cos(g.change_rad / 2.0) - 1.0) *
                    (1.0 + target.altitude_m / 6.371e6),
                1e-4 * g.radius_m);
    // The flight takes the shortened legs and the arc (R |dpsi| to 1e-5).
    EXPECT_NEAR(arrival_time_s(target), expected_arrival_s(target, g),
                1e-5 * g.radius_m * std::abs(g.change_rad) / target.speed_mps + 1e-6);
  }
}

TEST(SimulatorTurnTest, TurnsAreTightenedWhenALegIsTooShortForThem) {
  // Read from a file such waypoints are an error (ScenarioReaderTest); built
  // in code, the turns are tightened so that each leg is at most consumed.
  const SimulatedTarget target =
      make_target(1, 250.0, 6000.0, {{45.0, 15.0}, {45.0, 15.1}, {44.5, 15.1}, {44.5, 15.5}});
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  double total_m = 0.0;
  for (std::size_t i = 0; i + 1 < target.waypoints.size(); ++i) {
    double leg_m = 0.0;
    const Waypoint& a = target.waypoints[i];
    const Waypoint& b = target.waypoints[i + 1];
    wgs84.Inverse(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad),
                  rad_to_deg(b.latitude_rad), rad_to_deg(b.longitude_rad), leg_m);
    total_m += leg_m;
  }
  Eigen::Vector3d previous_m = position_at(target, 0.0);
  double flown_s = 0.0;
  while (target_position_ecef(target, flown_s + 0.1, nullptr)) {
    flown_s += 0.1;
    const Eigen::Vector3d position_m = position_at(target, flown_s);
    EXPECT_NEAR((position_m - previous_m).norm(), 25.0, 0.05) << "t " << flown_s;
    previous_m = position_m;
  }
  // Shorter than the legs (it cut the corners), longer than nothing.
  EXPECT_LT(flown_s * 250.0, total_m - 1000.0);
  EXPECT_GT(flown_s * 250.0, 0.5 * total_m);
}

TEST(SimulatorTest, TargetFliesAtTheConfiguredSpeedAndAltitude) {
  const SimulatedTarget target =
      make_target(1, 230.0, 7500.0, {{45.0, 15.0}, {45.5, 15.8}, {45.1, 16.9}}, 20.0);
  const TurnGeometry g = turn_geometry(target);
  const double arrival_s = arrival_time_s(target);
  EXPECT_NEAR(arrival_s, expected_arrival_s(target, g), 1e-3);

  Eigen::Vector3d position_m;
  EXPECT_FALSE(target_position_ecef(target, 19.99, &position_m));
  EXPECT_FALSE(target_position_ecef(target, arrival_s + 0.01, &position_m));

  // At the start and the end it is at its first and last waypoints.
  const std::vector<std::tuple<double, double, double>> at_waypoints = {
      {20.0, 45.0, 15.0}, {arrival_s - 1e-9, 45.1, 16.9}};
  for (const auto& [time_s, lat_deg, lon_deg] : at_waypoints) {
    ASSERT_TRUE(target_position_ecef(target, time_s, &position_m));
    const Eigen::Vector3d expected_m =
        geodetic_to_ecef({deg_to_rad(lat_deg), deg_to_rad(lon_deg), 7500.0});
    EXPECT_LT((position_m - expected_m).norm(), 1e-3) << "t " << time_s;
  }

  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  const double earth_radius_m = 6.371e6;
  Eigen::Vector3d previous_m;
  ASSERT_TRUE(target_position_ecef(target, 21.0, &previous_m));
  for (double time_s = 22.0; time_s < arrival_s; time_s += 1.0) {
    ASSERT_TRUE(target_position_ecef(target, time_s, &position_m));
    const GeodeticPoint point = ecef_to_geodetic(position_m);
    const GeodeticPoint before = ecef_to_geodetic(previous_m);
    EXPECT_NEAR(point.height_m, 7500.0, 1e-3);
    // Ground speed along the ellipsoid is the configured speed, in the turn
    // too (where the 1 s chord is shorter than the arc by 1.5e-5).
    double ground_m = 0.0;
    wgs84.Inverse(rad_to_deg(before.latitude_rad), rad_to_deg(before.longitude_rad),
                  rad_to_deg(point.latitude_rad), rad_to_deg(point.longitude_rad), ground_m);
    EXPECT_NEAR(ground_m, 230.0, 230.0 * 3e-5) << "t " << time_s;
    // In ECEF the speed is larger by the altitude over the earth radius.
    EXPECT_NEAR((position_m - previous_m).norm(), 230.0 * (1.0 + 7500.0 / earth_radius_m),
                230.0 * 5e-4)
        << "t " << time_s;
    previous_m = position_m;
  }
}

TEST(SimulatorTest, PlotsAreSortedInsideTheRunAndTheFlight) {
  Scenario scenario = test_scenario();
  // One target already flying at t = 0, one arriving before the end.
  scenario.targets.push_back(make_target(14, 250.0, 6000.0, {{45.3, 15.6}, {44.7, 17.6}}, -200.0));
  scenario.targets.push_back(make_target(15, 250.0, 6000.0, {{45.3, 16.5}, {45.3, 17.0}}, 100.0));
  const std::vector<SimulatedPlot> plots = simulate(scenario, 1);
  ASSERT_FALSE(plots.empty());
  for (std::size_t i = 0; i + 1 < plots.size(); ++i) {
    const Plot& a = plots[i].plot;
    const Plot& b = plots[i + 1].plot;
    EXPECT_LT(std::tie(a.time_s, a.radar_id, a.target_id),
              std::tie(b.time_s, b.radar_id, b.target_id));
  }
  std::map<std::uint32_t, std::pair<double, double>> first_last;
  for (const SimulatedPlot& p : plots) {
    EXPECT_GE(p.plot.time_s, 0.0);
    EXPECT_LT(p.plot.time_s, scenario.duration_s);
    const SimulatedTarget& target = target_of(scenario, p.plot.target_id);
    EXPECT_TRUE(target_position_ecef(target, p.plot.time_s, nullptr));
    auto [it, inserted] = first_last.try_emplace(p.plot.target_id, p.plot.time_s, p.plot.time_s);
    it->second.second = p.plot.time_s;
  }
  EXPECT_LT(first_last.at(14).first, 2.0);                       // already flying at 0
  EXPECT_GE(first_last.at(13).first, 30.0);                      // starts at 30 s
  EXPECT_LT(first_last.at(15).second, 100.0 + 40000.0 / 250.0);  // 39 km leg
}

// The targets of each scenario are mostly seen by two radars at once: the
// share of 10 s bins of its flight (inside the run) in which at least two
// radars plot it.
double share_seen_by_two(const Scenario& scenario, const std::vector<SimulatedPlot>& plots,
                         const SimulatedTarget& target) {
  std::map<int, std::set<std::uint16_t>> radars_by_bin;
  for (const SimulatedPlot& p : plots) {
    if (p.plot.target_id == target.id) {
      radars_by_bin[static_cast<int>(p.plot.time_s / 10.0)].insert(p.plot.radar_id);
    }
  }
  int flying_bins = 0;
  int seen_bins = 0;
  for (int bin = 0; bin * 10.0 < scenario.duration_s; ++bin) {
    if (!target_position_ecef(target, bin * 10.0 + 5.0, nullptr)) continue;
    ++flying_bins;
    if (radars_by_bin[bin].size() >= 2) ++seen_bins;
  }
  return flying_bins == 0 ? 0.0 : static_cast<double>(seen_bins) / flying_bins;
}

void expect_usable_scenario(const std::string& file) {
  SCOPED_TRACE(file);
  const Result<Scenario> scenario =
      io::read_scenario_yaml(std::string(RADBIAS_SOURCE_DIR) + "/" + file);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<SimulatedPlot> plots = simulate(*scenario, scenario->seed);
  std::map<std::uint16_t, int> per_radar;
  for (const SimulatedPlot& p : plots) ++per_radar[p.plot.radar_id];
  for (const SimulatedRadar& radar : scenario->radars) {
    EXPECT_GT(per_radar[radar.radar.id], 500) << "radar " << radar.radar.id;
  }
  for (const SimulatedTarget& target : scenario->targets) {
    EXPECT_GT(share_seen_by_two(*scenario, plots, target), 0.8) << "target " << target.id;
  }
  // Enough targets x 120 s buckets for the estimator's cluster jackknife.
  std::set<std::pair<std::uint32_t, int>> clusters;
  for (const SimulatedPlot& p : plots) {
    clusters.insert({p.plot.target_id, static_cast<int>(p.plot.time_s / 120.0)});
  }
  EXPECT_GE(clusters.size(), 20u);
  expect_scan_timing(*scenario, plots);
}

TEST(ShippedScenarioTest, PaperTwoRadarLoadsAndIsThePapersSetUp) {
  expect_usable_scenario("scenarios/paper-two-radar.yaml");
  const Result<Scenario> scenario =
      io::read_scenario_yaml(std::string(RADBIAS_SOURCE_DIR) + "/scenarios/paper-two-radar.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  ASSERT_EQ(scenario->radars.size(), 2u);
  // method.md section 6, Table 1.
  const RadarBias expected[2] = {{1000.0, 0.005, 0.0087, 0.0}, {1000.0, 0.004, 0.014, 0.0}};
  for (int i = 0; i < 2; ++i) {
    const SimulatedRadar& radar = scenario->radars[i];
    EXPECT_EQ(radar.radar.noise.sigma_range_m, 100.0);
    EXPECT_EQ(radar.radar.noise.sigma_elevation_rad, 0.0087);
    EXPECT_EQ(radar.radar.noise.sigma_azimuth_rad, 0.0087);
    EXPECT_EQ(radar.radar.scan_period_s, 2.0);
    EXPECT_EQ(radar.bias.range_offset_m, expected[i].range_offset_m);
    EXPECT_EQ(radar.bias.range_gain, expected[i].range_gain);
    EXPECT_EQ(radar.bias.azimuth_offset_rad, expected[i].azimuth_offset_rad);
  }
  EXPECT_NE(scenario->radars[0].scan_phase_s, scenario->radars[1].scan_phase_s);
  const double baseline_m = (geodetic_to_ecef(scenario->radars[0].radar.site) -
                             geodetic_to_ecef(scenario->radars[1].radar.site))
                                .norm();
  EXPECT_GT(baseline_m, 100000.0);
  EXPECT_LT(baseline_m, 150000.0);
  EXPECT_GE(scenario->targets.size(), 4u);
  for (const SimulatedTarget& target : scenario->targets) EXPECT_EQ(target.altitude_m, 6000.0);
}

TEST(ShippedScenarioTest, ThreeRadarLoadsAndEveryTargetIsSeenByTwo) {
  expect_usable_scenario("scenarios/three-radar.yaml");
}

Scenario shipped_scenario(const std::string& file) {
  const Result<Scenario> scenario =
      io::read_scenario_yaml(std::string(RADBIAS_SOURCE_DIR) + "/scenarios/" + file);
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return scenario.ok() ? *scenario : Scenario{};
}

// The heading changes (rad, signed) at the interior waypoints of a path.
std::vector<double> heading_changes_rad(const SimulatedTarget& target) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  std::vector<double> changes;
  double previous_end_deg = 0.0;
  for (std::size_t i = 0; i + 1 < target.waypoints.size(); ++i) {
    const Waypoint& a = target.waypoints[i];
    const Waypoint& b = target.waypoints[i + 1];
    double distance_m = 0.0;
    double start_deg = 0.0;
    double end_deg = 0.0;
    wgs84.Inverse(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad),
                  rad_to_deg(b.latitude_rad), rad_to_deg(b.longitude_rad), distance_m, start_deg,
                  end_deg);
    if (i > 0) changes.push_back(wrap_difference(deg_to_rad(start_deg - previous_end_deg)));
    previous_end_deg = end_deg;
  }
  return changes;
}

TEST(ShippedScenarioTest, PaperPathsFlyOneTargetPastThePapersRadars) {
  const Scenario paper = shipped_scenario("paper-two-radar.yaml");
  ASSERT_EQ(paper.radars.size(), 2u);
  for (const std::string file : {"paper-path1.yaml", "paper-path2.yaml"}) {
    SCOPED_TRACE(file);
    const Scenario scenario = shipped_scenario(file);
    ASSERT_EQ(scenario.radars.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
      const SimulatedRadar& a = scenario.radars[i];
      const SimulatedRadar& b = paper.radars[i];
      EXPECT_EQ(a.radar.id, b.radar.id);
      EXPECT_EQ(a.radar.site.latitude_rad, b.radar.site.latitude_rad);
      EXPECT_EQ(a.radar.site.longitude_rad, b.radar.site.longitude_rad);
      EXPECT_EQ(a.radar.site.height_m, b.radar.site.height_m);
      EXPECT_EQ(a.radar.noise.sigma_range_m, b.radar.noise.sigma_range_m);
      EXPECT_EQ(a.radar.noise.sigma_elevation_rad, b.radar.noise.sigma_elevation_rad);
      EXPECT_EQ(a.radar.noise.sigma_azimuth_rad, b.radar.noise.sigma_azimuth_rad);
      EXPECT_EQ(a.radar.scan_period_s, b.radar.scan_period_s);
      EXPECT_EQ(a.scan_phase_s, b.scan_phase_s);
      EXPECT_EQ(a.max_range_m, b.max_range_m);
      EXPECT_EQ(a.bias.range_offset_m, b.bias.range_offset_m);
      EXPECT_EQ(a.bias.range_gain, b.bias.range_gain);
      EXPECT_EQ(a.bias.azimuth_offset_rad, b.bias.azimuth_offset_rad);
    }
    // One path per Monte-Carlo table, at the paper's altitude, seen by both
    // radars over its whole flight, with plots for 900-1300 s.
    ASSERT_EQ(scenario.targets.size(), 1u);
    EXPECT_EQ(scenario.targets[0].altitude_m, 6000.0);
    const std::vector<SimulatedPlot> plots = simulate(scenario, scenario.seed);
    std::map<std::uint16_t, int> per_radar;
    for (const SimulatedPlot& p : plots) ++per_radar[p.plot.radar_id];
    EXPECT_GT(per_radar[1], 440);
    EXPECT_GT(per_radar[2], 440);
    EXPECT_GT(share_seen_by_two(scenario, plots, scenario.targets[0]), 0.95);
    expect_scan_timing(scenario, plots);
  }
}

// Deg (scaled) of the estimate and the Cramer-Rao bound of a shipped scenario.
struct Observedness {
  double deg = 0.0;
  std::vector<RadarEstimate> bound;
};

Observedness measure_observedness(const Scenario& scenario,
                                  const std::vector<SimulatedPlot>& plots) {
  Observedness result;
  std::vector<Plot> measured;
  measured.reserve(plots.size());
  for (const SimulatedPlot& p : plots) measured.push_back(p.plot);
  EstimatorOptions options;
  options.deg_kind = DegKind::kScaled;
  options.method = EstimationMethod::kWls;
  const Result<Estimate> estimate = estimate_biases(scenario_radars(scenario), measured, options);
  EXPECT_TRUE(estimate.ok()) << estimate.error();
  if (estimate.ok()) result.deg = estimate->deg;
  const Result<BiasBound> bound = cramer_rao_bound(scenario, plots, EstimatorOptions{});
  EXPECT_TRUE(bound.ok()) << bound.error();
  if (bound.ok()) result.bound = bound->radars;
  return result;
}

TEST(ShippedScenarioTest, PaperPath2IsFarWorseObservedThanPath1) {
  const Scenario path1 = shipped_scenario("paper-path1.yaml");
  const Scenario path2 = shipped_scenario("paper-path2.yaml");
  const std::vector<SimulatedPlot> plots1 = simulate(path1, 1);
  // Path 1 goes round both radars: its bearings from each span more than a
  // half circle (360 deg less the widest gap between bearings).
  std::map<std::uint16_t, std::vector<double>> bearings_deg;
  for (const SimulatedPlot& p : plots1) {
    bearings_deg[p.plot.radar_id].push_back(rad_to_deg(p.truth.azimuth_rad));
  }
  for (auto& [radar_id, bearings] : bearings_deg) {
    std::sort(bearings.begin(), bearings.end());
    double widest_gap_deg = 360.0 - bearings.back() + bearings.front();
    for (std::size_t i = 0; i + 1 < bearings.size(); ++i) {
      widest_gap_deg = std::max(widest_gap_deg, bearings[i + 1] - bearings[i]);
    }
    EXPECT_GT(360.0 - widest_gap_deg, 180.0) << "radar " << radar_id;
  }
  // Measured, not assumed (method.md section 6): scaled Deg and the bound.
  const Observedness one = measure_observedness(path1, plots1);
  const Observedness two = measure_observedness(path2, simulate(path2, 1));
  EXPECT_GT(one.deg, 1e-2);
  EXPECT_GT(one.deg, 5.0 * two.deg);
  ASSERT_EQ(one.bound.size(), 2u);
  ASSERT_EQ(two.bound.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("radar " + std::to_string(i + 1));
    const RadarBias& std1 = one.bound[i].std;
    const RadarBias& std2 = two.bound[i].std;
    // Path 1 near the paper's published spread (18 m, 0.015 %, 0.8 mrad).
    EXPECT_LT(std1.range_offset_m, 30.0);
    EXPECT_LT(std1.range_gain, 3e-4);
    EXPECT_LT(std1.azimuth_offset_rad, 0.6e-3);
    // Path 2 several times worse in range, like the paper's (57 m, 0.14 %).
    EXPECT_GT(std2.range_offset_m, 4.0 * std1.range_offset_m);
    EXPECT_GT(std2.range_gain, 4.0 * std1.range_gain);
    EXPECT_GT(std2.azimuth_offset_rad, 1.3 * std1.azimuth_offset_rad);
  }
}

TEST(ShippedScenarioTest, RadialPath2IsSeenAtOneBearingAndAllButUnobservable) {
  const Scenario path1 = shipped_scenario("paper-path1.yaml");
  const Scenario radial = shipped_scenario("paper-path2-radial.yaml");
  const std::vector<SimulatedPlot> plots = simulate(radial, 1);
  // Both radars see the target within a degree of east all the time.
  for (const SimulatedPlot& p : plots) {
    EXPECT_LT(std::abs(wrap_difference(p.truth.azimuth_rad - kPi / 2.0)), deg_to_rad(2.0));
  }
  const Observedness one = measure_observedness(path1, simulate(path1, 1));
  const Observedness two = measure_observedness(radial, plots);
  EXPECT_GT(one.deg, 1e3 * two.deg);
  ASSERT_EQ(two.bound.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_GT(two.bound[i].std.range_offset_m, 10.0 * one.bound[i].std.range_offset_m);
    EXPECT_GT(two.bound[i].std.range_gain, 10.0 * one.bound[i].std.range_gain);
  }
}

TEST(ShippedScenarioTest, ThreeRadarTurningHasTurnsOfNinetyDegreesAndMore) {
  expect_usable_scenario("scenarios/three-radar-turning.yaml");
  const Scenario scenario = shipped_scenario("three-radar-turning.yaml");
  EXPECT_EQ(scenario.radars.size(), 3u);
  EXPECT_GE(scenario.targets.size(), 5u);
  int wide_turns = 0;
  int turning_targets = 0;
  int straight_targets = 0;
  for (const SimulatedTarget& target : scenario.targets) {
    const std::vector<double> changes = heading_changes_rad(target);
    (changes.empty() ? straight_targets : turning_targets) += 1;
    for (double change : changes) wide_turns += std::abs(change) >= deg_to_rad(90.0) ? 1 : 0;
  }
  EXPECT_GE(wide_turns, 4);
  EXPECT_GE(turning_targets, 5);
  EXPECT_GE(straight_targets, 1);  // the comparison
}

}  // namespace
}  // namespace radbias
