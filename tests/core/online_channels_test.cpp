// The online estimator with a radar whose PSR and SSR / Mode S channels are
// separate (online_estimator.h, set_radar; docs/architecture.md "PSR and SSR
// channels"): scenarios/three-radar-channels.yaml streamed plot by plot ends
// on each channel's truth and on the offline estimate, by ml and by wls; a
// plot of unknown detection is refused and counted; a radar learned as one
// sensor splits; the state with channels passes its check and restores.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "paper_sample.h"
#include "radbias/channels.h"
#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/snapshot.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

struct Stream {
  Scenario scenario;
  std::vector<Radar> radars;  // the scenario's: radar 2 with separate channels
  std::vector<Plot> plots;    // in time order
};

const Stream& channels_stream() {
  static const Stream stream = [] {
    Stream s;
    const auto scenario = io::read_scenario_yaml(std::string(RADBIAS_SOURCE_DIR) +
                                                 "/scenarios/three-radar-channels.yaml");
    EXPECT_TRUE(scenario.ok()) << scenario.error();
    if (!scenario.ok()) return s;
    s.scenario = *scenario;
    s.radars = scenario_radars(s.scenario);
    for (const SimulatedPlot& p : simulate(s.scenario, 1)) s.plots.push_back(p.plot);
    std::stable_sort(s.plots.begin(), s.plots.end(),
                     [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
    return s;
  }();
  return stream;
}

OnlineEstimatorOptions options_of(EstimationMethod method) {
  OnlineEstimatorOptions options = test::service_like_options();
  options.estimator.method = method;
  return options;
}

OnlineEstimator streamed(const OnlineEstimatorOptions& options, const Stream& stream) {
  OnlineEstimator online(options);
  for (const Radar& radar : stream.radars) EXPECT_TRUE(online.set_radar(radar).ok());
  for (const Plot& plot : stream.plots) EXPECT_FALSE(online.add_plot(plot));
  online.flush_silent();
  return online;
}

// Both methods: four sensors (1, 2 ssr, 2 psr, 3), each VALID-able and
// within 4 sigma of its own truth, and within a quarter (ml) or three
// quarters (wls) of a sigma of the offline estimate of the same plots.
TEST(OnlineEstimatorChannels, EachChannelEndsOnItsTruthAndOnTheOfflineEstimate) {
  const Stream& stream = channels_stream();
  ASSERT_FALSE(stream.plots.empty());
  const std::vector<RadarBias> truth = sensor_biases(stream.scenario);
  for (const EstimationMethod method : {EstimationMethod::kMl, EstimationMethod::kWls}) {
    SCOPED_TRACE(method == EstimationMethod::kMl ? "ml" : "wls");
    const OnlineEstimatorOptions options = options_of(method);
    const OnlineEstimator online = streamed(options, stream);
    const auto offline = estimate_biases(stream.radars, stream.plots, options.estimator);
    ASSERT_TRUE(offline.ok()) << offline.error();
    const OnlineEstimate& estimate = online.estimate();
    ASSERT_EQ(estimate.radars.size(), 4u);
    ASSERT_EQ(offline->radars.size(), 4u);
    ASSERT_EQ(truth.size(), 4u);
    const std::vector<std::pair<std::uint16_t, Channel>> sensors = {
        {1, Channel::kWhole}, {2, Channel::kSsr}, {2, Channel::kPsr}, {3, Channel::kWhole}};
    // ml: segments of five minutes, a few hundredths of a sigma. wls: without
    // channels online and offline are the same numbers here; with them the
    // PSR channel's tracks, a PSR-only plot in three scans of ten, are
    // forgotten online after five scans without one (the service's bounded
    // memory), where offline keeps them: its estimate moves by half a sigma.
    const double tolerance = method == EstimationMethod::kMl ? 0.25 : 0.75;
    for (std::size_t i = 0; i < sensors.size(); ++i) {
      const RadarEstimateState& state = estimate.radars[i];
      const RadarEstimate& reference = offline->radars[i];
      SCOPED_TRACE(sensor_name(state.radar_id, state.channel));
      EXPECT_EQ(state.radar_id, sensors[i].first);
      EXPECT_EQ(state.channel, sensors[i].second);
      EXPECT_EQ(online.radars()[i].channel, sensors[i].second);
      ASSERT_TRUE(state.has_solution);
      EXPECT_LT(std::abs(state.bias.range_offset_m - truth[i].range_offset_m),
                4.0 * state.std.range_offset_m);
      EXPECT_LT(std::abs(state.bias.range_gain - truth[i].range_gain), 4.0 * state.std.range_gain);
      EXPECT_LT(std::abs(state.bias.azimuth_offset_rad - truth[i].azimuth_offset_rad),
                4.0 * state.std.azimuth_offset_rad);
      EXPECT_NEAR(state.bias.range_offset_m, reference.bias.range_offset_m,
                  tolerance * reference.std.range_offset_m);
      EXPECT_NEAR(state.bias.range_gain, reference.bias.range_gain,
                  tolerance * reference.std.range_gain);
      EXPECT_NEAR(state.bias.azimuth_offset_rad, reference.bias.azimuth_offset_rad,
                  tolerance * reference.std.azimuth_offset_rad);
    }
    // The channels' truths are far apart in their sigmas: one sensor for
    // both could not meet them.
    EXPECT_GT(std::abs(truth[1].range_offset_m - truth[2].range_offset_m),
              10.0 * estimate.radars[2].std.range_offset_m);
  }
}

TEST(OnlineEstimatorChannels, APlotOfUnknownDetectionOfASeparateRadarIsRefusedAndCounted) {
  const Stream& stream = channels_stream();
  OnlineEstimator online(options_of(EstimationMethod::kMl));
  for (const Radar& radar : stream.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  const auto of_radar = [&](std::uint16_t id) {
    return *std::find_if(stream.plots.begin(), stream.plots.end(),
                         [id](const Plot& p) { return p.radar_id == id; });
  };
  Plot unknown = of_radar(2);
  unknown.detection = Detection::kUnknown;
  EXPECT_EQ(online.add_plot(unknown), PlotRejection::kUnknownDetection);
  EXPECT_EQ(to_string(PlotRejection::kUnknownDetection), "unknown detection");
  // A whole radar's plot of unknown detection is any plot.
  Plot whole = of_radar(1);
  whole.detection = Detection::kUnknown;
  EXPECT_FALSE(online.add_plot(whole));
  EXPECT_FALSE(online.add_plot(of_radar(2)));
  const OnlineCounters& counters = online.counters();
  EXPECT_EQ(counters.rejected[static_cast<int>(PlotRejection::kUnknownDetection)], 1);
  EXPECT_EQ(counters.rejected_by_radar.at(2)[static_cast<int>(PlotRejection::kUnknownDetection)],
            1);
  EXPECT_EQ(counters.plots_accepted, 2);
}

// A radar first known as one sensor (a site without channels came first)
// splits when its channels become separate: its SSR channel in its place,
// its PSR channel appended; the way back is refused. The estimate then is
// the one of an estimator that knew the channels from the start, as far as
// the plots after the split go.
TEST(OnlineEstimatorChannels, ARadarKnownAsOneSensorSplitsAndDoesNotMergeBack) {
  const Stream& stream = channels_stream();
  OnlineEstimator online(options_of(EstimationMethod::kMl));
  for (Radar radar : stream.radars) {
    radar.separate_channels = false;
    ASSERT_TRUE(online.set_radar(radar).ok());
  }
  const std::size_t half = stream.plots.size() / 10;
  for (std::size_t k = 0; k < half; ++k) online.add_plot(stream.plots[k]);
  ASSERT_EQ(online.estimate().radars.size(), 3u);
  const auto split = online.set_radar(stream.radars[1]);
  ASSERT_TRUE(split.ok()) << split.error();
  EXPECT_EQ(*split, OnlineEstimator::RadarChange::kReplaced);
  EXPECT_EQ(online.counters().resets, 1);
  const std::vector<Radar> sensors = online.radars();
  ASSERT_EQ(sensors.size(), 4u);
  EXPECT_EQ(sensors[1].id, 2);
  EXPECT_EQ(sensors[1].channel, Channel::kSsr);
  EXPECT_EQ(sensors[3].id, 2);
  EXPECT_EQ(sensors[3].channel, Channel::kPsr);
  EXPECT_EQ(online.estimate().radars[3].channel, Channel::kPsr);
  EXPECT_FALSE(online.estimate().radars[1].has_solution);
  // The same site again changes nothing; without channels it is refused.
  EXPECT_EQ(*online.set_radar(stream.radars[1]), OnlineEstimator::RadarChange::kUnchanged);
  Radar merged = stream.radars[1];
  merged.separate_channels = false;
  const auto back = online.set_radar(merged);
  ASSERT_FALSE(back.ok());
  EXPECT_NE(back.error().find("cannot become one sensor again"), std::string::npos) << back.error();
  Radar channel = stream.radars[1];
  channel.channel = Channel::kPsr;
  EXPECT_FALSE(online.set_radar(channel).ok());

  for (std::size_t k = half; k < stream.plots.size(); ++k) online.add_plot(stream.plots[k]);
  online.flush_silent();
  const std::vector<RadarBias> truth = sensor_biases(stream.scenario);
  // sensor_biases is in the order 1, 2 ssr, 2 psr, 3; the split one is 1, 2 ssr, 3, 2 psr.
  const std::vector<std::size_t> truth_of = {0, 1, 3, 2};
  for (std::size_t i = 0; i < 4; ++i) {
    const RadarEstimateState& state = online.estimate().radars[i];
    SCOPED_TRACE(sensor_name(state.radar_id, state.channel));
    ASSERT_TRUE(state.has_solution);
    const RadarBias& t = truth[truth_of[i]];
    EXPECT_LT(std::abs(state.bias.range_offset_m - t.range_offset_m),
              4.0 * state.std.range_offset_m);
    EXPECT_LT(std::abs(state.bias.azimuth_offset_rad - t.azimuth_offset_rad),
              4.0 * state.std.azimuth_offset_rad);
  }
}

// The state of an estimator with channels passes its check, goes through
// the snapshot file, and a restored estimator goes on with the same
// sensors, estimates and held plots; a state with one radar id twice but
// not as its two channels is refused.
TEST(OnlineEstimatorChannels, TheStateCarriesTheChannelsThroughTheSnapshot) {
  const Stream& stream = channels_stream();
  OnlineEstimator online(options_of(EstimationMethod::kMl));
  for (const Radar& radar : stream.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  const std::size_t part = stream.plots.size() / 3;
  for (std::size_t k = 0; k < part; ++k) online.add_plot(stream.plots[k]);
  const OnlineEstimator::State state = online.export_state();
  ASSERT_TRUE(state.check().ok()) << state.check().error();
  ASSERT_EQ(state.radars.size(), 4u);

  io::ServiceSnapshot snapshot;
  snapshot.estimator = state;
  const auto read = io::decode_snapshot(io::encode_snapshot(snapshot));
  ASSERT_TRUE(read.ok()) << read.error();
  OnlineEstimator restored(options_of(EstimationMethod::kMl));
  ASSERT_TRUE(restored.restore(read->estimator).ok());
  ASSERT_EQ(restored.radars().size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(restored.radars()[i].channel, online.radars()[i].channel);
    EXPECT_EQ(restored.radars()[i].separate_channels, online.radars()[i].separate_channels);
    EXPECT_EQ(restored.estimate().radars[i].channel, online.estimate().radars[i].channel);
    EXPECT_EQ(restored.estimate().radars[i].bias.range_offset_m,
              online.estimate().radars[i].bias.range_offset_m);
  }
  EXPECT_EQ(restored.observations_held(), online.observations_held());
  // The rest of the plots give both the same estimate.
  for (std::size_t k = part; k < stream.plots.size(); ++k) {
    online.add_plot(stream.plots[k]);
    restored.add_plot(stream.plots[k]);
  }
  online.flush_silent();
  restored.flush_silent();
  for (std::size_t i = 0; i < 4; ++i) {
    const RadarEstimateState& a = online.estimate().radars[i];
    const RadarEstimateState& b = restored.estimate().radars[i];
    EXPECT_NEAR(a.bias.range_offset_m, b.bias.range_offset_m, 0.05 * a.std.range_offset_m);
    EXPECT_NEAR(a.bias.azimuth_offset_rad, b.bias.azimuth_offset_rad,
                0.05 * a.std.azimuth_offset_rad);
  }

  OnlineEstimator::State twice = state;
  twice.radars[2].channel = Channel::kSsr;  // 2 ssr twice
  twice.estimate.radars[2].channel = Channel::kSsr;
  EXPECT_FALSE(twice.check().ok());
  OnlineEstimator::State swapped = state;
  std::swap(swapped.radars[1], swapped.radars[2]);  // psr before ssr
  std::swap(swapped.estimate.radars[1], swapped.estimate.radars[2]);
  EXPECT_FALSE(swapped.check().ok());
  OnlineEstimator::State whole_too = state;
  whole_too.radars[2].channel = Channel::kWhole;  // 2 as a whole radar and a channel
  whole_too.estimate.radars[2].channel = Channel::kWhole;
  EXPECT_FALSE(whole_too.check().ok());
}

// A snapshot of format 5 (before the channels) still reads: its radars are
// whole, and the estimator restored from it is the one of the newer file.
TEST(OnlineEstimatorChannels, ASnapshotOfTheFormatBeforeTheChannelsStillReads) {
  const auto& sample = test::paper_sample();
  OnlineEstimator online(options_of(EstimationMethod::kMl));
  for (const Radar& radar : sample.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  for (std::size_t k = 0; k < sample.plots.size() / 2; ++k) online.add_plot(sample.plots[k]);
  io::ServiceSnapshot snapshot;
  snapshot.epoch_ns = 86'400'000'000'000;
  snapshot.estimator = online.export_state();
  const std::string v5 = io::encode_snapshot(snapshot, 5);
  const std::string v6 = io::encode_snapshot(snapshot);
  EXPECT_EQ(static_cast<unsigned char>(v5[8]), 5u);
  // Format 6 adds two bytes per radar, one per estimate and one per plot.
  const OnlineEstimator::State& s = snapshot.estimator;
  const std::size_t plots = s.window_plots.size() + s.recent_plots.size() + s.buffered_plots.size();
  EXPECT_EQ(v6.size() - v5.size(), 3 * s.radars.size() + plots);
  const auto read = io::decode_snapshot(v5);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->epoch_ns, snapshot.epoch_ns);
  EXPECT_EQ(io::encode_snapshot(*read), v6);
}

}  // namespace
}  // namespace radbias
