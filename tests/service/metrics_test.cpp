// /metrics and /healthz of radbias-service (http: {port: N}) over real HTTP
// on loopback, read with cpp-httplib's client while the service takes a
// replay over real DDS; the metrics are checked against what the service
// publishes on radbias/status and radbias/biases.
#include "metrics.h"

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>

#include "prometheus_text.h"
#include "service_config.h"
#include "service_test_support.h"
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber, kQos, ...

TEST(Metrics, PrometheusTextMatchesWhatTheServicePublishes) {
  constexpr int kDomain = 55;
  const int port = free_port();
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  Process service(
      "radbias-service",
      {RADBIAS_SERVICE, "--config",
       write_service_config(dir, {.estimator_id = "metrics-55",
                                  .domain_id = kDomain,
                                  .feed_silence_s = 3.0,
                                  .extra_yaml = "http: {port: " + std::to_string(port) + "}\n"})},
      dir.file("service.log"));
  ASSERT_TRUE(service.started());
  httplib::Client http("127.0.0.1", port);
  http.set_connection_timeout(2);
  // Alive as soon as it listens.
  auto health = http.Get("/healthz");
  for (int i = 0; i < 100 && !health; ++i) {
    std::this_thread::sleep_for(100ms);
    health = http.Get("/healthz");
  }
  ASSERT_TRUE(health) << service.describe();
  EXPECT_EQ(health->status, 200);
  EXPECT_EQ(health->body, "ok\n");

  Process replay(
      "radbias-replay",
      {RADBIAS_REPLAY, "--domain", std::to_string(kDomain), "--qos", kQos, "--participant-profile",
       kLoopback, "--scenario", kSource + "/scenarios/paper-two-radar.yaml", "--seed", "3",
       "--rate", "300", "--batch", "64", "--wait-readers", "1", "--linger-s", "0.5"},
      dir.file("replay.log"));
  ASSERT_EQ(replay.wait_exit(40s), 0) << replay.describe();
  // The feed is silent and the final estimates are out.
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        return s.status() && s.status()->feed_silent() && all_final(s, {1, 2});
      },
      20s))
      << subscriber.summary() << service.describe();
  // The metrics are those of the last status (written with it): wait for one
  // after the final estimate.
  std::this_thread::sleep_for(1500ms);
  const auto response = http.Get("/metrics");
  ASSERT_TRUE(response);
  EXPECT_EQ(response->status, 200);
  EXPECT_NE(response->get_header_value("Content-Type").find("text/plain; version=0.0.4"),
            std::string::npos);
  const Parsed metrics = parse(response->body);
  const EstimatorStatus status = *subscriber.status_snapshot();

  // Counters per radar, as on radbias/status.
  EXPECT_EQ(metrics.types.at("radbias_plots_received_total"), "counter");
  std::uint64_t received = 0;
  for (const RadarFeed& feed : status.radars()) {
    const std::string radar = "{radar=\"" + std::to_string(feed.radar_id()) + "\"}";
    EXPECT_EQ(sample(metrics, "radbias_plots_received_total" + radar),
              static_cast<double>(feed.plots_received()));
    EXPECT_EQ(sample(metrics, "radbias_sequence_gaps_total" + radar), 0.0);
    received += feed.plots_received();
  }
  EXPECT_GT(received, 3000u);
  EXPECT_EQ(sample(metrics, "radbias_service_plots_received_total"),
            static_cast<double>(status.plots_received()));
  EXPECT_EQ(sample(metrics, "radbias_service_plots_rejected_total{reason=\"late\"}"), 0.0);
  EXPECT_EQ(sample(metrics, "radbias_observations_held"),
            static_cast<double>(status.observations_held()));
  EXPECT_EQ(sample(metrics, "radbias_feed_silent"), 1.0);
  EXPECT_EQ(metrics.types.at("radbias_queue_depth"), "gauge");
  EXPECT_GT(*sample(metrics, "radbias_last_solve_duration_seconds"), 0.0);
  // Each radar's estimate, as on radbias/biases.
  for (const std::uint16_t radar : {1, 2}) {
    const BiasEstimate e = *subscriber.latest(radar);
    const std::string label = "{radar=\"" + std::to_string(radar) + "\"}";
    EXPECT_DOUBLE_EQ(*sample(metrics, "radbias_range_offset_meters" + label), e.range_offset_m());
    EXPECT_DOUBLE_EQ(*sample(metrics, "radbias_range_offset_sigma_meters" + label),
                     e.std_range_offset_m());
    EXPECT_DOUBLE_EQ(*sample(metrics, "radbias_range_gain_ratio" + label), e.range_gain());
    EXPECT_DOUBLE_EQ(*sample(metrics, "radbias_azimuth_offset_radians" + label),
                     e.azimuth_offset_rad());
    EXPECT_EQ(sample(metrics, "radbias_observations_used" + label),
              static_cast<double>(e.observations_used()));
    const std::string status_label = "{radar=\"" + std::to_string(radar) + "\",status=\"";
    EXPECT_EQ(sample(metrics, "radbias_radar_status" + status_label + "STALE\"}"), 1.0);
    EXPECT_EQ(sample(metrics, "radbias_radar_status" + status_label + "VALID\"}"), 0.0);
  }
  // Every sample's name is radbias_-prefixed and has a TYPE.
  for (const auto& [key, value] : metrics.samples) {
    const std::string name = key.substr(0, key.find('{'));
    EXPECT_EQ(name.rfind("radbias_", 0), 0u) << key;
    EXPECT_EQ(metrics.types.count(name), 1u) << key;
  }
  EXPECT_EQ(http.Get("/nothing")->status, 404);
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

