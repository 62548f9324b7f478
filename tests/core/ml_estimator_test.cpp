// Maximum likelihood on the raw plots (core/include/radbias/ml_estimator.h),
// called directly: solve_ml recovers the biases of a noise-free scene,
// its information matrix is a proper one, ml_information agrees with it at
// the solution, and the ADS-B consistency's normal deviate is Wilson-Hilferty's.
#include "radbias/ml_estimator.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <unordered_map>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

// A scene of the paper's two radars with the noise left out: each plot is
// its true measurement under the true bias.
struct NoiseFreeScene {
  Scenario scenario;
  std::vector<RadarModel> models;
  std::vector<IndexedPlot> plots;
  BiasLayout layout;
  Eigen::VectorXd truth;  // biases, SI, layout of BiasLayout
};

NoiseFreeScene noise_free_scene() {
  NoiseFreeScene scene;
  const auto scenario = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  scene.scenario = *scenario;
  const std::vector<Radar> radars = scenario_radars(scene.scenario);
  scene.models = std::vector<RadarModel>(radars.begin(), radars.end());
  scene.layout.radar_count = static_cast<int>(radars.size());
  std::unordered_map<std::uint16_t, int> index_of;
  for (int i = 0; i < scene.layout.radar_count; ++i) index_of.emplace(radars[i].id, i);
  scene.truth = Eigen::VectorXd::Zero(scene.layout.size());
  for (int i = 0; i < scene.layout.radar_count; ++i) {
    scene.layout.set_bias(scene.scenario.radars[i].bias, i, &scene.truth);
  }
  for (const SimulatedPlot& p : simulate(scene.scenario, 7)) {
    const int i = index_of.at(p.plot.radar_id);
    IndexedPlot exact{i, p.plot};
    exact.plot.measurement = apply_bias(p.truth, scene.scenario.radars[i].bias);
    scene.plots.push_back(exact);
  }
  return scene;
}

const NoiseFreeScene& scene() {
  static const NoiseFreeScene kScene = noise_free_scene();
  return kScene;
}

TEST(MlEstimator, RecoversTheBiasesOfANoiseFreeSceneFromAFarStart) {
  const NoiseFreeScene& s = scene();
  // Start 30 % off every bias: Gauss-Newton, not the starting point, finds them.
  const Eigen::VectorXd x0 = 0.7 * s.truth;
  const auto solution = solve_ml(s.models, s.plots, s.layout, x0, MlOptions{});
  ASSERT_TRUE(solution.ok()) << solution.error();
  EXPECT_TRUE(solution->converged);
  EXPECT_GT(solution->iterations, 1);
  const Eigen::VectorXd relative =
      (solution->x - s.truth).cwiseAbs().cwiseQuotient(s.truth.cwiseAbs());
  std::printf("worst relative error %.2e, chi-square/dof %.2e\n", relative.maxCoeff(),
              solution->chi_square_normalised);
  // The spline follows the flight: what remains is rounding (measured 3e-13).
  EXPECT_LT(relative.maxCoeff(), 1e-9);
  // Every plot of the scene lies in a segment both radars see.
  EXPECT_EQ(solution->plots_used, static_cast<int>(s.plots.size()));
  EXPECT_GT(solution->segments, 0);
  EXPECT_EQ(solution->segments_undetermined, 0);
  EXPECT_GT(solution->nuisance_parameters, 0);
  // Noise-free plots fit to rounding: chi-square/dof ~ 0 (measured 1e-23).
  EXPECT_LT(solution->chi_square_normalised, 1e-12);
}

