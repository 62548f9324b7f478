// Readers and writers of the project's files (interfaces.md section 2): round
// trips are bit-exact and every kind of bad input fails with "FILE:LINE: reason".
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include "../own_directory.h"
#include "fails_at.h"
#include "radbias/geodesy.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/io/text_file.h"
#include "radbias/io/truth_json.h"

namespace radbias::io {
namespace {

namespace fs = std::filesystem;

constexpr char kHeader[] = "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad";

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

std::string read_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

// Replaces the first occurrence of `from` in `text`; fails the test if absent
// so that a typo in a case cannot turn it into a test of the good file.
std::string replace_first(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "test setup: '" << from << "' not in the file";
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

using radbias::testing::fails_at;

// Each test gets its own directory, so tests may run in parallel (ctest -j).
class IoFilesTest : public radbias::testing::OwnDirectoryTest {};

Radar make_radar(std::uint16_t id, double lat_deg, double lon_deg) {
  Radar radar;
  radar.id = id;
  radar.site.latitude_rad = deg_to_rad(lat_deg);
  radar.site.longitude_rad = deg_to_rad(lon_deg);
  radar.site.height_m = 100.0;
  radar.noise = {100.0, 0.0087, 0.0087};
  radar.scan_period_s = 2.0;
  return radar;
}

// ---------------------------------------------------------------------------
// Plots CSV
// ---------------------------------------------------------------------------

using PlotsCsvTest = IoFilesTest;

TEST_F(PlotsCsvTest, RoundTripIsBitIdentical) {
  std::vector<Plot> plots;
  // Values whose decimal forms are long or awkward: a writer with too few
  // digits, or a locale-dependent one, changes at least one of them.
  const double times_s[] = {0.0, 0.1 + 0.2, 1.0 / 3.0, 1.7e9 + 0.123456789, 1.7e9 + 0.123456789};
  const double ranges_m[] = {0.0, 12345.678901234567, std::nextafter(1e5, 2e5), 4.9e-324, 3e5};
  const double elevations_rad[] = {-0.0, kPi / 2.0, -kPi / 2.0, 1e-300, 0.0123456789012345};
  const double azimuths_rad[] = {0.0, std::nextafter(2.0 * kPi, 0.0), kPi, 1e-17, 6.0};
  const std::uint16_t radar_ids[] = {1, 65535, 2, 258, 1};
  const std::uint32_t target_ids[] = {0, 4294967295u, 7, 123456, 0};
  for (int i = 0; i < 5; ++i) {
    Plot plot;
    plot.time_s = times_s[i];
    plot.radar_id = radar_ids[i];
    plot.target_id = target_ids[i];
    plot.measurement = {ranges_m[i], elevations_rad[i], azimuths_rad[i]};
    plots.push_back(plot);
  }
  const std::string file_path = path("plots.csv");
  const Result<bool> written = write_plots_csv(file_path, plots);
  ASSERT_TRUE(written.ok()) << written.error();
  EXPECT_EQ(read_file(file_path).rfind(std::string(kHeader) + "\n", 0), 0u);
  EXPECT_FALSE(fs::exists(file_path + ".tmp"));

  const Result<std::vector<Plot>> read = read_plots_csv(file_path, {});
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), plots.size());
  for (std::size_t i = 0; i < plots.size(); ++i) {
    SCOPED_TRACE("plot " + std::to_string(i));
    const Plot& expected = plots[i];
    const Plot& actual = (*read)[i];
    EXPECT_TRUE(same_bits(actual.time_s, expected.time_s));
    EXPECT_EQ(actual.radar_id, expected.radar_id);
    EXPECT_EQ(actual.target_id, expected.target_id);
    EXPECT_TRUE(same_bits(actual.measurement.range_m, expected.measurement.range_m));
    EXPECT_TRUE(same_bits(actual.measurement.elevation_rad, expected.measurement.elevation_rad));
    EXPECT_TRUE(same_bits(actual.measurement.azimuth_rad, expected.measurement.azimuth_rad));
  }
}

TEST_F(PlotsCsvTest, ReadsValuesWithCrlfBlankLinesSpacesAndExtraColumns) {
  const std::string file_path =
      write("plots.csv", std::string(kHeader) + ",altitude_m,comment\r\n" +
                             "\r\n"
                             "1.5,1,42,1000.25,0.01,3.0,9000,first\r\n"
                             "\n"
                             " 2.5 , 2 , 0 , 2000 , -0.02 , 0 \r\n");
  const Result<std::vector<Plot>> read =
      read_plots_csv(file_path, {make_radar(1, 45, 16), make_radar(2, 45, 17)});
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[0].time_s, 1.5);
  EXPECT_EQ((*read)[0].radar_id, 1);
  EXPECT_EQ((*read)[0].target_id, 42u);
  EXPECT_EQ((*read)[0].measurement.range_m, 1000.25);
  EXPECT_EQ((*read)[0].measurement.elevation_rad, 0.01);
  EXPECT_EQ((*read)[0].measurement.azimuth_rad, 3.0);
  EXPECT_EQ((*read)[1].time_s, 2.5);
  EXPECT_EQ((*read)[1].radar_id, 2);
  EXPECT_EQ((*read)[1].target_id, 0u);
  EXPECT_EQ((*read)[1].measurement.range_m, 2000.0);
  EXPECT_EQ((*read)[1].measurement.elevation_rad, -0.02);
  EXPECT_EQ((*read)[1].measurement.azimuth_rad, 0.0);
}

