// radbias-throughput at one low rate for about 2 s on its own DDS domain: it
// starts the service, drives it, exits 0 and reports no loss. Its bad input
// fails with a clear message before anything starts.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "../command_runner.h"

namespace {

namespace fs = std::filesystem;

using radbias::testing::CommandResult;

CommandResult run(const std::string& command) { return radbias::testing::run_command(command); }

const std::string kThroughput = RADBIAS_THROUGHPUT;

TEST(ThroughputCli, OneLowRateWithoutLoss) {
  const fs::path json = fs::temp_directory_path() / "radbias_throughput_cli_test.json";
  const CommandResult r = run(kThroughput + " --service " + RADBIAS_SERVICE +
                              " --domain 61 --radars 2 --targets 50 --rates 2000 --step-s 2 "
                              "--fail-on-loss --json " +
                              json.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("sustained:"), std::string::npos) << r.out;
  std::ifstream in(json);
  const nlohmann::json result = nlohmann::json::parse(in);
  ASSERT_EQ(result["steps"].size(), 1u) << result.dump(2);
  const nlohmann::json& step = result["steps"][0];
  EXPECT_TRUE(step["lossless"].get<bool>()) << step.dump(2);
  EXPECT_GT(step["plots_sent"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(step["plots_received"], step["plots_sent"]) << step.dump(2);
  EXPECT_EQ(step["sequence_gaps"].get<std::uint64_t>(), 0u);
  EXPECT_GT(step["service_rss_mib"].get<double>(), 0.0);
  fs::remove(json);
}

TEST(ThroughputCli, InBatchesEveryPlotIsProcessed) {
  const fs::path json = fs::temp_directory_path() / "radbias_throughput_cli_batch_test.json";
  const CommandResult r = run(kThroughput + " --service " + RADBIAS_SERVICE +
                              " --domain 62 --radars 2 --targets 50 --rates 20000 --step-s 2 "
                              "--batch 64 --fail-on-loss --json " +
                              json.string());
  ASSERT_EQ(r.status, 0) << r.out;
  std::ifstream in(json);
  const nlohmann::json result = nlohmann::json::parse(in);
  EXPECT_EQ(result["batch"].get<int>(), 64);
  EXPECT_GT(result["batches_written"].get<std::uint64_t>(), 0u) << result.dump(2);
  ASSERT_EQ(result["steps"].size(), 1u) << result.dump(2);
  const nlohmann::json& step = result["steps"][0];
  EXPECT_TRUE(step["lossless"].get<bool>()) << step.dump(2);
  EXPECT_TRUE(step["drained"].get<bool>()) << step.dump(2);
  EXPECT_GT(step["plots_sent"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(step["plots_processed"], step["plots_sent"]) << step.dump(2);
  // Fewer samples than plots: they went in batches.
  EXPECT_LT(result["batches_written"].get<std::uint64_t>(),
            step["plots_sent"].get<std::uint64_t>() / 4)
      << result.dump(2);
  fs::remove(json);
}

TEST(ThroughputCli, RefusesBadInputWithAClearMessage) {
  CommandResult r = run(kThroughput + " --rates 10k");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--rates must be a comma-separated list"), std::string::npos) << r.out;
  r = run(kThroughput + " --service /nonexistent/radbias-service");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("/nonexistent/radbias-service: no such service binary"), std::string::npos)
      << r.out;
  r = run(kThroughput + " --batch 513");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("--batch"), std::string::npos) << r.out;
}

}  // namespace
