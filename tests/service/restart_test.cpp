// Restart without loss (service/README.md): radbias-service killed with
// SIGKILL mid-run and started again with the same configuration goes on from
// its snapshot file; a clean shutdown's snapshot is published again before
// any plot; a corrupt snapshot is moved aside and the service starts afresh.
// Real DDS on loopback, domains 50-52.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <regex>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "radbias/io/scenario_yaml.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;

const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";
const std::string kSeed = "3";  // see dds_end_to_end_test.cpp: within 1.3 sigma of the truth

std::string write_config(const ScratchDir& dir, int domain_id, double feed_silence_s) {
  return write_service_config(
      dir, {.estimator_id = "restart-" + std::to_string(domain_id),
            .domain_id = domain_id,
            .feed_silence_s = feed_silence_s,
            .extra_yaml = "persistence:\n"
                          "  file: state.snapshot\n"  // relative to the configuration
                          "  period_s: 0.5\n"});
}

std::unique_ptr<Process> start_service(const ScratchDir& dir, const std::string& config,
                                       const std::string& log) {
  return std::make_unique<Process>("radbias-service",
                                   std::vector<std::string>{RADBIAS_SERVICE, "--config", config},
                                   dir.file(log));
}

bool both_with_status(const Subscriber& s, EstimateStatus status) {
  for (const std::uint16_t radar : {1, 2}) {
    const auto e = s.latest(radar);
    if (!e || e->status() != status || e->observations_used() == 0) return false;
  }
  return true;
}

double seconds_since(Clock::time_point from) {
  return std::chrono::duration<double>(Clock::now() - from).count();
}

// The largest |service - reference| / reported sigma over drb, drg and da.
double largest_z(const BiasEstimate& e, const RadarEstimate& reference) {
  return std::max(
      {std::abs(e.range_offset_m() - reference.bias.range_offset_m) / e.std_range_offset_m(),
       std::abs(e.range_gain() - reference.bias.range_gain) / e.std_range_gain(),
       std::abs(e.azimuth_offset_rad() - reference.bias.azimuth_offset_rad) /
           e.std_azimuth_offset_rad()});
}

