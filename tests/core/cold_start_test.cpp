// A cold start of the service's estimator (docs/online.md, "A solve that
// cannot run away") on scenarios/cold-start-north.yaml: few aircraft, long
// scans, noisy azimuths, flights across two radars' north. Every estimate it
// would publish is checked, not only the last.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/ml_estimator.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

constexpr double kPi = std::numbers::pi;

// deploy/radbias-service.yaml's estimator, on one thread.
OnlineEstimatorOptions shipped_options() {
  OnlineEstimatorOptions o = deployed_service_options();
  o.threads = 1;
  return o;
}

const Scenario& cold_start_north() {
  static const Scenario scenario = [] {
    auto read = io::read_scenario_yaml("scenarios/cold-start-north.yaml");
    EXPECT_TRUE(read.ok()) << read.error();
    return read.ok() ? *read : Scenario{};
  }();
  return scenario;
}

bool within(const RadarBias& b, const PlausibilityLimits& limits) {
  return std::abs(b.range_offset_m) <= limits.range_offset_m &&
         std::abs(b.range_gain) <= limits.range_gain &&
         std::abs(b.azimuth_offset_rad) <= limits.azimuth_offset_rad &&
         b.azimuth_offset_rad >= -kPi && b.azimuth_offset_rad < kPi;
}

struct ColdStartRun {
  int published = 0;  // radar estimates with a solution, over every update
  int outside = 0;    // of those, outside the limits or with an angle out of range
  OnlineEstimate final_estimate;
  OnlineCounters counters;
};

ColdStartRun cold_start(const Scenario& scenario, int seed, const OnlineEstimatorOptions& options) {
  ColdStartRun run;
  OnlineEstimator estimator(options);
  for (const Radar& radar : scenario_radars(scenario)) EXPECT_TRUE(estimator.set_radar(radar).ok());
  int sequence = -1;
  for (const SimulatedPlot& p : simulate(scenario, seed)) {
    estimator.add_plot(p.plot);
    const OnlineEstimate& estimate = estimator.estimate();
    if (estimate.sequence == sequence) continue;
    sequence = estimate.sequence;  // what the service would publish now
    for (const RadarEstimateState& state : estimate.radars) {
      if (!state.has_solution) continue;
      ++run.published;
      if (!within(state.bias, options.limits)) ++run.outside;
    }
  }
  estimator.flush_silent();
  run.final_estimate = estimator.estimate();
  run.counters = estimator.counters();
  return run;
}

TEST(ColdStart, EveryEstimateOnTheWayIsWithinThePlausibilityLimits) {
  const Scenario& scenario = cold_start_north();
  ASSERT_FALSE(scenario.radars.empty());
  for (int seed = 1; seed <= 6; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    OnlineEstimatorOptions options = shipped_options();
    options.hold_plots_for_sites = false;  // every site is known from the start
    const ColdStartRun run = cold_start(scenario, seed, options);
    EXPECT_GT(run.published, 300);
    EXPECT_EQ(run.outside, 0);
    // The first solves had too little to go on, and waited.
    EXPECT_GT(run.counters.solves_rejected[static_cast<int>(SolveRejection::kIllConditioned)], 0);
    EXPECT_EQ(run.counters.solves_rejected[static_cast<int>(SolveRejection::kImplausible)], 0);
    for (std::size_t i = 0; i < run.final_estimate.radars.size(); ++i) {
      const RadarEstimateState& state = run.final_estimate.radars[i];
      const RadarBias truth = scenario.radars[i].bias;
      ASSERT_TRUE(state.has_solution);
      EXPECT_NEAR(state.bias.range_offset_m, truth.range_offset_m, 4 * state.std.range_offset_m);
      EXPECT_NEAR(state.bias.range_gain, truth.range_gain, 4 * state.std.range_gain);
      EXPECT_NEAR(state.bias.azimuth_offset_rad, truth.azimuth_offset_rad,
                  4 * state.std.azimuth_offset_rad);
      EXPECT_LT(state.std.range_offset_m, 30.0);  // 14-15 m offline
    }
  }
}

