// The CAT021 encoder and decoder against Wireshark's ASTERIX dissector
// (CAT021 edition 2.6, tshark's default): reports with every item the
// encoder writes, varied over their ranges, written to a pcap one record a
// datagram, read by tshark (-T fields) and by the decoder, item by item.
// Edition 0.23 likewise, tshark told the edition (-o
// asterix.i021_version:"Version 0.23"), its ATP and ARC codes mapped to
// 2.x's by the decoder. The test runs tshark itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../tshark_fields.h"
#include "draws.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"

namespace {

using namespace radbias::asterix;
namespace fs = std::filesystem;
using radbias::testing::Draws;

constexpr double kMidnight = 1462406400.0;  // 2016-05-05T00:00:00Z
constexpr int kReports = 300;

std::vector<Cat021Report> reports() {
  Draws d(2016);
  std::vector<Cat021Report> out;
  for (int k = 0; k < kReports; ++k) {
    Cat021Report r;
    r.source = DataSource{static_cast<std::uint8_t>(d.integer(0, 255)),
                          static_cast<std::uint8_t>(d.integer(0, 255))};
    AdsbDescriptor descriptor;
    descriptor.address_type = static_cast<std::uint8_t>(d.integer(0, 3));
    descriptor.altitude_reporting = static_cast<std::uint8_t>(d.integer(0, 3));
    r.descriptor = descriptor;
    const double tod = 27000.0 + k * 0.37;
    r.time_of_applicability_position_s = tod;
    if (d.chance(0.8)) r.time_of_reception_position_s = tod + 0.1;
    if (d.chance(0.5)) r.time_of_reception_velocity_s = tod + 0.2;
    r.time_of_transmission_s = tod + 0.5;
    if (d.chance(0.7)) r.position = Wgs84Position{d.uniform(-90, 90), d.uniform(-180, 180)};
    r.position_high_resolution = Wgs84Position{d.uniform(-90, 90), d.uniform(-180, 180)};
    if (d.chance(0.5)) {
      const bool mach = d.chance(0.5);
      r.air_speed = AirSpeed{mach, mach ? d.uniform(0.1, 0.95) : d.uniform(0.01, 0.15)};
    }
    if (d.chance(0.5)) r.true_airspeed = TrueAirspeed{d.chance(0.1), d.uniform(50, 600)};
    r.target_address = static_cast<std::uint32_t>(d.integer(0, 0xFFFFFF));
    if (d.chance(0.9)) r.geometric_height_ft = d.uniform(-1500, 50000);
    AdsbQuality q;
    q.nucr_nacv = static_cast<std::uint8_t>(d.integer(0, 7));
    q.nucp_nic = static_cast<std::uint8_t>(d.integer(0, 11));
    if (d.chance(0.8)) {
      q.nic_baro = static_cast<std::uint8_t>(d.integer(0, 1));
      q.sil = static_cast<std::uint8_t>(d.integer(0, 3));
      q.nacp = static_cast<std::uint8_t>(d.integer(0, 11));
    }
    r.quality = q;
    r.mops_version = MopsVersion{false, static_cast<std::uint8_t>(d.integer(0, 2)), 2};
    if (d.chance(0.9)) r.flight_level = d.uniform(-15, 500);
    if (d.chance(0.5)) r.magnetic_heading_deg = d.uniform(0, 360);
    if (d.chance(0.5)) r.barometric_vertical_rate = VerticalRate{false, d.uniform(-6000, 6000)};
    if (d.chance(0.8))
      r.geometric_vertical_rate = VerticalRate{d.chance(0.1), d.uniform(-6000, 6000)};
    if (d.chance(0.9)) {
      r.ground_vector = GroundVector{d.chance(0.1), d.uniform(0.0, 0.3), d.uniform(0, 360)};
    }
    if (d.chance(0.5)) r.target_id = k % 2 ? "DLH4AB" : "EZY12KP";
    out.push_back(r);
  }
  return out;
}

// tshark's fields, in this order, one line per packet.
const std::vector<std::string> kFields = {
    "021_010_SAC",     "021_010_SIC",   "021_040_ATP",   "021_040_ARC",      "021_071_VALUE",
    "021_073_VALUE",   "021_075_VALUE", "021_077_VALUE", "021_130_LAT",      "021_130_LON",
    "021_131_LAT",     "021_131_LON",   "021_150_IM",    "021_150_AS",       "021_151_RE",
    "021_151_TAS",     "021_080_VALUE", "021_140_VALUE", "021_090_NUCRNACV", "021_090_NUCPNIC",
    "021_090_NICBARO", "021_090_SIL",   "021_090_NACP",  "021_210_VN",       "021_210_LTT",
    "021_145_VALUE",   "021_152_VALUE", "021_155_BVR",   "021_157_RE",       "021_157_GVR",
    "021_160_RE",      "021_160_GS",    "021_160_TA",    "021_170_VALUE"};

class AsterixTsharkCat021 : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / "radbias_tshark_cat021";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes the reports one a datagram, 0.37 s apart, and reads them back
  // with tshark (its `fields`, after `options`) into rows_ and with the
  // decoder (of `edition`) into decoded_.
  void write_and_read(const std::vector<Cat021Report>& in, const std::vector<std::string>& fields,
                      const std::string& options, Cat021Edition edition) {
    const std::string pcap = (dir_ / "cat021.pcap").string();
    std::vector<std::vector<std::uint8_t>> records(in.size());
    std::transform(in.begin(), in.end(), records.begin(), encode_cat021_record);
    radbias::testing::write_records_pcap(pcap, 21, records, kMidnight + 27000.0, 0.37);
    rows_ = radbias::testing::tshark_fields(pcap, fields, options);
    ASSERT_EQ(rows_.size(), in.size());
    DecodeCounters counters;
    CaptureCounters capture;
    ASSERT_TRUE(read_pcap_datagrams(
                    pcap,
                    [&](std::span<const std::uint8_t> payload, double packet_time_s) {
                      decode_blocks(payload, packet_time_s, decoded_, counters,
                                    DecodeOptions{edition});
                    },
                    capture)
                    .ok());
    EXPECT_EQ(counters.malformed_records() + counters.malformed_blocks(), 0u);
    ASSERT_EQ(decoded_.cat021.size(), in.size());
  }