TEST(Restart, KilledMidRunAndRestartedItEndsWithinHalfASigmaOfAnUninterruptedRun) {
  constexpr int kDomain = 50;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  const std::string config = write_config(dir, kDomain, /*feed_silence_s=*/3.0);
  auto service = start_service(dir, config, "service-1.log");
  // 900 s of traffic at 30 times real time: 30 s.
  auto replay = start_replay(dir, kDomain,
                             {"--scenario", kScenario, "--seed", kSeed, "--rate", "30", "--record",
                              dir.file("sent"), "--wait-readers", "1", "--linger-s", "0.5"});
  // Mid-run: VALID on 400 s of measurement time.
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        const auto one = s.latest(1);
        return both_with_status(s, VALID) && one->time_ns() > 400'000'000'000;
      },
      30s))
      << subscriber.summary() << service->describe();
  const BiasEstimate before_kill = *latest_of(subscriber.snapshot(), 1);
  ASSERT_TRUE(service->kill_now(5s));
  const Clock::time_point killed = Clock::now();

  // A subscriber that joins now hears only the new service. Its first
  // estimate already holds the observations of the last snapshot: a service
  // starting afresh would need some 150 s of traffic (5 s here) for 300.
  auto restarted = start_service(dir, config, "service-2.log");
  Subscriber late(kDomain);
  ASSERT_TRUE(late.error().empty()) << late.error();
  ASSERT_TRUE(late.wait_until([](const Subscriber& s) { return s.latest(1) && s.latest(2); }, 10s))
      << late.summary() << restarted->describe();
  const double restored_after_s = seconds_since(killed);
  for (const std::uint16_t radar : {1, 2}) {
    const BiasEstimate first = late.snapshot()[radar].front();
    EXPECT_EQ(first.status(), VALID);
    EXPECT_GT(first.observations_used(), 300u);
    // At most a snapshot period (0.5 s: 15 s of traffic) and a solve period
    // (30 s) older than the last estimate before the kill.
    EXPECT_GT(first.time_ns(), before_kill.time_ns() - 60'000'000'000);
  }
  const std::string log = restarted->output();
  EXPECT_NE(log.find("restored " + dir.file("state.snapshot")), std::string::npos)
      << log << service->describe();
  EXPECT_NE(log.find("s ago"), std::string::npos) << log;

  // The replay kept sending; what the dead service missed is lost.
  ASSERT_EQ(replay->wait_exit(60s), 0) << replay->describe();
  ASSERT_TRUE(
      subscriber.wait_until([](const Subscriber& s) { return both_with_status(s, STALE); }, 20s))
      << subscriber.summary() << restarted->describe();
  // The plots lost: the snapshot held the first P plots sent (one writer,
  // reliable and ordered: they arrived in the order sent), and the M that
  // followed reached nobody, or a service that died before its next
  // snapshot; the new service counts them as missing sequence numbers.
  std::optional<EstimatorStatus> status;
  ASSERT_TRUE(subscriber.wait_until(
      [&status](const Subscriber& s) {
        status = s.status();
        return status && status->feed_silent();
      },
      5s));
  std::uint64_t missing = 0;
  for (const RadarFeed& feed : status->radars()) missing += feed.plots_missing();
  const std::smatch restored_line = [&log] {
    std::smatch m;
    std::regex_search(log, m, std::regex(R"(observations of \d+ radar\(s\), (\d+) plots counted)"));
    return m;
  }();
  ASSERT_EQ(restored_line.size(), 2u) << log;
  const std::size_t held = std::stoul(restored_line[1].str());
  const auto radars = io::read_sites_yaml(dir.file("sent/sites.yaml"));
  ASSERT_TRUE(radars.ok()) << radars.error();
  auto sent = io::read_plots_csv(dir.file("sent/plots.csv"), *radars);
  ASSERT_TRUE(sent.ok()) << sent.error();
  ASSERT_GT(missing, 0u);
  ASSERT_LT(held + missing, sent->size());
  std::vector<Plot> same_plots(sent->begin(), sent->begin() + static_cast<long>(held));
  same_plots.insert(same_plots.end(), sent->begin() + static_cast<long>(held + missing),
                    sent->end());
  ASSERT_TRUE(io::write_plots_csv(dir.file("same_plots.csv"), same_plots).ok());

  // An uninterrupted service holds the offline estimate of its plots
  // (DdsEndToEnd checks it to 0.1 sigma): of the same plots, the reference
  // here; of every plot sent, what the restart cost.
  const Estimate same = offline_estimate(dir.file("sent/sites.yaml"), dir.file("same_plots.csv"));
  const Estimate every = offline_estimate(dir.file("sent/sites.yaml"), dir.file("sent/plots.csv"));
  const History seen = subscriber.snapshot();
  for (std::size_t i = 0; i < same.radars.size(); ++i) {
    const RadarEstimate& reference = same.radars[i];
    SCOPED_TRACE("radar " + std::to_string(reference.id));
    const BiasEstimate final_estimate = *latest_of(seen, reference.id);
    const double z = largest_z(final_estimate, reference);
    const double z_every = largest_z(final_estimate, every.radars[i]);
    const double used = final_estimate.observations_used();
    std::cout << "radar " << reference.id << ": drb " << final_estimate.range_offset_m() << " +- "
              << final_estimate.std_range_offset_m() << " m (same plots "
              << reference.bias.range_offset_m << ", every plot "
              << every.radars[i].bias.range_offset_m << "), da "
              << 1e3 * final_estimate.azimuth_offset_rad() << " +- "
              << 1e3 * final_estimate.std_azimuth_offset_rad() << " mrad (same plots "
              << 1e3 * reference.bias.azimuth_offset_rad << ", every plot "
              << 1e3 * every.radars[i].bias.azimuth_offset_rad << "); largest difference " << z
              << " sigma from the same plots, " << z_every << " from every plot; " << used
              << " observations, " << same.plots_used << " of the same plots, " << every.plots_used
              << " of every plot (" << missing << " of " << sent->size()
              << " plots lost); restored estimate " << restored_after_s << " s after the kill\n";
    EXPECT_LT(z, 0.5);
    EXPECT_LT(z_every, 1.0);
    // Two radars: every plot of a segment is an observation of both.
    EXPECT_LT(std::abs(used - same.plots_used), 0.02 * same.plots_used);
    EXPECT_GT(used, 0.9 * every.plots_used);
  }
  RecordProperty("restored_estimate_after_kill_ms", static_cast<int>(1000 * restored_after_s));
  EXPECT_EQ(restarted->terminate(10s), 0) << restarted->describe();
}

