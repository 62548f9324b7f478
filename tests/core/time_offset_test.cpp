// Per-radar time offsets (issue: clocks that are off): the observation's
// time columns, the gauge that a relative estimate needs, the simulator's
// clocks and every method on three-radar-clocks.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "clocks_scenario.h"
#include "radbias/bound.h"
#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"
#include "radbias/synchroniser.h"
#include "sigma_bound.h"

namespace radbias {
namespace {

using testing::clocks_scenario;
using testing::expect_sigmas_near_bound;
using testing::plots_from;
using testing::plots_of;
using testing::true_offsets_about_mean;

TEST(TimeOffset, TheSimulatorStampsPlotsWithTheRadarsClock) {
  Scenario scenario = clocks_scenario();
  const std::vector<SimulatedPlot> plots = simulate(scenario, 1);
  for (SimulatedRadar& r : scenario.radars) {
    r.bias.time_offset_s = 0.0;
    r.drift_per_hour.time_offset_s = 0.0;
  }
  const std::vector<SimulatedPlot> true_time = simulate(scenario, 1);
  ASSERT_EQ(plots.size(), true_time.size());
  // The same plots (the clock moves their stamps, not the beam), each
  // stamped with its radar's offset plus drift at its true time.
  auto key_less = [](const SimulatedPlot* a, const SimulatedPlot* b) {
    return std::tie(a->plot.radar_id, a->plot.target_id, a->truth.range_m) <
           std::tie(b->plot.radar_id, b->plot.target_id, b->truth.range_m);
  };
  std::vector<const SimulatedPlot*> stamped;
  std::vector<const SimulatedPlot*> truth;
  stamped.reserve(plots.size());
  truth.reserve(true_time.size());
  for (const SimulatedPlot& p : plots) stamped.push_back(&p);
  for (const SimulatedPlot& p : true_time) truth.push_back(&p);
  std::sort(stamped.begin(), stamped.end(), key_less);
  std::sort(truth.begin(), truth.end(), key_less);
  const Scenario original = clocks_scenario();
  for (std::size_t k = 0; k < stamped.size(); ++k) {
    ASSERT_EQ(stamped[k]->plot.radar_id, truth[k]->plot.radar_id);
    ASSERT_EQ(stamped[k]->truth.range_m, truth[k]->truth.range_m);
    const SimulatedRadar& radar = original.radars[stamped[k]->plot.radar_id - 1];
    const double expected = bias_at(radar, truth[k]->plot.time_s).time_offset_s;
    EXPECT_NEAR(stamped[k]->plot.time_s - truth[k]->plot.time_s, expected, 1e-9);
  }
  // Radar 2's clock drifts 0.01 s an hour: a plot near the end of the
  // 1200 s is stamped about 3 ms late.
  EXPECT_NEAR(bias_at(original.radars[1], 1200.0).time_offset_s, 0.01 / 3.0, 1e-12);
}

TEST(TimeOffset, TheTimeColumnsCancelForAClockErrorCommonToBothRadars) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  EstimatorOptions options;
  options.estimate_time = true;
  options.time_reference = 3;
  const auto layout = make_layout(radars, options);
  ASSERT_TRUE(layout.ok()) << layout.error();
  EXPECT_EQ(layout->per_radar(), 4);
  EXPECT_EQ(layout->time_gauge, 2);
  EXPECT_EQ(layout->gauge_index(), 11);
  SyncCounters counters;
  const auto observations =
      form_observations(radars, plots_of(scenario, 1), *layout, options.sync, &counters);
  ASSERT_TRUE(observations.ok()) << observations.error();
  ASSERT_GT(observations->size(), 1000u);
  const int t = layout->time_column();
  int between_free_radars = 0;
  std::vector<double> speeds;
  for (const Observation& obs : *observations) {
    // Radar 3 (index 2) is held: its column is zero.
    if (obs.radar_a == 2) {
      EXPECT_TRUE(obs.h_a.col(t).isZero());
    }
    if (obs.radar_b == 2) {
      EXPECT_TRUE(obs.h_b.col(t).isZero());
    }
    if (obs.radar_a == 2 || obs.radar_b == 2) continue;
    ++between_free_radars;
    // -v for both sides.
    EXPECT_EQ(obs.h_a.col(t), obs.h_b.col(t));
    speeds.push_back(obs.h_a.col(t).norm());
    // Both clocks late by the same 1 s: H X = 0.
    Eigen::VectorXd x = Eigen::VectorXd::Zero(layout->size());
    for (int i = 0; i < layout->radar_count; ++i) x(layout->offset(i) + t) = 1.0;
    EXPECT_LT(obs.predict(x, *layout).norm(), 1e-9);
  }
  // The velocity is the synchronised track's: noisy on a young track, the
  // targets' 150-260 m/s in the middle.
  std::nth_element(speeds.begin(), speeds.begin() + static_cast<std::ptrdiff_t>(speeds.size() / 2),
                   speeds.end());
  EXPECT_GT(speeds[speeds.size() / 2], 150.0);
  EXPECT_LT(speeds[speeds.size() / 2], 270.0);
  EXPECT_GT(between_free_radars, 1000);
}

TEST(TimeOffset, TheReferenceRadarIsZeroAndTheMeanReferenceSumsToZero) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<Plot> plots = plots_of(scenario, 2);
  for (EstimationMethod method : {EstimationMethod::kWls, EstimationMethod::kMl}) {
    EstimatorOptions options;
    options.method = method;
    options.estimate_time = true;
    const auto mean = estimate_biases(radars, plots, options);
    options.time_reference = 2;
    const auto radar2 = estimate_biases(radars, plots, options);
    ASSERT_TRUE(mean.ok()) << mean.error();
    ASSERT_TRUE(radar2.ok()) << radar2.error();
    EXPECT_EQ(mean->time_reference, "mean");
    EXPECT_EQ(radar2->time_reference, "2");
    double sum = 0.0;
    for (const RadarEstimate& r : mean->radars) {
      sum += r.bias.time_offset_s;
      EXPECT_GT(r.std.time_offset_s, 0.0);
    }
    EXPECT_NEAR(sum, 0.0, 1e-12) << to_string(method);
    EXPECT_EQ(radar2->radars[1].bias.time_offset_s, 0.0);
    EXPECT_EQ(radar2->radars[1].std.time_offset_s, 0.0);
    // A change of reference shifts every offset alike and leaves the
    // other biases where they were: exactly for wls, whose common time
    // offset is an exact null direction, within 0.15 sigma for ml,
    // whose trajectory splines absorb a common shift only approximately.
    const double tolerance = method == EstimationMethod::kWls ? 1e-6 : 0.15;
    const double shift = mean->radars[1].bias.time_offset_s;
    for (std::size_t i = 0; i < radars.size(); ++i) {
      EXPECT_NEAR(radar2->radars[i].bias.time_offset_s, mean->radars[i].bias.time_offset_s - shift,
                  tolerance * mean->radars[i].std.time_offset_s)
          << to_string(method) << " radar " << radars[i].id;
      EXPECT_NEAR(radar2->radars[i].bias.range_offset_m, mean->radars[i].bias.range_offset_m,
                  tolerance * mean->radars[i].std.range_offset_m);
    }
    // dt1 - dt3 is the same in both: its standard deviation too.
    const double var_mean = mean->solution.covariance(3, 3) + mean->solution.covariance(11, 11) -
                            2.0 * mean->solution.covariance(3, 11);
    const double var_radar2 = radar2->solution.covariance(3, 3) +
                              radar2->solution.covariance(11, 11) -
                              2.0 * radar2->solution.covariance(3, 11);
    EXPECT_NEAR(std::sqrt(var_radar2), std::sqrt(var_mean), tolerance * std::sqrt(var_mean));
  }
}

