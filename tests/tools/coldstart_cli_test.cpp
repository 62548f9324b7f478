// `radbias coldstart` as a user runs it: a small campaign of cold starts of
// the service's estimator (docs/results.md, "Cold starts"), its table and
// JSON, and a bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../command_runner.h"

namespace {

namespace fs = std::filesystem;

using radbias::testing::run_radbias;

TEST(ColdStartCli, FortyColdStartsPublishNothingOutsideTheLimitsAndEndAtTheTruth) {
  const fs::path json =
      fs::temp_directory_path() / ("radbias_coldstart_" + std::to_string(::getpid()) + ".json");
  const auto r = run_radbias("coldstart --runs 40 --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("cold-start-north"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("three-radar-2d"), std::string::npos) << r.out;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  fs::remove(json);
  ASSERT_EQ(j["runs"].size(), 40u);
  int valid = 0;
  int within = 0;
  for (const auto& [name, s] : j["scenarios"].items()) {
    EXPECT_EQ(s["runs"].get<int>(), 20) << name;
    EXPECT_GT(s["published"].get<int>(), 20 * 30) << name;
    EXPECT_EQ(s["outside"].get<int>(), 0) << name;
    valid += s["final_valid"].get<int>();
    within += s["final_within_3_sigma"].get<int>();
  }
  // 120 radars; each is within 3 sigma in all three components with a
  // chance of 0.992 if its sigmas are right: at most a few are not.
  EXPECT_GE(valid, 115);
  EXPECT_GE(within, valid - 5);
  for (const auto& run : j["runs"]) {
    EXPECT_LT(run["worst_sigma"].get<double>(), 4.5) << run.dump();
  }
}

TEST(ColdStartCli, AMissingScenarioIsRefusedWithAMessage) {
  const auto r = run_radbias("coldstart --runs 2 --scenario /nonexistent.yaml");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("/nonexistent.yaml"), std::string::npos) << r.out;
}

}  // namespace
