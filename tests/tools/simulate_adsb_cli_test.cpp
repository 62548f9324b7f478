// `radbias simulate` with ADS-B as a user runs it: scenarios/three-radar-adsb.yaml
// writes adsb.csv beside the plots, and with --asterix the same reports as
// CAT021 in the capture, dated by --time-origin; a scenario without ADS-B
// writes no adsb.csv.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "../own_directory.h"
#include "radbias/asterix/capture.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

// 2026-01-01 00:00:00 UTC.
constexpr double kTimeOrigin = 1767225600.0;

const std::string kScenarios = std::string(RADBIAS_SOURCE_DIR) + "/scenarios/";

class SimulateAdsbCli : public radbias::testing::OwnDirectoryTest {};

TEST_F(SimulateAdsbCli, WritesTheAdsbCsvThatTheReaderReadsBack) {
  const CommandResult r = run_radbias("simulate --scenario " + kScenarios +
                                      "three-radar-adsb.yaml --seed 3 --out " + dir_.string());
  ASSERT_EQ(r.status, 0) << r.out;
  const auto reports = radbias::io::read_adsb_csv(path("adsb.csv"));
  ASSERT_TRUE(reports.ok()) << reports.error();
  // The same reports as the library's, in the same order.
  const auto scenario = radbias::io::read_scenario_yaml(kScenarios + "three-radar-adsb.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<radbias::AdsbReport> expected = radbias::simulate_adsb(*scenario, 3);
  ASSERT_EQ(reports->size(), expected.size());
  ASSERT_GT(expected.size(), 3000u);
  std::set<std::uint32_t> addresses;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const radbias::AdsbReport& a = (*reports)[i];
    const radbias::AdsbReport& b = expected[i];
    ASSERT_EQ(a.time_s, b.time_s) << i;
    ASSERT_EQ(a.address, b.address) << i;
    ASSERT_EQ(a.source_id, 250);
    ASSERT_DOUBLE_EQ(a.position.latitude_rad, b.position.latitude_rad) << i;
    ASSERT_DOUBLE_EQ(a.position.longitude_rad, b.position.longitude_rad) << i;
    ASSERT_EQ(a.position.height_m, b.position.height_m) << i;
    ASSERT_EQ(a.nacp, b.nacp);
    addresses.insert(a.address);
  }
  EXPECT_EQ(addresses, (std::set<std::uint32_t>{301, 302, 303, 304, 306}));
  EXPECT_NE(r.out.find(std::to_string(expected.size()) + " ADS-B reports (5 aircraft)"),
            std::string::npos)
      << r.out;
  // The plots are those of the scenario without ADS-B.
  const fs::path clocks = dir_ / "clocks";
  const CommandResult c = run_radbias("simulate --scenario " + kScenarios +
                                      "three-radar-clocks.yaml --seed 3 --out " + clocks.string());
  ASSERT_EQ(c.status, 0) << c.out;
  const auto with_adsb = radbias::io::read_plots_csv(path("plots.csv"), {});
  const auto without = radbias::io::read_plots_csv((clocks / "plots.csv").string(), {});
  ASSERT_TRUE(with_adsb.ok() && without.ok());
  ASSERT_EQ(with_adsb->size(), without->size());
  for (std::size_t i = 0; i < without->size(); ++i) {
    ASSERT_EQ((*with_adsb)[i].time_s, (*without)[i].time_s);
    ASSERT_EQ((*with_adsb)[i].measurement.range_m, (*without)[i].measurement.range_m);
  }
  // Without an equipped target: no adsb.csv, and nothing said of ADS-B.
  EXPECT_FALSE(fs::exists(clocks / "adsb.csv"));
  EXPECT_EQ(c.out.find("ADS-B"), std::string::npos) << c.out;
}

TEST_F(SimulateAdsbCli, TheCaptureCarriesTheAdsbReportsAsCat021) {
  const CommandResult r =
      run_radbias("simulate --scenario " + kScenarios + "three-radar-adsb.yaml --out " +
                  dir_.string() + " --asterix " + path("net.pcap") + " --allow-3d --time-origin " +
                  std::to_string(kTimeOrigin));
  ASSERT_EQ(r.status, 0) << r.out;
  const auto csv = radbias::io::read_adsb_csv(path("adsb.csv"));
  ASSERT_TRUE(csv.ok()) << csv.error();
  ASSERT_FALSE(csv->empty());
  // --time-origin dates the ADS-B reports as it does the plots.
  EXPECT_GE(csv->front().time_s, kTimeOrigin);
  EXPECT_LT(csv->back().time_s, kTimeOrigin + 1200.0);

  const auto capture = radbias::asterix::read_asterix_plots(path("net.pcap"));
  ASSERT_TRUE(capture.ok()) << capture.error();
  const auto plots = radbias::io::read_plots_csv(path("plots.csv"), {});
  ASSERT_TRUE(plots.ok()) << plots.error();
  EXPECT_EQ(capture->plots.size(), plots->size());
  EXPECT_EQ(capture->duplicate_adsb_reports, 0u);
  ASSERT_EQ(capture->adsb_reports.size(), csv->size());
  // Each report back from CAT021 within its items' resolution: the time to
  // 1/128 s, the position to 180 / 2^30 deg (3e-9 rad, 2 cm), the height to 6.25 ft.
  std::map<std::uint32_t, std::vector<radbias::AdsbReport>> decoded;
  std::map<std::uint32_t, std::vector<radbias::AdsbReport>> written;
  for (const auto& a : capture->adsb_reports) decoded[a.address].push_back(a);
  for (const auto& a : *csv) written[a.address].push_back(a);
  ASSERT_EQ(decoded.size(), written.size());
  for (const auto& [address, reports] : written) {
    SCOPED_TRACE("address " + std::to_string(address));
    const std::vector<radbias::AdsbReport>& back = decoded[address];
    ASSERT_EQ(back.size(), reports.size());
    for (std::size_t i = 0; i < reports.size(); ++i) {
      ASSERT_NEAR(back[i].time_s, reports[i].time_s, 1.0 / 128.0) << i;
      ASSERT_EQ(back[i].source_id, 250);
      ASSERT_NEAR(back[i].position.latitude_rad, reports[i].position.latitude_rad, 2e-9);
      ASSERT_NEAR(back[i].position.longitude_rad, reports[i].position.longitude_rad, 2e-9);
      ASSERT_NEAR(back[i].position.height_m, reports[i].position.height_m, 1.0);
      ASSERT_EQ(back[i].nacp, reports[i].nacp);
      ASSERT_EQ(back[i].nic, reports[i].nic);
    }
  }
}

}  // namespace
