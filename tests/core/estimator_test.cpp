// The estimation chain on simulated plots: every method, with and without
// pruning, on noise-free data.
#include "radbias/estimator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

// The plots of a scenario with the noise left out: each measurement is its
// true value under the true bias (the estimator still weights with the sigmas).
std::vector<Plot> noise_free_plots(const Scenario& scenario) {
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(scenario, 7)) {
    Plot plot = p.plot;
    for (const SimulatedRadar& r : scenario.radars) {
      if (r.radar.id == plot.radar_id) plot.measurement = apply_bias(p.truth, r.bias);
    }
    plots.push_back(plot);
  }
  return plots;
}

double relative_error(const RadarBias& estimate, const RadarBias& truth, int c) {
  const double e[3] = {estimate.range_offset_m, estimate.range_gain, estimate.azimuth_offset_rad};
  const double t[3] = {truth.range_offset_m, truth.range_gain, truth.azimuth_offset_rad};
  return std::abs(e[c] - t[c]) / std::abs(t[c]);
}

class NoiseFree : public ::testing::TestWithParam<const char*> {};

TEST_P(NoiseFree, IteratedAndMlRecoverExactlyWhereWlsKeepsItsLinearisationError) {
  const auto scenario = io::read_scenario_yaml(GetParam());
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<Radar> radars = scenario_radars(*scenario);
  const std::vector<Plot> plots = noise_free_plots(*scenario);
  double worst[3] = {0.0, 0.0, 0.0};  // wls, iterated, ml
  const EstimationMethod methods[3] = {EstimationMethod::kWls, EstimationMethod::kIterated,
                                       EstimationMethod::kMl};
  for (int m = 0; m < 3; ++m) {
    EstimatorOptions options;
    options.method = methods[m];
    const auto estimate = estimate_biases(radars, plots, options);
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    EXPECT_TRUE(estimate->converged) << to_string(methods[m]);
    for (std::size_t i = 0; i < radars.size(); ++i) {
      for (int c = 0; c < 3; ++c) {
        worst[m] = std::max(worst[m],
                            relative_error(estimate->radars[i].bias, scenario->radars[i].bias, c));
      }
    }
  }
  std::printf("worst relative error: wls %.2e iterated %.2e ml %.2e\n", worst[0], worst[1],
              worst[2]);
  // Single-pass WLS keeps a second-order error of about 1-3 % (wls_test.cpp).
  EXPECT_GT(worst[0], 5e-3);
  // Iterated keeps only the track filter's approximation of the curved
  // flight (measured 1.5e-3 on paper-two-radar), ten times less; ml's spline
  // follows the flight to a few metres (measured below 1e-5).
  EXPECT_LT(worst[1], 3e-3);
  EXPECT_LT(worst[2], 1e-4);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, NoiseFree, ::testing::Values("scenarios/paper-two-radar.yaml"));

// Every method reports the phases it runs, each once, in the order they
// end (estimate_phase.h); being told changes nothing.
TEST(Estimator, EveryMethodReportsEachOfItsPhasesOnceAsItEnds) {
  const auto scenario = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(*scenario, 3)) plots.push_back(p.plot);
  using P = EstimatePhase;
  const std::vector<std::tuple<EstimationMethod, bool, std::vector<EstimatePhase>>> cases = {
      {EstimationMethod::kMl,
       false,
       {P::kSynchronise, P::kMlStart, P::kSegments, P::kLikelihood, P::kCovariance}},
      {EstimationMethod::kMl,
       true,
       {P::kSynchronise, P::kPrune, P::kMlStart, P::kSegments, P::kLikelihood, P::kCovariance}},
      {EstimationMethod::kWls, false, {P::kSynchronise, P::kSolve}},
      {EstimationMethod::kWls, true, {P::kSynchronise, P::kPrune, P::kSolve}},
      {EstimationMethod::kIterated, true, {P::kSynchronise, P::kPrune, P::kSolve, P::kIterate}}};
  for (const auto& [method, prune, expected] : cases) {
    SCOPED_TRACE(to_string(method) + (prune ? " pruned" : ""));
    EstimatorOptions options;
    options.method = method;
    options.prune = prune;
    std::vector<EstimatePhase> phases;
    options.phase_done = [&](EstimatePhase phase) { phases.push_back(phase); };
    const auto timed = estimate_biases(scenario_radars(*scenario), plots, options);
    ASSERT_TRUE(timed.ok()) << timed.error();
    EXPECT_EQ(phases, expected);
    options.phase_done = nullptr;
    const auto untimed = estimate_biases(scenario_radars(*scenario), plots, options);
    ASSERT_TRUE(untimed.ok()) << untimed.error();
    EXPECT_EQ(timed->solution.x, untimed->solution.x);
  }
}

TEST(Estimator, PhaseNamesAreDistinct) {
  std::set<std::string> names;
  for (int k = 0; k <= static_cast<int>(EstimatePhase::kAdsbCheck); ++k) {
    names.insert(phase_name(static_cast<EstimatePhase>(k)));
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(EstimatePhase::kAdsbCheck) + 1);
  EXPECT_STREQ(phase_name(EstimatePhase::kSynchronise), "synchronise");
  EXPECT_STREQ(phase_name(EstimatePhase::kAdsbCheck), "adsb_check");
}

