// A national network through the service over DDS: the 24 radars and 300
// flights of scenarios/national-24.yaml (30 minutes, about 550,000 plots)
// replayed as fast as the bus takes them into radbias-service with the
// shipped estimator settings (ml on an hour's window, a solve every 10 s of
// measurement time). The service must end honest — its errors over its own
// sigmas have an rms near 1 — and as precise as the offline estimate of the
// same plots.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>

#include "prometheus_text.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"
#include "service_test_support.h"
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias {
namespace {

using namespace service_test;
using namespace std::chrono_literals;

const std::string kScenario = kSource + "/scenarios/national-24.yaml";
constexpr int kRadars = 24;

std::string write_config(const ScratchDir& dir, int domain_id, int http_port) {
  std::string path = dir.file("service.yaml");
  std::ofstream(path) << "estimator_id: national\n"
                      << "domain_id: " << domain_id << "\n"
                      << "qos_file: " << kQos << "\n"
                      << "participant_profile: " << kLoopback << "\n"
                      << "log_level: info\n"
                      << "estimator:\n"
                      << "  method: ml\n"
                      << "  segment_s: 300\n"
                      << "  deg_kind: scaled\n"
                      << "  min_observations: 300\n"
                      << "  solve_period_s: 10\n"
                      << "  solve_every_observations: 2000\n"
                      << "  window_s: 3600\n"
                      << "feed_silence_s: 5\n"
                      << "status_period_s: 1\n"
                      << "http: {port: " << http_port << "}\n";
  return path;
}

bool all_final(const Subscriber& s) {
  for (std::uint16_t radar = 1; radar <= kRadars; ++radar) {
    const auto e = s.latest(radar);
    if (!e || e->status() != STALE || e->observations_used() == 0) return false;
  }
  return true;
}

TEST(National, TwentyFourRadarsEndHonestAndAsPreciseAsOffline) {
  constexpr int kDomain = 61;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  const int port = free_port();
  Process service("radbias-service",
                  {RADBIAS_SERVICE, "--config", write_config(dir, kDomain, port)},
                  dir.file("service.log"));
  ASSERT_TRUE(service.started());
  // /metrics is scraped every 200 ms while the plots arrive at full speed:
  // each scrape answers, and the counters never go back.
  std::atomic<bool> scraping{true};
  int scrapes = 0, unanswered = 0, backwards = 0;
  double highest_received = 0.0;
  std::thread scraper([&] {
    httplib::Client http("127.0.0.1", port);
    http.set_read_timeout(5);
    while (scraping) {
      std::this_thread::sleep_for(200ms);
      const auto response = http.Get("/metrics");
      if (!response || response->status != 200) {
        ++unanswered;
        continue;
      }
      ++scrapes;
      const auto received = sample(parse(response->body), "radbias_service_plots_received_total");
      if (!received) continue;  // before the first status
      if (*received < highest_received) ++backwards;
      highest_received = std::max(highest_received, *received);
    }
  });
  const Clock::time_point replay_start = Clock::now();
  Process replay(
      "radbias-replay",
      {RADBIAS_REPLAY, "--domain", std::to_string(kDomain), "--qos", kQos, "--participant-profile",
       kLoopback, "--scenario", kScenario, "--rate", "max", "--batch", "256", "--record",
       dir.file("sent"), "--wait-readers", "1", "--linger-s", "0.5"},
      dir.file("replay.log"));
  const auto replay_exit = replay.wait_exit(150s);
  const double replay_s = std::chrono::duration<double>(Clock::now() - replay_start).count();
  ASSERT_EQ(replay_exit, 0) << replay.describe() << service.describe();
  // The last solves and the feed silence; generous, for a loaded machine.
  const bool final = subscriber.wait_until(all_final, 240s);
  scraping = false;
  scraper.join();
  ASSERT_TRUE(final) << subscriber.summary() << service.describe();

  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const Estimate offline =
      offline_estimate(dir.file("sent/sites.yaml"), dir.file("sent/plots.csv"));
  ASSERT_EQ(offline.radars.size(), static_cast<std::size_t>(kRadars));
  const History seen = subscriber.snapshot();
  double squares = 0.0;
  double worst_ratio = 0.0;
  int parameters = 0;
  for (int i = 0; i < kRadars; ++i) {
    const SimulatedRadar& truth = scenario->radars[i];
    SCOPED_TRACE("radar " + std::to_string(truth.radar.id));
    const auto last = latest_of(seen, truth.radar.id);
    ASSERT_TRUE(last.has_value());
    ASSERT_TRUE(last_with(seen, truth.radar.id, VALID).has_value()) << "never VALID";
    const RadarEstimate& reference = offline.radars[i];
    ASSERT_EQ(reference.id, truth.radar.id);
    const double errors[3] = {last->range_offset_m() - truth.bias.range_offset_m,
                              last->range_gain() - truth.bias.range_gain,
                              last->azimuth_offset_rad() - truth.bias.azimuth_offset_rad};
    const double sigmas[3] = {last->std_range_offset_m(), last->std_range_gain(),
                              last->std_azimuth_offset_rad()};
    const double offline_sigmas[3] = {reference.std.range_offset_m, reference.std.range_gain,
                                      reference.std.azimuth_offset_rad};
    for (int k = 0; k < 3; ++k) {
      ASSERT_GT(sigmas[k], 0.0);
      squares += (errors[k] / sigmas[k]) * (errors[k] / sigmas[k]);
      ++parameters;
      worst_ratio = std::max(worst_ratio, sigmas[k] / offline_sigmas[k]);
      EXPECT_LT(sigmas[k], 1.25 * offline_sigmas[k]);
      EXPECT_GT(sigmas[k], 0.8 * offline_sigmas[k]);
    }
  }
  const double rms = std::sqrt(squares / parameters);
  std::cout << "national-24 through the service: rms of error / reported sigma " << rms << " over "
            << parameters << " biases; largest sigma / offline sigma " << worst_ratio << "\n";
  RecordProperty("rms_error_over_sigma_x1000", static_cast<int>(1000 * rms));
  EXPECT_GT(rms, 0.8);
  EXPECT_LT(rms, 1.25);

  // The metrics at the end: every plot sent, none rejected, and the
  // estimates of radbias/biases, for all 24 radars.
  const std::uint64_t sent = offline.sync.plots;
  std::cout << "metrics scraped " << scrapes << " times while " << sent << " plots arrived in "
            << replay_s << " s (" << static_cast<int>(static_cast<double>(sent) / replay_s)
            << " plots/s)\n";
  EXPECT_EQ(unanswered, 0);
  EXPECT_EQ(backwards, 0);
  EXPECT_GT(scrapes, 10);
  std::this_thread::sleep_for(1500ms);  // a status after the last estimate
  httplib::Client http("127.0.0.1", port);
  const auto response = http.Get("/metrics");
  ASSERT_TRUE(response);
  const Parsed metrics = parse(response->body);
  EXPECT_EQ(sample(metrics, "radbias_service_plots_received_total"), static_cast<double>(sent));
  double received = 0.0, rejected = 0.0;
  for (const auto& [key, value] : metrics.samples) {
    if (key.rfind("radbias_plots_received_total{", 0) == 0) received += value;
    if (key.rfind("radbias_service_plots_rejected_total{", 0) == 0) rejected += value;
  }
  EXPECT_EQ(received, static_cast<double>(sent));
  EXPECT_EQ(rejected, 0.0);
  for (std::uint16_t radar = 1; radar <= kRadars; ++radar) {
    const BiasEstimate e = *latest_of(seen, radar);
    const std::string label = "{radar=\"" + std::to_string(radar) + "\"}";
    EXPECT_EQ(sample(metrics, "radbias_range_offset_meters" + label), e.range_offset_m());
    EXPECT_EQ(sample(metrics, "radbias_azimuth_offset_sigma_radians" + label),
              e.std_azimuth_offset_rad());
    EXPECT_EQ(sample(metrics, "radbias_radar_status{radar=\"" + std::to_string(radar) +
                                  "\",status=\"STALE\"}"),
              1.0);
  }
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

}  // namespace
}  // namespace radbias
