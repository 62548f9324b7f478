// Gateway faults (service/README.md): a replay killed with SIGKILL mid-run
// leaves the bus when its participant's lease runs out; the service marks
// its radars STALE, and a new replay (a new participant, sequence numbers
// from 0 again) continuing the traffic brings them back to VALID. A radar
// that alone falls silent is STALE after radar_silence_s of wall clock.
// Real DDS on loopback, domains 53-55.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "radbias/io/scenario_yaml.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;

const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";
const std::string kSeed = "3";  // see dds_end_to_end_test.cpp: within 1.3 sigma of the truth
const std::string kSample = kSource + "/samples/paper-two-radar";

std::string write_config(const ScratchDir& dir, int domain_id, double radar_silence_s,
                         double feed_silence_s, double stale_after_s) {
  return write_service_config(
      dir, {.estimator_id = "fault-" + std::to_string(domain_id),
            .domain_id = domain_id,
            .stale_after_s = stale_after_s,
            .feed_silence_s = feed_silence_s,
            .status_period_s = 0.2,
            .extra_yaml = "radar_silence_s: " + std::to_string(radar_silence_s) + "\n"});
}

bool radar_has(const Subscriber& s, std::uint16_t radar, EstimateStatus status) {
  const auto e = s.latest(radar);
  return e && e->status() == status;
}

double seconds_since(Clock::time_point from) {
  return std::chrono::duration<double>(Clock::now() - from).count();
}

TEST(GatewayFault, AKilledReplayMakesItsRadarsStaleAndANewOneBringsThemBack) {
  constexpr int kDomain = 53;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  // Only the writer's departure can make a radar STALE here: the wall-clock
  // deadlines are far longer than the test, and with every radar silent the
  // measurement clock stands still.
  auto service = std::make_unique<Process>(
      "radbias-service",
      std::vector<std::string>{RADBIAS_SERVICE, "--config",
                               write_config(dir, kDomain, /*radar_silence_s=*/60.0,
                                            /*feed_silence_s=*/120.0, /*stale_after_s=*/30.0)},
      dir.file("service.log"));
  auto first = start_replay(dir, kDomain, "replay-1.log",
                            {"--scenario", kScenario, "--seed", kSeed, "--rate", "30",
                             "--wait-readers", "1", "--linger-s", "0"});
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        return radar_has(s, 1, VALID) && radar_has(s, 2, VALID) &&
               s.latest(1)->time_ns() > 300'000'000'000;
      },
      30s))
      << subscriber.summary() << service->describe();
  ASSERT_TRUE(first->kill_now(5s));
  const Clock::time_point killed = Clock::now();

  // Lease 3 s (deploy/radbias-qos.xml), checked by Fast DDS on its own timer.
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) { return radar_has(s, 1, STALE) && radar_has(s, 2, STALE); }, 15s))
      << subscriber.summary() << service->describe();
  const double stale_after_s = seconds_since(killed);
  EXPECT_LT(stale_after_s, 8.0);
  EXPECT_NE(service->output().find("radar 1: its writer left the bus"), std::string::npos)
      << service->describe();
  ASSERT_TRUE(
      subscriber.wait_until([](const Subscriber& s) { return s.status().has_value(); }, 2s));

  // Where the dead gateway stopped, in the traffic's seconds (file times).
  std::int64_t last_ns = 0;
  subscriber.wait_until(
      [&](const Subscriber& s) {
        for (const RadarFeed& feed : s.status()->radars()) {
          last_ns = std::max(last_ns, feed.last_plot_time_ns());
        }
        return true;
      },
      1s);
  ASSERT_GT(last_ns, 300'000'000'000);
  const double from_s = std::ceil(1e-9 * static_cast<double>(last_ns)) + 1.0;

  // The gateway comes back: a new participant, its sequence numbers from 0.
  const Clock::time_point restarted = Clock::now();
  auto second = start_replay(dir, kDomain, "replay-2.log",
                             {"--scenario", kScenario, "--seed", kSeed, "--rate", "30", "--from-s",
                              std::to_string(from_s), "--wait-readers", "1", "--linger-s", "0.5"});
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) { return radar_has(s, 1, VALID) && radar_has(s, 2, VALID); }, 20s))
      << subscriber.summary() << service->describe() << second->describe();
  const double valid_after_s = seconds_since(restarted);
  ASSERT_EQ(second->wait_exit(40s), 0) << second->describe();
  // The last solve of the traffic (it ends at 900 s; solves every 30 s); the
  // replay's clean exit takes its writer off the bus, so the radars are STALE
  // again by then, with the numbers of that solve.
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        return radar_has(s, 1, STALE) && radar_has(s, 2, STALE) &&
               s.latest(1)->time_ns() > 840'000'000'000 && s.latest(2)->time_ns() > 840'000'000'000;
      },
      10s))
      << subscriber.summary() << service->describe();

  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  for (const SimulatedRadar& radar : scenario->radars) {
    SCOPED_TRACE("radar " + std::to_string(radar.radar.id));
    const BiasEstimate e = *latest_of(subscriber.snapshot(), radar.radar.id);
    const RadarBias& truth = radar.bias;
    EXPECT_LT(std::abs(e.range_offset_m() - truth.range_offset_m), 3.0 * e.std_range_offset_m());
    EXPECT_LT(std::abs(e.range_gain() - truth.range_gain), 3.0 * e.std_range_gain());
    EXPECT_LT(std::abs(e.azimuth_offset_rad() - truth.azimuth_offset_rad),
              3.0 * e.std_azimuth_offset_rad());
    std::cout << "radar " << radar.radar.id << ": STALE " << stale_after_s
              << " s after the kill, VALID " << valid_after_s
              << " s after the new replay started; final drb " << e.range_offset_m() << " +- "
              << e.std_range_offset_m() << " m (truth " << truth.range_offset_m << "), da "
              << 1e3 * e.azimuth_offset_rad() << " +- " << 1e3 * e.std_azimuth_offset_rad()
              << " mrad (truth " << 1e3 * truth.azimuth_offset_rad << ")\n";
  }
  // The status counts the restart once per radar, and the new count of
  // sequence numbers neither as repeats nor as a gap.
  std::vector<RadarFeed> feeds;
  ASSERT_TRUE(subscriber.wait_until(
      [&feeds](const Subscriber& s) {
        if (!s.status() || s.status()->radars().size() != 2) return false;
        feeds = s.status()->radars();
        for (const RadarFeed& feed : feeds) {
          if (feed.writer_changes() != 1) return false;
        }
        return true;
      },
      5s))
      << subscriber.summary();
  for (const RadarFeed& feed : feeds) {
    EXPECT_EQ(feed.sequence_repeats(), 0u) << "radar " << feed.radar_id();
    EXPECT_EQ(feed.sequence_gaps(), 0u) << "radar " << feed.radar_id();
  }
  RecordProperty("stale_after_kill_ms", static_cast<int>(1000 * stale_after_s));
  RecordProperty("valid_after_new_replay_ms", static_cast<int>(1000 * valid_after_s));
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

