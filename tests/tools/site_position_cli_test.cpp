// Radar positions from CAT034 (I034/120) as a user meets them: `radbias
// decode --sites-out` writes the shared capture's radar 6412 (SAC 25 SIC 12)
// where tshark reads it; `radbias estimate` on the capture takes the site of
// a radar the sites file lacks from there, with a warning that says so, and
// warns of a sites-file position further from it than --site-mismatch-m,
// naming both. The test runs tshark itself.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "../own_directory.h"
#include "radbias/geodesy.h"
#include "radbias/io/sites_yaml.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_command;
using radbias::testing::run_radbias;

const std::string kCapture = std::string(RADBIAS_SOURCE_DIR) + "/tests/data/cat_034_048.pcap";

class SitePositionCli : public radbias::testing::OwnDirectoryTest {};

// tshark's reading of the capture's I034/120: "SAC SIC HGT LAT LON" lines.
std::vector<std::vector<std::string>> tshark_positions() {
  const CommandResult ports =
      run_command("tshark -r " + kCapture + " -T fields -e udp.dstport 2>/dev/null | sort -u",
                  radbias::testing::Stderr::kDiscarded);
  std::string decode_as;
  std::istringstream lines(ports.out);
  for (std::string port; std::getline(lines, port);) {
    if (!port.empty()) decode_as += " -d udp.port==" + port + ",asterix";
  }
  const CommandResult run =
      run_command("tshark -r " + kCapture + decode_as +
                      " -Y asterix.034_120 -T fields -e asterix.034_010_SAC -e asterix.034_010_SIC "
                      "-e asterix.034_120_HGT -e asterix.034_120_LAT -e asterix.034_120_LON",
                  radbias::testing::Stderr::kDiscarded);
  std::vector<std::vector<std::string>> rows;
  std::istringstream out(run.out);
  for (std::string line; std::getline(out, line);) {
    std::vector<std::string> fields;
    std::istringstream words(line);
    for (std::string w; words >> w;) fields.push_back(w);
    rows.push_back(fields);
  }
  return rows;
}

TEST_F(SitePositionCli, DecodeWritesRadar6412WhereTsharkReadsIt) {
  const std::vector<std::vector<std::string>> tshark = tshark_positions();
  ASSERT_FALSE(tshark.empty()) << "tshark did not run (Debian package tshark)";
  for (const auto& row : tshark) {
    ASSERT_EQ(row.size(), 5u);
    EXPECT_EQ(std::stoi(row[0], nullptr, 0), 25);
    EXPECT_EQ(std::stoi(row[1], nullptr, 0), 12);
  }
  const CommandResult r = run_radbias("decode " + kCapture + " --out " + path("p.csv") +
                                      " --sites-out " + path("sites.yaml"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("wrote 1 radar sites from I034/120"), std::string::npos) << r.out;
  // The capture's other radars send no position: named, not invented.
  EXPECT_NE(r.out.find("radars with plots that sent no I034/120"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" 6411 (SAC 25 SIC 11)"), std::string::npos) << r.out;
  const auto sites = radbias::io::read_sites_yaml(path("sites.yaml"));
  ASSERT_TRUE(sites.ok()) << sites.error();
  ASSERT_EQ(sites->size(), 1u);
  const radbias::Radar& radar = sites->front();
  EXPECT_EQ(radar.id, 6412);
  EXPECT_NEAR(radbias::rad_to_deg(radar.site.latitude_rad), std::stod(tshark[0][3]), 1e-9);
  EXPECT_NEAR(radbias::rad_to_deg(radar.site.longitude_rad), std::stod(tshark[0][4]), 1e-9);
  EXPECT_EQ(radar.site.height_m, std::stod(tshark[0][2]));
  EXPECT_NEAR(radbias::rad_to_deg(radar.site.latitude_rad), 43.5710263, 1e-7);  // the issue's
  EXPECT_TRUE(radar.is_2d());
  EXPECT_GT(radar.noise.sigma_range_m, 0.0);
  EXPECT_NEAR(radar.scan_period_s, 4.9453125, 1e-9);  // its I034/041
}

// The sites of the capture's radars, 6412 at (lat, lon, height) or left out.
std::string sites_text(bool with_6412, double lat_deg, double lon_deg, double height_m) {
  std::ostringstream text;
  text.precision(12);
  text << "radars:\n";
  for (int id : {6411, 6412, 6413, 6414, 6601, 6604, 6605}) {
    if (id == 6412 && !with_6412) continue;
    text << "  - id: " << id << "\n    lat_deg: " << (id == 6412 ? lat_deg : 44.0 + 0.01 * (id % 7))
         << "\n    lon_deg: " << (id == 6412 ? lon_deg : 16.0)
         << "\n    height_m: " << (id == 6412 ? height_m : 500.0)
         << "\n    sigma_range_m: 70\n    sigma_azimuth_rad: 0.0012\n    scan_period_s: 5\n";
  }
  return text.str();
}

TEST_F(SitePositionCli, EstimateTakesAMissingRadarsSiteFromI034_120AndSaysSo) {
  std::ofstream(path("sites.yaml")) << sites_text(false, 0, 0, 0);
  const CommandResult r =
      run_radbias("estimate --sites " + path("sites.yaml") + " --plots " + kCapture);
  EXPECT_NE(r.out.find("radbias estimate: warning: " + kCapture +
                       ": radar 6412 (SAC 25 SIC 12) is not in the sites file: its site is "
                       "taken from I034/120 (43.5710263, 16.4060640, 780.0 m) with default "
                       "sigmas"),
            std::string::npos)
      << r.out;
  // Not refused as a radar missing from the sites file.
  EXPECT_EQ(r.out.find("radars not in the sites file"), std::string::npos) << r.out;
}

TEST_F(SitePositionCli, EstimateWarnsOfASitesFilePositionFarFromI034_120) {
  // 100 m north of the radar's own position: warned of at the default 50 m.
  const double lat_deg = 43.5710263252258 + 100.2 / 111103.87;
  std::ofstream(path("far.yaml")) << sites_text(true, lat_deg, 16.4060640335083, 780.0);
  CommandResult r = run_radbias("estimate --sites " + path("far.yaml") + " --plots " + kCapture);
  EXPECT_NE(r.out.find("radar 6412 (SAC 25 SIC 12): the sites file's position (43.5719282, "
                       "16.4060640, 780.0 m) is 100."),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find(" m (more than 50 m) from I034/120's (43.5710263, 16.4060640, 780.0 m); "
                       "the sites file's is used"),
            std::string::npos)
      << r.out;
  // Not beyond a distance of 150 m.
  r = run_radbias("estimate --sites " + path("far.yaml") + " --plots " + kCapture +
                  " --site-mismatch-m 150");
  EXPECT_EQ(r.out.find("I034/120"), std::string::npos) << r.out;
  // Nor when the sites file agrees to the item's LSB.
  std::ofstream(path("near.yaml")) << sites_text(true, 43.5710263252258, 16.4060640335083, 780.0);
  r = run_radbias("estimate --sites " + path("near.yaml") + " --plots " + kCapture);
  EXPECT_EQ(r.out.find("I034/120"), std::string::npos) << r.out;
}

}  // namespace
