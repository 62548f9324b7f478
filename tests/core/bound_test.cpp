// The Cramer-Rao bound (core/include/radbias/bound.h), called directly: it
// is the inverse of a proper information matrix at the truth, and it moves
// with the data and the noise exactly as an inverse Fisher information must
// (twice the plots: 1/sqrt(2) of the standard deviation; twice the noise:
// twice the standard deviation; the first half of the run: wider).
#include "radbias/bound.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

struct SimulatedRun {
  Scenario scenario;
  std::vector<SimulatedPlot> plots;
};

const SimulatedRun& paper_run() {
  static const SimulatedRun kRun = [] {
    SimulatedRun run;
    const auto scenario = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
    EXPECT_TRUE(scenario.ok()) << scenario.error();
    run.scenario = *scenario;
    run.plots = simulate(run.scenario, 1);
    return run;
  }();
  return kRun;
}

double component(const RadarBias& b, int c) {
  const double values[3] = {b.range_offset_m, b.range_gain, b.azimuth_offset_rad};
  return values[c];
}

TEST(Bound, IsSymmetricPositiveDefiniteAndCarriesTheTruth) {
  const SimulatedRun& run = paper_run();
  const auto bound = cramer_rao_bound(run.scenario, run.plots, EstimatorOptions{});
  ASSERT_TRUE(bound.ok()) << bound.error();
  const Eigen::MatrixXd& c = bound->covariance;
  ASSERT_EQ(c.rows(), 6);
  ASSERT_EQ(c.cols(), 6);
  EXPECT_LT((c - c.transpose()).norm(), 1e-12 * c.norm());
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(c).eigenvalues().minCoeff(), 0.0);
  ASSERT_EQ(bound->radars.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const RadarEstimate& r = bound->radars[i];
    EXPECT_EQ(r.id, run.scenario.radars[i].radar.id);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(component(r.bias, k), component(run.scenario.radars[i].bias, k));
      EXPECT_NEAR(component(r.std, k), std::sqrt(c(3 * i + k, 3 * i + k)),
                  1e-12 * component(r.std, k));
    }
  }
  // The paper's geometry over 15 minutes: tens of metres, hundredths of a
  // per cent, tenths of a milliradian (samples/paper-two-radar's estimate
  // reports 46 m, 0.042 %, 0.23 mrad).
  EXPECT_GT(bound->radars[0].std.range_offset_m, 20.0);
  EXPECT_LT(bound->radars[0].std.range_offset_m, 100.0);
}

TEST(Bound, TwiceThePlotsShrinkTheStandardDeviationBySqrtTwo) {
  const SimulatedRun& run = paper_run();
  std::vector<SimulatedPlot> doubled;
  for (const SimulatedPlot& p : run.plots) {
    doubled.push_back(p);
    doubled.push_back(p);
  }
  const auto once = cramer_rao_bound(run.scenario, run.plots, EstimatorOptions{});
  const auto twice = cramer_rao_bound(run.scenario, doubled, EstimatorOptions{});
  ASSERT_TRUE(once.ok()) << once.error();
  ASSERT_TRUE(twice.ok()) << twice.error();
  // Every block of the information doubles, so does its Schur complement:
  // the covariance halves exactly.
  EXPECT_LT((twice->covariance - 0.5 * once->covariance).norm(), 1e-9 * once->covariance.norm());
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(component(twice->radars[i].std, k),
                  component(once->radars[i].std, k) / std::sqrt(2.0),
                  1e-9 * component(once->radars[i].std, k));
    }
  }
}

TEST(Bound, TwiceTheNoiseDoublesTheStandardDeviation) {
  const SimulatedRun& run = paper_run();
  Scenario noisier = run.scenario;
  for (SimulatedRadar& radar : noisier.radars) {
    radar.radar.noise.sigma_range_m *= 2.0;
    radar.radar.noise.sigma_elevation_rad *= 2.0;
    radar.radar.noise.sigma_azimuth_rad *= 2.0;
  }
  const auto quiet = cramer_rao_bound(run.scenario, run.plots, EstimatorOptions{});
  const auto noisy = cramer_rao_bound(noisier, run.plots, EstimatorOptions{});
  ASSERT_TRUE(quiet.ok()) << quiet.error();
  ASSERT_TRUE(noisy.ok()) << noisy.error();
  EXPECT_LT((noisy->covariance - 4.0 * quiet->covariance).norm(),
            1e-9 * 4.0 * quiet->covariance.norm());
}

TEST(Bound, TheFirstHalfOfTheRunBoundsLessTightly) {
  const SimulatedRun& run = paper_run();
  std::vector<SimulatedPlot> first_half;
  for (const SimulatedPlot& p : run.plots) {
    if (p.plot.time_s < 0.5 * run.scenario.duration_s) first_half.push_back(p);
  }
  const auto half = cramer_rao_bound(run.scenario, first_half, EstimatorOptions{});
  const auto full = cramer_rao_bound(run.scenario, run.plots, EstimatorOptions{});
  ASSERT_TRUE(half.ok()) << half.error();
  ASSERT_TRUE(full.ok()) << full.error();
  for (int i = 0; i < 2; ++i) {
    for (int k = 0; k < 3; ++k) {
      // Fewer plots carry less information: never a tighter bound.
      EXPECT_GT(component(half->radars[i].std, k), 1.05 * component(full->radars[i].std, k))
          << i << " " << k;
    }
  }
}

}  // namespace
}  // namespace radbias
