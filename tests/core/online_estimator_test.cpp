#include "radbias/online_estimator.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "paper_sample.h"
#include "radbias/estimator.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/synchroniser.h"

namespace radbias {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using test::paper_sample;
using test::Sample;

using test::service_like_options;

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
  options.time_backwards_tolerance_s = 1000.0;  // not time backwards: late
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
  // Finite but beyond any clock (kMaxAbsTimeS): no segment or cluster
  // bucket could hold it.
  with([](Plot& p) { p.time_s = 1.7e305; }, PlotRejection::kNotFinite);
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
  EXPECT_EQ(counters.rejected[static_cast<int>(PlotRejection::kNotFinite)], 3);
  EXPECT_EQ(counters.rejected[static_cast<int>(PlotRejection::kAzimuthOutOfRange)], 2);
  EXPECT_EQ(to_string(PlotRejection::kNoElevation), "no elevation");
}

// The plots of the sample up to `until_s`, fed; returns the newest fed plot of radar 1.
Plot feed_until(OnlineEstimator* online, double until_s) {
  Plot newest;
  for (const Plot& plot : paper_sample().plots) {
    if (plot.time_s > until_s) break;
    EXPECT_FALSE(online->add_plot(plot).has_value()) << "t " << plot.time_s;
    if (plot.radar_id == 1) newest = plot;
  }
  return newest;
}

TEST(OnlineEstimator, APlotOlderThanItsRadarsNewestBeyondTheToleranceIsTimeBackwards) {
  OnlineEstimatorOptions options = service_like_options();
  options.reorder_window_s = 2.0;  // and the tolerance, by default
  OnlineEstimator online = make_estimator(options, paper_sample().radars);
  const Plot newest = feed_until(&online, 100.0);
  Plot back = newest;
  back.time_s = newest.time_s - 2.5;
  back.target_id = 555;  // not a duplicate either
  EXPECT_EQ(online.add_plot(back), PlotRejection::kTimeBackwards);
  EXPECT_EQ(online.counters().rejected[static_cast<int>(PlotRejection::kTimeBackwards)], 1);
  // Within the tolerance (and the reorder window): accepted.
  back.time_s = newest.time_s - 0.5;
  EXPECT_FALSE(online.add_plot(back).has_value());
  // Each radar against its own newest: radar 2's plot of the same time passes.
  Plot other_radar = back;
  other_radar.radar_id = 2;
  other_radar.time_s = newest.time_s - 1.0;
  EXPECT_FALSE(online.add_plot(other_radar).has_value());
  EXPECT_EQ(to_string(PlotRejection::kTimeBackwards), "time backwards");

  // A wider tolerance lets the same plot through to the late check.
  options.time_backwards_tolerance_s = 50.0;
  OnlineEstimator tolerant = make_estimator(options, paper_sample().radars);
  feed_until(&tolerant, 100.0);
  back.time_s = newest.time_s - 2.5;
  EXPECT_EQ(tolerant.add_plot(back), PlotRejection::kLate);
  back.time_s = newest.time_s - 60.0;
  EXPECT_EQ(tolerant.add_plot(back), PlotRejection::kTimeBackwards);
  options.time_backwards_tolerance_s = std::numeric_limits<double>::infinity();
  EXPECT_NE(check_options(options).error().find("time_backwards_tolerance_s"), std::string::npos);
}

TEST(OnlineEstimator, APlotBeyondTheLatestPlausibleTimeIsFutureAndLeavesNoTrace) {
  OnlineEstimator online = make_estimator(service_like_options(), paper_sample().radars);
  const Plot newest = feed_until(&online, 100.0);
  Plot ahead = newest;
  ahead.time_s = 1e9;  // e.g. a gateway clock decades off
  ahead.target_id = 555;
  EXPECT_EQ(online.add_plot(ahead, /*latest_plausible_s=*/newest.time_s + 10.0),
            PlotRejection::kFuture);
  EXPECT_EQ(online.counters().rejected[static_cast<int>(PlotRejection::kFuture)], 1);
  EXPECT_EQ(to_string(PlotRejection::kFuture), "future");
  // It moved no clock: the plots after it are neither time backwards nor late.
  EXPECT_LT(online.estimate().clock_s, 200.0);
  for (const Plot& plot : paper_sample().plots) {
    if (plot.time_s <= 100.0) continue;
    if (plot.time_s > 110.0) break;
    EXPECT_FALSE(online.add_plot(plot, plot.time_s + 10.0).has_value()) << "t " << plot.time_s;
  }
  // Without a bound (the default) no time is too late.
  EXPECT_FALSE(online.add_plot(ahead).has_value());
}

