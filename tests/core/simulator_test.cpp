// Tests of the simulator (core/src/simulator.cpp) and of the scenario reader
// and shipped scenarios that feed it.
#include "radbias/simulator.h"

#include <gtest/gtest.h>

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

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
                            std::vector<std::pair<double, double>> waypoints_deg,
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
  const double n = static_cast<double>(m.count);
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
      const std::size_t n = std::min(a->second.size(), b->second.size());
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
    const double n = static_cast<double>(range_m.size());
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

TEST(SimulatorTest, TargetFliesAtTheConfiguredSpeedAndAltitude) {
  const SimulatedTarget target =
      make_target(1, 230.0, 7500.0, {{45.0, 15.0}, {45.5, 15.8}, {45.1, 16.9}}, 20.0);
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  double leg1_m = 0.0;
  double leg2_m = 0.0;
  wgs84.Inverse(45.0, 15.0, 45.5, 15.8, leg1_m);
  wgs84.Inverse(45.5, 15.8, 45.1, 16.9, leg2_m);
  const double arrival_s = 20.0 + (leg1_m + leg2_m) / 230.0;

  Eigen::Vector3d position_m;
  EXPECT_FALSE(target_position_ecef(target, 19.99, &position_m));
  EXPECT_FALSE(target_position_ecef(target, arrival_s + 0.01, &position_m));

  // At the start, the turn and the end it is at its waypoints.
  const std::vector<std::tuple<double, double, double>> at_waypoints = {
      {20.0, 45.0, 15.0}, {20.0 + leg1_m / 230.0, 45.5, 15.8}, {arrival_s - 1e-9, 45.1, 16.9}};
  for (const auto& [time_s, lat_deg, lon_deg] : at_waypoints) {
    ASSERT_TRUE(target_position_ecef(target, time_s, &position_m));
    const Eigen::Vector3d expected_m =
        geodetic_to_ecef({deg_to_rad(lat_deg), deg_to_rad(lon_deg), 7500.0});
    EXPECT_LT((position_m - expected_m).norm(), 1e-3) << "t " << time_s;
  }

  const double earth_radius_m = 6.371e6;
  Eigen::Vector3d previous_m;
  ASSERT_TRUE(target_position_ecef(target, 21.0, &previous_m));
  for (double time_s = 22.0; time_s < arrival_s; time_s += 1.0) {
    ASSERT_TRUE(target_position_ecef(target, time_s, &position_m));
    const GeodeticPoint point = ecef_to_geodetic(position_m);
    const GeodeticPoint before = ecef_to_geodetic(previous_m);
    EXPECT_NEAR(point.height_m, 7500.0, 1e-3);
    // Ground speed along the ellipsoid is the configured speed (except in the
    // one second that holds the waypoint, where the path bends).
    double ground_m = 0.0;
    wgs84.Inverse(rad_to_deg(before.latitude_rad), rad_to_deg(before.longitude_rad),
                  rad_to_deg(point.latitude_rad), rad_to_deg(point.longitude_rad), ground_m);
    const bool spans_waypoint = std::abs(time_s - 0.5 - (20.0 + leg1_m / 230.0)) < 0.5;
    if (!spans_waypoint) {
      EXPECT_NEAR(ground_m, 230.0, 1e-6) << "t " << time_s;
      // In ECEF the speed is larger by the altitude over the earth radius.
      EXPECT_NEAR((position_m - previous_m).norm(), 230.0 * (1.0 + 7500.0 / earth_radius_m),
                  230.0 * 5e-4)
          << "t " << time_s;
    }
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

// Writes `text` to a fresh file and returns its path.
std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// A valid scenario; line numbers matter to the tests below (1-based).
const char* const kValidScenario =
    "name: small\n"                                                                   // 1
    "duration_s: 100\n"                                                               // 2
    "seed: 3\n"                                                                       // 3
    "radars:\n"                                                                       // 4
    "  - id: 1\n"                                                                     // 5
    "    lat_deg: 45.0\n"                                                             // 6
    "    lon_deg: 16.0\n"                                                             // 7
    "    height_m: 100.0\n"                                                           // 8
    "    sigma_range_m: 100.0\n"                                                      // 9
    "    sigma_elevation_rad: 0.0087\n"                                               // 10
    "    sigma_azimuth_rad: 0.0087\n"                                                 // 11
    "    scan_period_s: 2.0\n"                                                        // 12
    "    scan_phase_s: 0.5\n"                                                         // 13
    "    max_range_m: 250000\n"                                                       // 14
    "    min_elevation_deg: 1.0\n"                                                    // 15
    "    bias: {range_offset_m: 10, range_gain: 0.001, azimuth_offset_rad: 0.002}\n"  // 16
    "targets:\n"                                                                      // 17
    "  - id: 101\n"                                                                   // 18
    "    speed_mps: 250\n"                                                            // 19
    "    altitude_m: 6000\n"                                                          // 20
    "    start_time_s: 5\n"                                                           // 21
    "    waypoints: [[45.5, 15.5], [44.5, 17.5]]\n";                                  // 22

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioReaderTest, ReadsEveryField) {
  const Result<Scenario> scenario =
      io::read_scenario_yaml(write_temp("valid.yaml", kValidScenario));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  EXPECT_EQ(scenario->name, "small");
  EXPECT_EQ(scenario->duration_s, 100.0);
  EXPECT_EQ(scenario->seed, 3u);
  ASSERT_EQ(scenario->radars.size(), 1u);
  const SimulatedRadar& radar = scenario->radars[0];
  EXPECT_EQ(radar.radar.id, 1);
  EXPECT_EQ(radar.scan_phase_s, 0.5);
  EXPECT_EQ(radar.max_range_m, 250000.0);
  EXPECT_DOUBLE_EQ(radar.min_elevation_rad, deg_to_rad(1.0));
  EXPECT_EQ(radar.bias.range_offset_m, 10.0);
  EXPECT_EQ(radar.bias.range_gain, 0.001);
  EXPECT_EQ(radar.bias.azimuth_offset_rad, 0.002);
  EXPECT_EQ(radar.bias.elevation_offset_rad, 0.0);
  ASSERT_EQ(scenario->targets.size(), 1u);
  const SimulatedTarget& target = scenario->targets[0];
  EXPECT_EQ(target.id, 101u);
  EXPECT_EQ(target.speed_mps, 250.0);
  EXPECT_EQ(target.altitude_m, 6000.0);
  EXPECT_EQ(target.start_time_s, 5.0);
  ASSERT_EQ(target.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(target.waypoints[1].latitude_rad, deg_to_rad(44.5));
  EXPECT_DOUBLE_EQ(target.waypoints[1].longitude_rad, deg_to_rad(17.5));
}

TEST(ScenarioReaderTest, BadScenariosFailNamingFileAndLine) {
  struct Case {
    std::string name;
    std::string text;
    int line;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"missing_speed", replace(kValidScenario, "    speed_mps: 250\n", ""), 18, "speed_mps"},
      {"zero_speed", replace(kValidScenario, "speed_mps: 250", "speed_mps: 0"), 19, "speed_mps"},
      {"text_speed", replace(kValidScenario, "speed_mps: 250", "speed_mps: fast"), 19, "speed_mps"},
      {"one_waypoint", replace(kValidScenario, "[[45.5, 15.5], [44.5, 17.5]]", "[[45.5, 15.5]]"),
       22, "waypoints"},
      {"bad_latitude", replace(kValidScenario, "[44.5, 17.5]", "[94.5, 17.5]"), 22, "lat_deg"},
      {"negative_duration", replace(kValidScenario, "duration_s: 100", "duration_s: -1"), 2,
       "duration_s"},
      {"negative_seed", replace(kValidScenario, "seed: 3", "seed: -3"), 3, "seed"},
      {"zero_target_id", replace(kValidScenario, "id: 101", "id: 0"), 18, "id"},
      {"huge_target_id", replace(kValidScenario, "id: 101", "id: 4294967296"), 18, "id"},
      {"unknown_target_key", replace(kValidScenario, "start_time_s: 5", "start_tme_s: 5"), 21,
       "start_tme_s"},
      {"missing_max_range", replace(kValidScenario, "    max_range_m: 250000\n", ""), 5,
       "max_range_m"},
      {"zero_max_range", replace(kValidScenario, "max_range_m: 250000", "max_range_m: 0"), 14,
       "max_range_m"},
      {"infinite_bias", replace(kValidScenario, "range_offset_m: 10", "range_offset_m: .inf"), 16,
       "range_offset_m"},
      {"missing_bias",
       replace(kValidScenario,
               "    bias: {range_offset_m: 10, range_gain: 0.001, "
               "azimuth_offset_rad: 0.002}\n",
               ""),
       5, "bias"},
      {"bad_sigma", replace(kValidScenario, "sigma_range_m: 100.0", "sigma_range_m: -5"), 9,
       "sigma_range_m"},
      {"duplicate_target",
       std::string(kValidScenario) +
           "  - {id: 101, speed_mps: 200, altitude_m: 5000, waypoints: [[45, 15], [45, 16]]}\n",
       23, "duplicate"},
      {"bad_yaml", replace(kValidScenario, "altitude_m: 6000", "altitude_m: [6000"), 21, ""},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_temp(c.name + ".yaml", c.text);
    const Result<Scenario> scenario = io::read_scenario_yaml(path);
    ASSERT_FALSE(scenario.ok());
    const std::string prefix = path + ":" + std::to_string(c.line) + ":";
    EXPECT_EQ(scenario.error().rfind(prefix, 0), 0u) << scenario.error();
    EXPECT_NE(scenario.error().find(c.says), std::string::npos) << scenario.error();
  }
}

TEST(ScenarioReaderTest, MissingFileFailsNamingIt) {
  const Result<Scenario> scenario = io::read_scenario_yaml("/nonexistent/scenario.yaml");
  ASSERT_FALSE(scenario.ok());
  EXPECT_NE(scenario.error().find("/nonexistent/scenario.yaml"), std::string::npos);
}

}  // namespace
}  // namespace radbias