TEST(Metrics, ABadOrBusyPortIsRefusedByName) {
  ScratchDir dir;
  const auto write = [&dir](const std::string& text) { return dir.write("c.yaml", text); };
  for (const char* bad : {"http: {port: 0}\n", "http: {port: 70000}\n", "http: {prt: 80}\n",
                          "http: 8080\n", "http: {}\n"}) {
    const auto config = service::read_service_config(write(bad));
    ASSERT_FALSE(config.ok()) << bad;
    EXPECT_NE(config.error().find("c.yaml:1:"), std::string::npos) << config.error();
  }
  const auto config = service::read_service_config(write("http: {port: 9100}\n"));
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->http_port, 9100);
  // A port already listened on.
  const int port = free_port();
  auto holder = service::MetricsEndpoint::start(port, 10.0);
  ASSERT_TRUE(holder.ok()) << holder.error();
  auto busy = service::MetricsEndpoint::start(port, 10.0);
  ASSERT_FALSE(busy.ok());
  EXPECT_NE(busy.error().find("cannot listen on port " + std::to_string(port)), std::string::npos)
      << busy.error();
}

// deploy/grafana/radbias-dashboard.json asks only for what /metrics has.
TEST(Metrics, TheGrafanaDashboardAsksOnlyForMetricsTheServiceExposes) {
  const EstimatorStatus status = status_with_feed(513, 10);
  OnlineEstimate estimate;
  RadarEstimateState radar;
  radar.radar_id = 513;
  radar.has_solution = true;
  estimate.radars.push_back(radar);
  // A service that estimates time offsets (the dashboard has a panel for
  // them, empty where they are not estimated).
  estimate.time_reference = "mean";
  service::MetricsExtras extras;
  extras.last_solve_s = 0.1;
  extras.snapshot_age_s = 3.0;
  const Parsed exposed = parse(service::render_metrics(status, estimate, extras));
  ASSERT_GT(exposed.types.size(), 20u);

  std::ifstream file(kSource + "/deploy/grafana/radbias-dashboard.json");
  ASSERT_TRUE(file.good());
  const nlohmann::json dashboard = nlohmann::json::parse(file);
  int queries = 0;
  for (const nlohmann::json& panel : dashboard.at("panels")) {
    for (const nlohmann::json& target : panel.at("targets")) {
      const std::string expr = target.at("expr");
      ++queries;
      for (std::size_t at = expr.find("radbias_"); at != std::string::npos;
           at = expr.find("radbias_", at + 1)) {
        std::size_t end = at;
        while (end < expr.size() &&
               (std::isalnum(static_cast<unsigned char>(expr[end])) || expr[end] == '_')) {
          ++end;
        }
        const std::string name = expr.substr(at, end - at);
        EXPECT_EQ(exposed.types.count(name), 1u) << panel.at("title") << ": " << name;
        at = end - 1;
      }
    }
  }
  EXPECT_GT(queries, 10);
}

