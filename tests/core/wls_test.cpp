#include <gtest/gtest.h>

#include <cmath>

#include "radbias/normal_equations.h"
#include "radbias/solver.h"
#include "test_geometry.h"

namespace radbias {
namespace {

using testing::make_radar;

// Noise-free observations of every target by every pair of radars, each
// radar measuring with its true bias, paired at the same instant.
std::vector<Observation> noise_free_observations(const std::vector<Radar>& radars,
                                                 const std::vector<RadarBias>& biases,
                                                 const std::vector<Eigen::Vector3d>& targets) {
  std::vector<RadarModel> models(radars.begin(), radars.end());
  std::vector<Observation> observations;
  std::uint32_t target_id = 0;
  for (const Eigen::Vector3d& target : targets) {
    ++target_id;
    for (std::size_t i = 0; i < models.size(); ++i) {
      for (std::size_t j = 0; j < models.size(); ++j) {
        if (i == j) continue;
        const Polar mi = apply_bias(models[i].measure(target), biases[i]);
        const Polar mj = apply_bias(models[j].measure(target), biases[j]);
        observations.push_back(
            make_observation(models[i], static_cast<int>(i), mi, models[j], static_cast<int>(j), mj,
                             models[j].position_covariance(mj), target_id, target_id * 200.0));
      }
    }
  }
  return observations;
}

// Single-pass WLS linearises at the measured values, so second-order terms
// stay in the estimate: the cross term of range and azimuth errors,
// (drb + drg r) da, is about 20 m beside the 1400 m of r da at 100 km, i.e.
// about 1.5-2.5 % of each paper-sized bias (measured: azimuth 2.0 % and 1.8 %
// low, range gain 2.4 % high). The tolerance is 3 % of each true bias; the
// small-bias test below shows the error shrinks with the square of the bias.
constexpr double kRelativeTolerance = 0.03;

void expect_recovers(const std::vector<Radar>& radars, const std::vector<RadarBias>& biases,
                     bool estimate_elevation) {
  const BiasLayout layout{static_cast<int>(radars.size()), estimate_elevation};
  const auto observations =
      noise_free_observations(radars, biases, testing::grid_targets(45.0, 16.7, 7));
  const auto solution = solve_wls(observations, {}, layout);
  ASSERT_TRUE(solution.ok()) << solution.error();
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const int o = layout.offset(static_cast<int>(i));
    const RadarBias& b = biases[i];
    EXPECT_NEAR(solution->x(o), b.range_offset_m, kRelativeTolerance * std::abs(b.range_offset_m))
        << "radar " << i;
    EXPECT_NEAR(solution->x(o + 1), b.range_gain, kRelativeTolerance * std::abs(b.range_gain))
        << "radar " << i;
    EXPECT_NEAR(solution->x(o + 2), b.azimuth_offset_rad,
                kRelativeTolerance * std::abs(b.azimuth_offset_rad))
        << "radar " << i;
    if (estimate_elevation) {
      EXPECT_NEAR(solution->x(o + 3), b.elevation_offset_rad,
                  kRelativeTolerance * std::abs(b.elevation_offset_rad))
          << "radar " << i;
    }
  }
}

TEST(WlsNoiseFree, TwoRadarsRecoverEveryBias) {
  const std::vector<Radar> radars = {make_radar(1, 45.0, 16.0, 100.0),
                                     make_radar(2, 45.3, 17.4, 300.0)};
  const auto biases = testing::paper_biases();
  expect_recovers(radars, {biases[0], biases[1]}, false);
}

TEST(WlsNoiseFree, ThreeRadarsRecoverEveryBias) {
  const std::vector<Radar> radars = {make_radar(1, 45.0, 16.0, 100.0),
                                     make_radar(2, 45.3, 17.4, 300.0),
                                     make_radar(3, 44.4, 16.9, 50.0)};
  expect_recovers(radars, testing::paper_biases(), false);
}

TEST(WlsNoiseFree, SmallBiasesAreRecoveredToLinearisationAccuracy) {
  // With biases 100 times smaller the second-order error is 10^4 times
  // smaller: the linear model itself is exact to first order.
  const std::vector<Radar> radars = {make_radar(1, 45.0, 16.0, 100.0),
                                     make_radar(2, 45.3, 17.4, 300.0)};
  const std::vector<RadarBias> biases = {{10.0, 5e-5, 8.7e-5, 0.0}, {-10.0, 4e-5, 1.4e-4, 0.0}};
  const BiasLayout layout{2, false};
  const auto solution = solve_wls(
      noise_free_observations(radars, biases, testing::grid_targets(45.0, 16.7, 7)), {}, layout);
  ASSERT_TRUE(solution.ok());
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(solution->x(3 * i), biases[i].range_offset_m, 1e-2);
    EXPECT_NEAR(solution->x(3 * i + 1), biases[i].range_gain, 1e-7);
    EXPECT_NEAR(solution->x(3 * i + 2), biases[i].azimuth_offset_rad, 1e-7);
  }
}

