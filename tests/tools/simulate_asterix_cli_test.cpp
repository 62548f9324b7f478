// `radbias simulate --asterix` as a user runs it: the 2D network of
// scenarios/three-radar-2d.yaml written as a CAT048/CAT034 pcap, decoded and
// estimated by every method. The ASTERIX items round every value to their
// LSB (RHO 1/256 NM, THETA 2^-16 turn, FL/4, time 1/128 s); the estimate
// from the capture must still find the truth, and agree with the estimate
// from the CSV of the same run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <string>

#include "../command_runner.h"

namespace {

namespace fs = std::filesystem;

using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

// 2026-01-01 00:00:00 UTC minus 300 s: the run crosses midnight, so the
// capture's dates must follow the packet times over the wrap.
constexpr double kTimeOrigin = 1767225600.0 - 300.0;

nlohmann::json read_json(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

class SimulateAsterix : public ::testing::TestWithParam<const char*> {
 protected:
  static void SetUpTestSuite() {
    // One directory per process: ctest runs each test of the suite in a
    // process of its own, in parallel.
    dir_ = new fs::path(fs::temp_directory_path() /
                        ("radbias_simulate_asterix_" + std::to_string(::getpid())));
    fs::remove_all(*dir_);
    const CommandResult r = run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                                        "/scenarios/three-radar-2d.yaml --out " + dir_->string() +
                                        " --asterix " + (*dir_ / "plots.pcap").string() +
                                        " --time-origin " + std::to_string(kTimeOrigin));
    simulate_status_ = r.status;
    simulate_out_ = new std::string(r.out);
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
    delete simulate_out_;
  }
  static fs::path* dir_;
  static int simulate_status_;
  static std::string* simulate_out_;
};

fs::path* SimulateAsterix::dir_ = nullptr;
int SimulateAsterix::simulate_status_ = -1;
std::string* SimulateAsterix::simulate_out_ = nullptr;

TEST_P(SimulateAsterix, CaptureEstimateRecoversEveryBiasWithinThreeReportedSigma) {
  ASSERT_EQ(simulate_status_, 0) << *simulate_out_;
  const std::string method = GetParam();
  const std::string sites = (*dir_ / "sites.yaml").string();
  const CommandResult from_pcap = run_radbias("estimate --method " + method + " --sites " + sites +
                                                  " --plots " + (*dir_ / "plots.pcap").string(),
                                              false);
  ASSERT_EQ(from_pcap.status, 0) << from_pcap.out;
  const CommandResult from_csv = run_radbias("estimate --method " + method + " --sites " + sites +
                                                 " --plots " + (*dir_ / "plots.csv").string(),
                                             false);
  ASSERT_EQ(from_csv.status, 0) << from_csv.out;
  const auto pcap = nlohmann::json::parse(from_pcap.out);
  const auto csv = nlohmann::json::parse(from_csv.out);
  const auto truth = read_json((*dir_ / "truth.json").string());
  EXPECT_EQ(pcap["method"], method);
  // Every plot of the CSV came back from the capture (none lost, none merged
  // as a duplicate).
  EXPECT_EQ(pcap["plots"]["total"], csv["plots"]["total"]);
  EXPECT_GT(pcap["observations_used"].get<int>(), 1000);

  ASSERT_EQ(pcap["radars"].size(), truth["radars"].size());
  std::printf("%-8s radar %-20s %12s %12s %10s %12s %12s\n", method.c_str(), "bias", "truth",
              "asterix", "error/sd", "csv", "error/sd");
  for (std::size_t i = 0; i < truth["radars"].size(); ++i) {
    const auto& t = truth["radars"][i];
    const auto& e = pcap["radars"][i];
    const auto& c = csv["radars"][i];
    ASSERT_EQ(e["id"], t["id"]);
    for (const std::string key : {"range_offset_m", "range_gain", "azimuth_offset_rad"}) {
      const double sd = e["std_" + key].get<double>();
      const double csv_sd = c["std_" + key].get<double>();
      const double true_value = t[key].get<double>();
      const double error = e[key].get<double>() - true_value;
      const double csv_error = c[key].get<double>() - true_value;
      std::printf("%-8s %-5d %-20s %12.6g %12.6g %10.2f %12.6g %10.2f\n", method.c_str(),
                  t["id"].get<int>(), key.c_str(), true_value, e[key].get<double>(), error / sd,
                  c[key].get<double>(), csv_error / csv_sd);
      EXPECT_GT(sd, 0.0) << key;
      EXPECT_LT(std::abs(error), 3.0 * sd) << "radar " << t["id"] << " " << key << ": estimate "
                                           << e[key] << " truth " << t[key] << " std " << sd;
      // The LSB rounding is far below the noise: the capture's estimate is
      // the CSV's within a small part of its sigma.
      EXPECT_LT(std::abs(e[key].get<double>() - c[key].get<double>()), 0.25 * csv_sd)
          << "radar " << t["id"] << " " << key << ": asterix " << e[key] << " csv " << c[key];
    }
  }
}

INSTANTIATE_TEST_SUITE_P(EveryMethod, SimulateAsterix, ::testing::Values("wls", "iterated", "ml"));

TEST(SimulateAsterixOptions, RefusesAnUnwritableCapture) {
  const fs::path dir = fs::temp_directory_path() / "radbias_simulate_asterix_unwritable";
  fs::remove_all(dir);
  const CommandResult r = run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                                      "/scenarios/three-radar-2d.yaml --out " + dir.string() +
                                      " --asterix /nonexistent-dir/plots.pcap");
  // Refused before the dataset is written: no plots.csv without its capture.
  EXPECT_FALSE(fs::exists(dir / "plots.csv"));
  fs::remove_all(dir);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out.rfind("radbias simulate: /nonexistent-dir/plots.pcap: ", 0), 0u) << r.out;
}