// A 2D radar's plot: no elevation (an empty field), its Mode C height in
// altitude_m, which is empty where the plot has none.
TEST_F(PlotsCsvTest, TwoDimensionalPlotsRoundTripWithEmptyFieldsForNone) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::vector<Plot> plots(3);
  plots[0].measurement = {150000.25, kNaN, 1.0, 9144.0};
  plots[1].measurement = {160000.0, kNaN, 1.1, kNaN};
  plots[2].measurement = {1000.0, 0.01, 2.0, 1.0 / 3.0};
  for (int i = 0; i < 3; ++i) {
    plots[i].time_s = 1.7e9 + i;
    plots[i].radar_id = i == 2 ? 2 : 1;
    plots[i].target_id = 0x4840d6;
  }
  const std::string file_path = path("plots.csv");
  ASSERT_TRUE(write_plots_csv(file_path, plots).ok());
  const std::string text = read_file(file_path);
  EXPECT_EQ(text.rfind(std::string(kHeader) + ",altitude_m\n", 0), 0u) << text;
  EXPECT_NE(text.find(",150000.25,,1,9144\n"), std::string::npos) << text;
  EXPECT_NE(text.find(",160000,,1.1,\n"), std::string::npos) << text;
  Radar two_d = make_radar(1, 45, 16);
  two_d.noise.sigma_elevation_rad = kNaN;
  const Result<std::vector<Plot>> read = read_plots_csv(file_path, {two_d, make_radar(2, 45, 17)});
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 3u);
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("plot " + std::to_string(i));
    const Polar& expected = plots[i].measurement;
    const Polar& actual = (*read)[i].measurement;
    EXPECT_TRUE(same_bits(actual.range_m, expected.range_m));
    EXPECT_EQ(std::isnan(actual.elevation_rad), std::isnan(expected.elevation_rad));
    if (!std::isnan(expected.elevation_rad)) {
      EXPECT_EQ(actual.elevation_rad, expected.elevation_rad);
    }
    EXPECT_EQ(std::isnan(actual.altitude_m), std::isnan(expected.altitude_m));
    if (!std::isnan(expected.altitude_m)) {
      EXPECT_TRUE(same_bits(actual.altitude_m, expected.altitude_m));
    }
  }
  // Radar 2 is 3D: its plots need their elevation.
  const std::string bad =
      write("bad.csv", std::string(kHeader) + ",altitude_m\n1,2,7,1000,,0.2,9000\n");
  EXPECT_TRUE(fails_at(read_plots_csv(bad, {two_d, make_radar(2, 45, 17)}), bad, 2,
                       "elevation_rad is empty, but radar 2 is 3D"));
  const std::string nan_altitude =
      write("nan.csv", std::string(kHeader) + ",altitude_m\n1,1,7,1000,,0.2,nan\n");
  EXPECT_TRUE(fails_at(read_plots_csv(nan_altitude, {two_d}), nan_altitude, 2,
                       "altitude_m is not a finite number (nan)"));
}

TEST_F(PlotsCsvTest, HeaderWithoutRowsIsAnEmptyRecording) {
  const Result<std::vector<Plot>> read =
      read_plots_csv(write("plots.csv", std::string(kHeader) + "\n"), {});
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_TRUE(read->empty());
}

TEST_F(PlotsCsvTest, EqualTimesAreAccepted) {
  const Result<std::vector<Plot>> read = read_plots_csv(
      write("plots.csv", std::string(kHeader) + "\n1,1,1,10,0,0\n1,2,1,10,0,0\n"), {});
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->size(), 2u);
}

// Files of a MiB and more are read into huge pages (core/io/src/csv_fields.h):
// the same rows as the parse of the same text, at sizes either side of that
// threshold (4 KB, 1.05 MB) and past one 2 MiB page (2.1 MB).
TEST_F(PlotsCsvTest, LargeFilesReadAsTheirText) {
  for (const int rows : {100, 30000, 60000}) {
    SCOPED_TRACE(std::to_string(rows) + " rows");
    std::string text = std::string(kHeader) + "\n";
    for (int k = 0; k < rows; ++k) {
      text += std::to_string(k) + ".25," + std::to_string(1 + k % 3) + "," +
              std::to_string(k % 17) + "," + std::to_string(10000 + k) + ".5,0.01," +
              std::to_string((k % 600) / 100.0) + "\n";
    }
    const Result<std::vector<Plot>> read = read_plots_csv(write("plots.csv", text), {});
    const Result<std::vector<Plot>> parsed = parse_plots_csv(text, "plots.csv", {});
    ASSERT_TRUE(read.ok()) << read.error();
    ASSERT_TRUE(parsed.ok()) << parsed.error();
    ASSERT_EQ(read->size(), static_cast<std::size_t>(rows));
    ASSERT_EQ(parsed->size(), read->size());
    for (std::size_t i = 0; i < read->size(); ++i) {
      ASSERT_TRUE(same_bits((*read)[i].time_s, (*parsed)[i].time_s)) << i;
      ASSERT_TRUE(same_bits((*read)[i].measurement.range_m, (*parsed)[i].measurement.range_m));
      ASSERT_TRUE(
          same_bits((*read)[i].measurement.azimuth_rad, (*parsed)[i].measurement.azimuth_rad));
    }
    EXPECT_EQ(read->back().time_s, rows - 1 + 0.25);
  }
}

TEST_F(PlotsCsvTest, MissingFileIsNamed) {
  const std::string file_path = path("absent.csv");
  const Result<std::vector<Plot>> read = read_plots_csv(file_path, {});
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error(), file_path + ": cannot open file");
}

TEST_F(PlotsCsvTest, EmptyFileFails) {
  const std::string file_path = write("plots.csv", "");
  const Result<std::vector<Plot>> read = read_plots_csv(file_path, {});
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error().rfind(file_path + ": empty file", 0), 0u) << read.error();
}