TEST(OnlineEstimator, ReplayedTrafficWithPastTimesIsAcceptedUnderAWallClockBound) {
  // Recorded traffic replayed many times faster than real time: every plot
  // is long past the caller's clock, and the clock of the bound moves with
  // the wall, not with the plots. Every plot must pass and the estimate be
  // the one without a bound.
  const Sample& sample = paper_sample();
  OnlineEstimator unbounded = make_estimator(service_like_options(), sample.radars);
  OnlineEstimator bounded = make_estimator(service_like_options(), sample.radars);
  const double wall_s = 1.8e9;  // "now", seconds on the plots' epoch
  for (std::size_t k = 0; k < sample.plots.size(); ++k) {
    unbounded.add_plot(sample.plots[k]);
    const double wall_now_s = wall_s + 1e-4 * static_cast<double>(k);  // 10000 plots/s
    EXPECT_FALSE(bounded.add_plot(sample.plots[k], wall_now_s + 10.0).has_value());
  }
  EXPECT_EQ(bounded.counters().plots_rejected(), 0);
  expect_same_estimate(unbounded.estimate(), bounded.estimate());
}

TEST(OnlineEstimator, APlotIdenticalToAnAcceptedOneIsADuplicate) {
  OnlineEstimator online = make_estimator(service_like_options(), paper_sample().radars);
  const Plot newest = feed_until(&online, 100.0);
  EXPECT_EQ(online.add_plot(newest), PlotRejection::kDuplicate);
  EXPECT_EQ(to_string(PlotRejection::kDuplicate), "duplicate");
  // Any difference in what the radar measured makes it another plot.
  Plot other = newest;
  other.measurement.range_m += 1.0;
  EXPECT_FALSE(online.add_plot(other).has_value());
  other = newest;
  other.target_id += 1;
  EXPECT_FALSE(online.add_plot(other).has_value());
  other = newest;
  other.radar_id = 2;  // same numbers from another radar: not a duplicate
  EXPECT_FALSE(online.add_plot(other).has_value());
  EXPECT_EQ(online.counters().rejected[static_cast<int>(PlotRejection::kDuplicate)], 1);
  EXPECT_EQ(online.add_plot(other), PlotRejection::kDuplicate);
}

TEST(OnlineEstimator, TheDuplicateCheckRemembersOnlyTheToleranceAndAtMostItsCap) {
  OnlineEstimatorOptions options = service_like_options();
  options.duplicate_memory = 16;
  OnlineEstimator online = make_estimator(options, paper_sample().radars);
  // 4 targets, two radars, 2 s scans, a 2 s tolerance: a few plots per radar.
  feed_until(&online, 600.0);
  EXPECT_GT(online.duplicate_memory_size(), 0);
  EXPECT_LE(online.duplicate_memory_size(), 2 * 8);
  // A burst of 1000 distinct plots at one time: the cap holds, and the
  // newest of them are still recognised.
  Plot burst = paper_sample().plots.front();
  burst.time_s = 601.0;
  for (std::uint32_t k = 0; k < 1000; ++k) {
    burst.target_id = 10000 + k;
    EXPECT_FALSE(online.add_plot(burst).has_value());
  }
  EXPECT_LE(online.duplicate_memory_size(), 16 + 8);
  EXPECT_EQ(online.add_plot(burst), PlotRejection::kDuplicate);
}

TEST(OnlineEstimator, RejectionsAreCountedPerRadarUnknownRadarsIncluded) {
  OnlineEstimator online = make_estimator(service_like_options(), paper_sample().radars);
  const Plot newest = feed_until(&online, 100.0);
  Plot unknown = newest;
  unknown.radar_id = 77;
  online.add_plot(unknown);
  online.add_plot(unknown);
  online.add_plot(newest);  // radar 1: duplicate
  Plot bad = newest;
  bad.radar_id = 2;
  bad.measurement.range_m = -5.0;
  online.add_plot(bad);  // radar 2: negative range
  const auto& by_radar = online.counters().rejected_by_radar;
  ASSERT_EQ(by_radar.size(), 3u);
  EXPECT_EQ(by_radar.at(77)[static_cast<int>(PlotRejection::kUnknownRadar)], 2);
  EXPECT_EQ(by_radar.at(1)[static_cast<int>(PlotRejection::kDuplicate)], 1);
  EXPECT_EQ(by_radar.at(2)[static_cast<int>(PlotRejection::kNegativeRange)], 1);
  std::int64_t sum = 0;
  for (const auto& [id, counts] : by_radar) {
    for (const std::int64_t c : counts) sum += c;
  }
  EXPECT_EQ(sum, online.counters().plots_rejected());
  EXPECT_EQ(sum, 4);
}

