// The ADS-B CSV (interfaces.md section 4): a good file read with its empty
// fields as unknowns, a round trip, and every kind of bad row refused with
// "FILE:LINE: reason".
#include "radbias/io/adsb_csv.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../own_directory.h"
#include "fails_at.h"
#include "radbias/geodesy.h"

namespace radbias::io {
namespace {

namespace fs = std::filesystem;

constexpr char kHeader[] =
    "time_s,address,source_id,lat_deg,lon_deg,height_m,pressure_altitude_m,nacp,nic,east_mps,"
    "north_mps,up_mps";
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using radbias::testing::fails_at;

class AdsbCsvTest : public radbias::testing::OwnDirectoryTest {};

TEST_F(AdsbCsvTest, ReadsAGoodFileWithEmptyFieldsAsUnknown) {
  const std::string file =
      write("adsb.csv",
            std::string(kHeader) +
                ",extra\r\n"
                "1462433354.5,3958284,6401,45.5,-22.25,10668.5,10668,9,8,-231.5,0.25,-10.16,x\r\n"
                "\n"
                "1462433354.5, 16777215 ,0,-90,180,,,,,,,\n"
                "1462433355,0,65535,90,-180,-45.72,-30.48,0,11,1,2,3\n");
  const auto read = read_adsb_csv(file);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 3u);
  const AdsbReport& a = (*read)[0];
  EXPECT_EQ(a.time_s, 1462433354.5);
  EXPECT_EQ(a.address, 0x3C660Cu);
  EXPECT_EQ(a.source_id, 0x1901);
  EXPECT_DOUBLE_EQ(rad_to_deg(a.position.latitude_rad), 45.5);
  EXPECT_DOUBLE_EQ(rad_to_deg(a.position.longitude_rad), -22.25);
  EXPECT_EQ(a.position.height_m, 10668.5);
  EXPECT_EQ(a.pressure_altitude_m, 10668.0);
  EXPECT_EQ(a.nacp, 9);
  EXPECT_EQ(a.nic, 8);
  EXPECT_EQ(a.east_mps, -231.5);
  EXPECT_EQ(a.north_mps, 0.25);
  EXPECT_EQ(a.up_mps, -10.16);
  const AdsbReport& b = (*read)[1];
  EXPECT_EQ(b.address, 0xFFFFFFu);
  EXPECT_TRUE(std::isnan(b.position.height_m));
  EXPECT_TRUE(std::isnan(b.pressure_altitude_m));
  EXPECT_EQ(b.nacp, -1);
  EXPECT_EQ(b.nic, -1);
  EXPECT_TRUE(std::isnan(b.east_mps) && std::isnan(b.north_mps) && std::isnan(b.up_mps));
  EXPECT_EQ((*read)[2].source_id, 65535);
}

TEST_F(AdsbCsvTest, RoundTrip) {
  std::vector<AdsbReport> reports(2);
  reports[0].time_s = 1462433354.6015625;
  reports[0].address = 0xABCDEF;
  reports[0].source_id = 0x1915;
  reports[0].position = {deg_to_rad(45.123456789), deg_to_rad(-179.5), 10972.8};
  reports[0].pressure_altitude_m = 10668.0;
  reports[0].nacp = 10;
  reports[0].nic = 7;
  reports[0].east_mps = -150.3;
  reports[0].north_mps = 180.7;
  reports[0].up_mps = 0.0;
  reports[1] = reports[0];
  reports[1].time_s += 0.5;
  reports[1].position.height_m = kNaN;
  reports[1].nacp = -1;
  reports[1].nic = -1;
  reports[1].east_mps = reports[1].north_mps = reports[1].up_mps = kNaN;
  const std::string file = path("adsb.csv");
  ASSERT_TRUE(write_adsb_csv(file, reports).ok());
  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, kHeader);
  const auto read = read_adsb_csv(file);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE(i);
    const AdsbReport& r = (*read)[i];
    EXPECT_EQ(r.time_s, reports[i].time_s);
    EXPECT_EQ(r.address, reports[i].address);
    EXPECT_EQ(r.source_id, reports[i].source_id);
    // Degrees on file: within an ulp or two of the radians.
    EXPECT_NEAR(r.position.latitude_rad, reports[i].position.latitude_rad, 1e-15);
    EXPECT_NEAR(r.position.longitude_rad, reports[i].position.longitude_rad, 1e-15);
    EXPECT_EQ(std::isnan(r.position.height_m), std::isnan(reports[i].position.height_m));
    EXPECT_EQ(r.nacp, reports[i].nacp);
    EXPECT_EQ(r.nic, reports[i].nic);
    EXPECT_EQ(std::isnan(r.east_mps), std::isnan(reports[i].east_mps));
  }
  EXPECT_EQ((*read)[0].position.height_m, 10972.8);
  EXPECT_EQ((*read)[0].east_mps, -150.3);
  EXPECT_EQ((*read)[0].up_mps, 0.0);
}