TEST(Metrics, WhatIsNotEstimatedIsLeftOutNotPrintedAsZero) {
  const EstimatorStatus status = status_with_feed(513, 10);
  OnlineEstimate estimate;
  RadarEstimateState radar_3d;
  radar_3d.radar_id = 513;
  radar_3d.has_solution = true;
  radar_3d.bias.elevation_offset_rad = 0.002;
  radar_3d.std.elevation_offset_rad = 0.0004;
  radar_3d.bias.time_offset_s = 0.25;
  radar_3d.std.time_offset_s = 0.01;
  RadarEstimateState radar_2d = radar_3d;  // a 2D radar: no elevation in its solution
  radar_2d.radar_id = 514;
  radar_2d.bias.elevation_offset_rad = 0.0;
  radar_2d.std.elevation_offset_rad = 0.0;
  estimate.radars = {radar_3d, radar_2d};
  service::MetricsExtras extras;

  // Neither elevation nor time offsets estimated: no such gauges at all.
  const Parsed plain = parse(service::render_metrics(status, estimate, extras));
  EXPECT_EQ(plain.types.count("radbias_range_offset_meters"), 1u);
  for (const char* name :
       {"radbias_elevation_offset_radians", "radbias_elevation_offset_sigma_radians",
        "radbias_time_offset_seconds", "radbias_time_offset_sigma_seconds"}) {
    EXPECT_EQ(plain.types.count(name), 0u) << name;
    for (const auto& [key, value] : plain.samples) EXPECT_NE(key.rfind(name, 0), 0u) << key;
  }

  // Both estimated: the time offset of every radar, the elevation offset of
  // the 3D radar only.
  extras.estimate_elevation = true;
  estimate.time_reference = "mean";
  const Parsed full = parse(service::render_metrics(status, estimate, extras));
  EXPECT_EQ(sample(full, "radbias_elevation_offset_radians{radar=\"513\"}"), 0.002);
  EXPECT_EQ(sample(full, "radbias_elevation_offset_sigma_radians{radar=\"513\"}"), 0.0004);
  EXPECT_FALSE(sample(full, "radbias_elevation_offset_radians{radar=\"514\"}"));
  EXPECT_FALSE(sample(full, "radbias_elevation_offset_sigma_radians{radar=\"514\"}"));
  for (const char* radar : {"513", "514"}) {
    const std::string label = std::string("{radar=\"") + radar + "\"}";
    EXPECT_EQ(sample(full, "radbias_time_offset_seconds" + label), 0.25);
    EXPECT_EQ(sample(full, "radbias_time_offset_sigma_seconds" + label), 0.01);
  }
}

TEST(Metrics, AdsbCountsAndRefusedAddressesOnlyWhereAdsbIsRead) {
  const EstimatorStatus status = status_with_feed(513, 10);
  const OnlineEstimate estimate;
  service::MetricsExtras extras;
  const Parsed without = parse(service::render_metrics(status, estimate, extras));
  for (const auto& [name, type] : without.types) EXPECT_NE(name.rfind("radbias_adsb_", 0), 0u);
  service::AdsbExtras adsb;
  adsb.received = 120;
  adsb.accepted = 110;
  adsb.rejected = {{"unusable", 9}, {"queue full", 1}};
  adsb.held = 100;
  adsb.used = 90;
  adsb.addresses_rejected = {0x4840D6, 205};
  extras.adsb = adsb;
  const Parsed with = parse(service::render_metrics(status, estimate, extras));
  EXPECT_EQ(with.types.at("radbias_adsb_received_total"), "counter");
  EXPECT_EQ(with.types.at("radbias_adsb_held"), "gauge");
  EXPECT_EQ(sample(with, "radbias_adsb_received_total"), 120.0);
  EXPECT_EQ(sample(with, "radbias_adsb_accepted_total"), 110.0);
  EXPECT_EQ(sample(with, "radbias_adsb_rejected_total{reason=\"unusable\"}"), 9.0);
  EXPECT_EQ(sample(with, "radbias_adsb_rejected_total{reason=\"queue full\"}"), 1.0);
  EXPECT_EQ(sample(with, "radbias_adsb_held"), 100.0);
  EXPECT_EQ(sample(with, "radbias_adsb_used"), 90.0);
  EXPECT_EQ(sample(with, "radbias_adsb_addresses_rejected"), 2.0);
  EXPECT_EQ(sample(with, "radbias_adsb_address_rejected{address=\"4735190\"}"), 1.0);
  EXPECT_EQ(sample(with, "radbias_adsb_address_rejected{address=\"205\"}"), 1.0);

  // The live view says the same.
  service::LiveView view({});
  view.update(status, estimate, extras, 1, 1);
  const nlohmann::json state = view.state(0).at("adsb");
  EXPECT_EQ(state.at("received"), 120);
  EXPECT_EQ(state.at("rejections").at("unusable"), 9);
  EXPECT_EQ(state.at("used"), 90);
  EXPECT_EQ(state.at("addresses_rejected"), nlohmann::json::array({0x4840D6, 205}));
  extras.adsb.reset();
  view.update(status, estimate, extras, 2, 2);
  EXPECT_TRUE(view.state(0).at("adsb").is_null());
}