TEST(WlsNoiseFree, ElevationOffsetAsFourthComponent) {
  const std::vector<Radar> radars = {make_radar(1, 45.0, 16.0, 100.0),
                                     make_radar(2, 45.3, 17.4, 300.0),
                                     make_radar(3, 44.4, 16.9, 50.0)};
  auto biases = testing::paper_biases();
  biases[0].elevation_offset_rad = 0.004;
  biases[1].elevation_offset_rad = -0.003;
  biases[2].elevation_offset_rad = 0.002;
  expect_recovers(radars, biases, true);
}

TEST(Wls, SolveUsesOnlyTheSelectedObservationsAndRejectsSingularSystems) {
  const std::vector<Radar> radars = {make_radar(1, 45.0, 16.0, 100.0),
                                     make_radar(2, 45.3, 17.4, 300.0)};
  const auto biases = testing::paper_biases();
  const auto observations =
      noise_free_observations(radars, {biases[0], biases[1]}, testing::grid_targets(45.0, 16.7, 5));
  const BiasLayout layout{2, false};
  // One observation cannot determine six biases.
  std::vector<bool> used(observations.size(), false);
  used[0] = true;
  const auto singular = solve_wls(observations, used, layout);
  EXPECT_FALSE(singular.ok());
  EXPECT_NE(singular.error().find("not positive definite"), std::string::npos);
  used.assign(observations.size(), true);
  used[3] = false;
  const auto most = solve_wls(observations, used, layout);
  ASSERT_TRUE(most.ok());
  EXPECT_EQ(most->observations, static_cast<int>(observations.size()) - 1);
}

TEST(Wls, JackknifeIsExactLeaveOneClusterOut) {
  // u_c = (A - C_c)^-1 G_c must equal x - x_{-c} computed by re-solving.
  const std::vector<Radar> radars = {make_radar(1, 45.0, 16.0, 100.0),
                                     make_radar(2, 45.3, 17.4, 300.0)};
  const auto biases = testing::paper_biases();
  auto observations =
      noise_free_observations(radars, {biases[0], biases[1]}, testing::grid_targets(45.0, 16.7, 7));
  // Perturb Z so that residuals are not zero.
  for (std::size_t k = 0; k < observations.size(); ++k) {
    const auto t = static_cast<double>(k);
    observations[k].z_m +=
        Eigen::Vector3d(std::sin(1.3 * t), std::cos(0.7 * t), std::sin(2.1 * t)) * 150.0;
  }
  const BiasLayout layout{2, false};
  WlsOptions options;
  options.cluster_bucket_s = 1.0;  // one cluster per target (time_s = 200 id)
  const auto full = solve_wls(observations, {}, layout, options);
  ASSERT_TRUE(full.ok());
  ASSERT_EQ(full->covariance_kind, CovarianceKind::kClusterJackknife);
  ASSERT_EQ(full->clusters, 49);
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(6, 6);
  for (std::uint32_t target = 1; target <= 49; ++target) {
    std::vector<bool> used(observations.size());
    for (std::size_t k = 0; k < observations.size(); ++k) {
      used[k] = observations[k].target_id != target;
    }
    const auto without = solve_wls(observations, used, layout, options);
    ASSERT_TRUE(without.ok());
    const Eigen::VectorXd shift = full->x - without->x;
    expected += shift * shift.transpose();
  }
  expected *= 48.0 / 49.0;
  for (int i = 0; i < 6; ++i) {
    EXPECT_NEAR(std::sqrt(full->covariance(i, i)), std::sqrt(expected(i, i)),
                1e-6 * std::sqrt(expected(i, i)));
  }
}

}  // namespace
}  // namespace radbias