// The one re-referencing (refer_time_offsets_to_mean), over some radars of a
// layout: theirs sum to zero and keep their differences, every other
// component and every other radar's rows and columns stay as they were.
TEST(TimeOffset, TheMeanOfSomeRadarsLeavesTheOthersAlone) {
  const BiasLayout layout{3, false, true, 0};
  const int p = layout.size();
  const int t = layout.time_column();
  Eigen::VectorXd x(p);
  for (int k = 0; k < p; ++k) x(k) = 0.5 + 0.25 * k;
  Eigen::MatrixXd root(p, p);
  for (int r = 0; r < p; ++r) {
    for (int c = 0; c < p; ++c) root(r, c) = std::sin(1.0 + r * 7.0 + c * 3.0);
  }
  const Eigen::MatrixXd covariance = root * root.transpose();
  const std::vector<bool> among{true, false, true};
  Eigen::VectorXd y = x;
  Eigen::MatrixXd cy = covariance;
  refer_time_offsets_to_mean(layout, &y, &cy, among);
  const int t0 = layout.offset(0) + t;
  const int t2 = layout.offset(2) + t;
  EXPECT_NEAR(y(t0) + y(t2), 0.0, 1e-15);
  EXPECT_NEAR(y(t0) - y(t2), x(t0) - x(t2), 1e-15);
  for (int k = 0; k < p; ++k) {
    if (k == t0 || k == t2) continue;
    EXPECT_EQ(y(k), x(k)) << k;
    for (int j = 0; j < p; ++j) {
      if (j == t0 || j == t2) continue;
      EXPECT_EQ(cy(k, j), covariance(k, j)) << k << "," << j;
    }
  }
  // var(dt0 - (dt0 + dt2) / 2) = var(dt0 - dt2) / 4.
  const double var_difference = covariance(t0, t0) + covariance(t2, t2) - 2.0 * covariance(t0, t2);
  EXPECT_NEAR(cy(t0, t0), var_difference / 4.0, 1e-12);
  EXPECT_NEAR(cy(t0, t2), -var_difference / 4.0, 1e-12);
  // Every radar named is every radar: the offline call, bit for bit.
  Eigen::VectorXd all = x;
  Eigen::MatrixXd call = covariance;
  refer_time_offsets_to_mean(layout, &all, &call);
  Eigen::VectorXd named = x;
  Eigen::MatrixXd cnamed = covariance;
  refer_time_offsets_to_mean(layout, &named, &cnamed, {true, true, true});
  EXPECT_EQ(all, named);
  EXPECT_EQ(call, cnamed);
  EXPECT_NEAR(all(t0) + all(layout.offset(1) + t) + all(t2), 0.0, 1e-14);
}