TEST_F(AdsbCsvTest, BadHeadersAndFiles) {
  const std::string renamed = write("adsb.csv", "time_s,addr,source_id\n");
  EXPECT_TRUE(fails_at(read_adsb_csv(renamed), renamed, 1,
                       "expected the header 'time_s,address,source_id,lat_deg,lon_deg,"));
  EXPECT_TRUE(
      fails_at(read_adsb_csv(renamed), renamed, 1, "column 2 is 'addr', expected 'address'"));
  // A plots CSV given as ADS-B.
  const std::string plots =
      write("plots.csv", "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad\n");
  EXPECT_TRUE(
      fails_at(read_adsb_csv(plots), plots, 1, "column 2 is 'radar_id', expected 'address'"));
  const std::string empty = write("empty.csv", "");
  EXPECT_EQ(read_adsb_csv(empty).error(),
            empty + ": empty file, expected the header '" + std::string(kHeader) + "'");
  EXPECT_EQ(read_adsb_csv(path("missing.csv")).error(), path("missing.csv") + ": cannot open file");
  const auto only_header = read_adsb_csv(write("header.csv", std::string(kHeader) + "\n"));
  ASSERT_TRUE(only_header.ok());
  EXPECT_TRUE(only_header->empty());
}

struct BadRow {
  const char* name;
  const char* row;  // line 3, after the header and a good row
  const char* reason;
};

void PrintTo(const BadRow& bad, std::ostream* os) { *os << bad.name; }

class AdsbCsvBadRowTest : public AdsbCsvTest, public ::testing::WithParamInterface<BadRow> {};

TEST_P(AdsbCsvBadRowTest, FailsWithFileLineAndReason) {
  const BadRow& bad = GetParam();
  const std::string file =
      write("adsb.csv", std::string(kHeader) + "\n10,1,1,45,16,1000,,9,8,1,2,3\n" + bad.row +
                            "\n20,1,1,45,16,1000,,9,8,1,2,3\n");
  EXPECT_TRUE(fails_at(read_adsb_csv(file), file, 3, bad.reason));
}

INSTANTIATE_TEST_SUITE_P(
    Rows, AdsbCsvBadRowTest,
    ::testing::Values(
        BadRow{"TooFewFields", "11,1,1,45,16,1000,,9,8,1,2", "expected at least 12 fields, got 11"},
        BadRow{"TimeNotANumber", "noon,1,1,45,16,,,,,,,", "time_s is not a number (noon)"},
        BadRow{"TimeEmpty", ",1,1,45,16,,,,,,,", "time_s is not a number ()"},
        BadRow{"DecreasingTime", "9.5,1,1,45,16,,,,,,,", "time_s decreases (9.5 after 10)"},
        BadRow{"AddressTooLarge", "11,16777216,1,45,16,,,,,,,",
               "address must be an integer in 0..16777215 (16777216)"},
        BadRow{"AddressNegative", "11,-1,1,45,16,,,,,,,",
               "address must be an integer in 0..16777215 (-1)"},
        BadRow{"AddressHex", "11,0x3c660c,1,45,16,,,,,,,", "address is not an integer (0x3c660c)"},
        BadRow{"SourceTooLarge", "11,1,65536,45,16,,,,,,,",
               "source_id must be an integer in 0..65535 (65536)"},
        BadRow{"LatitudeEmpty", "11,1,1,,16,,,,,,,", "lat_deg is not a number ()"},
        BadRow{"LatitudeBeyondThePole", "11,1,1,90.5,16,,,,,,,",
               "lat_deg is outside [-90, 90] (90.5)"},
        BadRow{"LongitudeBeyond180", "11,1,1,45,-180.1,,,,,,,",
               "lon_deg is outside [-180, 180] (-180.1)"},
        BadRow{"HeightNan", "11,1,1,45,16,nan,,,,,,", "height_m is not a finite number (nan)"},
        BadRow{"PressureAltitudeGarbage", "11,1,1,45,16,,FL350,,,,,",
               "pressure_altitude_m is not a number (FL350)"},
        BadRow{"NacpTooLarge", "11,1,1,45,16,,,12,,,,", "nacp must be an integer in 0..11 (12)"},
        BadRow{"NacpMinusOne", "11,1,1,45,16,,,-1,,,,", "nacp must be an integer in 0..11 (-1)"},
        BadRow{"NicFraction", "11,1,1,45,16,,,,7.5,,,", "nic is not an integer (7.5)"},
        BadRow{"EastInf", "11,1,1,45,16,,,,,inf,,", "east_mps is not a finite number (inf)"},
        BadRow{"UpOverflow", "11,1,1,45,16,,,,,,,1e999", "up_mps is out of range (1e999)"},
        BadRow{"TimeBeyondAnyClock", "1.7e305,1,1,45,16,,,,,,,",
               "time_s is beyond 1e12 s of its epoch (1.7e305)"}),
    [](const ::testing::TestParamInfo<BadRow>& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace radbias::io
