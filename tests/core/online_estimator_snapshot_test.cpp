// OnlineEstimator's export_state / restore (a restarted service continues
// where it stopped) and mark_radar_silent (a gateway gone quiet on the
// caller's wall clock).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <vector>

#include "paper_sample.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/online_estimator.h"

namespace radbias {
namespace {

using test::paper_sample;
using test::Sample;

// The service's options (deploy/radbias-service.yaml), with a window short
// enough that evictions happen in the sample's 900 s.
OnlineEstimatorOptions service_options() {
  OnlineEstimatorOptions options = test::service_like_options();
  options.window_s = 600.0;
  return options;
}

OnlineEstimator with_radars(const OnlineEstimatorOptions& options,
                            const std::vector<Radar>& radars) {
  OnlineEstimator estimator(options);
  for (const Radar& radar : radars) EXPECT_TRUE(estimator.set_radar(radar).ok());
  return estimator;
}

void expect_same_observations(const std::vector<Observation>& a,
                              const std::vector<Observation>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].radar_a, b[k].radar_a);
    EXPECT_EQ(a[k].radar_b, b[k].radar_b);
    EXPECT_EQ(a[k].target_id, b[k].target_id);
    EXPECT_EQ(a[k].time_s, b[k].time_s);
    EXPECT_EQ(a[k].z_m, b[k].z_m);
    EXPECT_EQ(a[k].h_a, b[k].h_a);
    EXPECT_EQ(a[k].h_b, b[k].h_b);
    EXPECT_EQ(a[k].weight, b[k].weight);
  }
}

void expect_same_estimate(const OnlineEstimate& a, const OnlineEstimate& b) {
  EXPECT_EQ(a.sequence, b.sequence);
  EXPECT_EQ(a.solves, b.solves);
  EXPECT_EQ(a.clock_s, b.clock_s);
  EXPECT_EQ(a.deg, b.deg);
  EXPECT_EQ(a.clusters, b.clusters);
  EXPECT_EQ(a.observations_used, b.observations_used);
  ASSERT_EQ(a.radars.size(), b.radars.size());
  for (std::size_t i = 0; i < a.radars.size(); ++i) {
    EXPECT_EQ(a.radars[i].status, b.radars[i].status);
    EXPECT_EQ(a.radars[i].bias.range_offset_m, b.radars[i].bias.range_offset_m);
    EXPECT_EQ(a.radars[i].bias.range_gain, b.radars[i].bias.range_gain);
    EXPECT_EQ(a.radars[i].bias.azimuth_offset_rad, b.radars[i].bias.azimuth_offset_rad);
    EXPECT_EQ(a.radars[i].std.range_offset_m, b.radars[i].std.range_offset_m);
    EXPECT_EQ(a.radars[i].observations_used, b.radars[i].observations_used);
  }
}

TEST(OnlineEstimatorSnapshot, ARestoredEstimatorHoldsWhatTheExportedOneHeld) {
  const Sample& sample = paper_sample();
  OnlineEstimator original = with_radars(service_options(), sample.radars);
  for (const Plot& plot : sample.plots) {
    if (plot.time_s < 700.0) original.add_plot(plot);
  }
  const OnlineEstimator::State state = original.export_state();
  ASSERT_GT(state.observations.size(), 1000u);
  ASSERT_GT(state.counters.observations_evicted, 0);  // the window moved

  OnlineEstimator restored(service_options());
  const auto done = restored.restore(state);
  ASSERT_TRUE(done.ok()) << done.error();
  expect_same_estimate(restored.estimate(), original.estimate());
  EXPECT_EQ(restored.observations_held(), original.observations_held());
  const OnlineCounters& a = restored.counters();
  const OnlineCounters& b = original.counters();
  EXPECT_EQ(a.plots_received, b.plots_received);
  EXPECT_EQ(a.plots_accepted, b.plots_accepted);
  EXPECT_EQ(a.rejected, b.rejected);
  EXPECT_EQ(a.plots_paired, b.plots_paired);
  EXPECT_EQ(a.out_of_order, b.out_of_order);
  EXPECT_EQ(a.observations_formed, b.observations_formed);
  EXPECT_EQ(a.observations_evicted, b.observations_evicted);
  ASSERT_EQ(restored.radars().size(), sample.radars.size());
  for (std::size_t i = 0; i < sample.radars.size(); ++i) {
    EXPECT_TRUE(same_radar_model(restored.radars()[i], sample.radars[i]));
  }
  const OnlineEstimator::State again = restored.export_state();
  expect_same_observations(again.observations, state.observations);
  EXPECT_EQ(again.released_s, state.released_s);
  EXPECT_EQ(again.next_solve_s, state.next_solve_s);
  EXPECT_EQ(again.last_heard_s, state.last_heard_s);
}

