// `radbias trace` as the figure script runs it: the estimate on growing time
// prefixes of a simulated recording, Deg(n) with and without pruning, JSON.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../command_runner.h"
#include "../own_directory.h"

namespace {

namespace fs = std::filesystem;

using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

class TraceCli : public radbias::testing::OwnDirectoryTest {
 protected:
  void SetUp() override {
    OwnDirectoryTest::SetUp();
    const CommandResult sim =
        run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                    "/scenarios/paper-path1.yaml --seed 3 --out " + dir_.string());
    ASSERT_EQ(sim.status, 0) << sim.out;
  }

  std::string files() const {
    return " --sites " + (dir_ / "sites.yaml").string() + " --plots " +
           (dir_ / "plots.csv").string();
  }
};

TEST_F(TraceCli, EstimatesGrowingPrefixesAndTracesDeg) {
  const std::string out = (dir_ / "trace.json").string();
  const CommandResult r =
      run_radbias("trace" + files() + " --method wls --deg scaled --points 6 --json " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(out);
  const nlohmann::json trace = nlohmann::json::parse(in);
  EXPECT_EQ(trace["method"], "wls");
  EXPECT_EQ(trace["deg_kind"], "scaled");
  EXPECT_EQ(trace["radar_ids"], nlohmann::json::array({1, 2}));
  const int total = trace["observations_total"].get<int>();
  EXPECT_GT(total, 1000);

  // Deg(n) at every observation, n = 1 .. total.
  const auto& curve = trace["deg_curve"];
  ASSERT_EQ(curve["observations"].size(), static_cast<std::size_t>(total));
  EXPECT_EQ(curve["observations"].back(), total);
  EXPECT_EQ(curve["deg"].size(), curve["observations"].size());
  EXPECT_GT(curve["deg"].back().get<double>(), 0.0);

  // K prefixes, growing, the last one all the plots; where an estimate
  // exists, pruning has not lowered Deg.
  const auto& points = trace["points"];
  ASSERT_EQ(points.size(), 6u);
  for (std::size_t k = 1; k < points.size(); ++k) {
    EXPECT_GT(points[k]["plots"].get<int>(), points[k - 1]["plots"].get<int>());
    EXPECT_GT(points[k]["end_time_s"].get<double>(), points[k - 1]["end_time_s"].get<double>());
  }
  int estimated = 0;
  for (const auto& point : points) {
    const auto& all = point["all"];
    const auto& pruned = point["pruned"];
    if (!all["ok"].get<bool>()) {
      EXPECT_FALSE(all["error"].get<std::string>().empty());
      continue;
    }
    ++estimated;
    ASSERT_TRUE(pruned["ok"].get<bool>()) << pruned["error"];
    EXPECT_GE(pruned["deg"].get<double>(), all["deg"].get<double>());
    EXPECT_LE(pruned["observations_used"].get<int>(), all["observations_used"].get<int>());
    // Deg of all observations of the prefix is the curve at its n.
    const int n = all["observations_total"].get<int>();
    ASSERT_GE(n, 1);
    EXPECT_DOUBLE_EQ(all["deg"].get<double>(), curve["deg"][n - 1].get<double>());
    EXPECT_GT(all["radars"][0]["std_range_offset_m"].get<double>(), 0.0);
  }
  EXPECT_GE(estimated, 5);
  EXPECT_EQ(points.back()["all"]["observations_total"], total);

  // The last prefix is the whole recording: the estimate of `radbias estimate`.
  const CommandResult e = run_radbias("estimate" + files() + " --method wls --deg scaled", false);
  ASSERT_EQ(e.status, 0) << e.out;
  const nlohmann::json estimate = nlohmann::json::parse(e.out);
  EXPECT_DOUBLE_EQ(points.back()["all"]["radars"][1]["range_offset_m"].get<double>(),
                   estimate["radars"][1]["range_offset_m"].get<double>());
  // And in the same JSON (io::estimate_json), with "ok" beside it.
  nlohmann::json last = points.back()["all"];
  last.erase("ok");
  for (const auto& [key, value] : estimate.items()) EXPECT_TRUE(last.contains(key)) << key;
  EXPECT_EQ(last.size(), estimate.size());
  EXPECT_EQ(last["plots"], estimate["plots"]);
}

TEST_F(TraceCli, BadInputFailsWithAMessage) {
  const std::string out = " --json " + (dir_ / "trace.json").string();
  struct Case {
    std::string arguments;
    std::string says;
  };
  const Case cases[] = {
      {"trace --sites " + (dir_ / "sites.yaml").string() + " --plots /nonexistent.csv" + out,
       "/nonexistent.csv"},
      {"trace" + files() + " --points 1" + out, "points"},
      {"trace" + files() + " --method magic" + out, "method"},
      {"trace" + files(), "json"},
      {"trace" + files() + " --json /nonexistent/dir/t.json", "/nonexistent/dir/t.json"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const CommandResult r = run_radbias(c.arguments);
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
  }
}

}  // namespace
