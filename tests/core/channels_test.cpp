// A combined radar's PSR and SSR / Mode S channels estimated apart
// (core/include/radbias/channels.h, docs/architecture.md "PSR and SSR
// channels"): the sensors and the plots' assignment, the simulator's
// channels, the sites file, the plots CSV, the estimate JSON, and the
// estimate of both channels of scenarios/three-radar-channels.yaml.
#include "radbias/channels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <tuple>
#include <vector>

#include "../temp_file.h"
#include "radbias/bound.h"
#include "radbias/estimator.h"
#include "radbias/io/estimate_json.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

using testing::write_temp;

Scenario read_scenario(const std::string& file) {
  const Result<Scenario> scenario =
      io::read_scenario_yaml(std::string(RADBIAS_SOURCE_DIR) + "/scenarios/" + file);
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return scenario.ok() ? *scenario : Scenario{};
}

std::vector<Plot> plots_of(const std::vector<SimulatedPlot>& simulated) {
  std::vector<Plot> plots;
  plots.reserve(simulated.size());
  for (const SimulatedPlot& p : simulated) plots.push_back(p.plot);
  return plots;
}

const RadarEstimate* find(const Estimate& estimate, std::uint16_t id, Channel channel) {
  for (const RadarEstimate& r : estimate.radars) {
    if (r.id == id && r.channel == channel) return &r;
  }
  return nullptr;
}

TEST(Channels, ASeparateRadarIsItsSsrThenItsPsrChannel) {
  Radar one;
  one.id = 1;
  Radar two;
  two.id = 2;
  two.separate_channels = true;
  const std::vector<Radar> sensors = channel_sensors({one, two});
  ASSERT_EQ(sensors.size(), 3u);
  EXPECT_EQ(sensors[0].id, 1);
  EXPECT_EQ(sensors[0].channel, Channel::kWhole);
  EXPECT_EQ(sensors[1].id, 2);
  EXPECT_EQ(sensors[1].channel, Channel::kSsr);
  EXPECT_EQ(sensors[2].id, 2);
  EXPECT_EQ(sensors[2].channel, Channel::kPsr);
  // Sensors stay sensors: made twice, the same list.
  EXPECT_EQ(channel_sensors(sensors).size(), 3u);

  const SensorIndex index(sensors);
  Plot plot;
  plot.radar_id = 1;
  plot.detection = Detection::kPsr;  // a radar that is one sensor: its detection is not read
  EXPECT_EQ(index.of(plot), 0);
  plot.radar_id = 2;
  EXPECT_EQ(index.of(plot), 2);
  plot.detection = Detection::kSsr;
  EXPECT_EQ(index.of(plot), 1);
  plot.detection = Detection::kCombined;  // combined detections go to SSR
  EXPECT_EQ(index.of(plot), 1);
  plot.detection = Detection::kUnknown;
  EXPECT_FALSE(index.of(plot).has_value());
  EXPECT_NE(index.why_not(plot).find("no detection type"), std::string::npos)
      << index.why_not(plot);
  plot.radar_id = 3;
  EXPECT_FALSE(index.of(plot).has_value());
  EXPECT_NE(index.why_not(plot).find("unknown radar 3"), std::string::npos) << index.why_not(plot);
}

TEST(Channels, TheSimulatorBiasesEachDetectionWithItsChannel) {
  const Scenario channels = read_scenario("three-radar-channels.yaml");
  const Scenario whole = read_scenario("three-radar.yaml");
  ASSERT_EQ(channels.radars.size(), 3u);
  ASSERT_TRUE(channels.radars[1].radar.separate_channels);
  const std::vector<SimulatedPlot> split = simulate(channels, 1);
  const std::vector<SimulatedPlot> undivided = simulate(whole, 1);
  ASSERT_EQ(split.size(), undivided.size());
  int counts[4] = {0, 0, 0, 0};
  for (std::size_t k = 0; k < split.size(); ++k) {
    const Plot& a = split[k].plot;
    const Plot& b = undivided[k].plot;
    ASSERT_EQ(std::tie(a.time_s, a.radar_id, a.target_id),
              std::tie(b.time_s, b.radar_id, b.target_id));
    if (a.radar_id != 2) {
      // The radars that are one sensor: their plots as before, bit for bit.
      EXPECT_EQ(a.detection, Detection::kUnknown);
      EXPECT_EQ(a.measurement.range_m, b.measurement.range_m);
      EXPECT_EQ(a.measurement.azimuth_rad, b.measurement.azimuth_rad);
      continue;
    }
    ++counts[static_cast<int>(a.detection)];
    // The same noise as the radar undivided: the plot less its channel's
    // biased truth is the undivided plot less radar 2's (the SSR channel's).
    const RadarBias bias =
        a.detection == Detection::kPsr ? channels.radars[1].psr_bias : channels.radars[1].bias;
    const Polar noise_free = apply_bias(split[k].truth, bias);
    const Polar reference = apply_bias(undivided[k].truth, whole.radars[1].bias);
    EXPECT_NEAR(a.measurement.range_m - noise_free.range_m,
                b.measurement.range_m - reference.range_m, 1e-6);
    EXPECT_NEAR(wrap_difference(a.measurement.azimuth_rad - noise_free.azimuth_rad),
                wrap_difference(b.measurement.azimuth_rad - reference.azimuth_rad), 1e-12);
  }
  // 30 % PSR-only, 20 % SSR-only, 50 % combined of about 2200 plots.
  const double n = counts[1] + counts[2] + counts[3];
  EXPECT_EQ(counts[0], 0);
  EXPECT_NEAR(counts[1] / n, 0.3, 0.04);
  EXPECT_NEAR(counts[2] / n, 0.2, 0.04);
  EXPECT_NEAR(counts[3] / n, 0.5, 0.04);
}