TEST_F(PlotsCsvTest, BadHeadersFailAtLineOne) {
  const std::string bad_headers[] = {
      "time,radar_id,target_id,range_m,elevation_rad,azimuth_rad",        // renamed column
      "radar_id,time_s,target_id,range_m,elevation_rad,azimuth_rad",      // reordered
      "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_radians",  // not a whole column
      "time_s,radar_id,target_id,range_m,elevation_rad",                  // a column short
      "1.0,1,1,1000,0,0",                                                 // no header at all
      "",                                                                 // blank first line
  };
  for (const std::string& header : bad_headers) {
    SCOPED_TRACE(header);
    const std::string file_path = write("plots.csv", header + "\n1.0,1,1,1000,0,0\n");
    EXPECT_TRUE(fails_at(read_plots_csv(file_path, {}), file_path, 1, "expected the header"));
  }
  // The message names the first column that differs.
  const std::string renamed =
      write("plots.csv", "time_s,radar,target_id,range_m,elevation_rad,azimuth_rad\n");
  EXPECT_TRUE(fails_at(read_plots_csv(renamed, {}), renamed, 1,
                       "column 2 is 'radar', expected 'radar_id'"));
  const std::string short_header = write("plots.csv", "time_s,radar_id,target_id,range_m\n");
  EXPECT_TRUE(fails_at(read_plots_csv(short_header, {}), short_header, 1,
                       "column 5 is missing, expected 'elevation_rad'"));
}

struct BadRow {
  const char* name;
  const char* row;  // follows the header and "1.0,1,7,1000,0.1,0.2" (lines 1-2)
  const char* reason;
};

void PrintTo(const BadRow& bad, std::ostream* os) { *os << bad.name; }

class PlotsCsvBadRowTest : public IoFilesTest, public ::testing::WithParamInterface<BadRow> {};

TEST_P(PlotsCsvBadRowTest, FailsWithFileLineAndReason) {
  const BadRow& bad = GetParam();
  const std::string file_path = write(
      "plots.csv", std::string(kHeader) + "\n1.0,1,7,1000,0.1,0.2\n" + bad.row + "\n2,1,7,1,0,0\n");
  const std::vector<Radar> known = {make_radar(1, 45, 16), make_radar(2, 45, 17)};
  EXPECT_TRUE(fails_at(read_plots_csv(file_path, known), file_path, 3, bad.reason));
}

INSTANTIATE_TEST_SUITE_P(
    Rows, PlotsCsvBadRowTest,
    ::testing::Values(
        BadRow{"TooFewFields", "1.5,1,7,1000,0.1", "expected at least 6 fields, got 5"},
        BadRow{"WhitespaceOnly", "   ", "expected at least 6 fields, got 1"},
        BadRow{"EmptyField", "1.5,1,7,,0.1,0.2", "range_m is not a number ()"},
        BadRow{"TrailingGarbage", "1.5,1,7,1000x,0.1,0.2", "range_m is not a number (1000x)"},
        BadRow{"TwoNumbersInAField", "1.5,1,7,1000 5,0.1,0.2", "range_m is not a number (1000 5)"},
        BadRow{"TimeNotANumber", "noon,1,7,1000,0.1,0.2", "time_s is not a number (noon)"},
        BadRow{"Nan", "1.5,1,7,1000,nan,0.2", "elevation_rad is not a finite number (nan)"},
        BadRow{"Inf", "1.5,1,7,inf,0.1,0.2", "range_m is not a finite number (inf)"},
        BadRow{"NegativeInf", "1.5,1,7,1000,0.1,-inf", "azimuth_rad is not a finite number (-inf)"},
        BadRow{"Overflow", "1e999,1,7,1000,0.1,0.2", "time_s is out of range (1e999)"},
        BadRow{"TimeBeyondAnyClock", "-2e12,1,7,1000,0.1,0.2",
               "time_s is beyond 1e12 s of its epoch (-2e12)"},
        BadRow{"NegativeRange", "1.5,1,7,-3.5,0.1,0.2", "range_m is negative (-3.5)"},
        BadRow{"AzimuthTwoPi", "1.5,1,7,1000,0.1,6.283185307179586",
               "azimuth_rad is outside [0, 2 pi) (6.283185307179586)"},
        BadRow{"AzimuthNegative", "1.5,1,7,1000,0.1,-0.1",
               "azimuth_rad is outside [0, 2 pi) (-0.1)"},
        BadRow{"ElevationAboveZenith", "1.5,1,7,1000,1.6,0.2",
               "elevation_rad is outside [-pi/2, pi/2] (1.6)"},
        BadRow{"ElevationBelowNadir", "1.5,1,7,1000,-1.6,0.2",
               "elevation_rad is outside [-pi/2, pi/2] (-1.6)"},
        BadRow{"DecreasingTime", "0.5,1,7,1000,0.1,0.2", "time_s decreases (0.5 after 1.0)"},
        BadRow{"RadarIdZero", "1.5,0,7,1000,0.1,0.2",
               "radar_id must be an integer in 1..65535 (0)"},
        BadRow{"RadarIdTooLarge", "1.5,70000,7,1000,0.1,0.2",
               "radar_id must be an integer in 1..65535 (70000)"},
        BadRow{"RadarIdFraction", "1.5,1.5,7,1000,0.1,0.2", "radar_id is not an integer (1.5)"},
        BadRow{"TargetIdNegative", "1.5,1,-1,1000,0.1,0.2",
               "target_id must be an integer in 0..4294967295 (-1)"},
        BadRow{"TargetIdTooLarge", "1.5,1,4294967296,1000,0.1,0.2",
               "target_id must be an integer in 0..4294967295 (4294967296)"},
        BadRow{"UnknownRadar", "1.5,3,7,1000,0.1,0.2", "radar_id is not a known radar (3)"}),
    [](const ::testing::TestParamInfo<BadRow>& info) { return std::string(info.param.name); });

TEST_F(PlotsCsvTest, LineNumbersCountBlankLinesAndCrlf) {
  const std::string file_path = write("plots.csv", std::string(kHeader) +
                                                       "\r\n"
                                                       "1,1,1,10,0,0\r\n"
                                                       "\r\n"
                                                       "\r\n"
                                                       "2,1,1,-10,0,0\r\n");
  EXPECT_TRUE(fails_at(read_plots_csv(file_path, {}), file_path, 5, "range_m is negative (-10)"));
}