TEST(Restart, ACleanShutdownsSnapshotIsPublishedAgainBeforeAnyPlot) {
  constexpr int kDomain = 51;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  const std::string config = write_config(dir, kDomain, /*feed_silence_s=*/2.0);
  auto service = start_service(dir, config, "service-1.log");
  auto replay = start_replay(
      dir, kDomain, {"--scenario", kScenario, "--seed", kSeed, "--rate", "max", "--linger-s", "0"});
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service->describe();
  ASSERT_TRUE(
      subscriber.wait_until([](const Subscriber& s) { return both_with_status(s, STALE); }, 20s))
      << subscriber.summary() << service->describe();
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) { return s.status() && s.status()->feed_silent(); }, 5s));
  std::this_thread::sleep_for(600ms);  // a status period: the counters have settled
  const History before = subscriber.snapshot();
  std::optional<EstimatorStatus> status_before;
  subscriber.wait_until(
      [&](const Subscriber& s) {
        status_before = s.status();
        return true;
      },
      1s);
  ASSERT_EQ(service->terminate(10s), 0) << service->describe();

  // No replay now: whatever the new service publishes comes from the file.
  const Clock::time_point started = Clock::now();
  auto restarted = start_service(dir, config, "service-2.log");
  Subscriber late(kDomain);
  ASSERT_TRUE(late.error().empty()) << late.error();
  ASSERT_TRUE(late.wait_until(
      [](const Subscriber& s) {
        return s.latest(1) && s.latest(2) && s.status() && s.status()->radars().size() == 2;
      },
      10s))
      << late.summary() << restarted->describe();
  RecordProperty("restored_estimate_after_start_ms",
                 static_cast<int>(1000 * seconds_since(started)));
  for (const std::uint16_t radar : {1, 2}) {
    SCOPED_TRACE("radar " + std::to_string(radar));
    // The same sample as the last one before the shutdown, to the bit.
    EXPECT_EQ(*late.snapshot()[radar].begin(), before.at(radar).back());
  }
  const History after = late.snapshot();
  std::optional<EstimatorStatus> status_after;
  late.wait_until(
      [&](const Subscriber& s) {
        status_after = s.status();
        return true;
      },
      1s);
  ASSERT_TRUE(status_before && status_after);
  EXPECT_EQ(status_after->epoch_ns(), status_before->epoch_ns());
  EXPECT_EQ(status_after->observations_held(), status_before->observations_held());
  EXPECT_EQ(status_after->plots_received(), status_before->plots_received());
  // The per-radar feed counters (sequence numbers included) survived.
  EXPECT_EQ(status_after->radars(), status_before->radars());
  EXPECT_EQ(restarted->terminate(10s), 0) << restarted->describe();
}

TEST(Restart, ACorruptSnapshotIsMovedAsideAndTheServiceStartsAfresh) {
  constexpr int kDomain = 52;
  ScratchDir dir;
  const std::string config = write_config(dir, kDomain, /*feed_silence_s=*/30.0);
  std::ofstream(dir.file("state.snapshot")) << "RBSNAP\r\n but not one\n";
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = start_service(dir, config, "service.log");
  ASSERT_TRUE(
      subscriber.wait_until([](const Subscriber& s) { return s.status().has_value(); }, 10s))
      << service->describe();
  EXPECT_TRUE(service->running());
  EXPECT_EQ(subscriber.status()->plots_received(), 0u);
  EXPECT_TRUE(fs::exists(dir.file("state.snapshot.corrupt")));
  const std::string log = service->output();
  EXPECT_NE(log.find("moved aside to " + dir.file("state.snapshot.corrupt")), std::string::npos)
      << log;
  // It snapshots afresh (every 0.5 s), and the new file reads back.
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
  EXPECT_TRUE(fs::exists(dir.file("state.snapshot")));
  EXPECT_FALSE(fs::exists(dir.file("state.snapshot.tmp")));
}

// The persistence keys are checked like every other: a bad one exits 1 with
// FILE:LINE and the key; no snapshot is attempted.
TEST(Restart, ABadPersistenceSettingIsRefusedByName) {
  ScratchDir dir;
  for (const auto& [yaml, expected] : std::vector<std::pair<std::string, std::string>>{
           {"persistence:\n  period_s: 0\n", "c.yaml:2: persistence.period_s must be > 0"},
           {"persistence:\n  file: [a]\n", "c.yaml:2: persistence.file must be a string"},
           {"persistence:\n  every_s: 3\n", "c.yaml:2: persistence: unknown key 'every_s'"},
           {"radar_silence_s: -1\n", "c.yaml:1: radar_silence_s must be >= 0"}}) {
    std::ofstream(dir.file("c.yaml")) << yaml;
    const auto result =
        testing::run_command(std::string(RADBIAS_SERVICE) + " --config " + dir.file("c.yaml"));
    EXPECT_EQ(result.status, 1) << yaml;
    EXPECT_NE(result.out.find(expected), std::string::npos) << result.out;
  }
}

}  // namespace
}  // namespace radbias