TEST(ColdStart, ASolveOutsideTheLimitsIsRejectedAndNothingOutsideIsEverPublished) {
  // Radar 3's true range offset is 900 m: with a limit of 700 m no solution
  // that finds it may be published, whatever its status.
  OnlineEstimatorOptions options = shipped_options();
  options.limits.range_offset_m = 700.0;
  const ColdStartRun run = cold_start(cold_start_north(), 1, options);
  EXPECT_EQ(run.outside, 0);
  EXPECT_GT(run.counters.solves_rejected[static_cast<int>(SolveRejection::kImplausible)], 0);
  EXPECT_NE(run.final_estimate.message.find("solve rejected (implausible): radar 3: range offset"),
            std::string::npos)
      << run.final_estimate.message;
}

TEST(ColdStart, AnAzimuthTwoPiAwayComesBackInRange) {
  // The likelihood is 2 pi-periodic in an azimuth offset: a start 2 pi away
  // is the same model, and the estimate is reported in [-pi, pi).
  const Scenario& scenario = cold_start_north();
  const std::vector<Radar> radars = scenario_radars(scenario);
  std::vector<RadarModel> models(radars.begin(), radars.end());
  std::vector<IndexedPlot> plots;
  for (const SimulatedPlot& p : simulate(scenario, 1)) {
    for (int i = 0; i < static_cast<int>(radars.size()); ++i) {
      if (radars[i].id == p.plot.radar_id) plots.push_back({i, p.plot});
    }
  }
  const BiasLayout layout{static_cast<int>(radars.size()), false, false, 0};
  Eigen::VectorXd x0 = Eigen::VectorXd::Zero(layout.size());
  for (int i = 0; i < layout.radar_count; ++i) {
    RadarBias start = scenario.radars[i].bias;
    start.azimuth_offset_rad += (i % 2 == 0 ? 2.0 : -6.0) * kPi;
    layout.set_bias(start, i, &x0);
  }
  const auto solved = solve_ml(models, plots, layout, x0, MlOptions{});
  ASSERT_TRUE(solved.ok()) << solved.error();
  EXPECT_TRUE(solved->converged);
  for (int i = 0; i < layout.radar_count; ++i) {
    const double azimuth = layout.bias(solved->x, i).azimuth_offset_rad;
    const double sd = std::sqrt(solved->covariance(layout.offset(i) + 2, layout.offset(i) + 2));
    EXPECT_NEAR(azimuth, scenario.radars[i].bias.azimuth_offset_rad, 4 * sd) << "radar " << i;
  }
}