TEST(Metrics, HealthzTurns503WhenTheLoopStopsBeating) {
  const int port = free_port();
  auto endpoint = service::MetricsEndpoint::start(port, /*stall_s=*/0.3);
  ASSERT_TRUE(endpoint.ok()) << endpoint.error();
  httplib::Client http("127.0.0.1", port);
  EXPECT_EQ(http.Get("/healthz")->status, 200);
  std::this_thread::sleep_for(500ms);
  const auto stalled = http.Get("/healthz");
  ASSERT_TRUE(stalled);
  EXPECT_EQ(stalled->status, 503);
  EXPECT_NE(stalled->body.find("has not run for"), std::string::npos);
  (*endpoint)->beat();
  EXPECT_EQ(http.Get("/healthz")->status, 200);
  (*endpoint)->publish("radbias_x 1\n");
  EXPECT_EQ(http.Get("/metrics")->body, "radbias_x 1\n");
}

// A radar whose PSR and SSR channels are separate: its estimate series once
// per channel, labelled channel="ssr" / "psr"; a whole radar's exactly as
// without it (no channel label).
TEST(Metrics, ASeparateRadarsSeriesCarryTheirChannelAWholeRadarsDoNot) {
  const EstimatorStatus status = status_with_feed(513, 10);
  OnlineEstimate whole_only;
  RadarEstimateState whole;
  whole.radar_id = 513;
  whole.has_solution = true;
  whole.bias.range_offset_m = 120.0;
  whole.std.range_offset_m = 9.0;
  whole_only.radars = {whole};
  const service::MetricsExtras extras;
  const std::string before = service::render_metrics(status, whole_only, extras);

  OnlineEstimate with_channels = whole_only;
  RadarEstimateState ssr = whole;
  ssr.radar_id = 514;
  ssr.channel = Channel::kSsr;
  ssr.bias.range_offset_m = 1000.0;
  ssr.status = BiasStatus::kValid;
  RadarEstimateState psr = ssr;
  psr.channel = Channel::kPsr;
  psr.bias.range_offset_m = 250.0;
  psr.status = BiasStatus::kConverging;
  with_channels.radars = {whole, ssr, psr};
  const std::string text = service::render_metrics(status, with_channels, extras);
  const Parsed metrics = parse(text);
  EXPECT_EQ(sample(metrics, "radbias_range_offset_meters{radar=\"513\"}"), 120.0);
  EXPECT_EQ(sample(metrics, "radbias_range_offset_meters{radar=\"514\",channel=\"ssr\"}"), 1000.0);
  EXPECT_EQ(sample(metrics, "radbias_range_offset_meters{radar=\"514\",channel=\"psr\"}"), 250.0);
  EXPECT_FALSE(sample(metrics, "radbias_range_offset_meters{radar=\"514\"}"));
  EXPECT_EQ(
      sample(metrics, "radbias_radar_status{radar=\"514\",channel=\"psr\",status=\"CONVERGING\"}"),
      1.0);
  EXPECT_EQ(sample(metrics, "radbias_radar_status{radar=\"514\",channel=\"ssr\",status=\"VALID\"}"),
            1.0);
  // Every line of the whole radar is as it was without the other.
  std::istringstream lines(before);
  for (std::string line; std::getline(lines, line);) {
    if (line.find("radar=\"513\"") == std::string::npos) continue;
    EXPECT_NE(text.find(line + "\n"), std::string::npos) << line;
  }
}

}  // namespace
}  // namespace radbias