TEST_F(PlotsCsvTest, AnyRadarIdIsAcceptedWithoutKnownRadars) {
  const Result<std::vector<Plot>> read =
      read_plots_csv(write("plots.csv", std::string(kHeader) + "\n1,999,1,10,0,0\n"), {});
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ((*read)[0].radar_id, 999);
}

TEST_F(PlotsCsvTest, WriteToMissingDirectoryFails) {
  const std::string file_path = path("no/such/dir/plots.csv");
  const Result<bool> written = write_plots_csv(file_path, {});
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().rfind(file_path + ": cannot write file", 0), 0u) << written.error();
}

// ---------------------------------------------------------------------------
// Sites YAML
// ---------------------------------------------------------------------------

// Line numbers are in the comments; the bad-input cases below rely on them.
constexpr char kSites[] =
    "radars:\n"                          // 1
    "  - id: 1\n"                        // 2
    "    name: north\n"                  // 3
    "    lat_deg: 45.0\n"                // 4
    "    lon_deg: 16.0\n"                // 5
    "    height_m: 100.0\n"              // 6
    "    sigma_range_m: 100.0\n"         // 7
    "    sigma_elevation_rad: 0.0087\n"  // 8
    "    sigma_azimuth_rad: 0.0087\n"    // 9
    "    scan_period_s: 2.0\n"           // 10
    "  - id: 2\n"                        // 11
    "    lat_deg: -33.5\n"               // 12
    "    lon_deg: 200.25\n"              // 13
    "    height_m: -20.5\n"              // 14
    "    sigma_range_m: 50.0\n"          // 15
    "    sigma_elevation_rad: 0.001\n"   // 16
    "    sigma_azimuth_rad: 0.002\n"     // 17
    "    scan_period_s: 4.8\n";          // 18

using SitesYamlTest = IoFilesTest;

TEST_F(SitesYamlTest, ReadsTheDocumentedSchema) {
  const Result<std::vector<Radar>> read = read_sites_yaml(write("sites.yaml", kSites));
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 2u);
  const Radar& north = (*read)[0];
  EXPECT_EQ(north.id, 1);
  EXPECT_EQ(north.name, "north");
  EXPECT_EQ(north.site.latitude_rad, deg_to_rad(45.0));
  EXPECT_EQ(north.site.longitude_rad, deg_to_rad(16.0));
  EXPECT_EQ(north.site.height_m, 100.0);
  EXPECT_EQ(north.noise.sigma_range_m, 100.0);
  EXPECT_EQ(north.noise.sigma_elevation_rad, 0.0087);
  EXPECT_EQ(north.noise.sigma_azimuth_rad, 0.0087);
  EXPECT_EQ(north.scan_period_s, 2.0);
  const Radar& second = (*read)[1];
  EXPECT_EQ(second.id, 2);
  EXPECT_EQ(second.name, "");
  EXPECT_EQ(second.site.latitude_rad, deg_to_rad(-33.5));
  // Longitudes east of 180 are kept as written, not wrapped.
  EXPECT_EQ(second.site.longitude_rad, deg_to_rad(200.25));
  EXPECT_EQ(second.site.height_m, -20.5);
  EXPECT_EQ(second.noise.sigma_range_m, 50.0);
  EXPECT_EQ(second.noise.sigma_elevation_rad, 0.001);
  EXPECT_EQ(second.noise.sigma_azimuth_rad, 0.002);
  EXPECT_EQ(second.scan_period_s, 4.8);
}

void expect_same_radar(const Radar& actual, const Radar& expected) {
  EXPECT_EQ(actual.id, expected.id);
  EXPECT_EQ(actual.name, expected.name);
  EXPECT_TRUE(same_bits(actual.site.latitude_rad, expected.site.latitude_rad));
  EXPECT_TRUE(same_bits(actual.site.longitude_rad, expected.site.longitude_rad));
  EXPECT_TRUE(same_bits(actual.site.height_m, expected.site.height_m));
  EXPECT_TRUE(same_bits(actual.noise.sigma_range_m, expected.noise.sigma_range_m));
  EXPECT_TRUE(same_bits(actual.noise.sigma_elevation_rad, expected.noise.sigma_elevation_rad));
  EXPECT_TRUE(same_bits(actual.noise.sigma_azimuth_rad, expected.noise.sigma_azimuth_rad));
  EXPECT_TRUE(same_bits(actual.scan_period_s, expected.scan_period_s));
}

TEST_F(SitesYamlTest, APlotsCsvPassedAsSitesIsNamedInAShortMessage) {
  std::string csv = "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad\n";
  for (int k = 0; k < 2000; ++k) csv += "0.5,1,101,150000.0,0.02,1.5\n";
  const Result<std::vector<Radar>> read = read_sites_yaml(write("plots.csv", csv));
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find("expected a mapping with a 'radars' list"), std::string::npos)
      << read.error();
  EXPECT_NE(read.error().find("time_s,radar_id"), std::string::npos) << read.error();
  EXPECT_LT(read.error().size(), 300u) << read.error();
}

