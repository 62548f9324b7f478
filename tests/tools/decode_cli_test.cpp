// `radbias decode` as a user runs it: the shared capture to a plots CSV, and
// the messages for a file that is not ASTERIX or does not exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "../command_runner.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

const std::string kCapture = std::string(RADBIAS_SOURCE_DIR) + "/tests/data/cat_034_048.pcap";

class DecodeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("radbias_decode_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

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

TEST_F(DecodeCli, EstimateReadsAnAsterixFileDirectly) {
  // The capture's radars (SAC 25) are not among the sample's sites (1, 2):
  // estimate reads the capture as ASTERIX, leaves them out and says so.
  const CommandResult r = run_radbias("estimate --sites " + std::string(RADBIAS_SOURCE_DIR) +
                                      "/samples/paper-two-radar/sites.yaml --plots " + kCapture);
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.out.find(kCapture + ": 63 plots of radars not in the sites file left out"),
            std::string::npos)
      << r.out;
}

}  // namespace
