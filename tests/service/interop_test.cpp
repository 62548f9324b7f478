// A second DDS vendor against radbias-service: a Cyclone DDS subscriber
// (tests/interop/cyclone_subscriber.c, built from radbias's IDL by Cyclone's
// idlc) reads the biases and the status a Fast DDS service publishes, and,
// asking for exclusive ownership, follows a hot-standby pair as radbias's
// own subscribers do, a primary's cold return and its change of ownership
// strength included. Loopback only; each test has its own domain.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "cyclone_loopback.h"
#include "service_test_support.h"
#include "subscriber_lines.h"
// Last: it includes cpp-httplib, whose system headers' macros would rename
// Eigen's code.
#include "standby_restart.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber, kQos, kCycloneLoopback, ...

const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";

std::unique_ptr<Process> cyclone_subscriber(const ScratchDir& dir, int domain, bool exclusive) {
  ::setenv("CYCLONEDDS_URI", kCycloneLoopback, 1);
  std::vector<std::string> args = {RADBIAS_CYCLONE_SUBSCRIBER, std::to_string(domain), "90"};
  if (exclusive) args.emplace_back("--exclusive");
  return std::make_unique<Process>("cyclone subscriber", args, dir.file("cyclone.log"));
}

std::unique_ptr<Process> start_service(const ScratchDir& dir, const std::string& id, int domain,
                                       const std::string& extra_yaml = "") {
  return service_test::start_service(
      dir,
      {.estimator_id = id, .domain_id = domain, .feed_silence_s = 3.0, .extra_yaml = extra_yaml});
}

// The paper scenario at 300 times real time, once `readers` services listen.
std::unique_ptr<Process> replay_to(const ScratchDir& dir, int domain, int readers) {
  return start_replay(dir, domain,
                      {"--scenario", kScenario, "--seed", "3", "--rate", "300", "--wait-readers",
                       std::to_string(readers), "--linger-s", "0.5"});
}

