// `radbias decode --adsb-out` as a user runs it: a capture of plots and
// ADS-B (written by the asterix library) to the plots CSV and the ADS-B CSV;
// the note when CAT021 is there and --adsb-out is not; the shared capture,
// which has no CAT021, decoded as before; CAT021 of edition 0.23 read with
// --cat021-edition 0.23 and counted as of the other edition without it; an
// unknown edition a usage error.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "../own_directory.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/pcap_writer.h"
#include "radbias/io/adsb_csv.h"
#include "radbias/io/plots_csv.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

constexpr double kMidnight = 1462406400.0;
const std::string kCapture = std::string(RADBIAS_SOURCE_DIR) + "/tests/data/cat_034_048.pcap";

class DecodeAdsbCli : public radbias::testing::OwnDirectoryTest {
 protected:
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

  std::vector<radbias::Plot> plots_;
  std::vector<radbias::AdsbReport> adsb_;
};

// 20 reports of one aircraft in CAT021 edition 0.23, one record a datagram.
std::vector<radbias::asterix::Cat021Report> write_v023_capture(const std::string& file) {
  namespace asterix = radbias::asterix;
  std::vector<asterix::Cat021Report> reports;
  auto writer = asterix::PcapWriter::open(file);
  EXPECT_TRUE(writer.ok()) << writer.error();
  for (int k = 0; k < 20; ++k) {
    asterix::Cat021Report r;
    r.edition = asterix::Cat021Edition::k0_23;
    r.source = asterix::DataSource{21, 7};
    r.descriptor = asterix::AdsbDescriptor{};  // ATP 0: a 24-bit ICAO address (2.x's code)
    r.time_of_applicability_position_s = 36000.0 + 1.5 * k;
    r.position = asterix::Wgs84Position{45.1 + 0.001 * k, 16.2 - 0.002 * k};
    r.target_address = 0x3C660C;
    r.geometric_height_ft = 35000.0 + 10.0 * k;
    r.flight_level = 340.0;
    r.quality = asterix::AdsbQuality{};
    r.quality->nucp_nic = 7;
    reports.push_back(r);
    const std::vector<std::vector<std::uint8_t>> records{asterix::encode_cat021_record(r)};
    std::vector<std::uint8_t> payload;
    asterix::append_data_blocks(21, records, payload);
    EXPECT_TRUE((*writer)->write_datagram(payload, kMidnight + 36000.0 + 1.5 * k).ok());
  }
  EXPECT_TRUE((*writer)->close().ok());
  return reports;
}

TEST_F(DecodeAdsbCli, Cat021Edition023IsReadWhenToldAndCountedWhenNot) {
  const std::string capture = path("v023.pcap");
  const auto in = write_v023_capture(capture);
  const CommandResult r = run_radbias("decode " + capture + " --out " + path("plots.csv") +
                                      " --adsb-out " + path("adsb.csv") + " --cat021-edition 0.23");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(", 20 CAT021 records (edition 0.23)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ADS-B reports: 20 (without geometric height 0, without NACp 20)"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("skipped records: none"), std::string::npos) << r.out;
  const auto adsb = radbias::io::read_adsb_csv(path("adsb.csv"));
  ASSERT_TRUE(adsb.ok()) << adsb.error();
  ASSERT_EQ(adsb->size(), in.size());
  const double lsb_rad = 180.0 / 8388608.0 * M_PI / 180.0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    SCOPED_TRACE(k);
    const radbias::AdsbReport& out = (*adsb)[k];
    EXPECT_EQ(out.address, 0x3C660Cu);
    EXPECT_EQ(out.source_id, 21 * 256 + 7);
    EXPECT_NEAR(out.time_s, kMidnight + *in[k].time_of_applicability_position_s, 0.5 / 128.0);
    EXPECT_NEAR(out.position.latitude_rad, in[k].position->latitude_deg * M_PI / 180.0,
                0.5 * lsb_rad);
    EXPECT_NEAR(out.position.longitude_rad, in[k].position->longitude_deg * M_PI / 180.0,
                0.5 * lsb_rad);
    EXPECT_NEAR(out.position.height_m, *in[k].geometric_height_ft * 0.3048, 0.5 * 6.25 * 0.3048);
    EXPECT_NEAR(out.pressure_altitude_m, 340.0 * 30.48, 1e-9);
    EXPECT_EQ(out.nacp, -1);  // 0.23 has no NACp
    EXPECT_EQ(out.nic, -1);   // and its figure of merit is a NUCp
  }
  // Read as 2.x (the default), its records are refused and counted as of
  // the other edition.
  const CommandResult as_two = run_radbias("decode " + capture + " --out " + path("plots.csv") +
                                           " --adsb-out " + path("adsb.csv"));
  ASSERT_EQ(as_two.status, 0) << as_two.out;
  EXPECT_NE(as_two.out.find(", 0 CAT021 records (edition 2.x)"), std::string::npos) << as_two.out;
  EXPECT_NE(as_two.out.find("skipped records: CAT021 of the other edition (--cat021-edition) 20"),
            std::string::npos)
      << as_two.out;
}

TEST_F(DecodeAdsbCli, AnUnknownCat021EditionIsAUsageError) {
  for (const std::string& command :
       {"decode " + kCapture + " --out " + path("plots.csv") + " --cat021-edition 0.26",
        "estimate --sites " + path("sites.yaml") + " --plots " + kCapture +
            " --cat021-edition 0.26"}) {
    const CommandResult r = run_radbias(command);
    EXPECT_EQ(r.status, 2) << command << "\n" << r.out;
    EXPECT_NE(r.out.find("the CAT021 edition must be 2.1 ... 2.6 (or 2) or 0.23 (got '0.26')"),
              std::string::npos)
        << command << "\n"
        << r.out;
  }
}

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