TEST(Channels, BothChannelsAreEstimatedAtTheirOwnBiases) {
  const Scenario scenario = read_scenario("three-radar-channels.yaml");
  const SimulatedRadar& two = scenario.radars[1];
  const std::vector<Radar> radars = scenario_radars(scenario);
  EstimatorOptions options;  // ml
  const std::vector<SimulatedPlot> first = simulate(scenario, 1);
  const Result<BiasBound> bound = cramer_rao_bound(scenario, first, options);
  ASSERT_TRUE(bound.ok()) << bound.error();
  ASSERT_EQ(bound->radars.size(), 4u);
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const Result<Estimate> estimate =
        estimate_biases(radars, plots_of(simulate(scenario, seed)), options);
    ASSERT_TRUE(estimate.ok()) << estimate.error();
    ASSERT_EQ(estimate->radars.size(), 4u);
    const RadarEstimate* ssr = find(*estimate, 2, Channel::kSsr);
    const RadarEstimate* psr = find(*estimate, 2, Channel::kPsr);
    ASSERT_NE(ssr, nullptr);
    ASSERT_NE(psr, nullptr);
    for (const auto& [estimated, truth] :
         {std::pair{ssr, two.bias}, std::pair{psr, two.psr_bias}}) {
      SCOPED_TRACE(to_string(estimated->channel) + " seed " + std::to_string(seed));
      EXPECT_LT(std::abs(estimated->bias.range_offset_m - truth.range_offset_m),
                4.0 * estimated->std.range_offset_m);
      EXPECT_LT(std::abs(estimated->bias.range_gain - truth.range_gain),
                4.0 * estimated->std.range_gain);
      EXPECT_LT(std::abs(estimated->bias.azimuth_offset_rad - truth.azimuth_offset_rad),
                4.0 * estimated->std.azimuth_offset_rad);
    }
    // The two channels' truths differ by far more than their sigmas: an
    // estimate of the radar as one sensor could not meet both.
    const double sigma_range = std::hypot(ssr->std.range_offset_m, psr->std.range_offset_m);
    const double sigma_azimuth =
        std::hypot(ssr->std.azimuth_offset_rad, psr->std.azimuth_offset_rad);
    EXPECT_GT(std::abs(two.bias.range_offset_m - two.psr_bias.range_offset_m), 10.0 * sigma_range);
    EXPECT_GT(std::abs(two.bias.azimuth_offset_rad - two.psr_bias.azimuth_offset_rad),
              10.0 * sigma_azimuth);
    // And the reported sigmas are the bound's within a factor of 2.
    for (const RadarEstimate& r : estimate->radars) {
      const RadarEstimate& b =
          bound->radars[static_cast<std::size_t>(&r - estimate->radars.data())];
      ASSERT_EQ(std::tie(r.id, r.channel), std::tie(b.id, b.channel));
      EXPECT_GT(r.std.range_offset_m, 0.5 * b.std.range_offset_m);
      EXPECT_LT(r.std.range_offset_m, 2.0 * b.std.range_offset_m);
      EXPECT_GT(r.std.azimuth_offset_rad, 0.5 * b.std.azimuth_offset_rad);
      EXPECT_LT(r.std.azimuth_offset_rad, 2.0 * b.std.azimuth_offset_rad);
    }
  }
}