TEST_F(SitesYamlTest, RoundTripIsBitIdentical) {
  // rad_to_deg(deg_to_rad(45.4)) is 45.39999999999999, (16.7) 16.699999999999996.
  std::vector<Radar> radars = {make_radar(1, 45.4, 16.7), make_radar(258, -90.0, -180.0),
                               make_radar(65535, 1.0 / 3.0, 359.99999999999994)};
  radars[0].name = "north";
  // Characters that would change the meaning of a plain YAML scalar.
  radars[1].name = "south: \"B\" #2 \\ \t";
  radars[2].site.height_m = 0.1 + 0.2;
  radars[2].noise = {1.0 / 3.0, 1e-9, std::nextafter(0.0087, 1.0)};
  radars[2].scan_period_s = 4.7999999999999998;

  const std::string file_path = path("sites.yaml");
  const Result<bool> written = write_sites_yaml(file_path, radars);
  ASSERT_TRUE(written.ok()) << written.error();
  const Result<std::vector<Radar>> read = read_sites_yaml(file_path);
  ASSERT_TRUE(read.ok()) << read.error() << "\n" << read_file(file_path);
  ASSERT_EQ(read->size(), radars.size());
  for (std::size_t i = 0; i < radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(i));
    expect_same_radar((*read)[i], radars[i]);
  }
  // Degrees are written in their shortest form, not as rad_to_deg gives them.
  const std::string text = read_file(file_path);
  EXPECT_NE(text.find("lat_deg: 45.4\n"), std::string::npos) << text;
  EXPECT_NE(text.find("lon_deg: 16.7\n"), std::string::npos) << text;
  EXPECT_NE(text.find("lat_deg: -90.0\n"), std::string::npos) << text;
}

TEST_F(SitesYamlTest, ReadWriteReadIsBitIdentical) {
  const Result<std::vector<Radar>> first = read_sites_yaml(write("sites.yaml", kSites));
  ASSERT_TRUE(first.ok()) << first.error();
  const std::string copy_path = path("copy.yaml");
  ASSERT_TRUE(write_sites_yaml(copy_path, *first).ok());
  const Result<std::vector<Radar>> second = read_sites_yaml(copy_path);
  ASSERT_TRUE(second.ok()) << second.error();
  ASSERT_EQ(second->size(), first->size());
  for (std::size_t i = 0; i < first->size(); ++i) expect_same_radar((*second)[i], (*first)[i]);
}

TEST_F(SitesYamlTest, ARadarWithoutSigmaElevationIs2dAndRoundTrips) {
  const std::string file_path = write("sites.yaml",
                                      "radars:\n"
                                      "  - {id: 258, lat_deg: 45, lon_deg: 16, height_m: 300,\n"
                                      "     sigma_range_m: 60, sigma_azimuth_rad: 0.0012,\n"
                                      "     scan_period_s: 4.8}\n"
                                      "  - {id: 259, lat_deg: 46, lon_deg: 16, height_m: 300,\n"
                                      "     sigma_range_m: 60, sigma_azimuth_rad: 0.0012,\n"
                                      "     sigma_altitude_m: 15, scan_period_s: 4.8}\n");
  const Result<std::vector<Radar>> read = read_sites_yaml(file_path);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_TRUE((*read)[0].is_2d());
  EXPECT_EQ((*read)[0].noise.sigma_altitude_m, 25.0);  // the default
  EXPECT_EQ((*read)[1].noise.sigma_altitude_m, 15.0);
  const std::string copy = path("copy.yaml");
  ASSERT_TRUE(write_sites_yaml(copy, *read).ok());
  EXPECT_EQ(read_file(copy).find("sigma_elevation_rad"), std::string::npos);
  const Result<std::vector<Radar>> again = read_sites_yaml(copy);
  ASSERT_TRUE(again.ok()) << again.error();
  EXPECT_TRUE((*again)[1].is_2d());
  EXPECT_EQ((*again)[1].noise.sigma_altitude_m, 15.0);
  const std::string bad = write("bad.yaml",
                                "radars:\n"
                                "  - {id: 1, lat_deg: 45, lon_deg: 16, height_m: 300,\n"
                                "     sigma_range_m: 60, sigma_azimuth_rad: 0.0012,\n"
                                "     sigma_altitude_m: -1, scan_period_s: 4.8}\n");
  const Result<std::vector<Radar>> refused = read_sites_yaml(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("sigma_altitude_m must be > 0"), std::string::npos)
      << refused.error();
}

TEST_F(SitesYamlTest, HexIdsAndPlusSignsAreAccepted) {
  const std::string text = replace_first(replace_first(kSites, "  - id: 1\n", "  - id: 0x0102\n"),
                                         "height_m: 100.0", "height_m: +7");
  const Result<std::vector<Radar>> read = read_sites_yaml(write("sites.yaml", text));
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ((*read)[0].id, 0x0102);
  EXPECT_EQ((*read)[0].site.height_m, 7.0);
}

TEST_F(SitesYamlTest, AnUnknownKeyOfARadarFailsAtItsLine) {
  // A misspelt sigma_elevation_rad would otherwise make the radar 2D.
  const std::string typo = write("typo.yaml",
                                 "radars:\n"
                                 "  - id: 3\n"
                                 "    lat_deg: 45.0\n"
                                 "    lon_deg: 16.0\n"
                                 "    height_m: 100.0\n"
                                 "    sigma_range_m: 100.0\n"
                                 "    sigma_elevaton_rad: 0.0087\n"
                                 "    sigma_azimuth_rad: 0.0087\n"
                                 "    scan_period_s: 2.0\n");
  EXPECT_TRUE(
      fails_at(read_sites_yaml(typo), typo, 7, "radar 3: unknown key 'sigma_elevaton_rad'"));
}

TEST_F(SitesYamlTest, MissingFileIsNamed) {
  const std::string file_path = path("absent.yaml");
  const Result<std::vector<Radar>> read = read_sites_yaml(file_path);
  ASSERT_FALSE(read.ok());
  EXPECT_EQ(read.error(), file_path + ": cannot open file");
}

TEST_F(SitesYamlTest, EmptyFileAndEmptyListFail) {
  const std::string empty_path = write("empty.yaml", "");
  const Result<std::vector<Radar>> empty = read_sites_yaml(empty_path);
  ASSERT_FALSE(empty.ok());
  EXPECT_EQ(empty.error().rfind(empty_path + ": ", 0), 0u) << empty.error();
  EXPECT_NE(empty.error().find("radars"), std::string::npos) << empty.error();

  const std::string list_path = write("list.yaml", "# none yet\nradars: []\n");
  EXPECT_TRUE(fails_at(read_sites_yaml(list_path), list_path, 2, "radars is empty"));

  const std::string other_path = write("other.yaml", "sites:\n  - id: 1\n");
  EXPECT_TRUE(fails_at(read_sites_yaml(other_path), other_path, 1, "missing key 'radars'"));
}