TEST(Estimator, PruningWorksWithEveryMethod) {
  const auto scenario = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(*scenario, 3)) plots.push_back(p.plot);
  for (EstimationMethod method :
       {EstimationMethod::kWls, EstimationMethod::kIterated, EstimationMethod::kMl}) {
    EstimatorOptions options;
    options.method = method;
    const auto all = estimate_biases(scenario_radars(*scenario), plots, options);
    options.prune = true;
    const auto pruned = estimate_biases(scenario_radars(*scenario), plots, options);
    ASSERT_TRUE(all.ok()) << all.error();
    ASSERT_TRUE(pruned.ok()) << pruned.error();
    EXPECT_LT(pruned->observations_used, all->observations_used) << to_string(method);
    // Deg before pruning is that of all the data; the pass raises it. (ml
    // without pruning sums the normal matrix on two threads, in another
    // order: Deg agrees to rounding amplified by cond(A) ~ 1e12.)
    EXPECT_NEAR(pruned->deg_all, all->deg_all, 1e-9 * all->deg_all) << to_string(method);
    EXPECT_GT(pruned->deg, pruned->deg_all) << to_string(method);
    if (method == EstimationMethod::kMl) {
      EXPECT_LT(pruned->plots_used, all->plots_used);
    }
    // A smaller subset of the same data: a wider, not a narrower, spread.
    EXPECT_GT(pruned->radars[0].std.range_offset_m, all->radars[0].std.range_offset_m)
        << to_string(method);
    // Every method reports its own fit: the simulation's noise is the
    // model's, so the normalised chi-square is near 1 (ml's over the plots,
    // wls's over the pair observations, whose linearisation adds a little).
    EXPECT_GT(all->solution.chi_square, 0.0) << to_string(method);
    EXPECT_NEAR(all->solution.chi_square_normalised, 1.0, 0.2) << to_string(method);
  }
}

}  // namespace
}  // namespace radbias

namespace radbias {
namespace {

class TurningTargets : public ::testing::TestWithParam<EstimationMethod> {};

TEST_P(TurningTargets, DoNotBiasTheEstimateBeyondItsReportedSpread) {
  const auto scenario = io::read_scenario_yaml("scenarios/three-radar-turning.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<Radar> radars = scenario_radars(*scenario);
  constexpr int kRuns = 12;
  const int parameters = 3 * static_cast<int>(radars.size());
  std::vector<double> sum(parameters, 0.0);
  std::vector<double> sum_std(parameters, 0.0);
  EstimatorOptions options;
  options.method = GetParam();
  int restarts = 0;
  for (int run = 0; run < kRuns; ++run) {
    std::vector<Plot> plots;
    for (const SimulatedPlot& p : simulate(*scenario, 500 + run)) plots.push_back(p.plot);
    const auto estimate = estimate_biases(radars, plots, options);
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    restarts += estimate->sync.manoeuvre_restarts;
    for (int k = 0; k < parameters; ++k) {
      const RadarEstimate& r = estimate->radars[k / 3];
      const double values[3] = {r.bias.range_offset_m, r.bias.range_gain,
                                r.bias.azimuth_offset_rad};
      const double stds[3] = {r.std.range_offset_m, r.std.range_gain, r.std.azimuth_offset_rad};
      sum[k] += values[k % 3];
      sum_std[k] += stds[k % 3];
    }
  }
  EXPECT_GT(restarts, 0) << "the turns should exercise the manoeuvre gate";
  for (int k = 0; k < parameters; ++k) {
    const RadarBias& truth = scenario->radars[k / 3].bias;
    const double t[3] = {truth.range_offset_m, truth.range_gain, truth.azimuth_offset_rad};
    const double bias = sum[k] / kRuns - t[k % 3];
    const double reported = sum_std[k] / kRuns;
    std::printf("%s radar %d parameter %d: mean - truth %10.3g, reported std %10.3g (%.2f)\n",
                to_string(GetParam()).c_str(), k / 3 + 1, k % 3, bias, reported, bias / reported);
    // The mean of 12 runs has a standard error of 0.29 reported sigma; a turn
    // bias beyond one reported sigma would show. Single-pass WLS keeps its
    // linearisation error besides (3 % of each bias, wls_test.cpp): its
    // azimuth offsets come out 0.3 mrad low here, as on straight flights.
    const double linearisation = GetParam() == EstimationMethod::kWls ? 0.03 : 0.0;
    EXPECT_LT(std::abs(bias), reported + linearisation * std::abs(t[k % 3]))
        << "radar " << k / 3 + 1 << " parameter " << k % 3;
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, TurningTargets,
                         ::testing::Values(EstimationMethod::kWls, EstimationMethod::kIterated,
                                           EstimationMethod::kMl),
                         [](const auto& info) { return to_string(info.param); });

}  // namespace
}  // namespace radbias
