// radbias-replay against a real radbias-service over real DDS on loopback
// (domains 91 and 92): `--time-origin now` at a rate far above real time
// gives an estimate (no plot is sent ahead of the service's clock), and a
// replay of times the service has already seen says so, from the service's
// radbias/status, with exit status 3.
#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber, kQos, ...
using namespace std::chrono_literals;

const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";

TEST(ReplayReport, TimeOriginNowFasterThanRealTimeGivesAnEstimate) {
  constexpr int kDomain = 91;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = start_service(dir, {.estimator_id = "report-91", .domain_id = kDomain});
  ASSERT_TRUE(service->started());
  // 900 s of traffic in 9 s: shifted so that the first plot is now, the last
  // would be 891 s ahead of the clock when sent (max_future_s is 10 s).
  auto replay = start_replay(dir, kDomain,
                             {"--scenario", kScenario, "--seed", "3", "--rate", "100",
                              "--time-origin", "now", "--linger-s", "0.5"});
  ASSERT_EQ(replay->wait_exit(60s), 0) << replay->describe() << service->describe();
  const std::string said = replay->output();
  EXPECT_NE(said.find("service report-91 received "), std::string::npos) << said;
  EXPECT_NE(said.find(", rejected 0\n"), std::string::npos) << said;
  EXPECT_EQ(said.find("future"), std::string::npos) << said;
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        // Each radar VALID once (later STALE when the feed falls silent).
        for (const std::uint16_t radar : {1, 2}) {
          if (!last_with(s.history(), radar, VALID)) return false;
        }
        return true;
      },
      20s))
      << subscriber.summary() << service->describe();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

TEST(ReplayReport, ASecondReplayOfTheSameTimesIsReportedAsRejected) {
  constexpr int kDomain = 92;
  ScratchDir dir;
  auto service = start_service(dir, {.estimator_id = "report-92", .domain_id = kDomain});
  ASSERT_TRUE(service->started());
  const std::vector<std::string> args = {"--scenario", kScenario, "--seed",     "3",
                                         "--rate",     "max",     "--linger-s", "0.5"};
  auto first = start_replay(dir, kDomain, "first.log", args);
  ASSERT_EQ(first->wait_exit(60s), 0) << first->describe() << service->describe();
  EXPECT_NE(first->output().find("service report-92 received "), std::string::npos)
      << first->describe();
  EXPECT_NE(first->output().find(", rejected 0\n"), std::string::npos) << first->describe();

  auto second = start_replay(dir, kDomain, "second.log", args);
  ASSERT_EQ(second->wait_exit(60s), 3) << second->describe() << service->describe();
  const std::string said = second->output();
  EXPECT_NE(said.find("time backwards: "), std::string::npos) << said;
  EXPECT_NE(said.find("service report-92 rejected most of the plots sent as time backwards"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("restart the service, or replay with --time-origin now"), std::string::npos)
      << said;

  // The hint works: the same traffic shifted to now is taken.
  auto third = start_replay(dir, kDomain, "third.log",
                            {"--scenario", kScenario, "--seed", "3", "--rate", "max",
                             "--time-origin", "now", "--linger-s", "0.5"});
  ASSERT_EQ(third->wait_exit(60s), 0) << third->describe() << service->describe();
  EXPECT_NE(third->output().find(", rejected 0\n"), std::string::npos) << third->describe();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

}  // namespace
}  // namespace radbias
