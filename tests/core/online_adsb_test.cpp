// ADS-B in the service's estimator (OnlineEstimator::add_adsb): the reports
// enter the ml window's segments beside the plots, as offline ml takes them
// (radbias estimate --adsb), the time offsets become absolute, the faulty
// transponder is refused by the offline test, and bad reports are counted
// by reason. The scenario is scenarios/three-radar-adsb.yaml: the clocks of
// three-radar-clocks.yaml, four sound transponders, one faulty (306, 2.5 km
// north) and one target without ADS-B.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <limits>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/snapshot.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

constexpr std::uint32_t kFaulty = 306;

Scenario adsb_scenario() {
  auto scenario = io::read_scenario_yaml("scenarios/three-radar-adsb.yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return *scenario;
}

OnlineEstimatorOptions online_options() {
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kMl;
  options.estimator.estimate_time = true;
  options.window_s = 3600.0;
  options.solve_every_observations = 2000;
  options.threads = 1;
  return options;
}

// Plots and ADS-B reports to the estimator in time order, as the gateway
// sends a capture.
void feed(OnlineEstimator* online, const std::vector<Plot>& plots,
          const std::vector<AdsbReport>& adsb) {
  std::size_t a = 0;
  for (const Plot& plot : plots) {
    for (; a < adsb.size() && adsb[a].time_s <= plot.time_s; ++a) online->add_adsb(adsb[a]);
    online->add_plot(plot);
  }
  for (; a < adsb.size(); ++a) online->add_adsb(adsb[a]);
  online->flush_silent();
}

struct Simulation {
  Scenario scenario;
  std::vector<Radar> radars;
  std::vector<Plot> plots;
  std::vector<AdsbReport> adsb;
};

Simulation run_of(std::uint64_t seed) {
  Simulation run;
  run.scenario = adsb_scenario();
  run.radars = scenario_radars(run.scenario);
  for (const SimulatedPlot& p : simulate(run.scenario, seed)) run.plots.push_back(p.plot);
  run.adsb = simulate_adsb(run.scenario, seed);
  std::stable_sort(run.adsb.begin(), run.adsb.end(),
                   [](const AdsbReport& x, const AdsbReport& y) { return x.time_s < y.time_s; });
  return run;
}

TEST(OnlineAdsb, TheServicesEstimatorEndsOnOfflineMlWithAdsbAndItsSigmas) {
  const Simulation run = run_of(4);
  OnlineEstimator online(online_options());
  for (const Radar& radar : run.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  feed(&online, run.plots, run.adsb);

  EstimatorOptions offline_options;
  offline_options.method = EstimationMethod::kMl;
  offline_options.estimate_time = true;
  const auto offline = estimate_biases(run.radars, run.plots, offline_options, run.adsb);
  ASSERT_TRUE(offline.ok()) << offline.error();
  ASSERT_EQ(offline->time_reference, "adsb");
  ASSERT_EQ(offline->adsb->addresses_rejected, std::vector<std::uint32_t>{kFaulty});

  const OnlineEstimate& estimate = online.estimate();
  EXPECT_EQ(estimate.time_reference, "adsb") << estimate.message;
  EXPECT_EQ(estimate.adsb_addresses_rejected, std::vector<std::uint32_t>{kFaulty});
  // The window's segments are cut every 300 s: the reports between the last
  // plot of one bucket and the first of the next are in no segment.
  EXPECT_NEAR(estimate.adsb_used, offline->adsb->reports_used, 0.03 * offline->adsb->reports_used);
  const OnlineCounters& counters = online.counters();
  EXPECT_EQ(counters.adsb_received, static_cast<std::int64_t>(run.adsb.size()));
  EXPECT_EQ(counters.adsb_accepted + counters.adsb_rejected_total(), counters.adsb_received);
  EXPECT_EQ(counters.adsb_accepted, static_cast<std::int64_t>(run.adsb.size()));
  for (std::size_t i = 0; i < run.radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(run.radars[i].id));
    const RadarEstimateState& state = estimate.radars[i];
    ASSERT_TRUE(state.has_solution) << estimate.message;
    EXPECT_EQ(state.status, BiasStatus::kStale);  // flushed: the feed is silent
    const RadarEstimate& reference = offline->radars[i];
    const RadarBias& truth = run.scenario.radars[i].bias;
    // Absolute: against the clocks themselves, not their mean.
    EXPECT_NEAR(state.bias.time_offset_s, truth.time_offset_s, 3.0 * state.std.time_offset_s);
    struct Component {
      double RadarBias::*field;
      const char* name;
    };
    for (const Component c : {Component{&RadarBias::range_offset_m, "range offset"},
                              Component{&RadarBias::range_gain, "range gain"},
                              Component{&RadarBias::azimuth_offset_rad, "azimuth offset"},
                              Component{&RadarBias::time_offset_s, "time offset"}}) {
      SCOPED_TRACE(c.name);
      const double sigma = reference.std.*c.field;
      EXPECT_NEAR(state.bias.*c.field, reference.bias.*c.field, 0.2 * sigma);
      EXPECT_NEAR(state.std.*c.field, sigma, 0.05 * sigma);
      std::printf("radar %u %s: online - offline %+.3f sigma, sigma online / offline %.4f\n",
                  static_cast<unsigned>(run.radars[i].id), c.name,
                  (state.bias.*c.field - reference.bias.*c.field) / sigma,
                  state.std.*c.field / sigma);
    }
  }

  // Without ADS-B the same plots give offsets against their mean, and wider
  // sigmas: what ADS-B adds is there online too.
  OnlineEstimator relative(online_options());
  for (const Radar& radar : run.radars) ASSERT_TRUE(relative.set_radar(radar).ok());
  feed(&relative, run.plots, {});
  EXPECT_EQ(relative.estimate().time_reference, "mean");
  EXPECT_EQ(relative.estimate().adsb_used, 0);
  for (std::size_t i = 0; i < run.radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(run.radars[i].id));
    EXPECT_LT(estimate.radars[i].std.range_offset_m,
              relative.estimate().radars[i].std.range_offset_m);
    EXPECT_LT(estimate.radars[i].std.time_offset_s,
              relative.estimate().radars[i].std.time_offset_s);
  }
}

