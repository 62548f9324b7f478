// Honest standard deviations: over many simulated runs the spread of each
// estimate and the mean reported standard deviation agree, for every method;
// no method beats the Cramer-Rao bound and ml attains it.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "radbias/bound.h"
#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/monte_carlo.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

double component(const RadarBias& b, int c) {
  const double values[3] = {b.range_offset_m, b.range_gain, b.azimuth_offset_rad};
  return values[c];
}

class Calibration : public ::testing::TestWithParam<EstimationMethod> {};

TEST_P(Calibration, SpreadOfEstimatesMatchesReportedStdOverFiftyRuns) {
  const auto scenario = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<Radar> radars = scenario_radars(*scenario);
  constexpr int kRuns = 50;
  constexpr int kParameters = 6;
  // Per parameter, each run's estimate and reported standard deviation.
  std::vector<double> values[kParameters];
  std::vector<double> reported_std[kParameters];
  EstimatorOptions options;
  options.method = GetParam();
  for (int run = 0; run < kRuns; ++run) {
    std::vector<Plot> plots;
    for (const SimulatedPlot& p : simulate(*scenario, 1000 + run)) plots.push_back(p.plot);
    const auto estimate = estimate_biases(radars, plots, options);
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    ASSERT_NE(estimate->solution.covariance_kind, CovarianceKind::kInverseNormal);
    ASSERT_TRUE(estimate->converged);
    for (int k = 0; k < kParameters; ++k) {
      const RadarEstimate& r = estimate->radars[k / 3];
      values[k].push_back(component(r.bias, k % 3));
      reported_std[k].push_back(component(r.std, k % 3));
    }
  }
  // The Cramer-Rao bound of the plot model for this geometry (the plot times
  // of seed 1000; they differ little between seeds).
  const auto bound = cramer_rao_bound(*scenario, simulate(*scenario, 1000), options);
  ASSERT_TRUE(bound.ok()) << bound.error();
  const char* names[3] = {"range_offset_m", "range_gain", "azimuth_offset_rad"};
  for (int k = 0; k < kParameters; ++k) {
    // The statistics of radbias montecarlo's table, computed as it does.
    const double truth = component(scenario->radars[k / 3].bias, k % 3);
    const double crlb = component(bound->radars[k / 3].std, k % 3);
    const ParameterStats stats = parameter_stats(values[k], reported_std[k], truth, crlb);
    const double mean = stats.estimate.mean;
    const double spread = stats.estimate.std;
    const double reported = stats.reported_std_mean;
    const std::string what =
        std::string(names[k % 3]) + " of radar " + std::to_string(scenario->radars[k / 3].radar.id);
    std::printf(
        "%-30s truth %10.4g mean %10.4g spread %9.3g reported %9.3g reported/spread %.3f "
        "crlb %9.3g spread/crlb %.3f\n",
        what.c_str(), truth, mean, spread, reported, stats.reported_over_spread, crlb,
        stats.spread_over_crlb);
    EXPECT_GT(stats.reported_over_spread, 0.75) << what;
    EXPECT_LT(stats.reported_over_spread, 1.25) << what;
    // Unbiased within three standard errors of the mean, up to single-pass
    // WLS's linearisation error (3 % of the bias, see wls_test.cpp).
    const double linearisation = GetParam() == EstimationMethod::kWls ? 0.03 : 0.0;
    EXPECT_LT(std::abs(mean - truth),
              linearisation * std::abs(truth) + 3.0 * spread / std::sqrt(kRuns))
        << what;
    // No unbiased method beats the bound; 50 runs estimate a spread to about
    // 10 %, hence 0.8.
    EXPECT_GT(stats.spread_over_crlb, 0.8) << what;
    if (GetParam() == EstimationMethod::kMl) {
      EXPECT_LT(stats.spread_over_crlb, 1.25)
          << what << ": ml should attain the bound of its model";
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, Calibration,
                         ::testing::Values(EstimationMethod::kWls, EstimationMethod::kIterated,
                                           EstimationMethod::kMl),
                         [](const auto& info) { return to_string(info.param); });

}  // namespace
}  // namespace radbias
