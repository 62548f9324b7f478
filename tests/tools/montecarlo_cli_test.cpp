// `radbias montecarlo` as a user runs it: a small Monte-Carlo run of a
// shipped scenario through the command, its table and JSON, and its errors.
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

const std::string kScenarios = std::string(RADBIAS_SOURCE_DIR) + "/scenarios";

class MonteCarloCli : public radbias::testing::OwnDirectoryTest {
 protected:
  nlohmann::json read_json(const std::string& name) const {
    std::ifstream in(dir_ / name);
    return nlohmann::json::parse(in);
  }
};

// The service's own estimator (OnlineEstimator with ml on the window, as
// deploy/radbias-service.yaml runs it) over simulated runs: unbiased,
// at the Cramer-Rao bound, and honest about its spread. docs/results.md
// quotes the same with 1000 runs (mean under 0.1 sigma, spread <= 1.1 x CRLB,
// reported within 10 % of the spread); with N runs here the limits widen by
// two standard errors of each statistic: sigma / sqrt(N) for the mean, a
// relative 1 / sqrt(2 N) for a spread.
void expect_online_at_the_bound(const nlohmann::json& mc, int runs) {
  ASSERT_EQ(mc["results"].size(), 1u);
  const auto& result = mc["results"][0];
  EXPECT_EQ(result["method"], "online");
  EXPECT_EQ(result["runs_ok"], runs);
  // Every radar VALID when the feed ends.
  EXPECT_EQ(result["not_converged"], 0);
  const double n = runs;
  const double spread_margin = 2.0 / std::sqrt(2.0 * n);
  for (const auto& p : result["parameters"]) {
    SCOPED_TRACE(p["name"].get<std::string>() + " of radar " + p["radar_id"].dump());
    const double spread = p["std"].get<double>();
    const double error = p["mean"].get<double>() - p["truth"].get<double>();
    EXPECT_LT(std::abs(error), 3.0 * spread / std::sqrt(n));
    EXPECT_LT(p["spread_over_crlb"].get<double>(), 1.1 + spread_margin);
    EXPECT_LT(std::abs(p["reported_over_spread"].get<double>() - 1.0), 0.1 + spread_margin);
  }
}

TEST_F(MonteCarloCli, TheServicesEstimatorIsAtTheBoundOnThePaperScenario) {
  const CommandResult r = run_radbias("montecarlo --scenario " + kScenarios +
                                          "/paper-two-radar.yaml --runs 200 --methods online "
                                          "--no-prune --json " +
                                          path("mc.json"),
                                      false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("online all"), std::string::npos) << r.out;
  expect_online_at_the_bound(read_json("mc.json"), 200);
}

TEST_F(MonteCarloCli, TheServicesEstimatorIsAtTheBoundThroughTurns) {
  const CommandResult r = run_radbias("montecarlo --scenario " + kScenarios +
                                          "/three-radar-turning.yaml --runs 100 --methods online "
                                          "--no-prune --json " +
                                          path("mc.json"),
                                      false);
  ASSERT_EQ(r.status, 0) << r.out;
  expect_online_at_the_bound(read_json("mc.json"), 100);
}

// Clocks that are off (three-radar-clocks.yaml): ml with --time-offset
// over 200 runs recovers every bias, time offsets included, unbiased (mean
// within 3 standard errors), at the bound, and reports honest sigmas (the
// spread within 15 % of the mean reported sigma). The time offsets are
// against the mean of the three radars, as the truth in the JSON.
TEST_F(MonteCarloCli, MlRecoversTheClocksAtTheBoundWithHonestSigmas) {
  constexpr int kRuns = 200;
  const CommandResult r = run_radbias(
      "montecarlo --scenario " + kScenarios + "/three-radar-clocks.yaml --runs " +
          std::to_string(kRuns) + " --methods ml --time-offset --json " + path("mc.json"),
      false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("dt1 ms"), std::string::npos) << r.out;
  const nlohmann::json mc = read_json("mc.json");
  ASSERT_EQ(mc["results"].size(), 1u);  // no pruned set: pruning takes no time offsets
  const auto& result = mc["results"][0];
  EXPECT_EQ(result["runs_ok"], kRuns);
  ASSERT_EQ(result["parameters"].size(), 12u);
  const double n = kRuns;
  int time_offsets = 0;
  for (const auto& p : result["parameters"]) {
    SCOPED_TRACE(p["name"].get<std::string>() + " of radar " + p["radar_id"].dump());
    const double spread = p["std"].get<double>();
    const double error = p["mean"].get<double>() - p["truth"].get<double>();
    EXPECT_LT(std::abs(error), 3.0 * spread / std::sqrt(n));
    EXPECT_LT(std::abs(p["reported_over_spread"].get<double>() - 1.0), 0.15);
    EXPECT_LT(p["spread_over_crlb"].get<double>(), 1.1 + 2.0 / std::sqrt(2.0 * n));
    if (p["name"] == "time_offset_s") ++time_offsets;
  }
  EXPECT_EQ(time_offsets, 3);
  // Against the mean: 0.3, 0 and -0.2 s less their mean.
  EXPECT_NEAR(result["parameters"][3]["truth"].get<double>(), 0.3 - 0.1 / 3.0, 1e-12);
}

