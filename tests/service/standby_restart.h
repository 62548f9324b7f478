// A hot-standby pair's primary killed and started again cold while the
// standby is VALID (service/README.md, "Hot standby"), for any subscriber
// that asks for EXCLUSIVE ownership: standby_test runs it with Fast DDS
// readers in the test's process, interop_test with Cyclone DDS's. The
// returning primary writes at ownership strength 0 until its own estimate
// is VALID (service/src/ownership_gate.h), so the subscriber keeps the
// standby's corrections until then and never gets one of the primary's that
// is less converged or older than the standby's.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "prometheus_text.h"
#include "service_test_support.h"
#include "subscriber_lines.h"
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias::service_test {

// One estimate a subscriber received: when (UTC ns), from which service (the
// estimator_id of the writer's participant; empty: not known), and what.
struct SeenEstimate {
  std::int64_t received_ns = 0;
  std::string source;
  std::uint16_t radar_id = 0;
  std::string status;
  std::int64_t time_ns = 0;  // the estimate's newest observation
  std::uint32_t observations_used = 0;
  double std_range_offset_m = 0.0;
};
using SeenEstimates = std::function<std::vector<SeenEstimate>()>;

// What the cold return looked like, in wall-clock seconds.
struct ColdReturn {
  double standby_after_kill_s = 0.0;     // every radar's corrections from the standby
  double raised_after_restart_s = 0.0;   // the new primary's /metrics said strength 20
  double primary_after_restart_s = 0.0;  // every radar's corrections from the primary again
  int estimates_checked = 0;             // received from the restart to the feed's end
  // The window of the checks (UTC ns): the restart, the start of the last
  // scrape at which the primary's strength was 0, the feed's end.
  std::int64_t restart_ns = 0;
  std::int64_t zero_ns = 0;
  std::int64_t end_ns = 0;
};

inline constexpr std::uint16_t kPairRadars[] = {1, 2};

// A member of the pair on `domain` with /metrics on `http_port`; its
// configuration and log in `dir`.
inline std::unique_ptr<Process> start_pair_member(const ScratchDir& dir, const std::string& id,
                                                  int domain, int strength, int http_port) {
  return start_service(dir, {.estimator_id = id,
                             .domain_id = domain,
                             .feed_silence_s = 3.0,
                             .extra_yaml = "ownership_strength: " + std::to_string(strength) +
                                           "\nhttp: {port: " + std::to_string(http_port) + "}\n"});
}

// radbias_ownership_strength of the service on `port`; nothing while it
// does not answer.
inline std::optional<double> ownership_strength_at(int port) {
  httplib::Client http("127.0.0.1", port);
  http.set_connection_timeout(0, 200'000);
  http.set_read_timeout(1);
  const auto response = http.Get("/metrics");
  if (!response || response->status != 200) return std::nullopt;
  return sample(parse(response->body), "radbias_ownership_strength");
}

// The latest of each radar's first estimate from `source` received at or
// after `since_ns` (with `status` unless empty); nothing until every radar
// has one.
inline std::optional<std::int64_t> every_radar_from(const std::vector<SeenEstimate>& seen,
                                                    const std::string& source,
                                                    std::int64_t since_ns,
                                                    const std::string& status = "") {
  std::map<std::uint16_t, std::int64_t> first;
  for (const SeenEstimate& e : seen) {
    if (e.source != source || e.received_ns < since_ns) continue;
    if (!status.empty() && e.status != status) continue;
    first.try_emplace(e.radar_id, e.received_ns);
  }
  if (first.size() != std::size(kPairRadars)) return std::nullopt;
  std::int64_t latest = 0;
  for (const auto& [radar, at] : first) latest = std::max(latest, at);
  return latest;
}

inline std::string describe_seen(const SeenEstimate& e) {
  char text[200];
  std::snprintf(text, sizeof(text),
                "radar %u from '%s' %s, time_ns %lld, %u observations, drb sigma %.1f m",
                e.radar_id, e.source.c_str(), e.status.c_str(), static_cast<long long>(e.time_ns),
                e.observations_used, e.std_range_offset_m);
  return text;
}

// Every estimate received from the primary's restart (`restart_ns`) to the
// feed's end (`end_ns`): from a known service; the standby's VALID; the
// primary's none before `zero_ns` (the start of the last scrape at which its
// /metrics still said strength 0), each VALID and no older (time_ns) than
// the standby's last of the same radar, and after the primary's first of a
// radar, none of the standby's. Prints what the subscriber saw at the
// takeover. Returns how many estimates it checked.
inline int expect_nothing_worse_from_the_returning_primary(const std::vector<SeenEstimate>& seen,
                                                           std::int64_t restart_ns,
                                                           std::int64_t zero_ns,
                                                           std::int64_t end_ns) {
  std::map<std::uint16_t, SeenEstimate> last_standby;
  std::map<std::uint16_t, SeenEstimate> first_primary;
  int checked = 0;
  for (const SeenEstimate& e : seen) {
    if (e.received_ns < restart_ns || e.received_ns >= end_ns) continue;
    ++checked;
    SCOPED_TRACE(describe_seen(e));
    if (e.source == "standby") {
      EXPECT_EQ(e.status, "VALID");
      EXPECT_EQ(first_primary.count(e.radar_id), 0u) << "the standby's after the primary's";
      last_standby[e.radar_id] = e;
      continue;
    }
    if (e.source != "primary") {
      ADD_FAILURE() << "an estimate of an unknown writer";
      continue;
    }
    EXPECT_GE(e.received_ns, zero_ns) << "the primary's while its strength was 0";
    EXPECT_EQ(e.status, "VALID");
    if (const auto it = last_standby.find(e.radar_id); it != last_standby.end()) {
      EXPECT_GE(e.time_ns, it->second.time_ns) << "older than the standby's";
    }
    if (first_primary.try_emplace(e.radar_id, e).second) {
      const auto before = last_standby.find(e.radar_id);
      std::printf(
          "  radar %u: the standby's last %s; then the primary's first %s, %.3f s after "
          "the restart\n",
          e.radar_id,
          before == last_standby.end() ? "(none)" : describe_seen(before->second).c_str(),
          describe_seen(e).c_str(), 1e-9 * static_cast<double>(e.received_ns - restart_ns));
    }
  }
  for (const std::uint16_t radar : kPairRadars) {
    EXPECT_EQ(first_primary.count(radar), 1u) << "radar " << radar << ": no estimate of the "
                                              << "returning primary before the feed's end";
  }
  return checked;
}

// The pair on `domain` takes the paper scenario at 30 times real time (30 s
// of feed) while the subscriber whose estimates `seen` returns listens: the
// primary's corrections once VALID, the standby's after SIGKILL of the
// primary (about 300 s into the traffic), then the primary started again
// with no state, which needs about 270 s of traffic (9 s) to be VALID
// again; until then the subscriber keeps the standby's.
inline void run_cold_return(int domain, const SeenEstimates& seen, ColdReturn* measured) {
  ScratchDir dir, primary_dir, standby_dir, returned_dir;
  const int primary_port = free_port();
  const int standby_port = free_port();
  auto primary = start_pair_member(primary_dir, "primary", domain, 20, primary_port);
  auto standby = start_pair_member(standby_dir, "standby", domain, 10, standby_port);
  ASSERT_TRUE(primary->started() && standby->started());
  auto replay = start_replay(dir, domain,
                             {"--scenario", kSource + "/scenarios/paper-two-radar.yaml", "--seed",
                              "3", "--rate", "30", "--wait-readers", "2", "--linger-s", "0.5"});
  const auto everyone = [&] {
    return primary->describe() + standby->describe() + replay->describe();
  };
  const auto wait_seen = [&](const std::function<std::optional<std::int64_t>()>& done,
                             std::chrono::milliseconds timeout) {
    const auto deadline = Clock::now() + timeout;
    while (Clock::now() < deadline) {
      if (auto at = done()) return at;
      std::this_thread::sleep_for(50ms);
    }
    return done();
  };

  // Both VALID: the primary's corrections, at its full strength.
  const auto primary_valid =
      wait_seen([&] { return every_radar_from(seen(), "primary", 0, "VALID"); }, 40s);
  ASSERT_TRUE(primary_valid.has_value()) << everyone();
  EXPECT_EQ(ownership_strength_at(primary_port), 20.0);
  // The standby, on the same plots, is VALID too (a solve later at most).
  EXPECT_TRUE(wait_seen(
                  [&]() -> std::optional<std::int64_t> {
                    if (ownership_strength_at(standby_port) == 10.0) return wall_now_ns();
                    return std::nullopt;
                  },
                  5s)
                  .has_value());
  ASSERT_TRUE(replay->running()) << "the feed ended before the kill";

  const std::int64_t killed_ns = wall_now_ns();
  ASSERT_TRUE(primary->kill_now(5s));
  const auto standby_took =
      wait_seen([&] { return every_radar_from(seen(), "standby", killed_ns, "VALID"); }, 10s);
  ASSERT_TRUE(standby_took.has_value()) << everyone();
  measured->standby_after_kill_s = 1e-9 * static_cast<double>(*standby_took - killed_ns);

  // The primary again, cold: no snapshot, a new participant.
  const std::int64_t restart_ns = wall_now_ns();
  primary = start_pair_member(returned_dir, "primary", domain, 20, primary_port);
  ASSERT_TRUE(primary->started());
  std::int64_t zero_ns = restart_ns;  // the start of the last scrape that said 0
  std::optional<std::int64_t> raised_ns;
  std::optional<std::int64_t> back_ns;
  bool zero_seen = false;
  const auto deadline = Clock::now() + 40s;
  while (Clock::now() < deadline && !back_ns) {
    const std::int64_t scrape_ns = wall_now_ns();
    const std::optional<double> strength = ownership_strength_at(primary_port);
    if (strength == 0.0 && !raised_ns) {
      zero_ns = scrape_ns;
      zero_seen = true;
    }
    if (strength == 20.0 && !raised_ns) raised_ns = wall_now_ns();
    back_ns = every_radar_from(seen(), "primary", restart_ns);
    if (!back_ns) std::this_thread::sleep_for(50ms);
  }
  ASSERT_TRUE(back_ns.has_value()) << everyone();
  EXPECT_TRUE(zero_seen) << "the returning primary's /metrics never said strength 0";
  ASSERT_TRUE(replay->running()) << "the feed ended before the primary was VALID again: "
                                 << everyone();
  // The scrape after the takeover says 20 at the latest.
  if (!raised_ns && ownership_strength_at(primary_port) == 20.0) raised_ns = wall_now_ns();
  ASSERT_TRUE(raised_ns.has_value()) << primary->describe();
  measured->raised_after_restart_s = 1e-9 * static_cast<double>(*raised_ns - restart_ns);
  measured->primary_after_restart_s = 1e-9 * static_cast<double>(*back_ns - restart_ns);

  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe();
  const std::int64_t end_ns = wall_now_ns();
  std::printf("primary killed: the standby's corrections %.3f s later\n",
              measured->standby_after_kill_s);
  std::printf(
      "primary restarted cold: strength 0 on its /metrics until %.3f s later (the last "
      "scrape that said so), 20 at %.3f s; every radar's corrections from it %.3f s "
      "later\n",
      1e-9 * static_cast<double>(zero_ns - restart_ns), measured->raised_after_restart_s,
      measured->primary_after_restart_s);
  measured->restart_ns = restart_ns;
  measured->zero_ns = zero_ns;
  measured->end_ns = end_ns;
  measured->estimates_checked =
      expect_nothing_worse_from_the_returning_primary(seen(), restart_ns, zero_ns, end_ns);
  EXPECT_NE(primary->output().find("ownership strength 0 -> 20"), std::string::npos)
      << primary->describe();
  EXPECT_EQ(primary->terminate(10s), 0) << primary->describe();
  EXPECT_EQ(standby->terminate(10s), 0) << standby->describe();
}

}  // namespace radbias::service_test