TEST(OnlineAdsb, ARestoredStateKeepsItsAdsbAndItsAbsoluteClocks) {
  const Simulation run = run_of(5);
  OnlineEstimator online(online_options());
  for (const Radar& radar : run.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  // The first 900 s, then a snapshot through the file's encoding.
  std::vector<Plot> first;
  std::vector<AdsbReport> first_adsb;
  std::copy_if(run.plots.begin(), run.plots.end(), std::back_inserter(first),
               [](const Plot& p) { return p.time_s < 900.0; });
  std::copy_if(run.adsb.begin(), run.adsb.end(), std::back_inserter(first_adsb),
               [](const AdsbReport& r) { return r.time_s < 900.0; });
  feed(&online, first, first_adsb);
  ASSERT_EQ(online.estimate().time_reference, "adsb") << online.estimate().message;
  ASSERT_EQ(online.estimate().adsb_addresses_rejected, std::vector<std::uint32_t>{kFaulty});
  io::ServiceSnapshot snapshot;
  snapshot.estimator = online.export_state();
  const auto decoded = io::decode_snapshot(io::encode_snapshot(snapshot));
  ASSERT_TRUE(decoded.ok()) << decoded.error();
  OnlineEstimator restored(online_options());
  ASSERT_TRUE(restored.restore(decoded->estimator).ok());
  EXPECT_EQ(restored.adsb_held(), online.adsb_held());
  EXPECT_EQ(restored.estimate().time_reference, "adsb");
  EXPECT_EQ(restored.estimate().adsb_used, online.estimate().adsb_used);
  EXPECT_EQ(restored.estimate().adsb_addresses_rejected, std::vector<std::uint32_t>{kFaulty});
  EXPECT_EQ(restored.counters().adsb_accepted, online.counters().adsb_accepted);
  // The rest of the run on both: the same estimate.
  std::vector<Plot> rest;
  std::vector<AdsbReport> rest_adsb;
  std::copy_if(run.plots.begin(), run.plots.end(), std::back_inserter(rest),
               [](const Plot& p) { return p.time_s >= 900.0; });
  std::copy_if(run.adsb.begin(), run.adsb.end(), std::back_inserter(rest_adsb),
               [](const AdsbReport& r) { return r.time_s >= 900.0; });
  feed(&online, rest, rest_adsb);
  feed(&restored, rest, rest_adsb);
  ASSERT_EQ(restored.estimate().time_reference, "adsb");
  for (std::size_t i = 0; i < run.radars.size(); ++i) {
    const RadarEstimateState& a = online.estimate().radars[i];
    const RadarEstimateState& b = restored.estimate().radars[i];
    EXPECT_NEAR(b.bias.time_offset_s, a.bias.time_offset_s, 0.05 * a.std.time_offset_s);
    EXPECT_NEAR(b.bias.range_offset_m, a.bias.range_offset_m, 0.05 * a.std.range_offset_m);
  }
}

TEST(OnlineAdsb, BadReportsAreCountedByReasonAndNeverHeld) {
  const Simulation run = run_of(6);
  OnlineEstimatorOptions options = online_options();
  options.window_s = 600.0;
  OnlineEstimator online(options);
  for (const Radar& radar : run.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  const AdsbReport good = run.adsb.front();
  auto with = [&](auto change) {
    AdsbReport report = good;
    change(&report);
    return report;
  };
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(online.add_adsb(good), std::nullopt);
  EXPECT_EQ(online.add_adsb(good), AdsbRejection::kDuplicate);
  EXPECT_EQ(online.add_adsb(with([&](AdsbReport* r) { r->time_s = kNaN; })),
            AdsbRejection::kNotFinite);
  EXPECT_EQ(online.add_adsb(with([&](AdsbReport* r) { r->position.latitude_rad = kNaN; })),
            AdsbRejection::kNotFinite);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->position.latitude_rad = 2.0; })),
            AdsbRejection::kOutOfRange);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->position.height_m = 1e6; })),
            AdsbRejection::kOutOfRange);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->time_s = -1.7e305; })),
            AdsbRejection::kOutOfRange);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->address = 0; })),
            AdsbRejection::kNoAddress);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->address = 1u << 24; })),
            AdsbRejection::kNoAddress);
  EXPECT_EQ(online.add_adsb(with([&](AdsbReport* r) {
    r->time_s += 1.0;
    r->position.height_m = kNaN;
  })),
            AdsbRejection::kUnusable);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) {
    r->time_s += 2.0;
    r->nacp = -1;
  })),
            AdsbRejection::kUnusable);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->time_s += 100.0; }), good.time_s + 10.0),
            AdsbRejection::kFuture);
  // After 1200 s of plots, a report of the first minute is older than the
  // 600 s window: it would leave at once.
  for (const Plot& plot : run.plots) online.add_plot(plot);
  EXPECT_EQ(online.add_adsb(with([](AdsbReport* r) { r->time_s += 3.0; })), AdsbRejection::kLate);
  const OnlineCounters& counters = online.counters();
  EXPECT_EQ(counters.adsb_received, 13);
  EXPECT_EQ(counters.adsb_accepted, 1);
  EXPECT_EQ(counters.adsb_rejected_total(), 12);
  EXPECT_EQ(counters.adsb_rejected[static_cast<int>(AdsbRejection::kNotFinite)], 2);
  EXPECT_EQ(counters.adsb_rejected[static_cast<int>(AdsbRejection::kUnusable)], 2);
  EXPECT_EQ(online.adsb_held(), 0);  // the one held left with its segment

  // wls takes no ADS-B: counted, not held.
  options.estimator.estimate_time = false;
  options.estimator.method = EstimationMethod::kWls;
  OnlineEstimator wls(options);
  EXPECT_EQ(wls.add_adsb(good), AdsbRejection::kMethodWls);
  EXPECT_EQ(wls.counters().adsb_rejected[static_cast<int>(AdsbRejection::kMethodWls)], 1);
  EXPECT_EQ(to_string(AdsbRejection::kMethodWls), "method wls");
  // The rejection threshold is an option of its own, checked.
  options = online_options();
  options.estimator.adsb.reject_z = 0.0;
  ASSERT_FALSE(check_options(options).ok());
  EXPECT_NE(check_options(options).error().find("reject_z"), std::string::npos);
}

}  // namespace
}  // namespace radbias