// The same clocks with ADS-B on four of the six aircraft and a faulty
// transponder on a fifth (three-radar-adsb.yaml): ml registered against
// ADS-B recovers the absolute time offsets (0.3, 0 and -0.2 s, no
// reference), unbiased and at its bound, with honest sigmas, every one
// smaller than without ADS-B. The limits widen by two standard errors of
// each statistic over the runs.
TEST_F(MonteCarloCli, AgainstAdsbTheClocksAreAbsoluteAndTheSigmasSmaller) {
  constexpr int kRuns = 100;
  const CommandResult with = run_radbias(
      "montecarlo --scenario " + kScenarios + "/three-radar-adsb.yaml --runs " +
          std::to_string(kRuns) + " --methods ml --time-offset --json " + path("adsb.json"),
      false);
  ASSERT_EQ(with.status, 0) << with.out;
  const CommandResult without = run_radbias(
      "montecarlo --scenario " + kScenarios +
          "/three-radar-adsb.yaml --runs 2 --methods ml --time-offset --no-adsb --json " +
          path("relative.json"),
      false);
  ASSERT_EQ(without.status, 0) << without.out;
  const nlohmann::json mc = read_json("adsb.json");
  const nlohmann::json relative = read_json("relative.json");
  EXPECT_TRUE(mc["adsb"].get<bool>());
  EXPECT_EQ(mc["time_reference"], "adsb");
  EXPECT_FALSE(relative["adsb"].get<bool>());
  EXPECT_EQ(relative["time_reference"], "mean");
  const auto& result = mc["results"][0];
  EXPECT_EQ(result["runs_ok"], kRuns);
  const double n = kRuns;
  const double spread_margin = 2.0 / std::sqrt(2.0 * n);
  for (std::size_t k = 0; k < result["parameters"].size(); ++k) {
    const auto& p = result["parameters"][k];
    SCOPED_TRACE(p["name"].get<std::string>() + " of radar " + p["radar_id"].dump());
    const double spread = p["std"].get<double>();
    EXPECT_LT(std::abs(p["mean"].get<double>() - p["truth"].get<double>()),
              3.0 * spread / std::sqrt(n));
    EXPECT_LT(std::abs(p["reported_over_spread"].get<double>() - 1.0), 0.15 + spread_margin);
    EXPECT_LT(p["spread_over_crlb"].get<double>(), 1.1 + spread_margin);
    // The bound against ADS-B is below the relative one.
    EXPECT_LT(p["crlb_std"].get<double>(),
              relative["results"][0]["parameters"][k]["crlb_std"].get<double>());
  }
  // Absolute truth: radar 1's clock is 0.3 s late.
  EXPECT_DOUBLE_EQ(result["parameters"][3]["truth"].get<double>(), 0.3);
  // Only ml takes ADS-B.
  const CommandResult wls = run_radbias("montecarlo --scenario " + kScenarios +
                                        "/three-radar-adsb.yaml --runs 2 --methods wls,ml");
  EXPECT_NE(wls.status, 0);
  EXPECT_NE(wls.out.find("--no-adsb"), std::string::npos) << wls.out;
}