TEST(Channels, OneSensorForBothChannelsMissesBoth) {
  // The same plots with radar 2 one sensor: its estimate lies between the
  // channels' biases, many sigmas from each (why the channels are apart).
  Scenario scenario = read_scenario("three-radar-channels.yaml");
  const std::vector<Plot> plots = plots_of(simulate(scenario, 1));
  std::vector<Radar> radars = scenario_radars(scenario);
  radars[1].separate_channels = false;
  const Result<Estimate> estimate = estimate_biases(radars, plots, EstimatorOptions{});
  ASSERT_TRUE(estimate.ok()) << estimate.error();
  const RadarEstimate* merged = find(*estimate, 2, Channel::kWhole);
  ASSERT_NE(merged, nullptr);
  for (const RadarBias& truth : {scenario.radars[1].bias, scenario.radars[1].psr_bias}) {
    EXPECT_GT(std::abs(merged->bias.azimuth_offset_rad - truth.azimuth_offset_rad),
              4.0 * merged->std.azimuth_offset_rad);
  }
}

TEST(Channels, APlotOfUnknownDetectionOfASeparateRadarIsRefused) {
  const Scenario scenario = read_scenario("three-radar-channels.yaml");
  std::vector<Plot> plots = plots_of(simulate(scenario, 1));
  const auto it =
      std::find_if(plots.begin(), plots.end(), [](const Plot& p) { return p.radar_id == 2; });
  ASSERT_NE(it, plots.end());
  it->detection = Detection::kUnknown;
  for (const EstimationMethod method : {EstimationMethod::kWls, EstimationMethod::kMl}) {
    EstimatorOptions options;
    options.method = method;
    const Result<Estimate> estimate = estimate_biases(scenario_radars(scenario), plots, options);
    ASSERT_FALSE(estimate.ok());
    EXPECT_NE(estimate.error().find("radar 2 (channels separate) has no detection type"),
              std::string::npos)
        << estimate.error();
  }
}

TEST(Channels, TheFilesCarryTheChannelsAndStayAsTheyWereWithout) {
  const Scenario scenario = read_scenario("three-radar-channels.yaml");
  const std::vector<Plot> plots = plots_of(simulate(scenario, 1));
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::string sites_path = ::testing::TempDir() + "channels_sites.yaml";
  const std::string plots_path = ::testing::TempDir() + "channels_plots.csv";
  ASSERT_TRUE(io::write_sites_yaml(sites_path, radars).ok());
  ASSERT_TRUE(io::write_plots_csv(plots_path, plots).ok());
  const auto sites = io::read_sites_yaml(sites_path);
  ASSERT_TRUE(sites.ok()) << sites.error();
  ASSERT_EQ(sites->size(), 3u);
  EXPECT_FALSE((*sites)[0].separate_channels);
  EXPECT_TRUE((*sites)[1].separate_channels);
  const auto read = io::read_plots_csv(plots_path, *sites);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), plots.size());
  for (std::size_t k = 0; k < plots.size(); ++k)
    ASSERT_EQ((*read)[k].detection, plots[k].detection);

  // Without a separate radar: no detection column, no channels key.
  const Scenario whole = read_scenario("three-radar.yaml");
  const std::string whole_plots = ::testing::TempDir() + "whole_plots.csv";
  const std::string whole_sites = ::testing::TempDir() + "whole_sites.yaml";
  ASSERT_TRUE(io::write_plots_csv(whole_plots, plots_of(simulate(whole, 1))).ok());
  ASSERT_TRUE(io::write_sites_yaml(whole_sites, scenario_radars(whole)).ok());
  std::ifstream csv(whole_plots);
  std::string header;
  std::getline(csv, header);
  EXPECT_EQ(header, "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad");
  std::ifstream yaml(whole_sites);
  const std::string text((std::istreambuf_iterator<char>(yaml)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("channels"), std::string::npos);
}

TEST(Channels, TheSitesFileRefusesABadChannelsValue) {
  const std::string base =
      "radars:\n"
      "  - id: 7\n"
      "    lat_deg: 45.0\n"
      "    lon_deg: 16.0\n"
      "    height_m: 100.0\n"
      "    sigma_range_m: 100.0\n"
      "    sigma_azimuth_rad: 0.001\n"
      "    scan_period_s: 4.0\n";
  for (const char* value : {"combined", "separate"}) {
    const auto read = io::parse_sites_yaml(base + "    channels: " + value + "\n", "s.yaml");
    ASSERT_TRUE(read.ok()) << read.error();
    EXPECT_EQ((*read)[0].separate_channels, std::string(value) == "separate");
  }
  const auto bad = io::parse_sites_yaml(base + "    channels: apart\n", "s.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(),
            "s.yaml:9: radar 7: channels must be 'separate' or 'combined' (got 'apart')");
  const auto list = io::parse_sites_yaml(base + "    channels: [psr, ssr]\n", "s.yaml");
  ASSERT_FALSE(list.ok());
  EXPECT_NE(list.error().find("channels must be 'separate' or 'combined'"), std::string::npos)
      << list.error();
}

