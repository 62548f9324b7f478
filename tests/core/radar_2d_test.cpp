// 2D radars: plots placed by slant range, azimuth and the Mode C height on
// the WGS-84 ellipsoid, their Jacobian, and every method on a 2D network
// whose Mode C heights are all off by a common offset.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/measurement.h"
#include "radbias/simulator.h"
#include "test_geometry.h"

namespace radbias {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Radar radar_2d() {
  Radar radar = testing::make_radar(7, 45.0, 16.0, 350.0);
  radar.noise.sigma_elevation_rad = kNaN;
  radar.noise.sigma_altitude_m = 25.0;
  return radar;
}

TEST(Radar2d, APlotLiesOnItsRangeSphereAzimuthAndReportedHeight) {
  const RadarModel radar(radar_2d());
  ASSERT_TRUE(radar.is_2d());
  for (const Polar m : {Polar{150000.0, kNaN, 1.0, 9000.0}, Polar{20000.0, kNaN, 4.0, 3000.0},
                        Polar{320000.0, kNaN, 5.5, 11500.0}}) {
    const Eigen::Vector3d p = radar.position_ecef(m);
    ASSERT_TRUE(p.allFinite());
    EXPECT_NEAR(ellipsoid_height_m(p), m.altitude_m, 1e-5);
    const Polar back = radar.measure(p);
    EXPECT_NEAR(back.range_m, m.range_m, 1e-6);
    EXPECT_NEAR(back.azimuth_rad, m.azimuth_rad, 1e-12);
    EXPECT_NEAR(back.altitude_m, m.altitude_m, 1e-5);
  }
}

TEST(Radar2d, JacobianMatchesNumericalDerivativeInRangeHeightAzimuth) {
  const RadarModel radar(radar_2d());
  for (const Polar m : {Polar{150000.0, kNaN, 1.0, 9000.0}, Polar{25000.0, kNaN, 3.0, 6000.0}}) {
    Eigen::Matrix3d analytic;
    radar.position_ecef(m, &analytic);
    const double steps[3] = {1.0, 1.0, 1e-6};
    Eigen::Matrix3d numeric;
    for (int c = 0; c < 3; ++c) {
      Polar plus = m;
      Polar minus = m;
      double* fp[3] = {&plus.range_m, &plus.altitude_m, &plus.azimuth_rad};
      double* fm[3] = {&minus.range_m, &minus.altitude_m, &minus.azimuth_rad};
      *fp[c] += steps[c];
      *fm[c] -= steps[c];
      numeric.col(c) = (radar.position_ecef(plus) - radar.position_ecef(minus)) / (2 * steps[c]);
    }
    for (int c = 0; c < 3; ++c) {
      EXPECT_LT((analytic.col(c) - numeric.col(c)).norm(), 1e-5 * analytic.col(c).norm())
          << "column " << c;
    }
    // jacobian_at, from a position alone, gives the same J.
    double range_m = 0.0;
    const Eigen::Matrix3d at = radar.jacobian_at(radar.position_ecef(m), &range_m);
    EXPECT_NEAR(range_m, m.range_m, 1e-6);
    EXPECT_LT((at - analytic).norm(), 1e-8 * analytic.norm());
  }
}

TEST(Radar2d, AHeightTheRangeCannotReachOrNoHeightPlacesNothing) {
  const RadarModel radar(radar_2d());
  EXPECT_FALSE(radar.position_ecef({5000.0, kNaN, 1.0, 9000.0}).allFinite());
  EXPECT_FALSE(radar.position_ecef({150000.0, kNaN, 1.0, kNaN}).allFinite());
}

TEST(Radar2d, NoElevationOffsetForA2dRadar) {
  const RadarModel radar(radar_2d());
  const Eigen::Matrix<double, 3, 4> g = radar.bias_jacobian({1e5, kNaN, 1.0, 9000.0});
  EXPECT_EQ(g.col(3).squaredNorm(), 0.0);
  EXPECT_EQ(g(0, 1), 1e5);
}

// The plots of a scenario without noise: the true measurement under the true
// bias; a 2D radar's with its Mode C height (true height plus the target's
// offset) and no elevation.
std::vector<Plot> noise_free_plots(const Scenario& scenario) {
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(scenario, 7)) {
    Plot plot = p.plot;
    for (const SimulatedRadar& r : scenario.radars) {
      if (r.radar.id != plot.radar_id) continue;
      plot.measurement = apply_bias(p.truth, r.bias);
      if (r.radar.is_2d()) {
        plot.measurement.elevation_rad = kNaN;
        for (const SimulatedTarget& t : scenario.targets) {
          if (t.id == plot.target_id) plot.measurement.altitude_m += t.altitude_offset_m;
        }
      }
    }
    plots.push_back(plot);
  }
  return plots;
}

