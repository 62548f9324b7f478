// `radbias decode --adsb-out` as a user runs it: a capture of plots and
// ADS-B (written by the asterix library) to the plots CSV and the ADS-B CSV;
// the note when CAT021 is there and --adsb-out is not; the shared capture,
// which has no CAT021, decoded as before.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "radbias/asterix/pcap_writer.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/plots_csv.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

constexpr double kMidnight = 1462406400.0;
const std::string kCapture = std::string(RADBIAS_SOURCE_DIR) + "/tests/data/cat_034_048.pcap";

class DecodeAdsbCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("radbias_decode_adsb_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // 30 plots of one radar and 60 ADS-B reports of two aircraft (one without
  // a geometric height or NACp), each written twice as redundant LANs do.
  std::string write_capture() {
    for (int k = 0; k < 30; ++k) {
      radbias::Plot p;
      p.time_s = kMidnight + 36000.0 + 4.0 * k;
      p.radar_id = 0x0101;
      p.target_id = 0x3C660C;
      p.measurement.range_m = 80000.0 - 900.0 * k;
      p.measurement.azimuth_rad = 1.0;
      p.measurement.elevation_rad = std::nan("");
      p.measurement.altitude_m = 10668.0;
      plots_.push_back(p);
      for (std::uint32_t address : {0x3C660Cu, 0x4CA123u}) {
        radbias::AdsbReport a;
        a.time_s = p.time_s + 0.3 + (address & 1);
        a.address = address;
        a.source_id = 0x1501;
        a.position = {0.8 + 1e-4 * k, 0.28, address & 1 ? std::nan("") : 10972.8};
        a.pressure_altitude_m = 10668.0;
        a.nacp = address & 1 ? -1 : 9;
        a.nic = 8;
        a.east_mps = -220.0;
        a.north_mps = 15.0;
        a.up_mps = 0.0;
        adsb_.push_back(a);
      }
    }
    std::vector<radbias::AdsbReport> twice;
    for (const auto& a : adsb_) {
      twice.push_back(a);
      twice.push_back(a);
    }
    std::string file = path("net.pcap");
    EXPECT_TRUE(radbias::asterix::write_asterix_pcap(file, plots_, {}, twice).ok());
    return file;
  }

  fs::path dir_;
  std::vector<radbias::Plot> plots_;
  std::vector<radbias::AdsbReport> adsb_;
};

TEST_F(DecodeAdsbCli, WritesTheAdsbReportsToTheirOwnCsv) {
  const std::string capture = write_capture();
  const CommandResult r = run_radbias("decode " + capture + " --out " + path("plots.csv") +
                                      " --adsb-out " + path("adsb.csv"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(", 120 CAT021 records"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ADS-B reports: 120 (without geometric height 60, without NACp 60); "
                       "duplicates dropped 60"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("CAT021 records not ADS-B reports: none"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 30 plots to " + path("plots.csv")), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 60 ADS-B reports to " + path("adsb.csv")), std::string::npos)
      << r.out;

  const auto plots = radbias::io::read_plots_csv(path("plots.csv"), {});
  ASSERT_TRUE(plots.ok()) << plots.error();
  EXPECT_EQ(plots->size(), plots_.size());
  const auto adsb = radbias::io::read_adsb_csv(path("adsb.csv"));
  ASSERT_TRUE(adsb.ok()) << adsb.error();
  ASSERT_EQ(adsb->size(), adsb_.size());
  for (std::size_t i = 0; i < adsb_.size(); ++i) {
    SCOPED_TRACE(i);
    const radbias::AdsbReport& in = adsb_[i];
    const radbias::AdsbReport& out = (*adsb)[i];
    EXPECT_EQ(out.address, in.address);
    EXPECT_EQ(out.source_id, in.source_id);
    EXPECT_NEAR(out.time_s, in.time_s, 0.5 / 128.0);
    EXPECT_NEAR(out.position.latitude_rad, in.position.latitude_rad, 2e-9);
    EXPECT_NEAR(out.position.longitude_rad, in.position.longitude_rad, 2e-9);
    EXPECT_EQ(std::isnan(out.position.height_m), std::isnan(in.position.height_m));
    if (!std::isnan(in.position.height_m)) {
      EXPECT_NEAR(out.position.height_m, in.position.height_m, 0.5 * 6.25 * 0.3048);
    }
    EXPECT_NEAR(out.pressure_altitude_m, in.pressure_altitude_m, 0.125 * 30.48);
    EXPECT_EQ(out.nacp, in.nacp);
    EXPECT_EQ(out.nic, in.nic);
    EXPECT_NEAR(out.east_mps, in.east_mps, 0.1);
    EXPECT_NEAR(out.north_mps, in.north_mps, 0.1);
    EXPECT_NEAR(out.up_mps, in.up_mps, 0.02);
  }
}

TEST_F(DecodeAdsbCli, WithoutAdsbOutSaysWhatWasNotWritten) {
  const std::string capture = write_capture();
  const CommandResult r = run_radbias("decode " + capture + " --out " + path("plots.csv"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("60 ADS-B reports (CAT021) not written: --adsb-out FILE writes them"),
            std::string::npos)
      << r.out;
  // --keep-duplicates keeps both copies of the ADS-B reports too.
  const CommandResult keep = run_radbias("decode " + capture + " --keep-duplicates --out " +
                                         path("plots.csv") + " --adsb-out " + path("adsb.csv"));
  ASSERT_EQ(keep.status, 0) << keep.out;
  EXPECT_NE(keep.out.find("wrote 120 ADS-B reports"), std::string::npos) << keep.out;
}

TEST_F(DecodeAdsbCli, TheSharedCaptureHasNoAdsbAndDecodesAsBefore) {
  const CommandResult r = run_radbias("decode " + kCapture + " --out " + path("plots.csv") +
                                      " --adsb-out " + path("adsb.csv"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("128 CAT048 records, 34 CAT034 records, 0 CAT021 records"),
            std::string::npos)
      << r.out;
  EXPECT_EQ(r.out.find("ADS-B reports:"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 63 plots"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 0 ADS-B reports"), std::string::npos) << r.out;
  const auto adsb = radbias::io::read_adsb_csv(path("adsb.csv"));
  ASSERT_TRUE(adsb.ok()) << adsb.error();
  EXPECT_TRUE(adsb->empty());
  // Without --adsb-out, nothing is said of ADS-B.
  const CommandResult plain = run_radbias("decode " + kCapture + " --out " + path("plots.csv"));
  EXPECT_EQ(plain.out.find("ADS-B"), std::string::npos) << plain.out;
}

TEST_F(DecodeAdsbCli, AnAdsbCsvThatCannotBeWrittenFails) {
  const std::string capture = write_capture();
  const CommandResult r = run_radbias("decode " + capture + " --out " + path("plots.csv") +
                                      " --adsb-out " + path("no/such/dir/adsb.csv"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("radbias decode: "), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(path("no/such/dir/adsb.csv")), std::string::npos) << r.out;
}

}  // namespace