TEST(TimeOffset, EveryMethodRecoversTheClocksAndKeepsTheRangeOffsetsUnbiased) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 4);
  const std::vector<Plot> plots = plots_from(simulated);
  EstimatorOptions bound_options;
  bound_options.estimate_time = true;  // time offsets against the mean, as estimated
  const auto bound = cramer_rao_bound(scenario, simulated, bound_options);
  ASSERT_TRUE(bound.ok()) << bound.error();
  const std::vector<double> truth = true_offsets_about_mean(scenario);
  for (EstimationMethod method :
       {EstimationMethod::kWls, EstimationMethod::kIterated, EstimationMethod::kMl}) {
    EstimatorOptions options;
    options.method = method;
    options.estimate_time = true;
    const auto estimate = estimate_biases(radars, plots, options);
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    for (std::size_t i = 0; i < radars.size(); ++i) {
      const RadarEstimate& r = estimate->radars[i];
      const RadarBias& true_bias = scenario.radars[i].bias;
      // Within 3 sigma, and the sigma itself near the bound of these plots
      // (measured: ml 0.99-1.00 times it; wls and iterated 1.3-2.2 times,
      // what the pairing of plots into observations loses, seen through a
      // cluster jackknife that is itself an estimate).
      const bool ml = method == EstimationMethod::kMl;
      {
        SCOPED_TRACE(to_string(method) + " radar " + std::to_string(r.id));
        expect_sigmas_near_bound(r.std, bound->radars[i].std, ml ? 0.9 : 0.8, ml ? 1.1 : 3.0,
                                 /*time_offset=*/true);
      }
      EXPECT_NEAR(r.bias.time_offset_s, truth[i], 3.0 * r.std.time_offset_s)
          << to_string(method) << " radar " << r.id;
      EXPECT_NEAR(r.bias.range_offset_m, true_bias.range_offset_m, 3.0 * r.std.range_offset_m)
          << to_string(method) << " radar " << r.id;
      EXPECT_NEAR(r.bias.range_gain, true_bias.range_gain, 3.0 * r.std.range_gain)
          << to_string(method) << " radar " << r.id;
      EXPECT_NEAR(r.bias.azimuth_offset_rad, true_bias.azimuth_offset_rad,
                  3.0 * r.std.azimuth_offset_rad)
          << to_string(method) << " radar " << r.id;
    }
  }
}