struct BadSites {
  std::string name;
  std::string from;  // replaced (first occurrence) in kSites
  std::string to;
  int line = 0;
  std::string reason;
};

void PrintTo(const BadSites& bad, std::ostream* os) { *os << bad.name; }

class SitesYamlBadInputTest : public IoFilesTest, public ::testing::WithParamInterface<BadSites> {};

TEST_P(SitesYamlBadInputTest, FailsWithFileLineAndReason) {
  const BadSites& bad = GetParam();
  const std::string file_path = write("sites.yaml", replace_first(kSites, bad.from, bad.to));
  EXPECT_TRUE(fails_at(read_sites_yaml(file_path), file_path, bad.line, bad.reason));
}

INSTANTIATE_TEST_SUITE_P(
    Sites, SitesYamlBadInputTest,
    ::testing::Values(
        BadSites{"MissingKey", "    sigma_azimuth_rad: 0.0087\n", "", 2,
                 "radar 1: missing key 'sigma_azimuth_rad'"},
        BadSites{"MissingKeyOfSecondRadar", "    scan_period_s: 4.8\n", "", 11,
                 "radar 2: missing key 'scan_period_s'"},
        BadSites{"MissingId", "  - id: 1\n    name: north\n", "  - name: north\n", 2,
                 "radar: missing key 'id'"},
        BadSites{"NegativeSigma", "sigma_range_m: 100.0", "sigma_range_m: -1", 7,
                 "radar 1: sigma_range_m must be > 0 (got '-1')"},
        BadSites{"ZeroSigma", "sigma_azimuth_rad: 0.002", "sigma_azimuth_rad: 0", 17,
                 "radar 2: sigma_azimuth_rad must be > 0 (got '0')"},
        BadSites{"NanSigma", "sigma_elevation_rad: 0.0087", "sigma_elevation_rad: .nan", 8,
                 "radar 1: sigma_elevation_rad must be a finite number (got '.nan')"},
        BadSites{"ZeroScanPeriod", "scan_period_s: 2.0", "scan_period_s: 0.0", 10,
                 "radar 1: scan_period_s must be > 0 (got '0.0')"},
        BadSites{"InfiniteHeight", "height_m: 100.0", "height_m: .inf", 6,
                 "radar 1: height_m must be a finite number (got '.inf')"},
        BadSites{"NotANumber", "lat_deg: 45.0", "lat_deg: 45.0 N", 4,
                 "radar 1: lat_deg must be a number (got '45.0 N')"},
        BadSites{"ListInsteadOfNumber", "lon_deg: 16.0", "lon_deg: [16.0]", 5,
                 "radar 1: lon_deg must be a number (got a list)"},
        BadSites{"DuplicateId", "  - id: 2\n", "  - id: 1\n", 11,
                 "radar 1: duplicate id (first at line 2)"},
        BadSites{"Latitude95", "lat_deg: 45.0", "lat_deg: 95", 4,
                 "radar 1: lat_deg must be in [-90, 90] (got 95)"},
        BadSites{"Longitude360", "lon_deg: 200.25", "lon_deg: 360", 13,
                 "radar 2: lon_deg must be in [-180, 360) (got 360)"},
        BadSites{"LongitudeBelowMinus180", "lon_deg: 16.0", "lon_deg: -180.5", 5,
                 "radar 1: lon_deg must be in [-180, 360) (got -180.5)"},
        BadSites{"IdZero", "  - id: 1\n", "  - id: 0\n", 2,
                 "radar: id must be an integer in 1..65535 (decimal, or hexadecimal after 0x) "
                 "(got '0')"},
        BadSites{"Id70000", "  - id: 2\n", "  - id: 70000\n", 11,
                 "radar: id must be an integer in 1..65535 (decimal, or hexadecimal after 0x) "
                 "(got '70000')"},
        BadSites{"IdFraction", "  - id: 2\n", "  - id: 2.5\n", 11,
                 "radar: id must be an integer in 1..65535 (decimal, or hexadecimal after 0x) "
                 "(got '2.5')"},
        BadSites{"NameTooLong", "name: north", "name: " + std::string(65, 'n'), 3,
                 "radar 1: name must be at most 64 characters (got 65)"},
        BadSites{"YamlSyntaxError", "lat_deg: 45.0", "lat_deg: 45.0: 3", 4,
                 "invalid YAML: illegal map value"},
        BadSites{"DuplicatedKey", "    height_m: 100.0\n",
                 "    height_m: 100.0\n    lat_deg: 46.0\n", 7,
                 "key 'lat_deg' given twice (first on line 4)"},
        BadSites{"DuplicatedRadarsList", "", "radars: []\n", 2,
                 "key 'radars' given twice (first on line 1)"},
        BadSites{"UnknownTopLevelKey", "", "stations: []\n", 1, "unknown key 'stations'"},
        BadSites{"NegativeInfiniteLongitude", "lon_deg: 16.0", "lon_deg: -.Inf", 5,
                 "radar 1: lon_deg must be a finite number (got '-.Inf')"},
        BadSites{"HugeNumber", "height_m: 100.0", "height_m: 1e999", 6,
                 "radar 1: height_m is out of range (got '1e999')"},
        BadSites{"IdBeyond64Bits", "  - id: 2\n", "  - id: 99999999999999999999\n", 11,
                 "radar: id must be an integer in 1..65535"},
        BadSites{"RadarNotAMapping", "  - id: 2\n", "  - just text\n  - id: 2\n", 11,
                 "radar: expected a mapping"}),
    [](const ::testing::TestParamInfo<BadSites>& info) { return info.param.name; });