TEST(OnlineEstimator, TracksOfTargetsThatStoppedAreForgottenAndTheirObservationsKept) {
  const Sample& sample = paper_sample();
  OnlineEstimator flushed = make_estimator(service_like_options(), sample.radars);
  OnlineEstimator forgetting = make_estimator(service_like_options(), sample.radars);
  for (const Plot& plot : sample.plots) {
    flushed.add_plot(plot);
    forgetting.add_plot(plot);
  }
  // The sample's 4 targets: a track per radar each.
  EXPECT_EQ(forgetting.live_tracks(), 8);
  flushed.flush_silent();
  // Radar 1 alone goes on plotting a new target long after: no pairs, so
  // every observation formed is one that waited in a forgotten track.
  const double end_s = sample.plots.back().time_s;
  Plot alone = sample.plots.back();
  alone.radar_id = 1;
  alone.target_id = 999;
  for (int k = 0; k < 100; ++k) {
    alone.time_s = end_s + 100.0 + 2.0 * k;
    alone.measurement.azimuth_rad = 1.0 + 1e-4 * k;
    EXPECT_FALSE(forgetting.add_plot(alone).has_value());
  }
  EXPECT_EQ(forgetting.live_tracks(), 1);
  EXPECT_EQ(forgetting.counters().tracks_forgotten, 8);
  EXPECT_EQ(forgetting.counters().observations_formed, flushed.counters().observations_formed);
}

TEST(Synchroniser, ForgetTracksReleasesTheirWaitingObservationsAndCountsThem) {
  const Sample& sample = paper_sample();
  std::vector<RadarModel> models;
  for (const Radar& radar : sample.radars) models.emplace_back(radar);
  const BiasLayout layout{2, false};
  Synchroniser forgetting(models, layout);
  Synchroniser flushed(models, layout);
  std::vector<Observation> a;
  std::vector<Observation> b;
  for (const Plot& plot : sample.plots) {
    if (plot.time_s > 300.0) break;
    const int index = plot.radar_id == 1 ? 0 : 1;
    forgetting.add_plot(index, plot, &a);
    flushed.add_plot(index, plot, &b);
  }
  flushed.flush(&b);
  // Only radar 2's tracks are old enough for its cut-off.
  EXPECT_EQ(forgetting.forget_tracks({-1.0, 1e9}, &a), 4);
  EXPECT_EQ(forgetting.track_count(), 4);
  EXPECT_EQ(forgetting.counters().tracks_forgotten, 4);
  EXPECT_EQ(forgetting.forget_tracks({1e9, 1e9}, &a), 4);
  EXPECT_EQ(forgetting.track_count(), 0);
  EXPECT_EQ(a.size(), b.size());
  EXPECT_EQ(forgetting.counters().observations, flushed.counters().observations);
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
  options.estimator.method = EstimationMethod::kIterated;
  EXPECT_NE(check_options(options).error().find("method"), std::string::npos);
  options = {};
  options.estimator.method = EstimationMethod::kMl;
  EXPECT_TRUE(check_options(options).ok());
  options.ml_segment_s = 0.0;
  EXPECT_NE(check_options(options).error().find("ml_segment_s"), std::string::npos);
  options = {};
  options.ml_relinearise_sigma = -1.0;
  EXPECT_NE(check_options(options).error().find("ml_relinearise_sigma"), std::string::npos);
  options = {};
  options.ml_relinearise_shift_m = -1.0;
  EXPECT_NE(check_options(options).error().find("ml_relinearise_shift_m"), std::string::npos);
  options.ml_relinearise_shift_m = 0.0;  // the sigma test alone
  EXPECT_TRUE(check_options(options).ok());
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
