// Honest standard deviations: over many simulated runs the spread of each
// estimate and the mean reported standard deviation agree.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

struct ParameterStats {
  double sum = 0.0;
  double sum_squares = 0.0;
  double sum_reported_std = 0.0;
};

TEST(Calibration, SpreadOfEstimatesMatchesReportedStdOverFiftyRuns) {
  const auto scenario = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<Radar> radars = scenario_radars(*scenario);
  constexpr int kRuns = 50;
  constexpr int kParameters = 6;
  ParameterStats stats[kParameters];
  for (int run = 0; run < kRuns; ++run) {
    std::vector<Plot> plots;
    for (const SimulatedPlot& p : simulate(*scenario, 1000 + run)) plots.push_back(p.plot);
    const auto estimate = estimate_biases(radars, plots, {});
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    ASSERT_EQ(estimate->solution.covariance_kind, CovarianceKind::kClusterJackknife);
    for (int i = 0; i < 2; ++i) {
      const RadarEstimate& r = estimate->radars[i];
      const double values[3] = {r.bias.range_offset_m, r.bias.range_gain,
                                r.bias.azimuth_offset_rad};
      const double stds[3] = {r.std.range_offset_m, r.std.range_gain, r.std.azimuth_offset_rad};
      for (int c = 0; c < 3; ++c) {
        stats[3 * i + c].sum += values[c];
        stats[3 * i + c].sum_squares += values[c] * values[c];
        stats[3 * i + c].sum_reported_std += stds[c];
      }
    }
  }
  const char* names[3] = {"range_offset_m", "range_gain", "azimuth_offset_rad"};
  for (int k = 0; k < kParameters; ++k) {
    const double mean = stats[k].sum / kRuns;
    const double spread = std::sqrt((stats[k].sum_squares - kRuns * mean * mean) / (kRuns - 1));
    const double reported = stats[k].sum_reported_std / kRuns;
    const SimulatedRadar& radar = scenario->radars[k / 3];
    const double truth[3] = {radar.bias.range_offset_m, radar.bias.range_gain,
                             radar.bias.azimuth_offset_rad};
    std::printf(
        "radar %u %-20s truth %12.6g mean %12.6g spread %10.4g reported %10.4g ratio %.3f\n",
        static_cast<unsigned>(radar.radar.id), names[k % 3], truth[k % 3], mean, spread, reported,
        reported / spread);
    EXPECT_GT(reported / spread, 0.75) << names[k % 3] << " of radar " << radar.radar.id;
    EXPECT_LT(reported / spread, 1.25) << names[k % 3] << " of radar " << radar.radar.id;
    // Unbiased up to single-pass WLS's linearisation error (3 % of the bias,
    // see wls_test.cpp) and three standard errors of the mean.
    EXPECT_LT(std::abs(mean - truth[k % 3]),
              0.03 * std::abs(truth[k % 3]) + 3.0 * spread / std::sqrt(kRuns))
        << names[k % 3];
  }
}

}  // namespace
}  // namespace radbias
