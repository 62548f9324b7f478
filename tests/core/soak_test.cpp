// 24 simulated hours through the OnlineEstimator: memory stays flat after the
// first window and the estimate follows a drifting bias (issue: bounded
// memory). Measurement time drives everything, so a day of plots runs in
// seconds; nothing here is timed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "radbias/bound.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"
#include "sigma_bound.h"

namespace radbias {
namespace {

using testing::expect_sigmas_near_bound;

constexpr double kHour = 3600.0;
constexpr double kDay = 24.0 * kHour;
constexpr double kStagger = 150.0;  // a new target every 150 s

// Resident memory of this process, bytes (/proc/self/statm, second field).
double resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  statm >> size >> resident;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE));
}

// The two radars of paper-two-radar with a lighter noise and a 4 s scan (a
// day of plots stays quick), radar 1's range offset drifting 10 m/h and radar
// 2's azimuth offset 0.5 mrad/h. Traffic: the four paths of that scenario,
// flown again every 600 s (one of them every 150 s, alternately reversed), so
// that about six targets are in the air at any time and targets keep ending.
Scenario soak_scenario() {
  const auto base = io::read_scenario_yaml("scenarios/paper-two-radar.yaml");
  EXPECT_TRUE(base.ok()) << base.error();
  Scenario scenario = *base;
  scenario.name = "soak";
  scenario.duration_s = kDay;
  for (SimulatedRadar& radar : scenario.radars) {
    radar.radar.noise = {30.0, 0.002, 0.002};
    radar.radar.scan_period_s = 4.0;
  }
  // Small true biases: the online WLS linearises at zero bias, and the
  // paper's 1 km and 14 mrad would leave a linearisation error of several
  // sigma at this noise (measured: 0.15-0.2 mrad of azimuth) that is not what
  // this test is about.
  scenario.radars[0].bias = {100.0, 0.0005, 0.002, 0.0};
  scenario.radars[1].bias = {-50.0, 0.0003, 0.003, 0.0};
  scenario.radars[0].drift_per_hour.range_offset_m = 4.0;
  scenario.radars[1].drift_per_hour.azimuth_offset_rad = 0.0001;
  const std::vector<SimulatedTarget> paths = base->targets;
  scenario.targets.clear();
  for (int k = 0; k * kStagger < kDay; ++k) {
    SimulatedTarget target = paths[k % paths.size()];
    target.id = 1000 + static_cast<std::uint32_t>(k);
    target.start_time_s = k * kStagger;
    if ((k / paths.size()) % 2 == 1) {
      std::reverse(target.waypoints.begin(), target.waypoints.end());
    }
    scenario.targets.push_back(target);
  }
  return scenario;
}

struct HourRecord {
  double rss_bytes = 0.0;
  int observations_held = 0;
  int live_tracks = 0;
};