TEST_F(MonteCarloCli, SmallRunOfPaperPath1GivesTheTableAndTheJson) {
  const CommandResult r = run_radbias(
      "montecarlo --scenario " + kScenarios +
          "/paper-path1.yaml --runs 8 --seed0 100 --methods wls --json " + path("mc.json"),
      false);
  ASSERT_EQ(r.status, 0) << r.out;
  // The paper's Table 1 layout: per parameter "mean / std" in m, %, mrad,
  // one row per method and set, the truth and the bound beside them.
  for (const char* text :
       {"mean / standard deviation", "drb1 m", "drg1 %", "da1 mrad", "drb2 m", "truth", "wls all",
        "wls pruned", "CRLB std", "RMSE", "reported/spread", "spread/CRLB", "Deg mean"}) {
    EXPECT_NE(r.out.find(text), std::string::npos) << text << " in\n" << r.out;
  }
  EXPECT_NE(r.out.find("1000.0"), std::string::npos);  // drb truth in m
  EXPECT_NE(r.out.find("0.5000"), std::string::npos);  // drg1 truth in %
  EXPECT_NE(r.out.find("8.700"), std::string::npos);   // da1 truth in mrad

  const nlohmann::json mc = read_json("mc.json");
  EXPECT_EQ(mc["scenario"], "paper-path1");
  EXPECT_EQ(mc["runs"], 8);
  EXPECT_EQ(mc["seed0"], 100);
  EXPECT_EQ(mc["deg_kind"], "raw");
  ASSERT_TRUE(mc["crlb"]["ok"].get<bool>()) << mc["crlb"]["error"];
  ASSERT_EQ(mc["results"].size(), 2u);
  EXPECT_EQ(mc["results"][0]["set"], "all");
  EXPECT_EQ(mc["results"][1]["set"], "pruned");
  for (const auto& result : mc["results"]) {
    SCOPED_TRACE(result["method"].get<std::string>() + " " + result["set"].get<std::string>());
    EXPECT_EQ(result["method"], "wls");
    EXPECT_EQ(result["runs_ok"], 8);
    EXPECT_EQ(result["failures"], 0);
    EXPECT_GT(result["deg"]["mean"].get<double>(), 0.0);
    EXPECT_GT(result["observations_used_mean"].get<double>(), 500.0);
    ASSERT_EQ(result["parameters"].size(), 6u);
    for (const auto& p : result["parameters"]) {
      SCOPED_TRACE(p["name"].get<std::string>() + " of radar " + p["radar_id"].dump());
      const double mean = p["mean"].get<double>();
      const double spread = p["std"].get<double>();
      const double truth = p["truth"].get<double>();
      ASSERT_TRUE(std::isfinite(mean) && std::isfinite(spread));
      EXPECT_GT(spread, 0.0);
      // SI units: an estimate in % or mrad would be 100 or 1000 times off.
      EXPECT_LT(std::abs(mean - truth), 4.0 * spread);
      EXPECT_GT(p["crlb_std"].get<double>(), 0.0);
      EXPECT_NEAR(p["spread_over_crlb"].get<double>(), spread / p["crlb_std"].get<double>(), 1e-9);
      EXPECT_GE(p["rmse"].get<double>(), std::abs(mean - truth));
    }
    // Per-run values for the histograms, one per run.
    const auto& per_run = result["per_run"];
    ASSERT_EQ(per_run["seed"].size(), 8u);
    EXPECT_EQ(per_run["seed"][0], 100);
    EXPECT_EQ(per_run["seed"][7], 107);
    ASSERT_EQ(per_run["radars"].size(), 2u);
    EXPECT_EQ(per_run["radars"][0]["range_offset_m"].size(), 8u);
    EXPECT_TRUE(per_run["radars"][1]["std_azimuth_offset_rad"][3].is_number());
  }
  // Pruning raises Deg (method.md section 4).
  EXPECT_GT(mc["results"][1]["deg"]["mean"].get<double>(),
            mc["results"][0]["deg"]["mean"].get<double>());
}

TEST_F(MonteCarloCli, ResultsDoNotDependOnTheNumberOfThreads) {
  const std::string common = "montecarlo --scenario " + kScenarios +
                             "/paper-path2.yaml --runs 5 --methods wls,iterated --json ";
  ASSERT_EQ(run_radbias(common + path("one.json") + " --threads 1").status, 0);
  ASSERT_EQ(run_radbias(common + path("two.json") + " --threads 2").status, 0);
  nlohmann::json one = read_json("one.json");
  nlohmann::json two = read_json("two.json");
  // Only the timings may differ.
  for (nlohmann::json* mc : {&one, &two}) {
    for (auto& result : (*mc)["results"]) {
      result.erase("estimate_seconds_total");
      result["per_run"].erase("estimate_s");
    }
  }
  EXPECT_EQ(one["results"], two["results"]);
  EXPECT_EQ(one["crlb"], two["crlb"]);
  EXPECT_EQ(one["threads"], 1);
  EXPECT_EQ(two["threads"], 2);
}