TEST(ParseRadarTest, TakesTheScenariosOwnKeysOnlyWhenToldThem) {
  const YAML::Node node = YAML::Load(
      "id: 7\n"
      "lat_deg: 10\n"
      "lon_deg: 20\n"
      "height_m: 30\n"
      "sigma_range_m: 40\n"
      "sigma_elevation_rad: 0.5\n"
      "sigma_azimuth_rad: 0.25\n"
      "scan_period_s: 5\n"
      "bias: {range_offset_m: 1000, range_gain: 0.005}\n"
      "scan_phase_s: 0.3\n");
  // As a sites-file radar, the scenario's keys are unknown.
  const Result<Radar> as_site = parse_radar(node, "sites.yaml");
  ASSERT_FALSE(as_site.ok());
  EXPECT_NE(as_site.error().find("radar 7: unknown key 'bias'"), std::string::npos)
      << as_site.error();
  const Result<Radar> radar = parse_radar(node, "scenario.yaml", {"bias", "scan_phase_s"});
  ASSERT_TRUE(radar.ok()) << radar.error();
  EXPECT_EQ(radar->id, 7);
  EXPECT_EQ(radar->site.latitude_rad, deg_to_rad(10.0));
  EXPECT_EQ(radar->site.longitude_rad, deg_to_rad(20.0));
  EXPECT_EQ(radar->site.height_m, 30.0);
  EXPECT_EQ(radar->noise.sigma_range_m, 40.0);
  EXPECT_EQ(radar->noise.sigma_elevation_rad, 0.5);
  EXPECT_EQ(radar->noise.sigma_azimuth_rad, 0.25);
  EXPECT_EQ(radar->scan_period_s, 5.0);
}

TEST(ParseRadarTest, MessagesArePrefixedWithWhere) {
  const YAML::Node node = YAML::Load("id: 7\nlat_deg: 10\n");
  const Result<Radar> radar = parse_radar(node, "scenario.yaml");
  EXPECT_TRUE(fails_at(radar, "scenario.yaml", 1, "radar 7: missing key 'lon_deg'"));
}

// ---------------------------------------------------------------------------
// truth.json and write_text_file
// ---------------------------------------------------------------------------

Scenario two_radar_scenario() {
  Scenario scenario;
  SimulatedRadar first;
  first.radar = make_radar(1, 45, 16);
  first.bias = {1000.0, 0.005, 0.0087, 0.0};
  SimulatedRadar second;
  second.radar = make_radar(513, 46, 17);
  second.bias = {-250.125, 1.0 / 3.0 * 1e-3, std::nextafter(-0.001, 0.0), 1e-4};
  scenario.radars = {first, second};
  return scenario;
}

using TruthJsonTest = IoFilesTest;

TEST_F(TruthJsonTest, HasTheDocumentedKeys) {
  const nlohmann::json truth = truth_json(two_radar_scenario());
  ASSERT_TRUE(truth.contains("radars"));
  ASSERT_EQ(truth["radars"].size(), 2u);
  const nlohmann::json& first = truth["radars"][0];
  EXPECT_EQ(first["id"], 1);
  EXPECT_EQ(first["range_offset_m"], 1000.0);
  EXPECT_EQ(first["range_gain"], 0.005);
  EXPECT_EQ(first["azimuth_offset_rad"], 0.0087);
  EXPECT_EQ(first["elevation_offset_rad"], 0.0);
  EXPECT_EQ(truth["radars"][1]["id"], 513);
}

TEST_F(TruthJsonTest, RoundTripIsBitIdentical) {
  const Scenario scenario = two_radar_scenario();
  const std::string file_path = path("truth.json");
  ASSERT_TRUE(write_text_file(file_path, truth_json(scenario).dump(2)).ok());
  const Result<std::vector<TruthEntry>> read = read_truth_json(file_path);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    SCOPED_TRACE("radar " + std::to_string(i));
    const RadarBias& expected = scenario.radars[i].bias;
    const RadarBias& actual = (*read)[i].bias;
    EXPECT_EQ((*read)[i].id, scenario.radars[i].radar.id);
    EXPECT_TRUE(same_bits(actual.range_offset_m, expected.range_offset_m));
    EXPECT_TRUE(same_bits(actual.range_gain, expected.range_gain));
    EXPECT_TRUE(same_bits(actual.azimuth_offset_rad, expected.azimuth_offset_rad));
    EXPECT_TRUE(same_bits(actual.elevation_offset_rad, expected.elevation_offset_rad));
  }
}

TEST_F(TruthJsonTest, ElevationOffsetIsOptional) {
  const Result<std::vector<TruthEntry>> read =
      read_truth_json(write("truth.json",
                            R"({"radars": [{"id": 1, "range_offset_m": 1000.0, "range_gain": 0.005,
                             "azimuth_offset_rad": 0.0087}]})"));
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 1u);
  EXPECT_EQ((*read)[0].bias.range_offset_m, 1000.0);
  EXPECT_EQ((*read)[0].bias.elevation_offset_rad, 0.0);
}

