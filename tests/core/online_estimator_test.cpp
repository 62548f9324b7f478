#include "radbias/online_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"

namespace radbias {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Sample {
  std::vector<Radar> radars;
  std::vector<Plot> plots;
};

const Sample& paper_sample() {
  static const Sample sample = [] {
    Sample s;
    auto radars = io::read_sites_yaml("samples/paper-two-radar/sites.yaml");
    EXPECT_TRUE(radars.ok()) << radars.error();
    auto plots = io::read_plots_csv("samples/paper-two-radar/plots.csv", *radars);
    EXPECT_TRUE(plots.ok()) << plots.error();
    s.radars = *radars;
    s.plots = *plots;
    return s;
  }();
  return sample;
}

OnlineEstimatorOptions service_like_options() {
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kWls;
  options.estimator.deg_kind = DegKind::kScaled;
  options.min_deg = 1e-3;
  options.min_observations = 300;
  options.solve_period_s = 30.0;
  return options;
}

OnlineEstimator make_estimator(const OnlineEstimatorOptions& options,
                               const std::vector<Radar>& radars) {
  EXPECT_TRUE(check_options(options).ok()) << check_options(options).error();
  OnlineEstimator estimator(options);
  for (const Radar& radar : radars) {
    const auto added = estimator.set_radar(radar);
    EXPECT_TRUE(added.ok()) << added.error();
    EXPECT_EQ(*added, OnlineEstimator::RadarChange::kAdded);
  }
  return estimator;
}

void expect_same_estimate(const OnlineEstimate& a, const OnlineEstimate& b) {
  ASSERT_EQ(a.radars.size(), b.radars.size());
  EXPECT_EQ(a.observations_used, b.observations_used);
  for (std::size_t i = 0; i < a.radars.size(); ++i) {
    EXPECT_EQ(a.radars[i].bias.range_offset_m, b.radars[i].bias.range_offset_m);
    EXPECT_EQ(a.radars[i].bias.range_gain, b.radars[i].bias.range_gain);
    EXPECT_EQ(a.radars[i].bias.azimuth_offset_rad, b.radars[i].bias.azimuth_offset_rad);
    EXPECT_EQ(a.radars[i].std.range_offset_m, b.radars[i].std.range_offset_m);
  }
}

TEST(OnlineEstimator, AfterTheFeedEndsItEqualsTheOfflineWlsEstimate) {
  const Sample& sample = paper_sample();
  const OnlineEstimatorOptions options = service_like_options();
  OnlineEstimator online = make_estimator(options, sample.radars);
  for (const Plot& plot : sample.plots) EXPECT_FALSE(online.add_plot(plot).has_value());
  online.flush_silent();

  const auto offline = estimate_biases(sample.radars, sample.plots, options.estimator);
  ASSERT_TRUE(offline.ok()) << offline.error();
  const OnlineEstimate& estimate = online.estimate();
  EXPECT_EQ(estimate.observations_used, offline->observations_used);
  EXPECT_NEAR(estimate.deg, offline->deg, 1e-12);
  EXPECT_EQ(estimate.covariance_kind, CovarianceKind::kClusterJackknife);
  ASSERT_EQ(estimate.radars.size(), offline->radars.size());
  for (std::size_t i = 0; i < estimate.radars.size(); ++i) {
    const RadarEstimateState& o = estimate.radars[i];
    const RadarEstimate& f = offline->radars[i];
    EXPECT_EQ(o.radar_id, f.id);
    EXPECT_TRUE(o.has_solution);
    EXPECT_NEAR(o.bias.range_offset_m, f.bias.range_offset_m, 1e-9 * f.std.range_offset_m);
    EXPECT_NEAR(o.bias.range_gain, f.bias.range_gain, 1e-9 * f.std.range_gain);
    EXPECT_NEAR(o.bias.azimuth_offset_rad, f.bias.azimuth_offset_rad,
                1e-9 * f.std.azimuth_offset_rad);
    EXPECT_NEAR(o.std.range_offset_m, f.std.range_offset_m, 1e-9 * f.std.range_offset_m);
    EXPECT_EQ(o.status, BiasStatus::kStale);  // the feed ended
  }
}

TEST(OnlineEstimator, ConvergingUntilEnoughObservationsAndClustersThenValid) {
  const Sample& sample = paper_sample();
  const OnlineEstimatorOptions options = service_like_options();
  OnlineEstimator online = make_estimator(options, sample.radars);
  std::vector<BiasStatus> seen;
  int last_sequence = online.estimate().sequence;
  bool valid_seen = false;
  for (const Plot& plot : sample.plots) {
    online.add_plot(plot);
    const OnlineEstimate& estimate = online.estimate();
    if (estimate.sequence == last_sequence) continue;
    last_sequence = estimate.sequence;
    for (const RadarEstimateState& radar : estimate.radars) {
      EXPECT_NE(radar.status, BiasStatus::kUnobservable) << "t " << estimate.clock_s;
      EXPECT_NE(radar.status, BiasStatus::kStale) << "t " << estimate.clock_s;
      if (radar.status == BiasStatus::kValid) {
        valid_seen = true;
        EXPECT_GE(radar.observations_used, options.min_observations);
        EXPECT_EQ(estimate.covariance_kind, CovarianceKind::kClusterJackknife);
        EXPECT_GE(estimate.deg, options.min_deg);
      } else {
        EXPECT_FALSE(valid_seen) << "radar " << radar.radar_id << " fell back from VALID at t "
                                 << estimate.clock_s;
      }
    }
  }
  EXPECT_TRUE(valid_seen);
  // Solves follow the measurement-time period (900 s / 30 s), not the plots.
  EXPECT_GE(online.estimate().solves, 28);
  EXPECT_LE(online.estimate().solves, 33);
}

TEST(OnlineEstimator, ArrivalOrderWithinTheReorderWindowDoesNotChangeTheEstimate) {
  const Sample& sample = paper_sample();
  const OnlineEstimatorOptions options = service_like_options();
  OnlineEstimator in_order = make_estimator(options, sample.radars);
  for (const Plot& plot : sample.plots) in_order.add_plot(plot);

  // Each radar's feed delayed differently: radar 2's plots arrive in blocks
  // of up to 1.5 s of measurement time after radar 1's.
  std::vector<Plot> shuffled = sample.plots;
  std::stable_sort(shuffled.begin(), shuffled.end(), [](const Plot& a, const Plot& b) {
    auto key = [](const Plot& p) {
      return p.radar_id == 2 ? std::floor(p.time_s / 1.5) * 1.5 + 1.5 : p.time_s;
    };
    return key(a) < key(b);
  });
  ASSERT_NE(shuffled.front().time_s, sample.plots.front().time_s);
  OnlineEstimator scrambled = make_estimator(options, sample.radars);
  for (const Plot& plot : shuffled) {
    EXPECT_FALSE(scrambled.add_plot(plot).has_value()) << "t " << plot.time_s;
  }
  expect_same_estimate(in_order.estimate(), scrambled.estimate());
  EXPECT_EQ(in_order.estimate().solves, scrambled.estimate().solves);
}

TEST(OnlineEstimator, APlotOlderThanWhatWasReleasedIsLate) {
  const Sample& sample = paper_sample();
  OnlineEstimatorOptions options = service_like_options();
  options.reorder_window_s = 1.0;
  OnlineEstimator online = make_estimator(options, sample.radars);
  int fed = 0;
  for (const Plot& plot : sample.plots) {
    online.add_plot(plot);
    if (plot.time_s > 100.0 && ++fed > 10) break;
  }
  Plot late = sample.plots.front();
  late.time_s = 50.0;
  EXPECT_EQ(online.add_plot(late), PlotRejection::kLate);
  EXPECT_EQ(online.counters().rejected[static_cast<int>(PlotRejection::kLate)], 1);
}

TEST(OnlineEstimator, EveryBadPlotIsRejectedForItsReasonAndCounted) {
  const Sample& sample = paper_sample();
  OnlineEstimator online = make_estimator(service_like_options(), sample.radars);
  const Plot good = sample.plots.front();
  struct Case {
    Plot plot;
    PlotRejection expected;
  };
  std::vector<Case> cases;
  auto with = [&](auto change, PlotRejection expected) {
    Plot p = good;
    change(p);
    cases.push_back({p, expected});
  };
  with([](Plot& p) { p.radar_id = 77; }, PlotRejection::kUnknownRadar);
  with([](Plot& p) { p.measurement.range_m = kNaN; }, PlotRejection::kNotFinite);
  with([](Plot& p) { p.time_s = std::numeric_limits<double>::infinity(); },
       PlotRejection::kNotFinite);
  with([](Plot& p) { p.measurement.elevation_rad = kNaN; }, PlotRejection::kNoElevation);
  with([](Plot& p) { p.measurement.range_m = -1.0; }, PlotRejection::kNegativeRange);
  with([](Plot& p) { p.measurement.azimuth_rad = 2.0 * kPi; }, PlotRejection::kAzimuthOutOfRange);
  with([](Plot& p) { p.measurement.azimuth_rad = -0.1; }, PlotRejection::kAzimuthOutOfRange);
  with([](Plot& p) { p.measurement.elevation_rad = 1.6; }, PlotRejection::kElevationOutOfRange);
  for (const Case& c : cases) EXPECT_EQ(online.add_plot(c.plot), c.expected);
  EXPECT_FALSE(online.add_plot(good).has_value());

  const OnlineCounters& counters = online.counters();
  EXPECT_EQ(counters.plots_received, static_cast<std::int64_t>(cases.size()) + 1);
  EXPECT_EQ(counters.plots_accepted, 1);
  EXPECT_EQ(counters.plots_rejected(), static_cast<std::int64_t>(cases.size()));
  EXPECT_EQ(counters.rejected[static_cast<int>(PlotRejection::kNotFinite)], 2);
  EXPECT_EQ(counters.rejected[static_cast<int>(PlotRejection::kAzimuthOutOfRange)], 2);
  EXPECT_EQ(to_string(PlotRejection::kNoElevation), "no elevation");
}

TEST(OnlineEstimator, ARadarSilentInMeasurementTimeIsStaleTheOtherIsNot) {
  const Sample& sample = paper_sample();
  const OnlineEstimatorOptions options = service_like_options();
  OnlineEstimator online = make_estimator(options, sample.radars);
  for (const Plot& plot : sample.plots) {
    if (plot.radar_id == 2 && plot.time_s > 600.0) continue;
    online.add_plot(plot);
  }
  const OnlineEstimate& estimate = online.estimate();
  ASSERT_EQ(estimate.radars.size(), 2u);
  EXPECT_EQ(estimate.radars[0].status, BiasStatus::kValid);
  EXPECT_EQ(estimate.radars[1].status, BiasStatus::kStale);
  EXPECT_TRUE(estimate.radars[1].has_solution);  // the last numbers stay
  EXPECT_NEAR(estimate.radars[1].last_heard_time_s, 600.0, 2.0);
}

TEST(OnlineEstimator, FeedSilenceMarksEveryRadarStaleUntilPlotsResume) {
  const Sample& sample = paper_sample();
  OnlineEstimator online = make_estimator(service_like_options(), sample.radars);
  std::size_t k = 0;
  for (; k < sample.plots.size() && sample.plots[k].time_s < 700.0; ++k) {
    online.add_plot(sample.plots[k]);
  }
  const int sequence = online.estimate().sequence;
  online.flush_silent();
  EXPECT_GT(online.estimate().sequence, sequence);
  EXPECT_TRUE(online.estimate().feed_silent);
  for (const auto& radar : online.estimate().radars) EXPECT_EQ(radar.status, BiasStatus::kStale);

  // Plots that the flush already released past are late; later ones resume.
  for (; k < sample.plots.size() && sample.plots[k].time_s < 705.0; ++k) {
    online.add_plot(sample.plots[k]);
  }
  EXPECT_FALSE(online.estimate().feed_silent);
  for (const auto& radar : online.estimate().radars) EXPECT_EQ(radar.status, BiasStatus::kValid);
}

TEST(OnlineEstimator, EnoughObservationsBelowTheDegThresholdAreUnobservable) {
  const Sample& sample = paper_sample();
  OnlineEstimatorOptions options = service_like_options();
  options.min_deg = 0.5;  // the paper geometry reaches about 0.008 (scaled)
  OnlineEstimator online = make_estimator(options, sample.radars);
  for (const Plot& plot : sample.plots) online.add_plot(plot);
  for (const auto& radar : online.estimate().radars) {
    EXPECT_EQ(radar.status, BiasStatus::kUnobservable);
    EXPECT_TRUE(radar.has_solution);
  }
}

TEST(OnlineEstimator, ARadarWithoutCommonTargetsDoesNotHoldTheOthersBack) {
  const Sample& sample = paper_sample();
  std::vector<Radar> radars = sample.radars;
  Radar lonely = radars[0];
  lonely.id = 3;
  lonely.site.latitude_rad += deg_to_rad(0.5);
  radars.push_back(lonely);
  std::vector<Plot> plots;
  for (const Plot& plot : sample.plots) {
    plots.push_back(plot);
    if (plot.radar_id == 1) {  // radar 3 sees radar 1's targets under other ids
      Plot other = plot;
      other.radar_id = 3;
      other.target_id += 1000;
      plots.push_back(other);
    }
  }
  OnlineEstimator online = make_estimator(service_like_options(), radars);
  for (const Plot& plot : plots) online.add_plot(plot);
  const OnlineEstimate& estimate = online.estimate();
  ASSERT_EQ(estimate.radars.size(), 3u);
  EXPECT_EQ(estimate.radars[0].status, BiasStatus::kValid);
  EXPECT_EQ(estimate.radars[1].status, BiasStatus::kValid);
  EXPECT_EQ(estimate.radars[2].status, BiasStatus::kConverging);
  EXPECT_FALSE(estimate.radars[2].has_solution);
  EXPECT_TRUE(std::isinf(estimate.radars[2].std.range_offset_m));
}

TEST(OnlineEstimator, TheWindowAndTheCapEvictTheOldestObservations) {
  const Sample& sample = paper_sample();
  OnlineEstimatorOptions options = service_like_options();
  options.window_s = 200.0;
  OnlineEstimator windowed = make_estimator(options, sample.radars);
  options.window_s = 0.0;
  options.max_observations = 500;
  OnlineEstimator capped = make_estimator(options, sample.radars);
  for (const Plot& plot : sample.plots) {
    windowed.add_plot(plot);
    capped.add_plot(plot);
  }
  // About 4 observations per second; evictions happen at the solves, every 30 s.
  EXPECT_LT(windowed.observations_held(), 4 * (200 + 30) + 100);
  EXPECT_GT(windowed.counters().observations_evicted, 2000);
  EXPECT_LE(capped.observations_held(), 500 + 4 * 30 + 50);
  EXPECT_GT(capped.counters().observations_evicted, 2500);
  EXPECT_LE(capped.estimate().observations_used, 500);
}

TEST(OnlineEstimator, AChangedSiteDropsThatRadarsObservationsANewNameDoesNot) {
  const Sample& sample = paper_sample();
  OnlineEstimator online = make_estimator(service_like_options(), sample.radars);
  for (const Plot& plot : sample.plots) {
    if (plot.time_s > 300.0) break;
    online.add_plot(plot);
  }
  ASSERT_GT(online.observations_held(), 500);

  Radar renamed = sample.radars[0];
  renamed.name = "other name";
  EXPECT_EQ(*online.set_radar(renamed), OnlineEstimator::RadarChange::kUnchanged);
  EXPECT_EQ(online.radars()[0].name, "other name");
  Radar ulp = sample.radars[0];
  ulp.site.latitude_rad = std::nextafter(ulp.site.latitude_rad, 1.0);
  EXPECT_EQ(*online.set_radar(ulp), OnlineEstimator::RadarChange::kUnchanged);
  EXPECT_GT(online.observations_held(), 500);

  Radar moved = sample.radars[0];
  moved.site.height_m += 50.0;
  EXPECT_EQ(*online.set_radar(moved), OnlineEstimator::RadarChange::kReplaced);
  EXPECT_EQ(online.observations_held(), 0);  // with two radars, every observation had radar 1
  EXPECT_EQ(online.counters().resets, 1);

  Radar broken = sample.radars[0];
  broken.noise.sigma_range_m = 0.0;
  EXPECT_FALSE(online.set_radar(broken).ok());
  Radar zero = sample.radars[0];
  zero.id = 0;
  EXPECT_FALSE(online.set_radar(zero).ok());
}

TEST(OnlineEstimator, ARadarLearnedMidStreamJoinsTheEstimate) {
  const Sample& sample = paper_sample();
  OnlineEstimator online = make_estimator(service_like_options(), {sample.radars[0]});
  bool added = false;
  for (const Plot& plot : sample.plots) {
    if (!added && plot.time_s > 100.0) {
      EXPECT_EQ(*online.set_radar(sample.radars[1]), OnlineEstimator::RadarChange::kAdded);
      added = true;
    }
    online.add_plot(plot);
  }
  EXPECT_GT(online.counters().rejected[static_cast<int>(PlotRejection::kUnknownRadar)], 100);
  for (const auto& radar : online.estimate().radars) EXPECT_EQ(radar.status, BiasStatus::kValid);
}

TEST(OnlineEstimator, ACountTriggerSolvesEveryNObservations) {
  const Sample& sample = paper_sample();
  OnlineEstimatorOptions options = service_like_options();
  options.solve_period_s = 0.0;
  options.solve_every_observations = 500;
  OnlineEstimator online = make_estimator(options, sample.radars);
  for (const Plot& plot : sample.plots) online.add_plot(plot);
  // 3500 observations: 7 scheduled solves, plus those of set_radar.
  EXPECT_GE(online.estimate().solves, 7);
  EXPECT_LE(online.estimate().solves, 9);
}

TEST(OnlineEstimator, OptionsOutOfTheirDomainAreRefusedByName) {
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kMl;
  EXPECT_NE(check_options(options).error().find("method"), std::string::npos);
  options = {};
  options.solve_period_s = 0.0;
  options.solve_every_observations = 0;
  EXPECT_NE(check_options(options).error().find("solve_period_s"), std::string::npos);
  options = {};
  options.min_deg = 2.0;
  EXPECT_NE(check_options(options).error().find("min_deg"), std::string::npos);
  options = {};
  options.stale_after_s = 0.0;
  EXPECT_NE(check_options(options).error().find("stale_after_s"), std::string::npos);
  EXPECT_TRUE(check_options(OnlineEstimatorOptions{}).ok());
}

}  // namespace
}  // namespace radbias