TEST_F(MonteCarloCli, FailedRunsAreCountedAndReported) {
  // Two radars 330 km apart and a target that only the first one sees: every
  // estimate fails with "no observations".
  std::ofstream(dir_ / "blind.yaml")
      << "name: blind\nduration_s: 60\nradars:\n"
         "  - {id: 1, lat_deg: 45.0, lon_deg: 16.0, height_m: 0, sigma_range_m: 100,\n"
         "     sigma_elevation_rad: 0.0087, sigma_azimuth_rad: 0.0087, scan_period_s: 2,\n"
         "     scan_phase_s: 0, max_range_m: 250000, min_elevation_deg: 0,\n"
         "     bias: {range_offset_m: 0, range_gain: 0, azimuth_offset_rad: 0}}\n"
         "  - {id: 2, lat_deg: 48.0, lon_deg: 16.0, height_m: 0, sigma_range_m: 100,\n"
         "     sigma_elevation_rad: 0.0087, sigma_azimuth_rad: 0.0087, scan_period_s: 2,\n"
         "     scan_phase_s: 0, max_range_m: 250000, min_elevation_deg: 0,\n"
         "     bias: {range_offset_m: 0, range_gain: 0, azimuth_offset_rad: 0}}\n"
         "targets:\n"
         "  - {id: 1, speed_mps: 200, altitude_m: 3000, waypoints: [[44.8, 15.8], [44.8, 16.2]]}\n";
  const CommandResult r =
      run_radbias("montecarlo --scenario " + path("blind.yaml") +
                  " --runs 3 --methods wls --no-prune --json " + path("mc.json"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("3 runs failed"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no observations"), std::string::npos) << r.out;
  const nlohmann::json mc = read_json("mc.json");
  ASSERT_EQ(mc["results"].size(), 1u);
  const auto& result = mc["results"][0];
  EXPECT_EQ(result["runs_ok"], 0);
  EXPECT_EQ(result["failures"], 3);
  ASSERT_EQ(result["errors"].size(), 1u);
  EXPECT_EQ(result["errors"][0]["count"], 3);
  EXPECT_TRUE(result["per_run"]["radars"][0]["range_offset_m"][0].is_null());
  EXPECT_FALSE(result["per_run"]["ok"][0].get<bool>());
}

TEST_F(MonteCarloCli, BadInputFailsWithAMessage) {
  const std::string scenario = " --scenario " + kScenarios + "/paper-path1.yaml";
  struct Case {
    std::string arguments;
    std::string says;  // in the message; empty: any message
  };
  const Case cases[] = {
      {"montecarlo --scenario /nonexistent/s.yaml --runs 2", "/nonexistent/s.yaml"},
      {"montecarlo" + scenario + " --runs 0", "runs"},
      {"montecarlo" + scenario + " --runs many", "runs"},
      {"montecarlo" + scenario, "runs"},
      {"montecarlo --runs 2", "scenario"},
      {"montecarlo" + scenario + " --runs 2 --methods wls,magic", "unknown method 'magic'"},
      {"montecarlo" + scenario + " --runs 2 --methods wls,wls", "twice"},
      {"montecarlo" + scenario + " --runs 2 --methods wls,", "comma-separated"},
      {"montecarlo" + scenario + " --runs 2 --seed0 -1", "--seed0"},
      {"montecarlo" + scenario + " --runs 2 --deg kelvin", "deg"},
      {"montecarlo" + scenario + " --runs 2 --threads 0", "threads"},
      {"montecarlo" + scenario + " --runs 2 --json /nonexistent/dir/mc.json",
       "/nonexistent/dir/mc.json"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.arguments);
    const CommandResult r = run_radbias(c.arguments);
    EXPECT_NE(r.status, 0) << r.out;
    EXPECT_FALSE(r.out.empty());
    EXPECT_NE(r.out.find(c.says), std::string::npos) << r.out;
  }
}

}  // namespace