// One radar of a gateway that goes on sending the other's plots: no writer
// leaves, and radar 2's own measurement-time rule is out of play (a long
// stale_after_s); only the service's wall-clock deadline sees it.
TEST(GatewayFault, ARadarSilentOnTheWallClockIsStaleUntilItsPlotsResume) {
  constexpr int kDomain = 54;
  ScratchDir dir;
  // The paper sample without radar 2's plots between 300 s and 600 s.
  const auto radars = io::read_sites_yaml(kSample + "/sites.yaml");
  ASSERT_TRUE(radars.ok()) << radars.error();
  auto plots = io::read_plots_csv(kSample + "/plots.csv", *radars);
  ASSERT_TRUE(plots.ok()) << plots.error();
  std::erase_if(*plots, [](const Plot& p) {
    return p.radar_id == 2 && p.time_s > 300.0 && p.time_s < 600.0;
  });
  ASSERT_TRUE(io::write_plots_csv(dir.file("gap.csv"), *plots).ok());

  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = std::make_unique<Process>(
      "radbias-service",
      std::vector<std::string>{RADBIAS_SERVICE, "--config",
                               write_config(dir, kDomain, /*radar_silence_s=*/1.0,
                                            /*feed_silence_s=*/30.0, /*stale_after_s=*/1000.0)},
      dir.file("service.log"));
  // 900 s at 30 times real time: radar 2 is silent for 10 s of wall clock.
  auto replay = start_replay(dir, kDomain, "replay.log",
                             {"--plots", dir.file("gap.csv"), "--sites", kSample + "/sites.yaml",
                              "--rate", "30", "--wait-readers", "1", "--linger-s", "0.5"});
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) { return radar_has(s, 1, VALID) && radar_has(s, 2, VALID); }, 20s))
      << subscriber.summary() << service->describe();
  ASSERT_TRUE(
      subscriber.wait_until([](const Subscriber& s) { return radar_has(s, 2, STALE); }, 15s))
      << subscriber.summary() << service->describe();
  EXPECT_EQ(latest_of(subscriber.snapshot(), 1)->status(), VALID) << "radar 1 kept sending";
  EXPECT_NE(service->output().find("radar 2: no plot for 1.0 s (radar_silence_s)"),
            std::string::npos)
      << service->describe();
  ASSERT_TRUE(
      subscriber.wait_until([](const Subscriber& s) { return radar_has(s, 2, VALID); }, 20s))
      << subscriber.summary() << service->describe();
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

}  // namespace
}  // namespace radbias