// Every scenario of scenarios/ with --asterix: a capture that `radbias
// estimate` reads with the run's sites file, or a refusal that says why and
// what to do, with nothing written.
TEST(SimulateAsterixOptions, EveryScenarioGivesACaptureEstimateReadsOrWritesNothing) {
  const fs::path dir =
      fs::temp_directory_path() / ("radbias_simulate_asterix_every_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  int written = 0;
  for (const auto& entry : fs::directory_iterator(std::string(RADBIAS_SOURCE_DIR) + "/scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string name = entry.path().stem().string();
    SCOPED_TRACE(name);
    const fs::path out = dir / name;
    const fs::path pcap = dir / (name + ".pcap");
    const CommandResult r =
        run_radbias("simulate --scenario " + entry.path().string() + " --out " + out.string() +
                    " --asterix " + pcap.string() + " --time-origin 1700000000");
    if (r.status == 0) {
      ++written;
      const CommandResult e = run_radbias("estimate --sites " + (out / "sites.yaml").string() +
                                          " --plots " + pcap.string());
      EXPECT_EQ(e.status, 0) << e.out;
    } else {
      EXPECT_EQ(r.status, 1) << r.out;
      EXPECT_NE(r.out.find("CAT048 carries no elevation"), std::string::npos) << r.out;
      EXPECT_NE(r.out.find("--allow-3d"), std::string::npos) << r.out;
      EXPECT_FALSE(fs::exists(out)) << r.out;
      EXPECT_FALSE(fs::exists(pcap)) << r.out;
    }
  }
  EXPECT_GE(written, 1);  // three-radar-2d.yaml at least
  fs::remove_all(dir);
}

TEST(SimulateAsterixOptions, AnEarlyClockWithoutTimeOriginIsRefusedBeforeAnyFile) {
  const fs::path dir =
      fs::temp_directory_path() / ("radbias_simulate_asterix_early_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const CommandResult r =
      run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                  "/scenarios/three-radar-clocks.yaml --out " + dir.string() + " --asterix " +
                  (dir / "plots.pcap").string() + " --allow-3d");
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("before the Unix epoch (its clock is early): give --time-origin"),
            std::string::npos)
      << r.out;
  EXPECT_FALSE(fs::exists(dir)) << r.out;  // no CSV written either
  fs::remove_all(dir);
}

// A capture cut short: estimate refuses it naming the byte where it breaks,
// unless --accept-damaged, which estimates on what precedes it and warns.
TEST(SimulateAsterixOptions, EstimateRefusesACaptureCutShortUnlessAccepted) {
  const fs::path dir =
      fs::temp_directory_path() / ("radbias_simulate_asterix_cut_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  const std::string pcap = (dir / "plots.pcap").string();
  const CommandResult sim =
      run_radbias("simulate --scenario " + std::string(RADBIAS_SOURCE_DIR) +
                  "/scenarios/three-radar-2d.yaml --out " + dir.string() + " --asterix " + pcap +
                  " --time-origin " + std::to_string(kTimeOrigin));
  ASSERT_EQ(sim.status, 0) << sim.out;
  const std::string cut = (dir / "cut.pcap").string();
  {
    std::ifstream in(pcap, std::ios::binary);
    const std::string bytes(std::istreambuf_iterator<char>(in), {});
    std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() * 2 / 3 + 7);
  }
  const std::string sites = " --sites " + (dir / "sites.yaml").string();
  const CommandResult refused = run_radbias("estimate" + sites + " --plots " + cut);
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_EQ(refused.out.rfind("radbias estimate: " + cut + ": capture damaged at byte ", 0), 0u)
      << refused.out;
  EXPECT_NE(refused.out.find("--accept-damaged"), std::string::npos) << refused.out;
  const CommandResult accepted =
      run_radbias("estimate --accept-damaged" + sites + " --plots " + cut, false);
  EXPECT_EQ(accepted.status, 0) << accepted.out;
  EXPECT_NO_THROW(nlohmann::json::parse(accepted.out)) << accepted.out;
  const CommandResult warned =
      run_radbias("estimate --accept-damaged --table" + sites + " --plots " + cut);
  EXPECT_NE(warned.out.find("radbias estimate: warning: " + cut + ": capture damaged at byte "),
            std::string::npos)
      << warned.out;
  fs::remove_all(dir);
}

}  // namespace