TEST(Soak, TwentyFourHoursStayBoundedAndFollowADriftingBias) {
  const Scenario scenario = soak_scenario();
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 7);
  ASSERT_GT(simulated.size(), 100000u);

  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kWls;
  options.estimator.deg_kind = DegKind::kScaled;
  options.min_deg = 1e-4;
  options.min_observations = 300;
  options.solve_period_s = 600.0;
  options.window_s = kHour;
  // About 10000 observations form per hour here: the cap binds only when
  // traffic is denser than that, and then the oldest leave first.
  options.max_observations = 15000;
  OnlineEstimator online(options);
  for (const Radar& radar : scenario_radars(scenario)) ASSERT_TRUE(online.set_radar(radar).ok());

  std::vector<HourRecord> hours;  // hours[h]: at h hours of measurement time
  int max_tracks_after_first_window = 0;
  int max_held_after_first_window = 0;
  auto check_estimate = [&](double t) {
    const OnlineEstimate& estimate = online.estimate();
    // The plots of the solution's window: the hour before its newest
    // observation.
    double newest_s = 0.0;
    for (const RadarEstimateState& r : estimate.radars) {
      newest_s = std::max(newest_s, r.newest_observation_time_s);
    }
    std::vector<SimulatedPlot> window;
    for (const SimulatedPlot& p : simulated) {
      if (p.plot.time_s >= newest_s - options.window_s && p.plot.time_s <= newest_s) {
        window.push_back(p);
      }
    }
    const auto bound = cramer_rao_bound(scenario, window, options.estimator);
    ASSERT_TRUE(bound.ok()) << bound.error();
    for (std::size_t i = 0; i < scenario.radars.size(); ++i) {
      const SimulatedRadar& truth = scenario.radars[i];
      const RadarEstimateState& radar = estimate.radars[i];
      ASSERT_EQ(radar.status, BiasStatus::kValid) << "hour " << t / kHour;
      // The sigma near the bound of the window's plots: measured 1.02-1.18
      // times it (wls loses a little to the pairing of plots; its cluster
      // jackknife is itself an estimate).
      {
        SCOPED_TRACE("radar " + std::to_string(radar.radar_id) + " hour " +
                     std::to_string(t / kHour));
        expect_sigmas_near_bound(radar.std, bound->radars[i].std, 0.8, 1.5,
                                 /*time_offset=*/false);
      }
      // The window averages the drift over its observations: the solution is
      // the bias of about the middle of its window, newest observation minus
      // half a window, and the truth has moved on since by drift x that age.
      const double age_h = (t - (radar.newest_observation_time_s - options.window_s / 2.0)) / kHour;
      const RadarBias now = bias_at(truth, t);
      const RadarBias& d = truth.drift_per_hour;
      EXPECT_NEAR(radar.bias.range_offset_m, now.range_offset_m,
                  3.0 * radar.std.range_offset_m + std::abs(d.range_offset_m) * age_h)
          << "radar " << radar.radar_id << " hour " << t / kHour;
      EXPECT_NEAR(radar.bias.range_gain, now.range_gain,
                  3.0 * radar.std.range_gain + std::abs(d.range_gain) * age_h)
          << "radar " << radar.radar_id << " hour " << t / kHour;
      EXPECT_NEAR(radar.bias.azimuth_offset_rad, now.azimuth_offset_rad,
                  3.0 * radar.std.azimuth_offset_rad + std::abs(d.azimuth_offset_rad) * age_h)
          << "radar " << radar.radar_id << " hour " << t / kHour;
    }
  };

  double next_hour_s = 0.0;
  for (const SimulatedPlot& s : simulated) {
    while (s.plot.time_s >= next_hour_s) {
      const int h = static_cast<int>(std::lround(next_hour_s / kHour));
      hours.push_back({resident_bytes(), online.observations_held(), online.live_tracks()});
      if (h >= 2) {
        max_tracks_after_first_window =
            std::max(max_tracks_after_first_window, online.live_tracks());
        max_held_after_first_window =
            std::max(max_held_after_first_window, online.observations_held());
      }
      if (h >= 4 && h % 4 == 0) check_estimate(next_hour_s);
      next_hour_s += kHour;
    }
    ASSERT_FALSE(online.add_plot(s.plot).has_value()) << "t " << s.plot.time_s;
  }
  ASSERT_EQ(hours.size(), 24u);
  // Hour 24 itself: the end of the plots.
  hours.push_back({resident_bytes(), online.observations_held(), online.live_tracks()});
  check_estimate(simulated.back().plot.time_s);

  // The window (with the schedule's period of slack) and the cap hold the
  // observations; the tracks are those of the targets in the air.
  const double per_hour = static_cast<double>(online.counters().observations_formed) / 24.0;
  const double per_period = per_hour * options.solve_period_s / kHour;
  EXPECT_LE(max_held_after_first_window, options.max_observations + 1.3 * per_period);
  EXPECT_LE(max_held_after_first_window, 1.3 * (per_hour + per_period));
  EXPECT_GE(online.counters().observations_evicted,
            online.counters().observations_formed - max_held_after_first_window);
  // In the air at once: a path takes at most ~1000 s, so ceil(1000 / 150) + 1
  // targets, each with a track per radar, plus those not yet forgotten
  // (5 scans).
  const int airborne = static_cast<int>(std::ceil(1000.0 / kStagger)) + 1;
  EXPECT_LE(max_tracks_after_first_window, 2 * (airborne + 1));
  EXPECT_GE(online.counters().tracks_forgotten,
            2 * static_cast<std::int64_t>(scenario.targets.size()) - 2 * (airborne + 1));

  // Resident memory: by hour 4 every steady structure (the window, the
  // tracks, the solver's scratch) has reached its size; what may still move
  // is the window's count (traffic varies by a few percent) and the heap's
  // fragmentation. 4 MiB allows for that; keeping every observation instead
  // would add (24 - 4) hours of them, measured here as well.
  const double margin = 4.0 * 1024 * 1024;
  const double unbounded_growth = 20.0 * per_hour * sizeof(Observation);
  EXPECT_LT(margin, unbounded_growth / 5.0) << "the margin would hide a leak of the window";
  EXPECT_LE(hours[24].rss_bytes, hours[4].rss_bytes + margin);
  for (std::size_t h = 0; h < hours.size(); ++h) {
    std::printf("hour %2zu: RSS %.1f MiB, %d observations held, %d tracks\n", h,
                hours[h].rss_bytes / 1048576.0, hours[h].observations_held, hours[h].live_tracks);
  }
  const OnlineEstimate& estimate = online.estimate();
  for (std::size_t i = 0; i < estimate.radars.size(); ++i) {
    const RadarBias truth = bias_at(scenario.radars[i], simulated.back().plot.time_s);
    std::printf(
        "radar %u at 24 h: drb %.1f +- %.1f m (true %.1f), da %.3f +- %.3f mrad (true %.3f)\n",
        estimate.radars[i].radar_id, estimate.radars[i].bias.range_offset_m,
        estimate.radars[i].std.range_offset_m, truth.range_offset_m,
        1e3 * estimate.radars[i].bias.azimuth_offset_rad,
        1e3 * estimate.radars[i].std.azimuth_offset_rad, 1e3 * truth.azimuth_offset_rad);
  }
}

}  // namespace
}  // namespace radbias