Scenario two_d_scenario(double altitude_offset_m) {
  auto scenario = io::read_scenario_yaml("scenarios/three-radar-2d.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  for (SimulatedTarget& t : scenario->targets) t.altitude_offset_m = altitude_offset_m;
  return *scenario;
}

const EstimationMethod kMethods[3] = {EstimationMethod::kWls, EstimationMethod::kIterated,
                                      EstimationMethod::kMl};

// A common Mode C offset moves no estimate: each method eliminates it per
// target (ml: per trajectory segment; wls and iterated: per target, through
// the altitude columns of the observations and the tracks). Measured against
// the spread of each method on noisy data; without the elimination, wls
// moves by 10-20 m (0.5-1 sigma) for this offset.
TEST(Radar2d, NoiseFreeEstimatesDoNotMoveWithACommonAltitudeOffset) {
  const Scenario without = two_d_scenario(0.0);
  const Scenario with = two_d_scenario(60.0);
  const std::vector<Radar> radars = scenario_radars(with);
  ASSERT_TRUE(radars[0].is_2d());
  std::vector<Plot> noisy;
  for (const SimulatedPlot& p : simulate(with, 11)) noisy.push_back(p.plot);
  for (const EstimationMethod method : kMethods) {
    EstimatorOptions options;
    options.method = method;
    const auto a = estimate_biases(radars, noise_free_plots(without), options);
    const auto b = estimate_biases(radars, noise_free_plots(with), options);
    const auto spread = estimate_biases(radars, noisy, options);
    ASSERT_TRUE(a.ok()) << a.error();
    ASSERT_TRUE(b.ok()) << b.error();
    ASSERT_TRUE(spread.ok()) << spread.error();
    double worst_shift_sigma = 0.0;
    for (std::size_t i = 0; i < radars.size(); ++i) {
      const RadarBias& x = b->radars[i].bias;
      const RadarBias& y = a->radars[i].bias;
      const RadarBias& sd = spread->radars[i].std;
      std::printf("%s radar %u: shift drb %.3f m drg %.2e da %.4f mrad\n",
                  to_string(method).c_str(), radars[i].id, x.range_offset_m - y.range_offset_m,
                  x.range_gain - y.range_gain, 1e3 * (x.azimuth_offset_rad - y.azimuth_offset_rad));
      worst_shift_sigma = std::max(
          {worst_shift_sigma, std::abs(x.range_offset_m - y.range_offset_m) / sd.range_offset_m,
           std::abs(x.range_gain - y.range_gain) / sd.range_gain,
           std::abs(x.azimuth_offset_rad - y.azimuth_offset_rad) / sd.azimuth_offset_rad});
    }
    std::printf("%s: a 60 m Mode C offset moves the estimate by at most %.3f sigma\n",
                to_string(method).c_str(), worst_shift_sigma);
    // wls and iterated linearise the offset (measured 0.06 and 0.04 sigma);
    // ml models it exactly (measured 1e-4).
    EXPECT_LT(worst_shift_sigma, method == EstimationMethod::kMl ? 0.01 : 0.1);
  }
}

TEST(Radar2d, NoisyEstimatesOfEveryMethodLieWithinThreeSigmaOfTheTruth) {
  const Scenario scenario = two_d_scenario(40.0);
  const std::vector<Radar> radars = scenario_radars(scenario);
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(scenario, 11)) plots.push_back(p.plot);
  for (const EstimationMethod method : kMethods) {
    EstimatorOptions options;
    options.method = method;
    const auto estimate = estimate_biases(radars, plots, options);
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    for (std::size_t i = 0; i < radars.size(); ++i) {
      const RadarBias& x = estimate->radars[i].bias;
      const RadarBias& sd = estimate->radars[i].std;
      const RadarBias& truth = scenario.radars[i].bias;
      std::printf(
          "%s radar %u: drb %.1f +- %.1f (%.0f) drg %.5f +- %.5f (%.4f) da %.3f +- %.3f "
          "mrad (%.2f)\n",
          to_string(method).c_str(), radars[i].id, x.range_offset_m, sd.range_offset_m,
          truth.range_offset_m, x.range_gain, sd.range_gain, truth.range_gain,
          1e3 * x.azimuth_offset_rad, 1e3 * sd.azimuth_offset_rad, 1e3 * truth.azimuth_offset_rad);
      EXPECT_LT(std::abs(x.range_offset_m - truth.range_offset_m), 3 * sd.range_offset_m);
      EXPECT_LT(std::abs(x.range_gain - truth.range_gain), 3 * sd.range_gain);
      EXPECT_LT(std::abs(x.azimuth_offset_rad - truth.azimuth_offset_rad),
                3 * sd.azimuth_offset_rad);
    }
  }
}

TEST(Radar2d, AnElevationOffsetOfA2dRadarIsRefused) {
  const Scenario scenario = two_d_scenario(0.0);
  EstimatorOptions options;
  options.estimate_elevation = true;
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(scenario, 1)) plots.push_back(p.plot);
  const auto estimate = estimate_biases(scenario_radars(scenario), plots, options);
  ASSERT_FALSE(estimate.ok());
  EXPECT_NE(estimate.error().find("is 2D"), std::string::npos) << estimate.error();
}

}  // namespace
}  // namespace radbias
