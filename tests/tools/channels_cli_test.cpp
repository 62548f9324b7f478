// A combined radar's PSR and SSR channels through the commands as a user
// runs them (docs/interfaces.md section 6): `radbias simulate` of
// scenarios/three-radar-channels.yaml, `radbias estimate` of its files and,
// its radars made 2D, of its capture (the channels from I048/020 TYP), and
// the commands that refuse such a radar.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>

#include "../command_runner.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

const std::string kScenario =
    std::string(RADBIAS_SOURCE_DIR) + "/scenarios/three-radar-channels.yaml";

class ChannelsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("radbias_channels_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  static std::string read(const fs::path& path) {
    std::ifstream file(path);
    return {std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  }

  // Radar 2's entry of an estimate's JSON held to truth.json's: both
  // channels within 4 reported standard deviations of their own truth.
  static void expect_both_channels(const nlohmann::json& estimate, const nlohmann::json& truth) {
    ASSERT_EQ(estimate["radars"].size(), 3u);
    const nlohmann::json& two = estimate["radars"][1];
    const nlohmann::json& true_two = truth["radars"][1];
    ASSERT_EQ(two["id"], 2);
    ASSERT_EQ(two["channels"], "separate");
    ASSERT_TRUE(two.contains("psr")) << two.dump();
    for (const char* key : {"range_offset_m", "range_gain", "azimuth_offset_rad"}) {
      SCOPED_TRACE(key);
      const std::string std_key = std::string("std_") + key;
      EXPECT_LT(std::abs(two[key].get<double>() - true_two[key].get<double>()),
                4.0 * two[std_key].get<double>());
      EXPECT_LT(std::abs(two["psr"][key].get<double>() - true_two["psr"][key].get<double>()),
                4.0 * two["psr"][std_key].get<double>());
    }
    EXPECT_FALSE(estimate["radars"][0].contains("psr"));
  }

  fs::path dir_;
};

TEST_F(ChannelsCli, EstimateOfTheSimulatedFilesHasBothChannels) {
  const fs::path out = dir_ / "run";
  const CommandResult s =
      run_radbias("simulate --scenario " + kScenario + " --seed 3 --out " + out.string());
  ASSERT_EQ(s.status, 0) << s.out;
  EXPECT_NE(read(out / "sites.yaml").find("channels: separate"), std::string::npos);
  const std::string sites = (out / "sites.yaml").string();
  const std::string plots = (out / "plots.csv").string();
  const CommandResult e = run_radbias("estimate --sites " + sites + " --plots " + plots, false);
  ASSERT_EQ(e.status, 0) << e.out;
  expect_both_channels(nlohmann::json::parse(e.out),
                       nlohmann::json::parse(read(out / "truth.json")));

  // The plots without their detection column: radar 2's channels unknown.
  std::ifstream in(plots);
  std::ofstream cut(dir_ / "cut.csv");
  for (std::string line; std::getline(in, line);) cut << line.substr(0, line.rfind(',')) << "\n";
  cut.close();
  const CommandResult refused =
      run_radbias("estimate --sites " + sites + " --plots " + (dir_ / "cut.csv").string());
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_NE(refused.out.find("plot of radar 2 (channels separate) has no detection type"),
            std::string::npos)
      << refused.out;
}

TEST_F(ChannelsCli, EstimateOfTheCaptureTakesTheChannelsFromTyp) {
  // The scenario's radars 2D (CAT048 carries no elevation).
  const std::string text = std::regex_replace(
      read(kScenario), std::regex("\n    sigma_elevation_rad: [0-9.]+"), std::string(""));
  const fs::path scenario = dir_ / "channels-2d.yaml";
  std::ofstream(scenario) << text;
  const fs::path out = dir_ / "run";
  const fs::path pcap = dir_ / "plots.pcap";
  const CommandResult s =
      run_radbias("simulate --scenario " + scenario.string() + " --out " + out.string() +
                  " --asterix " + pcap.string() + " --time-origin 1700000000");
  ASSERT_EQ(s.status, 0) << s.out;
  const CommandResult e = run_radbias(
      "estimate --sites " + (out / "sites.yaml").string() + " --plots " + pcap.string(), false);
  ASSERT_EQ(e.status, 0) << e.out;
  expect_both_channels(nlohmann::json::parse(e.out),
                       nlohmann::json::parse(read(out / "truth.json")));

  // decode writes the detections only when asked.
  const CommandResult plain =
      run_radbias("decode " + pcap.string() + " --out " + (dir_ / "plain.csv").string());
  ASSERT_EQ(plain.status, 0) << plain.out;
  EXPECT_EQ(read(dir_ / "plain.csv").find("detection"), std::string::npos);
  const CommandResult with =
      run_radbias("decode " + pcap.string() + " --detection --out " + (dir_ / "with.csv").string());
  ASSERT_EQ(with.status, 0) << with.out;
  const std::string decoded = read(dir_ / "with.csv");
  EXPECT_NE(decoded.find(",altitude_m,detection\n"), std::string::npos);
  EXPECT_NE(decoded.find(",psr\n"), std::string::npos);
  EXPECT_NE(decoded.find(",combined\n"), std::string::npos);
}

TEST_F(ChannelsCli, TheOnlineCampaignsRefuseSeparateChannels) {
  const CommandResult online =
      run_radbias("montecarlo --scenario " + kScenario + " --runs 1 --methods online");
  EXPECT_EQ(online.status, 1) << online.out;
  EXPECT_NE(online.out.find("montecarlo's online variant does not take yet"), std::string::npos)
      << online.out;
  const CommandResult coldstart = run_radbias("coldstart --runs 1 --scenario " + kScenario);
  EXPECT_EQ(coldstart.status, 1) << coldstart.out;
  EXPECT_NE(coldstart.out.find("radar 2 has channels: separate"), std::string::npos)
      << coldstart.out;
}

TEST_F(ChannelsCli, MontecarloHasARowPerChannel) {
  const CommandResult r = run_radbias("montecarlo --scenario " + kScenario +
                                      " --runs 2 --methods ml --no-prune --threads 1 --json " +
                                      (dir_ / "mc.json").string());
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("drb2-ssr m"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("drb2-psr m"), std::string::npos) << r.out;
  const nlohmann::json json = nlohmann::json::parse(read(dir_ / "mc.json"));
  ASSERT_EQ(json["truth"]["radars"].size(), 4u);
  EXPECT_EQ(json["truth"]["radars"][1]["channel"], "ssr");
  EXPECT_EQ(json["truth"]["radars"][2]["channel"], "psr");
  EXPECT_EQ(json["truth"]["radars"][2]["range_offset_m"], 250.0);
  EXPECT_FALSE(json["truth"]["radars"][0].contains("channel"));
}

}  // namespace
