// CAT021 editions (asterix/README.md, "Editions"): edition 0.23's UAP read
// from octets written by hand, its ATP and ARC codes given as 2.x's, its
// round trip through the encoder; each edition's records read with the
// other's UAP refused and counted as of the other edition; an ADS-B report
// of edition 0.23 (NUCp, no NACp); and the names --cat021-edition takes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"

namespace {

using namespace radbias::asterix;

constexpr double kMidnight = 1462406400.0;  // 2016-05-05T00:00:00Z

std::vector<std::uint8_t> block_of(const std::vector<std::vector<std::uint8_t>>& records) {
  std::vector<std::uint8_t> bytes;
  append_data_blocks(21, records, bytes);
  return bytes;
}

TEST(AsterixCat021Edition, Edition023ItemsFromHandWrittenOctets) {
  const std::vector<std::uint8_t> record = {
      0xFF,                                // FSPEC 1: FRN 1-7, FX
      0x95,                                // FSPEC 2: FRN 8 (210), 11 (150), 13 (152), FX
      0x50,                                // FSPEC 3: FRN 16 (160), 18 (170)
      0x15, 0x01,                          // 010: SAC 21, SIC 1
      0x90, 0x28,                          // 040: DCR, TST; ATP 1 (24-bit ICAO), ARC 1 (25 ft)
      0x3A, 0x98, 0x40,                    // 030: 0x3A9840 / 128 = 30000.5 s
      0x20, 0x00, 0x00,                    // 130 latitude: 0x200000 x 180/2^23 = 45 deg
      0xF0, 0x00, 0x00,                    // 130 longitude: -0x100000 x 180/2^23 = -22.5 deg
      0x3C, 0x66, 0x0C,                    // 080
      0x06, 0x40,                          // 140: 1600 x 6.25 = 10000 ft
      0x00, 0x07,                          // 090: PA (NUCp) 7
      0x08,                                // 210: link technology (MDS): not a MOPS version
      0x80, 0x64,                          // 150: Mach, 100 x 0.001
      0x40, 0x00,                          // 152: 0x4000 x 360/2^16 = 90 deg
      0xFF, 0x00,                          // 160 GS: -256 / 16384 NM/s (two's complement, no RE)
      0x80, 0x00,                          // 160 TA: 180 deg
      0x10, 0x13, 0x38, 0x82, 0x08, 0x20,  // 170: "DAL8" and 4 spaces, 6 bits each
  };
  DecodedRecords out;
  DecodeCounters counters;
  decode_blocks(block_of({record}), kMidnight + 30000.0, out, counters,
                DecodeOptions{Cat021Edition::k0_23});
  ASSERT_EQ(counters.malformed_records(), 0u);
  ASSERT_EQ(out.cat021.size(), 1u);
  const Cat021Report& r = out.cat021[0];
  EXPECT_EQ(r.edition, Cat021Edition::k0_23);
  EXPECT_EQ(r.source->sac, 21);
  EXPECT_EQ(r.source->sic, 1);
  EXPECT_TRUE(r.descriptor->differential_correction);
  EXPECT_TRUE(r.descriptor->test_target);
  EXPECT_FALSE(r.descriptor->ground);
  EXPECT_EQ(r.descriptor->address_type, 0);        // 2.x's code of a 24-bit ICAO address
  EXPECT_EQ(r.descriptor->altitude_reporting, 0);  // 2.x's code of 25 ft
  EXPECT_DOUBLE_EQ(*r.time_of_applicability_position_s, 30000.5);
  EXPECT_DOUBLE_EQ(r.time_utc_s, kMidnight + 30000.5);
  EXPECT_DOUBLE_EQ(r.position->latitude_deg, 45.0);
  EXPECT_DOUBLE_EQ(r.position->longitude_deg, -22.5);
  EXPECT_EQ(*r.target_address, 0x3C660Cu);
  EXPECT_DOUBLE_EQ(*r.geometric_height_ft, 10000.0);
  EXPECT_EQ(r.quality->nucp_nic, 7);
  EXPECT_FALSE(r.quality->nacp.has_value());
  EXPECT_FALSE(r.mops_version.has_value());
  EXPECT_TRUE(r.air_speed->mach);
  EXPECT_DOUBLE_EQ(r.air_speed->value, 0.1);
  EXPECT_DOUBLE_EQ(*r.magnetic_heading_deg, 90.0);
  EXPECT_DOUBLE_EQ(r.ground_vector->ground_speed_nm_s, -256.0 / 16384.0);
  EXPECT_FALSE(r.ground_vector->range_exceeded);
  EXPECT_DOUBLE_EQ(r.ground_vector->track_angle_deg, 180.0);
  EXPECT_EQ(r.target_id->substr(0, 4), "DAL8");

  // The same octets read as 2.x run past the record: refused, counted as
  // of the other edition (the block reads whole as 0.23).
  DecodedRecords as_two;
  DecodeCounters two_counters;
  decode_blocks(block_of({record}), kMidnight + 30000.0, as_two, two_counters);
  EXPECT_TRUE(as_two.cat021.empty());
  EXPECT_EQ(two_counters.cat021_other_edition, 1u);
  EXPECT_EQ(two_counters.malformed_records(), 1u);
}

TEST(AsterixCat021Edition, AddressTypeAndAltitudeReportingCodesMapTo2x) {
  // 0.23 code -> 2.x code, for ATP and ARC.
  const std::uint8_t atp[8][2] = {{0, 1}, {1, 0}, {2, 2}, {3, 3}, {4, 4}, {5, 5}, {6, 6}, {7, 7}};
  const std::uint8_t arc[4][2] = {{0, 2}, {1, 0}, {2, 1}, {3, 3}};
  for (const auto& [v023, v2] : atp) {
    for (const auto& [arc023, arc2] : arc) {
      const std::vector<std::uint8_t> record = {0x40, static_cast<std::uint8_t>(0x00),
                                                static_cast<std::uint8_t>(v023 << 5 | arc023 << 3)};
      DecodedRecords out;
      DecodeCounters counters;
      decode_blocks(block_of({record}), kMidnight, out, counters,
                    DecodeOptions{Cat021Edition::k0_23});
      ASSERT_EQ(out.cat021.size(), 1u);
      EXPECT_EQ(out.cat021[0].descriptor->address_type, v2) << int(v023);
      EXPECT_EQ(out.cat021[0].descriptor->altitude_reporting, arc2) << int(arc023);
      // The encoder writes 0.23's codes back.
      Cat021Report again = out.cat021[0];
      EXPECT_EQ(encode_cat021_record(again), record);
    }
  }
}

TEST(AsterixCat021Edition, Edition023RoundTripThroughTheEncoderWithinLsb) {
  Cat021Report in;
  in.edition = Cat021Edition::k0_23;
  in.source = DataSource{25, 201};
  in.descriptor = AdsbDescriptor{};
  in.descriptor->ground = true;
  in.descriptor->no_selected_altitude = true;
  in.time_of_applicability_position_s = 45123.4;
  in.position = Wgs84Position{43.5710263, 16.4060640};
  in.target_address = 0x4CA123;
  in.geometric_height_ft = 36012.0;
  in.quality = AdsbQuality{};
  in.quality->nucp_nic = 5;
  in.flight_level = 350.3;
  in.air_speed = AirSpeed{false, 0.07};
  in.true_airspeed = TrueAirspeed{false, 451.2};
  in.magnetic_heading_deg = 271.3;
  in.barometric_vertical_rate = VerticalRate{false, -1520.0};
  in.geometric_vertical_rate = VerticalRate{false, 2013.0};
  in.ground_vector = GroundVector{false, 0.1234, 12.5};
  in.target_id = "EZY12KP ";
  DecodedRecords out;
  DecodeCounters counters;
  decode_blocks(block_of({encode_cat021_record(in)}), kMidnight + 45000.0, out, counters,
                DecodeOptions{Cat021Edition::k0_23});
  ASSERT_EQ(counters.malformed_records(), 0u);
  ASSERT_EQ(out.cat021.size(), 1u);
  const Cat021Report& r = out.cat021[0];
  EXPECT_EQ(r.source->sic, 201);
  EXPECT_TRUE(r.descriptor->ground);
  EXPECT_TRUE(r.descriptor->no_selected_altitude);
  EXPECT_EQ(r.descriptor->address_type, 0);
  EXPECT_NEAR(*r.time_of_applicability_position_s, 45123.4, 0.5 / 128);
  EXPECT_NEAR(r.position->latitude_deg, 43.5710263, 0.5 * 180.0 / 8388608.0);
  EXPECT_NEAR(r.position->longitude_deg, 16.4060640, 0.5 * 180.0 / 8388608.0);
  EXPECT_EQ(*r.target_address, 0x4CA123u);
  EXPECT_NEAR(*r.geometric_height_ft, 36012.0, 3.125);
  EXPECT_EQ(r.quality->nucp_nic, 5);
  EXPECT_NEAR(*r.flight_level, 350.3, 0.125);
  EXPECT_NEAR(r.air_speed->value, 0.07, 0.5 / 16384.0);
  EXPECT_NEAR(r.true_airspeed->speed_kt, 451.2, 0.5);
  EXPECT_NEAR(*r.magnetic_heading_deg, 271.3, 0.5 * 360.0 / 65536.0);
  EXPECT_NEAR(r.barometric_vertical_rate->rate_ft_min, -1520.0, 3.125);
  EXPECT_NEAR(r.geometric_vertical_rate->rate_ft_min, 2013.0, 3.125);
  EXPECT_NEAR(r.ground_vector->ground_speed_nm_s, 0.1234, 0.5 / 16384.0);
  EXPECT_NEAR(r.ground_vector->track_angle_deg, 12.5, 0.5 * 360.0 / 65536.0);
  EXPECT_EQ(*r.target_id, "EZY12KP ");
  // Items 0.23 lacks are neither written nor read.
  EXPECT_FALSE(r.position_high_resolution.has_value());
  EXPECT_FALSE(r.time_of_reception_position_s.has_value());

  // As an ADS-B report: NUCp is no NIC, and 0.23 carries no NACp.
  AdsbCounters adsb;
  const auto report = adsb_from_report(r, adsb);
  ASSERT_TRUE(report.has_value());
  EXPECT_EQ(report->address, 0x4CA123u);
  EXPECT_EQ(report->source_id, 25 * 256 + 201);
  EXPECT_NEAR(report->time_s, kMidnight + 45123.4, 0.5 / 128);
  EXPECT_NEAR(report->position.height_m, 36012.0 * 0.3048, 1.0);
  EXPECT_EQ(report->nic, -1);
  EXPECT_EQ(report->nacp, -1);
  EXPECT_EQ(adsb.without_nacp, 1u);
}

TEST(AsterixCat021Edition, A2xRecordReadAsEdition023IsOfTheOtherEdition) {
  Cat021Report in;
  in.source = DataSource{1, 2};
  in.time_of_applicability_position_s = 100.0;
  in.position_high_resolution = Wgs84Position{45.0, 16.0};
  in.target_address = 0x123456;
  in.time_of_transmission_s = 100.5;  // FRN 28: spare in 0.23
  const auto block = block_of({encode_cat021_record(in), encode_cat021_record(in)});
  DecodedRecords out;
  DecodeCounters counters;
  decode_blocks(block, kMidnight, out, counters, DecodeOptions{Cat021Edition::k0_23});
  EXPECT_TRUE(out.cat021.empty());
  EXPECT_EQ(counters.cat021_other_edition, 1u);  // once per block: its rest is lost
  EXPECT_EQ(counters.item_beyond_uap, 0u);
  // A record neither edition reads keeps its own reason.
  const std::vector<std::uint8_t> broken = {0x80, 0x01};  // 010 cut short
  DecodeCounters broken_counters;
  decode_blocks(block_of({broken}), kMidnight, out, broken_counters,
                DecodeOptions{Cat021Edition::k0_23});
  EXPECT_EQ(broken_counters.truncated_record, 1u);
  EXPECT_EQ(broken_counters.cat021_other_edition, 0u);
  // And read as 2.x, the block decodes.
  DecodedRecords two;
  DecodeCounters two_counters;
  decode_blocks(block, kMidnight, two, two_counters);
  EXPECT_EQ(two.cat021.size(), 2u);
  EXPECT_EQ(two_counters.malformed_records(), 0u);
}

// A 0.23 record whose first octets make a whole 2.x record by chance (010,
// 040, 030, 130, 080, 140: 18 octets, of which 2.x takes 15 as 010, 040,
// 161, 015, 071, 130) leaves a broken rest: the block, read whole as 0.23,
// is of the other edition, and the chance record is not kept.
TEST(AsterixCat021Edition, ARecordThatFitsTheWrongEditionByChanceIsNotKept) {
  Cat021Report in;
  in.edition = Cat021Edition::k0_23;
  in.source = DataSource{21, 7};
  in.descriptor = AdsbDescriptor{};
  in.time_of_applicability_position_s = 36000.0;
  in.position = Wgs84Position{45.1, 16.2};
  in.target_address = 0x4CA123;
  in.geometric_height_ft = 36000.0;
  const auto block = block_of({encode_cat021_record(in)});
  DecodedRecords out;
  DecodeCounters counters;
  decode_blocks(block, kMidnight + 36000.0, out, counters);
  EXPECT_TRUE(out.cat021.empty());
  EXPECT_EQ(counters.cat021_records, 0u);
  EXPECT_EQ(counters.cat021_other_edition, 1u);
  EXPECT_EQ(counters.malformed_records(), 1u);
  EXPECT_EQ(counters.blocks, 1u);
}

TEST(AsterixCat021Edition, EditionNames) {
  for (const char* two : {"2", "2.1", "2.4", "2.5", "2.6"}) {
    EXPECT_EQ(parse_cat021_edition(two), Cat021Edition::k2) << two;
  }
  EXPECT_EQ(parse_cat021_edition("0.23"), Cat021Edition::k0_23);
  for (const char* bad : {"", "0.26", "2.7", "1.0", "v2", "0.230"}) {
    EXPECT_FALSE(parse_cat021_edition(bad).has_value()) << bad;
  }
  EXPECT_STREQ(to_string(Cat021Edition::k0_23), "0.23");
  EXPECT_STREQ(to_string(Cat021Edition::k2), "2.x");
}

}  // namespace