TEST_F(TruthJsonTest, BadFilesFailWithPathAndReason) {
  const std::string absent = path("absent.json");
  const Result<std::vector<TruthEntry>> missing = read_truth_json(absent);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), absent + ": cannot open file");

  const std::string syntax = write("syntax.json", "{\"radars\": [\n  {\"id\": 1,,}\n]}\n");
  EXPECT_TRUE(fails_at(read_truth_json(syntax), syntax, 2, "invalid JSON"));

  const std::string no_gain = write(
      "gain.json", R"({"radars": [{"id": 1, "range_offset_m": 1, "azimuth_offset_rad": 0}]})");
  const Result<std::vector<TruthEntry>> gain = read_truth_json(no_gain);
  ASSERT_FALSE(gain.ok());
  EXPECT_EQ(gain.error(), no_gain + ": radars[0]: missing key 'range_gain'");

  const std::string no_radars = write("empty.json", "{}");
  const Result<std::vector<TruthEntry>> radars = read_truth_json(no_radars);
  ASSERT_FALSE(radars.ok());
  EXPECT_EQ(radars.error(), no_radars + ": missing key 'radars'");

  const std::string bad_id = write(
      "id.json",
      R"({"radars": [{"id": 0, "range_offset_m": 1, "range_gain": 0, "azimuth_offset_rad": 0}]})");
  const Result<std::vector<TruthEntry>> id = read_truth_json(bad_id);
  ASSERT_FALSE(id.ok());
  EXPECT_EQ(id.error(), bad_id + ": radars[0]: id must be an integer in 1..65535 (got 0)");
}

using WriteTextFileTest = IoFilesTest;

TEST_F(WriteTextFileTest, ReplacesTheFileAndLeavesNoTemporary) {
  const std::string file_path = write("out.txt", "old contents that are longer\n");
  const Result<bool> written = write_text_file(file_path, "new\n");
  ASSERT_TRUE(written.ok()) << written.error();
  EXPECT_EQ(read_file(file_path), "new\n");
  EXPECT_FALSE(fs::exists(file_path + ".tmp"));
}

TEST_F(WriteTextFileTest, FailureNamesThePath) {
  const std::string file_path = path("missing_dir/out.txt");
  const Result<bool> written = write_text_file(file_path, "text");
  ASSERT_FALSE(written.ok());
  EXPECT_EQ(written.error().rfind(file_path + ": cannot write file", 0), 0u) << written.error();
  EXPECT_FALSE(fs::exists(file_path));
}

// ---------------------------------------------------------------------------
// Scenario size (the rest of the scenario schema: tests/core/simulator_test.cpp)
// ---------------------------------------------------------------------------

using ScenarioSizeTest = IoFilesTest;

std::string shipped_scenario() {
  return read_file(std::string(RADBIAS_SOURCE_DIR) + "/scenarios/paper-two-radar.yaml");
}

TEST_F(ScenarioSizeTest, ShippedScenarioIsWellWithinTheBound) {
  const Result<Scenario> scenario = read_scenario_yaml(write("s.yaml", shipped_scenario()));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  // 2 radars x 4 targets flying the whole 900 s with 2 s scans: 2 x 450 + 16
  // crossings per pair. The simulator makes 3583 (scenarios/README.md).
  EXPECT_LE(scenario_plot_bound(*scenario), 8 * (2 * 450.0 + 16));
  EXPECT_GE(scenario_plot_bound(*scenario), 3583);
}

// A long flight (a near-motionless target over a long duration), or a scan
// period of microseconds, made `radbias simulate` allocate a plot per beam
// crossing until the machine killed it. They must fail at the reader, with a
// message that says what to change.
TEST_F(ScenarioSizeTest, ScenariosTooLargeForMemoryAreRefused) {
  struct Case {
    const char* from;
    const char* to;
  };
  const Case cases[] = {
      {"speed_mps: 280", "speed_mps: 1e-300"},
      {"speed_mps: 280", "speed_mps: 0.01"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    std::string text = replace_first(shipped_scenario(), "duration_s: 900", "duration_s: 1e9");
    text = replace_first(text, c.from, c.to);
    const std::string file_path = write("big.yaml", text);
    const Result<Scenario> scenario = read_scenario_yaml(file_path);
    ASSERT_FALSE(scenario.ok());
    EXPECT_EQ(scenario.error().rfind(file_path + ":", 0), 0u) << scenario.error();
    EXPECT_NE(scenario.error().find("plots"), std::string::npos) << scenario.error();
    EXPECT_NE(scenario.error().find("duration_s"), std::string::npos) << scenario.error();
  }
}

TEST_F(ScenarioSizeTest, ALongDurationAloneIsNotTooLarge) {
  // Targets land after their flight, so a long duration costs nothing more.
  const std::string text = replace_first(shipped_scenario(), "duration_s: 900", "duration_s: 1e9");
  const Result<Scenario> scenario = read_scenario_yaml(write("long.yaml", text));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  EXPECT_LT(scenario_plot_bound(*scenario), 1e4);
}

// UBSan in fuzz_scenario_yaml: scan_phase_s 1e300 made the simulator convert
// -5e299 scans to long long (undefined behaviour); a start time of 1e20 s in
// a longer duration did the same. The reader bounds what the counts are made
// of, naming the key and its line.
TEST_F(ScenarioSizeTest, ValuesThatWouldOverflowTheScanCountAreRefused) {
  struct Case {
    const char* from;
    const char* to;
    int line;
    const char* reason;
  };
  const Case cases[] = {
      {"duration_s: 900", "duration_s: 1.5e9", 12, "duration_s must be at most 1000000000"},
      {"duration_s: 900", "duration_s: 1e300", 12, "duration_s must be at most 1000000000"},
      {"scan_period_s: 2.0", "scan_period_s: 1e-5", 23,
       "radar 1: scan_period_s must be at least 0.001 s"},
      {"scan_phase_s: 0.7", "scan_phase_s: 1e300", 37,
       "radar 2: scan_phase_s must be in [0, scan_period_s)"},
      {"scan_phase_s: 0.7", "scan_phase_s: 2.0", 37,
       "radar 2: scan_phase_s must be in [0, scan_period_s)"},
      {"scan_phase_s: 0.0", "scan_phase_s: -0.1", 24,
       "radar 1: scan_phase_s must be in [0, scan_period_s)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.to);
    const std::string file_path =
        write("overflow.yaml", replace_first(shipped_scenario(), c.from, c.to));
    EXPECT_TRUE(fails_at(read_scenario_yaml(file_path), file_path, c.line, c.reason));
  }
}

}  // namespace
}  // namespace radbias::io