  fs::path dir_;
  std::vector<std::vector<std::string>> rows_;
  DecodedRecords decoded_;
};

TEST_F(AsterixTsharkCat021, EveryItemTheEncoderWritesAsWiresharkReadsIt) {
  const std::vector<Cat021Report> in = reports();
  // tshark reads edition 2.6 unless told otherwise.
  write_and_read(in, kFields, "", Cat021Edition::k2);
  if (HasFatalFailure()) return;
  int compared = 0;
  double max_difference = 0.0;  // tshark prints 15 significant digits
  for (std::size_t k = 0; k < in.size(); ++k) {
    SCOPED_TRACE("CAT021 record " + std::to_string(k));
    radbias::testing::TsharkRow row(kFields, rows_[k]);
    auto number = [&](const std::string& name, std::optional<double> ours) {
      row.number(name, ours);
    };
    auto integer = [&](const std::string& name, std::optional<long> ours) {
      row.integer(name, ours);
    };
    auto flag = [](bool b) { return std::optional<long>(b ? 1 : 0); };
    const Cat021Report& r = decoded_.cat021[k];
    integer("021_010_SAC", r.source->sac);
    integer("021_010_SIC", r.source->sic);
    integer("021_040_ATP", r.descriptor->address_type);
    integer("021_040_ARC", r.descriptor->altitude_reporting);
    number("021_071_VALUE", r.time_of_applicability_position_s);
    number("021_073_VALUE", r.time_of_reception_position_s);
    number("021_075_VALUE", r.time_of_reception_velocity_s);
    number("021_077_VALUE", r.time_of_transmission_s);
    number("021_130_LAT", r.position ? std::optional(r.position->latitude_deg) : std::nullopt);
    number("021_130_LON", r.position ? std::optional(r.position->longitude_deg) : std::nullopt);
    number("021_131_LAT", r.position_high_resolution->latitude_deg);
    number("021_131_LON", r.position_high_resolution->longitude_deg);
    if (r.air_speed) {
      integer("021_150_IM", r.air_speed->mach ? 1 : 0);
      // tshark gives the raw 15 bits.
      integer("021_150_AS", std::lround(r.air_speed->mach ? r.air_speed->value * 1000.0
                                                          : r.air_speed->value * 16384.0));
    } else {
      integer("021_150_IM", std::nullopt);
    }
    if (r.true_airspeed) {
      integer("021_151_RE", flag(r.true_airspeed->range_exceeded));
      number("021_151_TAS", r.true_airspeed->speed_kt);
    } else {
      number("021_151_TAS", std::nullopt);
    }
    integer("021_080_VALUE", *r.target_address);
    number("021_140_VALUE", r.geometric_height_ft);
    integer("021_090_NUCRNACV", r.quality->nucr_nacv);
    integer("021_090_NUCPNIC", r.quality->nucp_nic);
    integer("021_090_NICBARO", r.quality->nic_baro);
    integer("021_090_SIL", r.quality->sil);
    integer("021_090_NACP", r.quality->nacp);
    integer("021_210_VN", r.mops_version->version);
    integer("021_210_LTT", r.mops_version->link);
    number("021_145_VALUE", r.flight_level);
    number("021_152_VALUE", r.magnetic_heading_deg);
    number("021_155_BVR", r.barometric_vertical_rate
                              ? std::optional(r.barometric_vertical_rate->rate_ft_min)
                              : std::nullopt);
    if (r.geometric_vertical_rate) {
      integer("021_157_RE", flag(r.geometric_vertical_rate->range_exceeded));
      number("021_157_GVR", r.geometric_vertical_rate->rate_ft_min);
    } else {
      number("021_157_GVR", std::nullopt);
    }
    if (r.ground_vector) {
      integer("021_160_RE", flag(r.ground_vector->range_exceeded));
      number("021_160_GS", r.ground_vector->ground_speed_nm_s);
      number("021_160_TA", r.ground_vector->track_angle_deg);
    } else {
      number("021_160_GS", std::nullopt);
    }
    const auto id = row.column("021_170_VALUE");
    ASSERT_EQ(r.target_id.has_value(), id.has_value());
    if (id) {
      EXPECT_EQ(r.target_id->substr(0, id->size()), *id);
    }

    // And the decoded values are the encoded ones within half an LSB.
    const Cat021Report& e = in[k];
    EXPECT_NEAR(r.position_high_resolution->latitude_deg, e.position_high_resolution->latitude_deg,
                0.5 * 180.0 / 1073741824.0);
    EXPECT_NEAR(r.position_high_resolution->longitude_deg,
                e.position_high_resolution->longitude_deg, 0.5 * 180.0 / 1073741824.0);
    if (e.geometric_height_ft) {
      EXPECT_NEAR(*r.geometric_height_ft, *e.geometric_height_ft, 3.125);
    }
    if (e.flight_level) {
      EXPECT_NEAR(*r.flight_level, *e.flight_level, 0.125);
    }
    compared += row.compared();
    max_difference = std::max(max_difference, row.largest_difference());
  }
  std::ostringstream figures;
  figures << in.size() << " CAT021 reports, " << compared
          << " values compared with tshark; largest relative difference " << max_difference;
  std::cout << "tshark CAT021 comparison: " << figures.str() << "\n";
  ::testing::Test::RecordProperty("tshark_cat021_comparison", figures.str());
}