TEST(TimeOffset, IgnoringTheClocksBiasesTheRangeGains) {
  // What the time offsets are for: without them, ml puts the clocks into
  // the other biases, many sigmas off in the same data.
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<Plot> plots = plots_of(scenario, 4);
  EstimatorOptions options;
  options.method = EstimationMethod::kMl;
  const auto estimate = estimate_biases(radars, plots, options);
  ASSERT_TRUE(estimate.ok()) << estimate.error();
  double worst_sigmas = 0.0;
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const RadarEstimate& r = estimate->radars[i];
    worst_sigmas =
        std::max(worst_sigmas, std::abs(r.bias.range_gain - scenario.radars[i].bias.range_gain) /
                                   r.std.range_gain);
  }
  EXPECT_GT(worst_sigmas, 4.0);
}

TEST(TimeOffset, TheBoundHasTheTimeOffsetsAndMlIsNearIt) {
  const Scenario scenario = clocks_scenario();
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 5);
  EstimatorOptions options;
  options.method = EstimationMethod::kMl;
  options.estimate_time = true;
  const auto bound = cramer_rao_bound(scenario, simulated, options);
  ASSERT_TRUE(bound.ok()) << bound.error();
  const std::vector<Plot> plots = plots_from(simulated);
  const auto estimate = estimate_biases(scenario_radars(scenario), plots, options);
  ASSERT_TRUE(estimate.ok()) << estimate.error();
  const std::vector<double> truth = true_offsets_about_mean(scenario);
  for (std::size_t i = 0; i < scenario.radars.size(); ++i) {
    EXPECT_NEAR(bound->radars[i].bias.time_offset_s, truth[i], 1e-12);
    const double bound_std = bound->radars[i].std.time_offset_s;
    EXPECT_GT(bound_std, 0.002);
    EXPECT_LT(bound_std, 0.1);
    // ml's reported sigma is its inverse Fisher information at the
    // estimate: within a few per cent of the bound at the truth.
    EXPECT_NEAR(estimate->radars[i].std.time_offset_s, bound_std, 0.1 * bound_std);
  }
}

