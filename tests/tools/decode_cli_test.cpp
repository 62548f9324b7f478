// `radbias decode` as a user runs it: the shared capture to a plots CSV, and
// the messages for a file that is not ASTERIX or does not exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../command_runner.h"
#include "../own_directory.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

const std::string kCapture = std::string(RADBIAS_SOURCE_DIR) + "/tests/data/cat_034_048.pcap";

class DecodeCli : public radbias::testing::OwnDirectoryTest {};

TEST_F(DecodeCli, DecodesTheCaptureToPlotsCsv) {
  const std::string out = (dir_ / "plots.csv").string();
  const CommandResult r = run_radbias("decode " + kCapture + " --out " + out);
  ASSERT_EQ(r.status, 0) << r.out;
  // What was read, decoded and skipped, by reason.
  EXPECT_NE(r.out.find("pcap, 100 packets, 100 UDP datagrams"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("128 CAT048 records, 34 CAT034 records"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("without position (I048/040) 2"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("duplicates dropped 63"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 63 plots"), std::string::npos) << r.out;

  std::ifstream in(out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad", 0), 0u);
  int rows = 0;
  for (std::string line; std::getline(in, line);) ++rows;
  EXPECT_EQ(rows, 63);

  // Kept, both copies of each datagram of the two redundant networks.
  const CommandResult keep = run_radbias("decode " + kCapture + " --keep-duplicates --out " + out);
  ASSERT_EQ(keep.status, 0) << keep.out;
  EXPECT_NE(keep.out.find("wrote 126 plots"), std::string::npos) << keep.out;
}

TEST_F(DecodeCli, RefusesAFileThatIsNotAsterix) {
  const std::string bad = (dir_ / "notes.txt").string();
  std::ofstream(bad) << "time_s,radar_id\nthis is not a radar recording\n";
  const CommandResult r = run_radbias("decode " + bad + " --out " + (dir_ / "p.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out.rfind("radbias decode: " + bad + ": not ASTERIX", 0), 0u) << r.out;
  EXPECT_FALSE(fs::exists(dir_ / "p.csv"));
}

TEST_F(DecodeCli, RefusesAMissingFile) {
  const std::string missing = (dir_ / "missing.pcap").string();
  const CommandResult r = run_radbias("decode " + missing + " --out " + (dir_ / "p.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out, "radbias decode: " + missing + ": No such file or directory\n");
}

TEST_F(DecodeCli, RefusesATruncatedCapture) {
  // A pcap cut inside its file header.
  std::ifstream in(kCapture, std::ios::binary);
  std::string bytes(std::istreambuf_iterator<char>(in), {});
  const std::string cut = (dir_ / "cut.pcap").string();
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, 10);
  const CommandResult r = run_radbias("decode " + cut + " --out " + (dir_ / "p.csv").string());
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.out.rfind("radbias decode: " + cut + ": ", 0), 0u) << r.out;
}

// The offset where a pcap's last whole record ends at or before byte `cut`:
// the 24-byte file header, then records of a 16-byte header and incl_len
// bytes (little-endian, as the shared capture is written).
std::size_t whole_records_end(const std::string& bytes, std::size_t cut) {
  std::size_t at = 24;
  for (;;) {
    if (at + 16 > cut) return at;
    const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(bytes[i]); };
    const std::size_t length = byte(at + 8) | byte(at + 9) << 8 | byte(at + 10) << 16 |
                               static_cast<std::size_t>(byte(at + 11)) << 24;
    if (at + 16 + length > cut) return at;
    at += 16 + length;
  }
}

TEST_F(DecodeCli, ACaptureCutShortExitsThreeWithTheByteWhereItBreaks) {
  std::ifstream in(kCapture, std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(in), {});
  const std::size_t cut_at = bytes.size() / 2;
  const std::size_t breaks_at = whole_records_end(bytes, cut_at);
  ASSERT_LT(breaks_at, cut_at);  // the cut is inside a record
  const std::string cut = (dir_ / "cut.pcap").string();
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, cut_at);
  const std::string csv = (dir_ / "p.csv").string();
  const CommandResult r = run_radbias("decode " + cut + " --out " + csv);
  EXPECT_EQ(r.status, 3) << r.out;
  EXPECT_NE(r.out.find("radbias decode: " + cut + ": capture damaged at byte " +
                       std::to_string(breaks_at) + " (after "),
            std::string::npos)
      << r.out;
  // What precedes the damage is written.
  std::ifstream written(csv);
  std::size_t rows = 0;
  for (std::string line; std::getline(written, line);) ++rows;
  EXPECT_GT(rows, 1u);
}

TEST_F(DecodeCli, EstimateRefusesRadarsMissingFromTheSitesFileAsForACsv) {
  // The capture's radars (SAC 25) are not among the sample's sites (1, 2):
  // refused, each named with its plots, as a CSV row of such a radar is;
  // but for 6412, which sends its position (I034/120): its site is taken
  // from there, with a warning (tests/tools/site_position_cli_test.cpp).
  const std::string sites = std::string(RADBIAS_SOURCE_DIR) + "/samples/paper-two-radar/sites.yaml";
  const CommandResult r = run_radbias("estimate --sites " + sites + " --plots " + kCapture);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find("radbias estimate: " + kCapture + ": radars not in the sites file " + sites +
                       ": 6411 (SAC 25 SIC 11: 4 plots), 6413 (SAC 25 SIC 13: "),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("; add their sites to it"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("radar 6412 (SAC 25 SIC 12) is not in the sites file: its site is taken "
                       "from I034/120"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("left out"), std::string::npos) << r.out;
}

}  // namespace