// The other vendor's reader receives what radbias's own does: each radar's
// final estimate to the last bit, and the status with every plot counted.
TEST(Interop, ACycloneDdsSubscriberReadsTheBiasesAndTheStatusOfTheService) {
  constexpr int kDomain = 65;
  ScratchDir dir;
  Subscriber own(kDomain);
  ASSERT_TRUE(own.error().empty()) << own.error();
  auto cyclone = cyclone_subscriber(dir, kDomain, /*exclusive=*/false);
  auto service = start_service(dir, "interop-65", kDomain);
  ASSERT_TRUE(service->started() && cyclone->started());
  auto replay = replay_to(dir, kDomain, 1);
  ASSERT_EQ(replay->wait_exit(std::chrono::seconds(40)), 0) << replay->describe();
  ASSERT_TRUE(own.wait_until(
      [](const Subscriber& s) {
        return all_final(s, {1, 2});
      },
      std::chrono::seconds(30)))
      << own.summary() << service->describe();
  std::uint64_t plots = 0;
  ASSERT_TRUE(own.wait_until(
      [&plots](const Subscriber& s) {
        if (!s.status() || !s.status()->feed_silent()) return false;
        plots = s.status()->plots_received();
        return true;
      },
      std::chrono::seconds(10)));
  ASSERT_GT(plots, 3000u);

  // The last estimate of each radar Cyclone received: Fast DDS's final one.
  const auto finals = wait_for<std::map<std::uint16_t, nlohmann::json>>(
      *cyclone,
      [&](const Lines& lines) -> std::optional<std::map<std::uint16_t, nlohmann::json>> {
        std::map<std::uint16_t, nlohmann::json> last;
        for (const nlohmann::json& line : lines) {
          if (is_bias(line)) last[line["radar_id"].get<std::uint16_t>()] = line;
        }
        for (const std::uint16_t radar : {1, 2}) {
          const auto it = last.find(radar);
          const auto mine = own.latest(radar);
          if (it == last.end() || !mine ||
              it->second["range_offset_m"].get<double>() != mine->range_offset_m()) {
            return std::nullopt;
          }
        }
        return last;
      },
      std::chrono::seconds(10));
  ASSERT_TRUE(finals.has_value()) << cyclone->describe() << own.summary();
  for (const std::uint16_t radar : {1, 2}) {
    const nlohmann::json& theirs = finals->at(radar);
    const BiasEstimate mine = *own.latest(radar);
    SCOPED_TRACE("radar " + std::to_string(radar));
    EXPECT_EQ(theirs["status"], "STALE");
    EXPECT_EQ(theirs["range_gain"].get<double>(), mine.range_gain());
    EXPECT_EQ(theirs["azimuth_offset_rad"].get<double>(), mine.azimuth_offset_rad());
    EXPECT_EQ(theirs["std_range_offset_m"].get<double>(), mine.std_range_offset_m());
    EXPECT_EQ(theirs["observations_used"].get<std::uint32_t>(), mine.observations_used());
    EXPECT_EQ(source_of(theirs), "interop-65");
  }
  const auto status = wait_for<nlohmann::json>(
      *cyclone,
      [plots](const Lines& lines) -> std::optional<nlohmann::json> {
        const auto last =
            std::find_if(lines.rbegin(), lines.rend(), [&](const nlohmann::json& line) {
              return line.value("topic", "") == "radbias/status" &&
                     line["feed_silent"].get<bool>() &&
                     line["plots_received"].get<std::uint64_t>() == plots;
            });
        if (last == lines.rend()) return std::nullopt;
        return *last;
      },
      std::chrono::seconds(10));
  ASSERT_TRUE(status.has_value()) << cyclone->describe();
  EXPECT_EQ((*status)["estimator_id"], "interop-65");
  EXPECT_EQ((*status)["plots_rejected"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(service->terminate(std::chrono::seconds(10)), 0) << service->describe();
}

// A hot-standby pair seen from Cyclone DDS with EXCLUSIVE ownership: the
// primary's corrections only while it lives (once both are VALID and the
// readers know the primary's full strength), the standby's within the
// lease of its death.
TEST(Interop, ACycloneDdsExclusiveSubscriberFollowsTheHotStandby) {
  constexpr int kDomain = 66;
  ScratchDir dir, primary_dir, standby_dir;
  auto cyclone = cyclone_subscriber(dir, kDomain, /*exclusive=*/true);
  auto primary = start_service(primary_dir, "primary", kDomain, "ownership_strength: 20\n");
  auto standby = start_service(standby_dir, "standby", kDomain, "ownership_strength: 10\n");
  ASSERT_TRUE(cyclone->started() && primary->started() && standby->started());
  auto replay = replay_to(dir, kDomain, 2);
  ASSERT_EQ(replay->wait_exit(std::chrono::seconds(40)), 0) << replay->describe();

  // Both radars' estimates with a solution from the primary.
  const auto owned = wait_for<std::int64_t>(
      *cyclone,
      [](const Lines& lines) -> std::optional<std::int64_t> {
        std::map<std::uint16_t, std::int64_t> first;
        for (const nlohmann::json& line : lines) {
          if (is_bias(line) && source_of(line) == "primary" &&
              line["observations_used"].get<std::uint32_t>() > 0) {
            first.try_emplace(line["radar_id"].get<std::uint16_t>(),
                              line["received_ns"].get<std::int64_t>());
          }
        }
        if (first.size() != 2) return std::nullopt;
        return std::max(first.at(1), first.at(2));
      },
      std::chrono::seconds(30));
  ASSERT_TRUE(owned.has_value()) << cyclone->describe() << primary->describe();
  std::this_thread::sleep_for(std::chrono::seconds(2));
  const std::int64_t killed_ns = wall_now_ns();
  // Both wrote at strength 0 until VALID (ownership_gate.h); a standby VALID
  // a moment before the primary may be heard until the primary's next write
  // at its new strength, half a lease later.
  const std::int64_t settled_ns = *owned + 1'000'000'000;
  int from_primary = 0, from_standby_before = 0;
  for (const nlohmann::json& line : lines_of(cyclone->output())) {
    if (!is_bias(line)) continue;
    const std::int64_t at = line["received_ns"].get<std::int64_t>();
    if (at < settled_ns) continue;
    if (source_of(line) == "primary") ++from_primary;
    if (source_of(line) == "standby") ++from_standby_before;
  }
  // Written again twice a lease: a few a second from the primary alone.
  EXPECT_GT(from_primary, 4);
  EXPECT_EQ(from_standby_before, 0) << cyclone->describe();

  ASSERT_TRUE(primary->kill_now(std::chrono::seconds(5)));
  const auto taken = wait_for<std::int64_t>(
      *cyclone,
      [killed_ns](const Lines& lines) -> std::optional<std::int64_t> {
        std::map<std::uint16_t, std::int64_t> first;
        for (const nlohmann::json& line : lines) {
          const std::int64_t at = line.value("received_ns", std::int64_t{0});
          if (is_bias(line) && source_of(line) == "standby" && at >= killed_ns) {
            first.try_emplace(line["radar_id"].get<std::uint16_t>(), at);
          }
        }
        if (first.size() != 2) return std::nullopt;
        return std::max(first.at(1), first.at(2));
      },
      std::chrono::seconds(10));
  ASSERT_TRUE(taken.has_value()) << cyclone->describe() << standby->describe();
  const double takeover_s = static_cast<double>(*taken - killed_ns) * 1e-9;
  std::printf(
      "Cyclone DDS, exclusive: the standby's corrections %.3f s after SIGKILL of the "
      "primary\n",
      takeover_s);
  EXPECT_LT(takeover_s, 3.0);
  EXPECT_EQ(standby->terminate(std::chrono::seconds(10)), 0) << standby->describe();
}

// The estimates a Cyclone DDS subscriber printed so far.
std::vector<SeenEstimate> seen_by(const Process& subscriber) {
  std::vector<SeenEstimate> seen;
  for (const nlohmann::json& line : lines_of(subscriber.output())) {
    if (!is_bias(line)) continue;
    SeenEstimate e;
    e.received_ns = line["received_ns"].get<std::int64_t>();
    e.source = source_of(line);
    e.radar_id = line["radar_id"].get<std::uint16_t>();
    e.status = line["status"].get<std::string>();
    e.time_ns = line["time_ns"].get<std::int64_t>();
    e.observations_used = line["observations_used"].get<std::uint32_t>();
    e.std_range_offset_m = line["std_range_offset_m"].is_number()
                               ? line["std_range_offset_m"].get<double>()
                               : std::numeric_limits<double>::infinity();
    seen.push_back(e);
  }
  return seen;
}

// The primary killed while both are VALID, then started again cold: a
// Cyclone DDS reader learns the returning primary's change of ownership
// strength from its announcement as Fast DDS's readers do, and keeps the
// standby's corrections until the primary's are VALID.
TEST(Interop, ACycloneDdsExclusiveSubscriberKeepsTheStandbyUntilAColdPrimaryIsValid) {
  constexpr int kDomain = 68;
  ScratchDir dir;
  auto cyclone = cyclone_subscriber(dir, kDomain, /*exclusive=*/true);
  ASSERT_TRUE(cyclone->started());
  ColdReturn measured;
  run_cold_return(
      kDomain, [&] { return seen_by(*cyclone); }, &measured);
  if (HasFatalFailure()) return;
  std::printf("Cyclone DDS: %d estimates checked from the restart to the feed's end\n",
              measured.estimates_checked);
  EXPECT_GT(measured.estimates_checked, 20) << cyclone->describe();
  EXPECT_LT(measured.standby_after_kill_s, 3.0);
  EXPECT_GT(measured.primary_after_restart_s, 4.0);
}

}  // namespace
}  // namespace radbias
