// `radbias estimate` and `radbias simulate` as a user runs them: a process,
// real files, JSON on stdout, messages on stderr and the exit status.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../command_runner.h"
#include "../own_directory.h"

namespace {

namespace fs = std::filesystem;

using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

const std::string kSample = std::string(RADBIAS_SOURCE_DIR) + "/samples/paper-two-radar";

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

class EstimateCliMethod : public ::testing::TestWithParam<const char*> {};

TEST_P(EstimateCliMethod, ShippedSampleRecoversEveryBiasWithinThreeReportedSigma) {
  const std::string method = GetParam();
  const CommandResult r = run_radbias("estimate --method " + method + " --sites " + kSample +
                                          "/sites.yaml --plots " + kSample + "/plots.csv",
                                      false);
  ASSERT_EQ(r.status, 0) << r.out;
  const auto estimate = nlohmann::json::parse(r.out);
  const auto truth = read_json(kSample + "/truth.json");
  EXPECT_EQ(estimate["method"], method);
  EXPECT_EQ(estimate["deg_kind"], "raw");
  EXPECT_EQ(estimate["covariance_kind"], method == "ml" ? "inverse-fisher" : "cluster-jackknife");
  EXPECT_TRUE(estimate["converged"].get<bool>());
  EXPECT_GT(estimate["observations_used"].get<int>(), 1000);
  EXPECT_GT(estimate["deg"].get<double>(), 0.0);
  // Single-pass WLS keeps its linearisation error of up to 3 % of each bias
  // (tests/core/wls_test.cpp); the iterated methods do not.
  const double linearisation = method == "wls" ? 0.03 : 0.0;
  ASSERT_EQ(estimate["radars"].size(), truth["radars"].size());
  for (std::size_t i = 0; i < truth["radars"].size(); ++i) {
    const auto& t = truth["radars"][i];
    const auto& e = estimate["radars"][i];
    ASSERT_EQ(e["id"], t["id"]);
    for (const std::string key : {"range_offset_m", "range_gain", "azimuth_offset_rad"}) {
      const double sd = e["std_" + key].get<double>();
      const double true_value = t[key].get<double>();
      EXPECT_GT(sd, 0.0) << key;
      EXPECT_LT(std::abs(e[key].get<double>() - true_value),
                3.0 * sd + linearisation * std::abs(true_value))
          << "radar " << t["id"] << " " << key << ": estimate " << e[key] << " truth " << t[key]
          << " std " << sd;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, EstimateCliMethod,
                         ::testing::Values("wls", "iterated", "ml"));

TEST(EstimateCli, DefaultMethodIsMl) {
  const CommandResult r = run_radbias(
      "estimate --sites " + kSample + "/sites.yaml --plots " + kSample + "/plots.csv", false);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(nlohmann::json::parse(r.out)["method"], "ml");
}

TEST(EstimateCli, PruneAndScaledDegAreReported) {
  const CommandResult all = run_radbias(
      "estimate --deg scaled --sites " + kSample + "/sites.yaml --plots " + kSample + "/plots.csv",
      false);
  const CommandResult pruned = run_radbias("estimate --prune --deg scaled --sites " + kSample +
                                               "/sites.yaml --plots " + kSample + "/plots.csv",
                                           false);
  ASSERT_EQ(all.status, 0) << all.out;
  ASSERT_EQ(pruned.status, 0) << pruned.out;
  const auto a = nlohmann::json::parse(all.out);
  const auto p = nlohmann::json::parse(pruned.out);
  EXPECT_EQ(p["deg_kind"], "scaled");
  EXPECT_TRUE(p["pruned"].get<bool>());
  EXPECT_EQ(p["observations_total"], a["observations_total"]);
  EXPECT_LT(p["observations_used"].get<int>(), a["observations_used"].get<int>());
  EXPECT_GE(p["deg"].get<double>(), a["deg"].get<double>());
  // ml without pruning sums the normal matrix on two threads, in another
  // order than the pruning pass: equal to rounding amplified by cond(A).
  EXPECT_NEAR(p["deg_all_observations"].get<double>(), a["deg"].get<double>(),
              1e-9 * a["deg"].get<double>());
}

class BadInput : public radbias::testing::OwnDirectoryTest {
 protected:
  void SetUp() override {
    OwnDirectoryTest::SetUp();
    fs::copy_file(kSample + "/sites.yaml", dir_ / "sites.yaml",
                  fs::copy_options::overwrite_existing);
  }

  // Writes a plots file of the given rows and runs estimate on it.
  CommandResult estimate_rows(const std::string& rows) {
    std::ofstream(dir_ / "plots.csv")
        << "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad\n"
        << rows;
    return run_radbias("estimate --sites " + (dir_ / "sites.yaml").string() + " --plots " +
                       (dir_ / "plots.csv").string());
  }
};

TEST_F(BadInput, MissingFileNamesTheFile) {
  const CommandResult r = run_radbias("estimate --sites " + (dir_ / "sites.yaml").string() +
                                      " --plots /nonexistent/plots.csv");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("/nonexistent/plots.csv"), std::string::npos) << r.out;
  const CommandResult s = run_radbias("estimate --sites /nonexistent/sites.yaml --plots x.csv");
  EXPECT_NE(s.status, 0);
  EXPECT_NE(s.out.find("/nonexistent/sites.yaml"), std::string::npos) << s.out;
}

TEST_F(BadInput, EachBadRowGetsFileLineAndReason) {
  const std::string good = "0.0,1,7,50000,0.1,1.0\n";
  const struct {
    std::string row;
    std::string reason;
  } cases[] = {
      {"0.5,1,7,50000,0.1\n", "fields"},        {"0.5,1,7,5e4x,0.1,1.0\n", "range_m"},
      {"0.5,99,7,50000,0.1,1.0\n", "99"},       {"0.5,1,7,nan,0.1,1.0\n", "finite"},
      {"0.5,1,7,-5,0.1,1.0\n", "negative"},     {"0.5,1,7,50000,0.1,6.3\n", "azimuth"},
      {"0.5,1,7,50000,1.7,1.0\n", "elevation"},
  };
  for (const auto& c : cases) {
    const CommandResult r = estimate_rows(good + c.row);
    EXPECT_NE(r.status, 0) << c.row;
    EXPECT_NE(r.out.find("plots.csv:3:"), std::string::npos) << c.row << " -> " << r.out;
    EXPECT_NE(r.out.find(c.reason), std::string::npos) << c.row << " -> " << r.out;
  }
}

TEST_F(BadInput, NoCommonTargetIsAnErrorNotAZero) {
  const CommandResult r = estimate_rows("0.0,1,7,50000,0.1,1.0\n2.0,1,7,50100,0.1,1.0\n");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.out.find("no observations"), std::string::npos) << r.out;
}

TEST_F(BadInput, UnknownOptionsAndMethodsAreRejected) {
  EXPECT_NE(run_radbias("estimate --sites a --plots b --method kalman").status, 0);
  EXPECT_NE(run_radbias("estimate --sites a --plots b --deg kelvin").status, 0);
  EXPECT_NE(run_radbias("estimate --plots b").status, 0);
  EXPECT_NE(run_radbias("frobnicate").status, 0);
}

// A range offset of 15 km is beyond the service's plausibility limit of
// 10 km: estimate still prints what it found, but says so and exits 3, so
// that a script does not take such an estimate for a correction.
TEST(EstimateCli, AnImplausibleEstimateIsPrintedWithAWarningAndExit3) {
  const fs::path out = fs::temp_directory_path() / "radbias_estimate_implausible";
  fs::remove_all(out);
  fs::create_directories(out);
  std::ifstream in(std::string(RADBIAS_SOURCE_DIR) + "/scenarios/paper-two-radar.yaml");
  std::string scenario((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string west = "bias: {range_offset_m: 1000.0, range_gain: 0.005";
  const std::size_t at = scenario.find(west);
  ASSERT_NE(at, std::string::npos);
  scenario.replace(at, west.size(), "bias: {range_offset_m: 15000.0, range_gain: 0.005");
  std::ofstream(out / "far.yaml") << scenario;
  ASSERT_EQ(run_radbias("simulate --scenario " + (out / "far.yaml").string() + " --seed 2 --out " +
                        out.string())
                .status,
            0);
  const std::string files =
      " --sites " + (out / "sites.yaml").string() + " --plots " + (out / "plots.csv").string();
  const CommandResult printed = run_radbias("estimate" + files, false);
  EXPECT_EQ(printed.status, 3) << printed.out;
  const auto estimate = nlohmann::json::parse(printed.out);
  ASSERT_EQ(estimate["radars"].size(), 2u);
  EXPECT_NEAR(estimate["radars"][0]["range_offset_m"].get<double>(), 15000.0,
              3.0 * estimate["radars"][0]["std_range_offset_m"].get<double>());
  const CommandResult merged = run_radbias("estimate --table" + files);
  EXPECT_EQ(merged.status, 3);
  EXPECT_NE(merged.out.find("warning: radar 1: range offset"), std::string::npos) << merged.out;
  EXPECT_EQ(merged.out.find("radar 2:"), std::string::npos) << merged.out;
  fs::remove_all(out);
}

TEST(SimulateCli, WritesTheThreeFilesThatEstimateReads) {
  const fs::path out = fs::temp_directory_path() / "radbias_simulate_cli";
  fs::remove_all(out);
  const CommandResult sim =
      run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                  "/scenarios/three-radar.yaml --seed 4 --out " + out.string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  for (const char* name : {"plots.csv", "sites.yaml", "truth.json"}) {
    EXPECT_TRUE(fs::exists(out / name)) << name;
  }
  const CommandResult est = run_radbias("estimate --sites " + (out / "sites.yaml").string() +
                                            " --plots " + (out / "plots.csv").string(),
                                        false);
  ASSERT_EQ(est.status, 0) << est.out;
  EXPECT_EQ(nlohmann::json::parse(est.out)["radars"].size(), 3u);
  const CommandResult bad =
      run_radbias("simulate --scenario /nonexistent.yaml --out " + out.string());
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("/nonexistent.yaml"), std::string::npos) << bad.out;
  fs::remove_all(out);
}

TEST(SimulateCli, ClocksThatAreOffComeOutOfEstimateAgainstTheReferenceAsked) {
  const fs::path out = fs::temp_directory_path() / "radbias_simulate_clocks_cli";
  fs::remove_all(out);
  const CommandResult sim =
      run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                  "/scenarios/three-radar-clocks.yaml --seed 2 --out " + out.string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  // truth.json has the clock of each radar whose clock is off.
  const auto truth = read_json((out / "truth.json").string());
  EXPECT_DOUBLE_EQ(truth["radars"][0]["time_offset_s"].get<double>(), 0.3);
  EXPECT_FALSE(truth["radars"][1].contains("time_offset_s"));
  const std::string files =
      " --sites " + (out / "sites.yaml").string() + " --plots " + (out / "plots.csv").string();
  const CommandResult mean = run_radbias("estimate --time-offset" + files, false);
  ASSERT_EQ(mean.status, 0) << mean.out;
  const auto m = nlohmann::json::parse(mean.out);
  EXPECT_EQ(m["time_reference"], "mean");
  const double truth_about_mean[3] = {0.3 - 0.1 / 3.0, -0.1 / 3.0, -0.2 - 0.1 / 3.0};
  for (int i = 0; i < 3; ++i) {
    const auto& radar = m["radars"][i];
    EXPECT_NEAR(radar["time_offset_s"].get<double>(), truth_about_mean[i],
                3.0 * radar["std_time_offset_s"].get<double>())
        << radar.dump();
  }
  const CommandResult radar3 =
      run_radbias("estimate --time-offset --time-reference 3" + files, false);
  ASSERT_EQ(radar3.status, 0) << radar3.out;
  const auto r3 = nlohmann::json::parse(radar3.out);
  EXPECT_EQ(r3["time_reference"], 3);
  EXPECT_EQ(r3["radars"][2]["time_offset_s"], 0.0);
  EXPECT_EQ(r3["radars"][2]["std_time_offset_s"], 0.0);
  // Without the flag the estimate has no time keys.
  const CommandResult plain = run_radbias("estimate" + files, false);
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_FALSE(nlohmann::json::parse(plain.out).contains("time_reference"));
  EXPECT_FALSE(nlohmann::json::parse(plain.out)["radars"][0].contains("time_offset_s"));
  // A reference that is not a radar of the sites, or not a radar id.
  const CommandResult unknown = run_radbias("estimate --time-offset --time-reference 9" + files);
  EXPECT_NE(unknown.status, 0);
  EXPECT_NE(unknown.out.find("time reference radar 9 is not among the sites"), std::string::npos)
      << unknown.out;
  const CommandResult junk = run_radbias("estimate --time-offset --time-reference first" + files);
  EXPECT_NE(junk.status, 0);
  EXPECT_NE(junk.out.find("--time-reference"), std::string::npos) << junk.out;
  fs::remove_all(out);
}

// Pruning with time offsets, by every method, and --phases: one line per
// phase on stderr, in the order they run, the ones the method does not run
// left out.
TEST(SimulateCli, EstimatePrunesWithTimeOffsetsAndTimesItsPhases) {
  const fs::path out = fs::temp_directory_path() / "radbias_estimate_prune_time_cli";
  fs::remove_all(out);
  const CommandResult sim =
      run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                  "/scenarios/three-radar-clocks.yaml --seed 2 --out " + out.string());
  ASSERT_EQ(sim.status, 0) << sim.out;
  const std::string files =
      " --sites " + (out / "sites.yaml").string() + " --plots " + (out / "plots.csv").string();
  const double truth_about_mean[3] = {0.3 - 0.1 / 3.0, -0.1 / 3.0, -0.2 - 0.1 / 3.0};
  const std::vector<std::pair<std::string, std::vector<std::string>>> methods = {
      {"wls", {"start", "read", "synchronise", "prune", "solve", "write"}},
      {"iterated", {"start", "read", "synchronise", "prune", "solve", "iterate", "write"}},
      {"ml",
       {"start", "read", "synchronise", "prune", "ml_start", "segments", "likelihood", "covariance",
        "write"}}};
  for (const auto& [method, expected_phases] : methods) {
    SCOPED_TRACE(method);
    // stderr merged: the phase lines, and the JSON on stdout between them.
    const CommandResult r =
        run_radbias("estimate --method " + method + " --prune --time-offset --phases" + files);
    // Iterated with pruning and time offsets stops at its 30 iterations
    // without meeting the step tolerance here (the kept set, carried by
    // identity, moves with the clocks' re-synchronisation): estimate says so
    // and exits 3; its last accepted point must still hold the clocks.
    if (method == "iterated") {
      ASSERT_TRUE(
          r.status == 0 ||
          (r.status == 3 && r.out.find("warning: iterated did not converge") != std::string::npos))
          << r.out;
    } else {
      ASSERT_EQ(r.status, 0) << r.out;
    }
    std::istringstream lines(r.out);
    std::string line;
    std::string json;
    std::vector<std::string> phases;
    while (std::getline(lines, line)) {
      if (line.rfind("radbias estimate: warning: ", 0) == 0) continue;
      if (line.rfind("phase ", 0) != 0) {
        json += line + "\n";
        continue;
      }
      std::istringstream fields(line.substr(6));
      std::string name;
      std::string cpu_s;
      std::string wall_s;
      ASSERT_TRUE(fields >> name >> cpu_s >> wall_s) << line;
      phases.push_back(name);
      EXPECT_GE(std::stod(cpu_s), 0.0) << line;
      if (name == "start") {
        EXPECT_EQ(wall_s, "nan") << line;
        EXPECT_GT(std::stod(cpu_s), 0.0) << line;  // the process ran before the command
      } else {
        EXPECT_GE(std::stod(wall_s), 0.0) << line;
      }
    }
    EXPECT_EQ(phases, expected_phases);
    const auto e = nlohmann::json::parse(json);
    EXPECT_TRUE(e["pruned"].get<bool>());
    EXPECT_EQ(e["time_reference"], "mean");
    EXPECT_LT(e["observations_used"].get<int>(), e["observations_total"].get<int>());
    for (int i = 0; i < 3; ++i) {
      const auto& radar = e["radars"][i];
      EXPECT_NEAR(radar["time_offset_s"].get<double>(), truth_about_mean[i],
                  4.0 * radar["std_time_offset_s"].get<double>())
          << radar.dump();
    }
  }
  // Without --phases nothing on stderr.
  const CommandResult quiet = run_radbias("estimate --method wls --prune --time-offset" + files);
  ASSERT_EQ(quiet.status, 0) << quiet.out;
  EXPECT_EQ(quiet.out.find("phase "), std::string::npos) << quiet.out;
  fs::remove_all(out);
}

TEST(SimulateCli, EstimateTakesAdsbFromACsvOrACaptureAndNamesTheFaultyTransponder) {
  const fs::path out = fs::temp_directory_path() / "radbias_simulate_adsb_estimate_cli";
  fs::remove_all(out);
  const CommandResult sim = run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                                        "/scenarios/three-radar-adsb.yaml --seed 3 --out " +
                                        out.string() + " --asterix " + (out / "run.pcap").string() +
                                        " --allow-3d --time-origin 1700000000");
  ASSERT_EQ(sim.status, 0) << sim.out;
  const std::string files =
      " --sites " + (out / "sites.yaml").string() + " --plots " + (out / "plots.csv").string();
  for (const std::string adsb : {"adsb.csv", "run.pcap"}) {
    SCOPED_TRACE(adsb);
    const CommandResult r =
        run_radbias("estimate --time-offset --adsb " + (out / adsb).string() + files, false);
    ASSERT_EQ(r.status, 0) << r.out;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["time_reference"], "adsb");
    EXPECT_GT(j["adsb"]["reports_used"].get<int>(), 2000);
    ASSERT_EQ(j["adsb"]["addresses_rejected"].size(), 1u);
    EXPECT_EQ(j["adsb"]["addresses_rejected"][0], 306);  // 2.5 km off
    const double truth[3] = {0.3, 0.0, -0.2};            // absolute
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(j["radars"][i]["time_offset_s"].get<double>(), truth[i],
                  3.0 * j["radars"][i]["std_time_offset_s"].get<double>());
    }
  }
  const CommandResult wls =
      run_radbias("estimate --method wls --adsb " + (out / "adsb.csv").string() + files);
  EXPECT_NE(wls.status, 0);
  EXPECT_NE(wls.out.find("--no-adsb"), std::string::npos) << wls.out;
  const CommandResult both =
      run_radbias("estimate --no-adsb --adsb " + (out / "adsb.csv").string() + files);
  EXPECT_NE(both.status, 0);
  const CommandResult missing = run_radbias("estimate --adsb /nonexistent.csv" + files);
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.out.find("/nonexistent.csv"), std::string::npos) << missing.out;
  fs::remove_all(out);
}

}  // namespace