TEST(Channels, ThePlotsCsvReadsTheDetectionColumn) {
  const std::string head = "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad";
  const auto with_altitude =
      io::parse_plots_csv(head +
                              ",altitude_m,detection\n1,2,3,1000,,1.0,6000,psr\n2,2,3,1000,,1.0,,"
                              "combined\n3,2,3,1000,,1.0,,\n",
                          "p.csv", {});
  ASSERT_TRUE(with_altitude.ok()) << with_altitude.error();
  EXPECT_EQ((*with_altitude)[0].detection, Detection::kPsr);
  EXPECT_EQ((*with_altitude)[0].measurement.altitude_m, 6000.0);
  EXPECT_EQ((*with_altitude)[1].detection, Detection::kCombined);
  EXPECT_EQ((*with_altitude)[2].detection, Detection::kUnknown);
  const auto without_altitude =
      io::parse_plots_csv(head + ",detection\n1,2,3,1000,0.1,1.0,ssr\n", "p.csv", {});
  ASSERT_TRUE(without_altitude.ok()) << without_altitude.error();
  EXPECT_EQ((*without_altitude)[0].detection, Detection::kSsr);
  EXPECT_TRUE(std::isnan((*without_altitude)[0].measurement.altitude_m));
  const auto bad =
      io::parse_plots_csv(head + ",detection\n1,2,3,1000,0.1,1.0,modes\n", "p.csv", {});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "p.csv:2: detection must be psr, ssr, combined or empty (got modes)");
}

TEST(Channels, TheEstimateJsonHasThePsrChannelBesideTheSsrOne) {
  Estimate estimate;
  RadarEstimate one;
  one.id = 1;
  one.bias.range_offset_m = 10.0;
  RadarEstimate ssr;
  ssr.id = 2;
  ssr.channel = Channel::kSsr;
  ssr.bias.range_offset_m = 1000.0;
  RadarEstimate psr = ssr;
  psr.channel = Channel::kPsr;
  psr.bias.range_offset_m = 250.0;
  psr.std.range_offset_m = 30.0;
  estimate.radars = {one, ssr, psr};
  const nlohmann::json json = io::estimate_json(estimate);
  ASSERT_EQ(json["radars"].size(), 2u);
  EXPECT_FALSE(json["radars"][0].contains("channels"));
  EXPECT_FALSE(json["radars"][0].contains("psr"));
  EXPECT_EQ(json["radars"][1]["id"], 2);
  EXPECT_EQ(json["radars"][1]["channels"], "separate");
  EXPECT_EQ(json["radars"][1]["range_offset_m"], 1000.0);
  EXPECT_EQ(json["radars"][1]["psr"]["range_offset_m"], 250.0);
  EXPECT_EQ(json["radars"][1]["psr"]["std_range_offset_m"], 30.0);
}

TEST(Channels, TheScenarioRefusesPsrKeysWithoutSeparateChannels) {
  const std::string base = std::string(RADBIAS_SOURCE_DIR) + "/scenarios/three-radar-channels.yaml";
  std::ifstream file(base);
  const std::string text((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  auto with = [&](const std::string& from, const std::string& to) {
    std::string changed = text;
    const std::size_t at = changed.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    changed.replace(at, from.size(), to);
    return io::read_scenario_yaml(write_temp("channels_scenario.yaml", changed));
  };
  const auto combined = with("channels: separate", "channels: combined");
  ASSERT_FALSE(combined.ok());
  EXPECT_NE(combined.error().find("radar 2: psr_bias needs channels: separate"), std::string::npos)
      << combined.error();
  const auto shares = with("psr_only: 0.3", "psr_only: 0.9");
  ASSERT_FALSE(shares.ok());
  EXPECT_NE(shares.error().find("psr_only + ssr_only must be at most 1"), std::string::npos)
      << shares.error();
  const auto clock = with("psr_bias: {", "psr_bias: {time_offset_s: 0.1, ");
  ASSERT_FALSE(clock.ok());
  EXPECT_NE(clock.error().find("time_offset_s"), std::string::npos) << clock.error();
}

}  // namespace
}  // namespace radbias