TEST(MlEstimator, InformationIsSymmetricPositiveDefiniteAndItsInverseIsTheCovariance) {
  const NoiseFreeScene& s = scene();
  const auto solution = solve_ml(s.models, s.plots, s.layout, s.truth, MlOptions{});
  ASSERT_TRUE(solution.ok()) << solution.error();
  const Eigen::MatrixXd& information = solution->information;
  const int p = s.layout.size();
  ASSERT_EQ(information.rows(), p);
  ASSERT_EQ(information.cols(), p);
  EXPECT_LT((information - information.transpose()).norm(), 1e-12 * information.norm());
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(information);
  EXPECT_GT(eigen.eigenvalues().minCoeff(), 0.0);
  // chi-square/dof below 1: the covariance is S^-1 unscaled.
  ASSERT_LT(solution->chi_square_normalised, 1.0);
  const Eigen::MatrixXd product = solution->covariance * information;
  EXPECT_LT((product - Eigen::MatrixXd::Identity(p, p)).norm(), 1e-8);
}

TEST(MlEstimator, InformationAtTheTruthIsTheSolutionsAndNeedsNoIteration) {
  const NoiseFreeScene& s = scene();
  const auto solution = solve_ml(s.models, s.plots, s.layout, 0.9 * s.truth, MlOptions{});
  ASSERT_TRUE(solution.ok()) << solution.error();
  const auto at_truth = ml_information(s.models, s.plots, s.layout, s.truth, MlOptions{});
  ASSERT_TRUE(at_truth.ok()) << at_truth.error();
  EXPECT_EQ(at_truth->x, s.truth);  // evaluated where asked, not moved
  EXPECT_EQ(at_truth->iterations, 0);
  // The solution is the truth to rounding, so the two informations agree.
  EXPECT_LT((at_truth->information - solution->information).norm(),
            1e-8 * solution->information.norm());
  EXPECT_EQ(at_truth->plots_used, solution->plots_used);
  EXPECT_EQ(at_truth->segments, solution->segments);
}

TEST(MlEstimator, TheResultDoesNotDependOnTheNumberOfThreads) {
  const NoiseFreeScene& s = scene();
  MlOptions one;
  one.threads = 1;
  MlOptions three;
  three.threads = 3;
  const auto a = solve_ml(s.models, s.plots, s.layout, 0.8 * s.truth, one);
  const auto b = solve_ml(s.models, s.plots, s.layout, 0.8 * s.truth, three);
  ASSERT_TRUE(a.ok()) << a.error();
  ASSERT_TRUE(b.ok()) << b.error();
  EXPECT_EQ(a->x, b->x);
  EXPECT_EQ(a->information, b->information);
  EXPECT_EQ(a->iterations, b->iterations);
}

TEST(MlEstimator, OneRadarAloneHasNoSegmentToSolve) {
  const NoiseFreeScene& s = scene();
  std::vector<IndexedPlot> first_radar;
  for (const IndexedPlot& plot : s.plots) {
    if (plot.radar_index == 0) first_radar.push_back(plot);
  }
  ASSERT_FALSE(first_radar.empty());
  const auto solution = solve_ml(s.models, first_radar, s.layout, s.truth, MlOptions{});
  ASSERT_FALSE(solution.ok());
  EXPECT_NE(solution.error().find("no target is seen by two radars"), std::string::npos)
      << solution.error();
}

TEST(MlEstimator, AdsbConsistencyDeviateIsWilsonHilferty) {
  // z = ((chi2 / k)^(1/3) - (1 - 2 / (9 k))) / sqrt(2 / (9 k)).
  AdsbConsistency at_mean{.address = 1, .chi_square = 18.0, .dof = 18, .measurements = 10};
  EXPECT_NEAR(at_mean.z(), std::sqrt(2.0 / (9.0 * 18.0)), 1e-12);  // (1 - 1 + c) / sqrt(c)
  AdsbConsistency eight_times{.address = 1, .chi_square = 8.0 * 18.0, .dof = 18};
  const double c = 2.0 / (9.0 * 18.0);
  EXPECT_NEAR(eight_times.z(), (2.0 - (1.0 - c)) / std::sqrt(c), 1e-12);  // cbrt(8) = 2
  EXPECT_GT(eight_times.z(), 5.0);  // far beyond a sound transponder
  AdsbConsistency none{.address = 1, .chi_square = 3.0, .dof = 0};
  EXPECT_EQ(none.z(), 0.0);
}

}  // namespace
}  // namespace radbias