// Edition 0.23: reports of the items its encoder writes, varied over their
// ranges, read by tshark as edition 0.23 and by the decoder told so.
TEST_F(AsterixTsharkCat021, Edition023AsWiresharkReadsIt) {
  Draws d(23);
  std::vector<Cat021Report> in;
  for (int k = 0; k < kReports; ++k) {
    Cat021Report r;
    r.edition = Cat021Edition::k0_23;
    r.source = DataSource{static_cast<std::uint8_t>(d.integer(0, 255)),
                          static_cast<std::uint8_t>(d.integer(0, 255))};
    AdsbDescriptor descriptor;
    descriptor.address_type = static_cast<std::uint8_t>(d.integer(0, 7));
    descriptor.altitude_reporting = static_cast<std::uint8_t>(d.integer(0, 3));
    descriptor.ground = d.chance(0.3);
    descriptor.no_selected_altitude = d.chance(0.3);
    r.descriptor = descriptor;
    r.time_of_applicability_position_s = 27000.0 + k * 0.37;
    r.position = Wgs84Position{d.uniform(-90, 90), d.uniform(-180, 180)};
    r.target_address = static_cast<std::uint32_t>(d.integer(0, 0xFFFFFF));
    if (d.chance(0.9)) r.geometric_height_ft = d.uniform(-1500, 50000);
    if (d.chance(0.9)) {
      AdsbQuality q;
      q.nucp_nic = static_cast<std::uint8_t>(d.integer(0, 9));
      r.quality = q;
    }
    if (d.chance(0.9)) r.flight_level = d.uniform(-15, 500);
    if (d.chance(0.5)) {
      const bool mach = d.chance(0.5);
      r.air_speed = AirSpeed{mach, mach ? d.uniform(0.1, 0.95) : d.uniform(0.01, 0.15)};
    }
    if (d.chance(0.5)) r.true_airspeed = TrueAirspeed{false, d.uniform(50, 600)};
    if (d.chance(0.5)) r.magnetic_heading_deg = d.uniform(0, 360);
    if (d.chance(0.5)) r.barometric_vertical_rate = VerticalRate{false, d.uniform(-6000, 6000)};
    if (d.chance(0.8)) r.geometric_vertical_rate = VerticalRate{false, d.uniform(-6000, 6000)};
    if (d.chance(0.9)) {
      r.ground_vector = GroundVector{false, d.uniform(-0.3, 0.3), d.uniform(0, 360)};
    }
    if (d.chance(0.5)) r.target_id = k % 2 ? "DLH4AB  " : "EZY12KP ";
    in.push_back(r);
  }
  std::vector<std::string> fields = {
      "010_SAC",   "010_SIC", "040_ATP", "040_ARC",   "040_GBS",   "040_SAA",
      "030_VALUE", "130_LAT", "130_LON", "080_VALUE", "140_VALUE", "090_PA",
      "145_VALUE", "150_IM",  "150_AS",  "151_VALUE", "152_VALUE", "155_VALUE",
      "157_VALUE", "160_GS",  "160_TA",  "170_VALUE"};
  for (std::string& field : fields) field = "021_V0_23_" + field;
  write_and_read(in, fields, "-o 'asterix.i021_version:Version 0.23'", Cat021Edition::k0_23);
  if (HasFatalFailure()) return;
  // 0.23's codes of 2.x's ATP and ARC (records.h).
  constexpr long kAddressType[8] = {1, 0, 2, 3, 4, 5, 6, 7};
  constexpr long kAltitudeReporting[4] = {1, 2, 0, 3};
  int compared = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    SCOPED_TRACE("CAT021 0.23 record " + std::to_string(k));
    radbias::testing::TsharkRow row(fields, rows_[k]);
    auto column = [&](const std::string& name) { return row.column("021_V0_23_" + name); };
    auto number = [&](const std::string& name, std::optional<double> ours) {
      row.number("021_V0_23_" + name, ours);
    };
    auto integer = [&](const std::string& name, std::optional<long> ours) {
      row.integer("021_V0_23_" + name, ours);
    };
    const Cat021Report& r = decoded_.cat021[k];
    const Cat021Report& e = in[k];
    integer("010_SAC", r.source->sac);
    integer("010_SIC", r.source->sic);
    // The decoder's 2.x codes are the encoded ones, and tshark's 0.23 codes theirs.
    EXPECT_EQ(r.descriptor->address_type, e.descriptor->address_type);
    EXPECT_EQ(r.descriptor->altitude_reporting, e.descriptor->altitude_reporting);
    integer("040_ATP", kAddressType[r.descriptor->address_type]);
    integer("040_ARC", kAltitudeReporting[r.descriptor->altitude_reporting]);
    integer("040_GBS", r.descriptor->ground ? 1 : 0);
    integer("040_SAA", r.descriptor->no_selected_altitude ? 1 : 0);
    number("030_VALUE", r.time_of_applicability_position_s);
    number("130_LAT", r.position->latitude_deg);
    number("130_LON", r.position->longitude_deg);
    integer("080_VALUE", *r.target_address);
    number("140_VALUE", r.geometric_height_ft);
    // Wireshark reads PA as a signed 4-bit number (9 as -7); a NUCp is 0-9:
    // the same 4 bits.
    if (r.quality) {
      const auto pa = column("090_PA");
      ASSERT_TRUE(pa.has_value());
      EXPECT_EQ(r.quality->nucp_nic, std::stol(*pa) & 0x0F) << "090_PA " << *pa;
      ++compared;
    } else {
      integer("090_PA", std::nullopt);
    }
    number("145_VALUE", r.flight_level);
    if (r.air_speed) {
      integer("150_IM", r.air_speed->mach ? 1 : 0);
      integer("150_AS", std::lround(r.air_speed->mach ? r.air_speed->value * 1000.0
                                                      : r.air_speed->value * 16384.0));
    } else {
      integer("150_IM", std::nullopt);
    }
    number("151_VALUE", r.true_airspeed ? std::optional(r.true_airspeed->speed_kt) : std::nullopt);
    number("152_VALUE", r.magnetic_heading_deg);
    number("155_VALUE", r.barometric_vertical_rate
                            ? std::optional(r.barometric_vertical_rate->rate_ft_min)
                            : std::nullopt);
    number("157_VALUE", r.geometric_vertical_rate
                            ? std::optional(r.geometric_vertical_rate->rate_ft_min)
                            : std::nullopt);
    number("160_GS",
           r.ground_vector ? std::optional(r.ground_vector->ground_speed_nm_s) : std::nullopt);
    number("160_TA",
           r.ground_vector ? std::optional(r.ground_vector->track_angle_deg) : std::nullopt);
    const auto id = column("170_VALUE");
    ASSERT_EQ(r.target_id.has_value(), id.has_value());
    if (id) {
      EXPECT_EQ(r.target_id->substr(0, id->size()), *id);
    }
    // And within half an LSB of what was encoded.
    EXPECT_NEAR(r.position->latitude_deg, e.position->latitude_deg, 0.5 * 180.0 / 8388608.0);
    if (e.ground_vector) {
      EXPECT_NEAR(r.ground_vector->ground_speed_nm_s, e.ground_vector->ground_speed_nm_s,
                  0.5 / 16384.0);
    }
    compared += row.compared();
  }
  std::cout << "tshark CAT021 0.23 comparison: " << in.size() << " reports, " << compared
            << " values compared with tshark\n";
}

}  // namespace