TEST(TimeOffset, TheServicesEstimatorFindsTheClocksAsOfflineMlDoes) {
  // OnlineEstimator with ml on its window, as radbias-service runs it with
  // estimator.estimate_time: true, against radbias estimate --time-offset.
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 6);
  const std::vector<Plot> plots = plots_from(simulated);
  EstimatorOptions bound_options;
  bound_options.estimate_time = true;
  const auto bound = cramer_rao_bound(scenario, simulated, bound_options);
  ASSERT_TRUE(bound.ok()) << bound.error();
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kMl;
  options.estimator.estimate_time = true;
  options.window_s = 3600.0;
  options.solve_every_observations = 2000;
  options.threads = 1;
  OnlineEstimator online(options);
  for (const Radar& radar : radars) ASSERT_TRUE(online.set_radar(radar).ok());
  for (const Plot& plot : plots) online.add_plot(plot);
  online.flush_silent();
  EstimatorOptions offline_options;
  offline_options.method = EstimationMethod::kMl;
  offline_options.estimate_time = true;
  const auto offline = estimate_biases(radars, plots, offline_options);
  ASSERT_TRUE(offline.ok()) << offline.error();
  const std::vector<double> truth = true_offsets_about_mean(scenario);
  double sum = 0.0;
  for (std::size_t i = 0; i < radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(radars[i].id));
    const RadarEstimateState& state = online.estimate().radars[i];
    ASSERT_TRUE(state.has_solution) << online.estimate().message;
    const RadarEstimate& reference = offline->radars[i];
    EXPECT_NEAR(state.bias.time_offset_s, truth[i], 3.0 * state.std.time_offset_s);
    // ml on the window's plots attains the bound (measured 0.99-1.01 times
    // it); the offline sigmas follow from the comparison below.
    expect_sigmas_near_bound(state.std, bound->radars[i].std, 0.9, 1.1, /*time_offset=*/true);
    EXPECT_NEAR(state.bias.time_offset_s, reference.bias.time_offset_s,
                0.2 * reference.std.time_offset_s);
    EXPECT_NEAR(state.std.time_offset_s, reference.std.time_offset_s,
                0.05 * reference.std.time_offset_s);
    EXPECT_NEAR(state.bias.range_gain, reference.bias.range_gain, 0.2 * reference.std.range_gain);
    sum += state.bias.time_offset_s;
  }
  EXPECT_NEAR(sum, 0.0, 1e-9);
  EXPECT_GT(online.estimate().deg, 0.0);
  EXPECT_TRUE(check_options(options).ok());
  // wls online takes no time offsets: refused by name.
  options.estimator.method = EstimationMethod::kWls;
  ASSERT_FALSE(check_options(options).ok());
  EXPECT_NE(check_options(options).error().find("time_offset"), std::string::npos);
}

TEST(TimeOffset, RefusesWhatItCannotDo) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<Plot> plots = plots_of(scenario, 1);
  EstimatorOptions options;
  options.estimate_time = true;
  options.time_reference = 9;
  auto estimate = estimate_biases(radars, plots, options);
  ASSERT_FALSE(estimate.ok());
  EXPECT_NE(estimate.error().find("time reference radar 9 is not among the sites"),
            std::string::npos)
      << estimate.error();
}

// Pruning with time offsets: the held radar's gauge is carried through the
// pass (Deg of the gauge-fixed matrix, not 0 for a singular one), so the
// pass drops observations and every method that prunes still finds the
// clocks, against the mean and against a radar held at 0.
TEST(TimeOffset, EveryMethodPrunesAndStillRecoversTheClocks) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<Plot> plots = plots_of(scenario, 4);
  const std::vector<double> truth = true_offsets_about_mean(scenario);
  for (EstimationMethod method :
       {EstimationMethod::kWls, EstimationMethod::kIterated, EstimationMethod::kMl}) {
    for (const std::optional<std::uint16_t> reference :
         {std::optional<std::uint16_t>(), std::optional<std::uint16_t>(radars[1].id)}) {
      EstimatorOptions options;
      options.method = method;
      options.estimate_time = true;
      options.prune = true;
      options.time_reference = reference;
      const auto estimate = estimate_biases(radars, plots, options);
      ASSERT_TRUE(estimate.ok()) << estimate.error();
      const std::string what = to_string(method) + (reference ? " held radar" : " mean");
      EXPECT_TRUE(estimate->pruned) << what;
      EXPECT_GT(estimate->deg_all, 0.0) << what;
      EXPECT_GT(estimate->deg, estimate->deg_all) << what;
      EXPECT_LT(estimate->observations_used, estimate->observations_total) << what;
      const double held = reference ? truth[1] : 0.0;
      for (std::size_t i = 0; i < radars.size(); ++i) {
        const RadarEstimate& r = estimate->radars[i];
        if (reference && i == 1) {
          EXPECT_EQ(r.bias.time_offset_s, 0.0) << what;
          continue;
        }
        EXPECT_GT(r.std.time_offset_s, 0.0) << what << " radar " << r.id;
        EXPECT_NEAR(r.bias.time_offset_s, truth[i] - held, 4.0 * r.std.time_offset_s)
            << what << " radar " << r.id;
        EXPECT_NEAR(r.bias.range_offset_m, scenario.radars[i].bias.range_offset_m,
                    4.0 * r.std.range_offset_m)
            << what << " radar " << r.id;
      }
    }
  }
}

}  // namespace
}  // namespace radbias