// Stopped at 450 s, restored, and fed the rest: the same estimate as never
// stopping, to within what the restart changes — the tracks, formed again
// from the last scans' plots, predict differently for a while, so the
// observations after the restart are not bit for bit the same.
TEST(OnlineEstimatorSnapshot, RestoredAndFedTheRestEndsWithinHalfASigmaOfNeverStopping) {
  const Sample& sample = paper_sample();
  OnlineEstimatorOptions options = service_options();
  options.window_s = 0.0;  // every observation counts: a loss would show in the total
  OnlineEstimator uninterrupted = with_radars(options, sample.radars);
  for (const Plot& plot : sample.plots) uninterrupted.add_plot(plot);
  uninterrupted.flush_silent();

  constexpr double kStop_s = 450.0;
  OnlineEstimator first = with_radars(options, sample.radars);
  std::size_t k = 0;
  for (; k < sample.plots.size() && sample.plots[k].time_s < kStop_s; ++k) {
    first.add_plot(sample.plots[k]);
  }
  const OnlineEstimator::State state = first.export_state();
  OnlineEstimator second(options);
  ASSERT_TRUE(second.restore(state).ok());
  int rejected = 0;
  for (; k < sample.plots.size(); ++k) rejected += second.add_plot(sample.plots[k]).has_value();
  second.flush_silent();
  EXPECT_EQ(rejected, 0);  // nothing late: the rest starts after what was released

  const OnlineEstimate& a = uninterrupted.estimate();
  const OnlineEstimate& b = second.estimate();
  const int lost = a.observations_used - b.observations_used;
  RecordProperty("observations_uninterrupted", a.observations_used);
  RecordProperty("observations_lost_by_restart", lost);
  std::cout << "restart at " << kStop_s << " s: " << a.observations_used << " observations "
            << "uninterrupted, " << b.observations_used << " restored and continued\n";
  EXPECT_LT(std::abs(lost), a.observations_used / 100);
  // Within half a reported standard deviation (jackknife) of never stopping.
  // Without the recent plots (tracks started from nothing) radar 2's range
  // offset moves by 1.5 sigma on this sample.
  ASSERT_EQ(a.radars.size(), b.radars.size());
  double worst = 0.0;
  for (std::size_t i = 0; i < a.radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(a.radars[i].radar_id));
    const RadarEstimateState& x = a.radars[i];
    const RadarEstimateState& y = b.radars[i];
    for (const double z :
         {(y.bias.range_offset_m - x.bias.range_offset_m) / x.std.range_offset_m,
          (y.bias.range_gain - x.bias.range_gain) / x.std.range_gain,
          (y.bias.azimuth_offset_rad - x.bias.azimuth_offset_rad) / x.std.azimuth_offset_rad}) {
      EXPECT_LT(std::abs(z), 0.5);
      worst = std::max(worst, std::abs(z));
    }
  }
  std::cout << "largest difference from never stopping: " << worst << " sigma\n";
  // The counters go on from the restored ones.
  EXPECT_EQ(second.counters().plots_received, static_cast<long>(sample.plots.size()));
}

TEST(OnlineEstimatorSnapshot, RestoreRefusesAnInconsistentStateOrAUsedEstimator) {
  const Sample& sample = paper_sample();
  OnlineEstimator original = with_radars(service_options(), sample.radars);
  for (std::size_t k = 0; k < 500; ++k) original.add_plot(sample.plots[k]);
  const OnlineEstimator::State state = original.export_state();

  OnlineEstimator used = with_radars(service_options(), sample.radars);
  EXPECT_FALSE(used.restore(state).ok());

  OnlineEstimator::State bad_index = state;
  ASSERT_FALSE(bad_index.observations.empty());
  bad_index.observations.back().radar_b = 7;
  OnlineEstimator fresh(service_options());
  const auto refused = fresh.restore(bad_index);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("radar index"), std::string::npos) << refused.error();
  EXPECT_TRUE(fresh.radars().empty());  // unchanged

  OnlineEstimator::State short_list = state;
  short_list.last_heard_s.pop_back();
  EXPECT_FALSE(fresh.restore(short_list).ok());
  EXPECT_TRUE(fresh.restore(state).ok());
}

TEST(OnlineEstimatorSnapshot, ARadarMarkedSilentIsStaleUntilItsNextPlot) {
  const Sample& sample = paper_sample();
  OnlineEstimator online = with_radars(service_options(), sample.radars);
  std::size_t k = 0;
  for (; k < sample.plots.size() && sample.plots[k].time_s < 700.0; ++k) {
    online.add_plot(sample.plots[k]);
  }
  ASSERT_EQ(online.estimate().radars[1].status, BiasStatus::kValid);
  const OnlineEstimate before = online.estimate();

  EXPECT_FALSE(online.mark_radar_silent(999));
  ASSERT_TRUE(online.mark_radar_silent(2));
  EXPECT_EQ(online.estimate().sequence, before.sequence + 1);
  EXPECT_EQ(online.estimate().radars[1].status, BiasStatus::kStale);
  EXPECT_EQ(online.estimate().radars[0].status, BiasStatus::kValid);
  EXPECT_FALSE(online.estimate().feed_silent);
  // The numbers stay: only the status says the radar went quiet.
  EXPECT_EQ(online.estimate().radars[1].bias.range_offset_m, before.radars[1].bias.range_offset_m);
  EXPECT_EQ(online.estimate().solves, before.solves);
  EXPECT_TRUE(online.mark_radar_silent(2));  // again: nothing changes
  EXPECT_EQ(online.estimate().sequence, before.sequence + 1);

  // Radar 1's plots do not clear radar 2; radar 2's next plot does.
  for (; sample.plots[k].radar_id != 2; ++k) online.add_plot(sample.plots[k]);
  EXPECT_EQ(online.estimate().radars[1].status, BiasStatus::kStale);
  online.add_plot(sample.plots[k]);
  EXPECT_EQ(online.estimate().radars[1].status, BiasStatus::kValid);
}

}  // namespace
}  // namespace radbias
