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
#include "prometheus_text.h"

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

// The metrics under the load of the figure: 100,000 plots/s of two
// radars in batches for 3 s, /metrics scraped ten times a second meanwhile.
// Every scrape is answered, no counter ever goes back, and once the step is
// drained the exposition's totals, the service-wide and the per-radar ones,
// are the status's and the plots sent. (Whether the service keeps up at
// that rate is docs/performance.md's business, not this test's.)
TEST(ThroughputCli, TheMetricsStayRightAt100000PlotsPerSecond) {
  const fs::path json = fs::temp_directory_path() / "radbias_throughput_cli_metrics_test.json";
  const int port = radbias::service_test::free_port();
  const CommandResult r = run(kThroughput + " --service " + RADBIAS_SERVICE +
                              " --domain 64 --radars 2 --rates 100000 --step-s 3 --batch 64 "
                              "--fail-on-loss --http-port " +
                              std::to_string(port) + " --json " + json.string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("agrees with the status"), std::string::npos) << r.out;
  std::ifstream in(json);
  const nlohmann::json result = nlohmann::json::parse(in);
  ASSERT_EQ(result["steps"].size(), 1u) << result.dump(2);
  const nlohmann::json& step = result["steps"][0];
  const nlohmann::json& metrics = step["metrics"];
  std::printf(
      "100,000 plots/s offered, %.0f sent; /metrics scraped %llu times, deepest queue "
      "%llu plots, drained %.2f s after the last plot\n",
      step["achieved_rate_plots_per_s"].get<double>(), metrics["scrapes"].get<unsigned long long>(),
      metrics["max_queue_depth"].get<unsigned long long>(),
      step["drain_s"].is_number() ? step["drain_s"].get<double>() : -1.0);
  // The sender offered the rate (a loaded machine may fall a little short).
  EXPECT_GT(step["achieved_rate_plots_per_s"].get<double>(), 90'000.0) << step.dump(2);
  EXPECT_TRUE(step["lossless"].get<bool>()) << step.dump(2);
  EXPECT_TRUE(metrics["agree"].get<bool>()) << metrics.dump(2);
  EXPECT_GE(metrics["scrapes"].get<std::uint64_t>(), 20u) << metrics.dump(2);
  EXPECT_EQ(metrics["failed_scrapes"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(metrics["counter_regressions"].get<std::uint64_t>(), 0u);
  // The totals since the start: every plot of the step (and no more).
  EXPECT_EQ(metrics["plots_received_total"], step["plots_sent"]) << metrics.dump(2);
  EXPECT_EQ(metrics["radar_plots_received_total"], step["plots_sent"]) << metrics.dump(2);
  EXPECT_EQ(metrics["plots_rejected_total"].get<std::uint64_t>(), 0u);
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