TEST(ColdStart, PlotsBeforeTheirSiteAreHeldAndAdmittedWhenItComes) {
  // The sites come 2 s (of measurement time) after the first plots, as from
  // a gateway that publishes its sites late; radar 3's comes after 40 s.
  const Scenario& scenario = cold_start_north();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<SimulatedPlot> plots = simulate(scenario, 1);
  OnlineEstimatorOptions options = shipped_options();
  // give_up_s: the caller's patience (its wall clock is measurement time here).
  auto run = [&](double late_s, double radar_3_late_s, double give_up_s = 60.0) {
    OnlineEstimator estimator(options);
    std::vector<bool> added(radars.size(), false);
    const double first_s = plots.front().plot.time_s;
    for (const SimulatedPlot& p : plots) {
      for (std::size_t i = 0; i < radars.size(); ++i) {
        const double due_s = first_s + (radars[i].id == 3 ? radar_3_late_s : late_s);
        if (!added[i] && p.plot.time_s >= due_s) {
          EXPECT_TRUE(estimator.set_radar(radars[i]).ok());
          added[i] = true;
        }
      }
      estimator.add_plot(p.plot);
      if (p.plot.time_s >= first_s + give_up_s) {
        for (const std::uint16_t id : estimator.radars_waiting_for_site()) {
          estimator.give_up_site(id);
        }
      }
    }
    estimator.flush_silent();
    return std::make_pair(estimator.counters(), estimator.estimate());
  };
  const auto [on_time_counters, on_time] = run(0.0, 0.0);
  const auto [late_counters, late] = run(2.0, 40.0);
  EXPECT_EQ(late_counters.rejected[static_cast<int>(PlotRejection::kUnknownRadar)], 0);
  EXPECT_EQ(late_counters.plots_accepted, on_time_counters.plots_accepted);
  for (int k = 0; k < kPlotRejectionCount; ++k)
    EXPECT_EQ(late_counters.rejected[k], 0) << to_string(static_cast<PlotRejection>(k));
  // The same plots; the solves came at other moments (the release waited),
  // so the window's stored linearisations differ a little.
  for (std::size_t i = 0; i < radars.size(); ++i) {
    EXPECT_NEAR(late.radars[i].bias.range_offset_m, on_time.radars[i].bias.range_offset_m,
                0.1 * on_time.radars[i].std.range_offset_m);
  }
  // A site 100 s late: the first 60 s of its plots waited, then the radar's
  // plots are rejected until the site comes; the others lose nothing.
  const auto [too_late_counters, too_late] = run(0.0, 100.0);
  const std::int64_t unknown =
      too_late_counters.rejected[static_cast<int>(PlotRejection::kUnknownRadar)];
  EXPECT_GT(unknown, 0);
  EXPECT_EQ(unknown, too_late_counters.rejected_by_radar.at(
                         3)[static_cast<int>(PlotRejection::kUnknownRadar)]);
  EXPECT_LT(unknown, 30);  // radar 3 plots about one aircraft every 5 s then
  EXPECT_EQ(too_late_counters.plots_accepted + unknown, on_time_counters.plots_accepted);
}

// iterated on the first 40 s of a cold start, where the plots determine no
// bias: its steps are bounded and accepted only when the fit does not get
// worse, so it ends not converged but finite and within the steps it may
// take (it took range offsets to 1e41 m before); on 120 s it converges.
TEST(ColdStart, AnIteratedSolveOnTooFewPlotsStaysBounded) {
  const std::vector<Radar> radars = scenario_radars(cold_start_north());
  std::vector<Plot> early;
  std::vector<Plot> later;
  for (const SimulatedPlot& p : simulate(cold_start_north(), 2)) {
    if (p.plot.time_s < 40.0) early.push_back(p.plot);
    if (p.plot.time_s < 120.0) later.push_back(p.plot);
  }
  EstimatorOptions options;
  options.method = EstimationMethod::kIterated;
  const auto few = estimate_biases(radars, early, options);
  ASSERT_TRUE(few.ok()) << few.error();
  EXPECT_FALSE(few->converged);
  const PlausibilityLimits& step = options.iteration.max_step;
  const double reach = (options.iteration.max_iterations + 1) * step.range_offset_m;
  for (const RadarEstimate& r : few->radars) {
    EXPECT_TRUE(std::isfinite(r.bias.range_offset_m) && std::isfinite(r.bias.range_gain));
    EXPECT_LE(std::abs(r.bias.range_offset_m), reach) << r.id;
    EXPECT_GE(r.bias.azimuth_offset_rad, -kPi);
    EXPECT_LT(r.bias.azimuth_offset_rad, kPi);
  }
  const auto enough = estimate_biases(radars, later, options);
  ASSERT_TRUE(enough.ok()) << enough.error();
  EXPECT_TRUE(enough->converged);
  for (const RadarEstimate& r : enough->radars) EXPECT_TRUE(within(r.bias, PlausibilityLimits{}));
}

}  // namespace
}  // namespace radbias
