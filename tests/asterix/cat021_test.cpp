// CAT021 ADS-B target reports: each decoded item of hand-made records, the
// items only skipped (every format of the edition 2.x UAP, RE and SP
// included), truncated and malformed records, the conversion to
// radbias::AdsbReport and back, the encoder round trip, and ADS-B through a
// pcap beside plots.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "../own_directory.h"
#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/pcap_writer.h"
#include "radbias/asterix/time_of_day.h"

namespace {

using namespace radbias::asterix;
using Bytes = std::vector<std::uint8_t>;
namespace fs = std::filesystem;

constexpr double kMidnight = 1462406400.0;  // 2016-05-05T00:00:00Z
constexpr double kDegPerRad = 180.0 / std::numbers::pi;

Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Bytes block(std::uint8_t category, const Bytes& body) {
  const std::size_t len = body.size() + 3;
  return Bytes{category, static_cast<std::uint8_t>(len >> 8), static_cast<std::uint8_t>(len)} +
         body;
}

// A record of the given (FRN, item octets), FRNs ascending: the FSPEC
// computed here, independently of the encoder.
Bytes record(const std::vector<std::pair<int, Bytes>>& items) {
  Bytes fspec;
  Bytes body;
  for (const auto& [frn, octets] : items) {
    const std::size_t octet = static_cast<std::size_t>(frn - 1) / 7;
    if (fspec.size() <= octet) fspec.resize(octet + 1, 0);
    fspec[octet] |= static_cast<std::uint8_t>(0x80 >> ((frn - 1) % 7));
    body = body + octets;
  }
  for (std::size_t i = 0; i + 1 < fspec.size(); ++i) fspec[i] |= 1;
  return fspec + body;
}

Bytes be(std::uint64_t v, int octets) {
  Bytes b;
  for (int i = octets - 1; i >= 0; --i) b.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return b;
}
Bytes tod(double s) { return be(static_cast<std::uint64_t>(s * 128.0), 3); }
Bytes twos(std::int64_t v, int octets) {
  return be(static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << (8 * octets)) - 1), octets);
}

struct Decoded {
  DecodedRecords records;
  DecodeCounters counters;
};

Decoded decode(const Bytes& bytes, double reference_utc_s = kMidnight + 27000.0) {
  Decoded d;
  decode_blocks(bytes, reference_utc_s, d.records, d.counters);
  return d;
}

// 010, 040 (two octets), 071, 131, 080, 140, 090 (three octets), 145,
// 157, 160: the items an ADS-B report is made of.
const Bytes kAdsbRecord = record(
    {{1, {0x19, 0x01}},
     {2, {0x01, 0x00}},
     {5, tod(27354.5)},
     {7, be(1u << 28, 4) + twos(-(std::int64_t{1} << 27), 4)},  // 45 N, 22.5 W
     {11, {0x3C, 0x66, 0x0C}},
     {16, twos(5600, 2)},         // 35000 ft
     {17, {0x71, 0xD3, 0x32}},    // NUCr 3, NIC 8; NIC baro 1, SIL 2, NACp 9; SILS 1, SDA 2, GVA 1
     {21, twos(1400, 2)},         // FL 350
     {25, be(-320 & 0x7FFF, 2)},  // -2000 ft/min
     {26, be(0x0800, 2) + be(0xC000, 2)}});  // 0.125 NM/s, 270 deg

TEST(AsterixCat021, EachItemDecodes) {
  // The ICAO 6-bit text "DLH4AB  ".
  std::uint64_t id = 0;
  for (unsigned c : {4u, 12u, 8u, 52u, 1u, 2u, 32u, 32u}) id = id << 6 | c;
  const Bytes body = record({
      {1, {0x19, 0x01}},
      {2, {0x0B, 0x31, 0x00}},  // ATP 0, ARC 1, RAB; SIM, TST; a second extent (skipped)
      {3, {0x0F, 0xFF}},        // track number 4095
      {5, tod(27354.6015625)},
      {6, twos(2120533, 3) + twos(-1000000, 3)},
      {7, be(1u << 28, 4) + twos(-(std::int64_t{1} << 27), 4)},
      {8, tod(27354.25)},
      {9, be(0x8000 | 800, 2)},   // Mach 0.8
      {10, be(0x8000 | 480, 2)},  // RE, 480 kt
      {11, {0x3C, 0x66, 0x0C}},
      {12, tod(27354.5)},
      {14, tod(27354.75)},
      {16, twos(-16, 2)},              // -100 ft
      {17, {0x71, 0xD3, 0x33, 0x70}},  // ... and a third extent: PIC 7
      {18, {0x52}},                    // VNS, version 2, 1090 ES
      {21, twos(-4, 2)},               // FL -1
      {22, be(0x4000, 2)},             // 90 deg
      {24, be(-320 & 0x7FFF, 2)},
      {25, be(0x8000 | 160, 2)},            // RE, +1000 ft/min
      {26, be(0x8800, 2) + be(0xC000, 2)},  // RE, 0.125 NM/s, 270 deg
      {28, tod(27355.0)},
      {29, be(id, 6)},
  });
  const Decoded d = decode(block(21, body));
  ASSERT_EQ(d.records.cat021.size(), 1u) << d.counters.malformed_records();
  EXPECT_EQ(d.counters.cat021_records, 1u);
  EXPECT_EQ(d.counters.malformed_records() + d.counters.malformed_blocks(), 0u);
  const Cat021Report& r = d.records.cat021[0];
  EXPECT_EQ(r.source->radar_id(), 0x1901);
  EXPECT_EQ(r.descriptor->address_type, 0);
  EXPECT_EQ(r.descriptor->altitude_reporting, 1);
  EXPECT_FALSE(r.descriptor->range_check);
  EXPECT_TRUE(r.descriptor->fixed_transponder);
  EXPECT_TRUE(r.descriptor->has_first_extent);
  EXPECT_TRUE(r.descriptor->simulated);
  EXPECT_TRUE(r.descriptor->test_target);
  EXPECT_FALSE(r.descriptor->ground);
  EXPECT_EQ(*r.track_number, 4095);
  EXPECT_EQ(*r.time_of_applicability_position_s, 27354.6015625);
  EXPECT_EQ(*r.time_of_applicability_velocity_s, 27354.25);
  EXPECT_EQ(*r.time_of_reception_position_s, 27354.5);
  EXPECT_EQ(*r.time_of_reception_velocity_s, 27354.75);
  EXPECT_EQ(*r.time_of_transmission_s, 27355.0);
  EXPECT_EQ(r.time_utc_s, kMidnight + 27354.6015625);
  EXPECT_EQ(r.position->latitude_deg, 2120533 * (180.0 / 8388608.0));
  EXPECT_EQ(r.position->longitude_deg, -1000000 * (180.0 / 8388608.0));
  EXPECT_EQ(r.position_high_resolution->latitude_deg, 45.0);
  EXPECT_EQ(r.position_high_resolution->longitude_deg, -22.5);
  EXPECT_TRUE(r.air_speed->mach);
  EXPECT_DOUBLE_EQ(r.air_speed->value, 0.8);
  EXPECT_TRUE(r.true_airspeed->range_exceeded);
  EXPECT_EQ(r.true_airspeed->speed_kt, 480.0);
  EXPECT_EQ(*r.target_address, 0x3C660Cu);
  EXPECT_EQ(*r.geometric_height_ft, -100.0);
  EXPECT_EQ(r.quality->nucr_nacv, 3);
  EXPECT_EQ(r.quality->nucp_nic, 8);
  EXPECT_EQ(*r.quality->nic_baro, 1);
  EXPECT_EQ(*r.quality->sil, 2);
  EXPECT_EQ(*r.quality->nacp, 9);
  EXPECT_EQ(*r.quality->sil_supplement, 1);
  EXPECT_EQ(*r.quality->sda, 2);
  EXPECT_EQ(*r.quality->gva, 1);
  EXPECT_EQ(*r.quality->pic, 7);
  EXPECT_TRUE(r.mops_version->not_supported);
  EXPECT_EQ(r.mops_version->version, 2);
  EXPECT_EQ(r.mops_version->link, 2);
  EXPECT_EQ(*r.flight_level, -1.0);
  EXPECT_EQ(*r.magnetic_heading_deg, 90.0);
  EXPECT_FALSE(r.barometric_vertical_rate->range_exceeded);
  EXPECT_EQ(r.barometric_vertical_rate->rate_ft_min, -2000.0);
  EXPECT_TRUE(r.geometric_vertical_rate->range_exceeded);
  EXPECT_EQ(r.geometric_vertical_rate->rate_ft_min, 1000.0);
  EXPECT_TRUE(r.ground_vector->range_exceeded);
  EXPECT_EQ(r.ground_vector->ground_speed_nm_s, 0.125);
  EXPECT_EQ(r.ground_vector->track_angle_deg, 270.0);
  EXPECT_EQ(*r.target_id, "DLH4AB  ");
}

TEST(AsterixCat021, QualityExtentsAbsentAreEmpty) {
  const Decoded d = decode(block(21, record({{1, {1, 2}}, {17, {0x10}}})));
  ASSERT_EQ(d.records.cat021.size(), 1u);
  const AdsbQuality& q = *d.records.cat021[0].quality;
  EXPECT_EQ(q.nucp_nic, 8);
  EXPECT_FALSE(q.nacp.has_value());
  EXPECT_FALSE(q.sda.has_value());
  EXPECT_FALSE(q.pic.has_value());
  EXPECT_FALSE(d.records.cat021[0].descriptor.has_value());
  EXPECT_TRUE(std::isnan(d.records.cat021[0].time_utc_s));  // neither 071 nor 073
}

TEST(AsterixCat021, TimeOfReceptionDatesAReportWithoutTimeOfApplicability) {
  // 073 at 23:59:59.5, received just after midnight: the day before.
  const Decoded d = decode(block(21, record({{1, {1, 2}}, {12, tod(86399.5)}})), kMidnight + 0.25);
  ASSERT_EQ(d.records.cat021.size(), 1u);
  EXPECT_EQ(d.records.cat021[0].time_utc_s, kMidnight - 0.5);
  // A time of day beyond 24 h: dropped and counted, the record kept.
  const Decoded bad = decode(block(21, record({{1, {1, 2}}, {5, {0xFF, 0xFF, 0xFF}}})));
  EXPECT_EQ(bad.counters.bad_time_of_day, 1u);
  ASSERT_EQ(bad.records.cat021.size(), 1u);
  EXPECT_FALSE(bad.records.cat021[0].time_of_applicability_position_s.has_value());
}

TEST(AsterixCat021, EveryOtherItemIsSkippedByItsLength) {
  const Bytes body = record({
      {1, {0x19, 0x01}},
      {4, {0x07}},                                         // 015 service identification
      {13, be(0x40000000, 4)},                             // 074
      {15, be(0x40000000, 4)},                             // 076
      {19, {0x0A, 0xBC}},                                  // 070
      {20, {0xFF, 0x00}},                                  // 230
      {23, {0x00}},                                        // 200
      {27, {0x00, 0x20}},                                  // 165
      {30, {0x03}},                                        // 020
      {31, {0x90, 0x00, 0x20, 0x05}},                      // 220 compound: WS, TRB
      {32, {0x00, 0x64}},                                  // 146
      {33, {0x00, 0x64}},                                  // 148
      {34, Bytes{0xC0, 0x01, 0x00, 2} + Bytes(30, 0xEE)},  // 110: TIS (2 octets), TID 2 x 15
      {35, {0x08}},                                        // 016
      {36, {0x00}},                                        // 008
      {37, {0x01, 0x10}},                                  // 271 extended, 2 octets
      {38, {0xB5}},                                        // 132
      {39, Bytes{1} + Bytes(8, 0x30)},                     // 250 repetitive 1 x 8
      {40, Bytes(7, 0x11)},                                // 260
      {41, {0x02}},                                        // 400
      {42, {0x81, 0x01, 0x01, 0x80, 12, 34}},  // 295: AOS and ARA (fourth primary octet)
      {48, {3, 9, 9}},                         // RE
      {49, {2, 7}},                            // SP
  });
  const Decoded d = decode(block(21, body + kAdsbRecord) + block(48, {0x80, 1, 2}));
  EXPECT_EQ(d.counters.malformed_records(), 0u);
  ASSERT_EQ(d.records.cat021.size(), 2u);
  EXPECT_EQ(d.records.cat021[0].source->radar_id(), 0x1901);
  EXPECT_FALSE(d.records.cat021[0].position.has_value());
  EXPECT_EQ(*d.records.cat021[1].target_address, 0x3C660Cu);  // the record after them
  EXPECT_EQ(d.records.cat048.size(), 1u);                     // and the block after
}

TEST(AsterixCat021, ARecordWithReAndSpFieldsKeepsItsItems) {
  const Bytes body = record({{1, {0x19, 0x01}},
                             {11, {0xAB, 0xCD, 0xEF}},
                             {48, Bytes{6, 0x80, 0x01, 0x02, 0x03, 0x04}},
                             {49, Bytes{4, 0xDE, 0xAD, 0x00}}});
  const Decoded d = decode(block(21, body + body));
  EXPECT_EQ(d.counters.malformed_records(), 0u);
  ASSERT_EQ(d.records.cat021.size(), 2u);
  EXPECT_EQ(*d.records.cat021[1].target_address, 0xABCDEFu);
}

TEST(AsterixCat021, MalformedRecordsAreCountedByReason) {
  // 131 announced, 5 of its 8 octets there.
  EXPECT_EQ(decode(block(21, record({{7, {1, 2, 3, 4, 5}}}))).counters.truncated_record, 1u);
  // 090 whose FX chain never ends.
  EXPECT_EQ(decode(block(21, record({{17, {0x01, 0x01}}}))).counters.truncated_record, 1u);
  // 250 announcing 2 x 8 octets, 8 there.
  EXPECT_EQ(decode(block(21, record({{39, Bytes{2} + Bytes(8, 0)}}))).counters.truncated_record,
            1u);
  // 110's TID announcing 2 x 15 octets, 15 there.
  EXPECT_EQ(
      decode(block(21, record({{34, Bytes{0x40, 2} + Bytes(15, 0)}}))).counters.truncated_record,
      1u);
  // RE of length 6 with 3 octets.
  EXPECT_EQ(decode(block(21, record({{48, {6, 1, 2}}}))).counters.truncated_record, 1u);
  // SP of length 0.
  EXPECT_EQ(decode(block(21, record({{49, {0}}}))).counters.bad_explicit_length, 1u);
  // FRN 43-47 are spare.
  for (int frn = 43; frn <= 47; ++frn) {
    const Decoded d = decode(block(21, record({{1, {1, 2}}, {frn, {}}})));
    EXPECT_EQ(d.counters.item_beyond_uap, 1u) << frn;
    EXPECT_TRUE(d.records.cat021.empty());
  }
  // FRN 50 does not exist.
  EXPECT_EQ(
      decode(block(21, {0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x01, 0x40})).counters.item_beyond_uap,
      1u);
  // 220 announcing a spare subfield (bit 4), and 295 its 24th (there are 23).
  EXPECT_EQ(decode(block(21, record({{31, {0x08}}}))).counters.undefined_subfield, 1u);
  EXPECT_EQ(
      decode(block(21, record({{42, {0x01, 0x01, 0x01, 0x20, 0}}}))).counters.undefined_subfield,
      1u);
  // A bad record loses the rest of its block, not the next block.
  const Decoded d = decode(block(21, kAdsbRecord + record({{7, {1, 2}}})) + block(21, kAdsbRecord));
  EXPECT_EQ(d.counters.truncated_record, 1u);
  EXPECT_EQ(d.records.cat021.size(), 2u);
}

TEST(AsterixCat021, RawStreamStartingWithCat021IsAsterix) {
  EXPECT_TRUE(starts_with_asterix_block(block(21, kAdsbRecord)));
  // FRN 7 is 131 (8 octets) in 2.x, 090 (2) in 0.23: two octets are a
  // record of 0.23, which a raw stream may be; one octet is neither's.
  EXPECT_TRUE(starts_with_asterix_block(block(21, record({{7, {1, 2}}}))));
  EXPECT_FALSE(starts_with_asterix_block(block(21, record({{7, {1}}}))));
}

TEST(AsterixAdsb, ReportFromCat021) {
  const Decoded d = decode(block(21, kAdsbRecord));
  ASSERT_EQ(d.records.cat021.size(), 1u);
  AdsbCounters counters;
  const auto a = adsb_from_report(d.records.cat021[0], counters);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->time_s, kMidnight + 27354.5);
  EXPECT_EQ(a->address, 0x3C660Cu);
  EXPECT_EQ(a->source_id, 0x1901);
  EXPECT_DOUBLE_EQ(a->position.latitude_rad * kDegPerRad, 45.0);
  EXPECT_DOUBLE_EQ(a->position.longitude_rad * kDegPerRad, -22.5);
  EXPECT_DOUBLE_EQ(a->position.height_m, 35000.0 * 0.3048);
  EXPECT_DOUBLE_EQ(a->pressure_altitude_m, 350.0 * 30.48);
  EXPECT_EQ(a->nacp, 9);
  EXPECT_EQ(a->nic, 8);
  // 0.125 NM/s on 270 deg: due west; -2000 ft/min.
  EXPECT_NEAR(a->east_mps, -0.125 * 1852.0, 1e-9);
  EXPECT_NEAR(a->north_mps, 0.0, 1e-9);
  EXPECT_DOUBLE_EQ(a->up_mps, -2000.0 * 0.3048 / 60.0);
  EXPECT_EQ(counters.adsb_reports, 1u);
  EXPECT_EQ(counters.without_nacp + counters.without_geometric_height, 0u);
}

TEST(AsterixAdsb, ReportsThatAreNotUsableAreCounted) {
  Cat021Report r;
  r.source = DataSource{1, 2};
  r.time_utc_s = kMidnight;
  r.target_address = 0x123456;
  AdsbCounters counters;
  EXPECT_FALSE(adsb_from_report(r, counters));  // no position
  r.position = Wgs84Position{10.0, 20.0};
  EXPECT_TRUE(adsb_from_report(r, counters));
  r.descriptor = AdsbDescriptor{};
  r.descriptor->address_type = 3;  // anonymous
  EXPECT_FALSE(adsb_from_report(r, counters));
  r.descriptor->address_type = 0;
  r.position_high_resolution = Wgs84Position{95.0, 20.0};  // preferred, and out of range
  EXPECT_FALSE(adsb_from_report(r, counters));
  r.position_high_resolution.reset();
  r.target_address.reset();
  EXPECT_FALSE(adsb_from_report(r, counters));
  r.target_address = 0x123456;
  r.time_utc_s = kNaN;
  EXPECT_FALSE(adsb_from_report(r, counters));
  r.time_utc_s = kMidnight;
  r.source.reset();
  EXPECT_FALSE(adsb_from_report(r, counters));
  EXPECT_EQ(counters.reports, 7u);
  EXPECT_EQ(counters.adsb_reports, 1u);
  EXPECT_EQ(counters.without_position, 1u);
  EXPECT_EQ(counters.not_icao_address, 1u);
  EXPECT_EQ(counters.bad_position, 1u);
  EXPECT_EQ(counters.without_address, 1u);
  EXPECT_EQ(counters.without_time, 1u);
  EXPECT_EQ(counters.without_source, 1u);
  EXPECT_EQ(counters.without_geometric_height, 1u);
  EXPECT_EQ(counters.without_nacp, 1u);
}

TEST(AsterixAdsb, ValuesBeyondTheirRangeOrOfMopsVersion0AreUnknown) {
  Cat021Report r;
  r.source = DataSource{1, 2};
  r.time_utc_s = kMidnight;
  r.target_address = 0x123456;
  r.position = Wgs84Position{10.0, 20.0};
  r.geometric_height_ft = kGeometricHeightAboveRangeFt;  // "greater than"
  r.ground_vector = GroundVector{true, 1.0, 90.0};
  r.geometric_vertical_rate = VerticalRate{true, 6000.0};
  r.quality = AdsbQuality{};
  r.quality->nucp_nic = 7;
  r.mops_version = MopsVersion{false, 0, 2};  // DO-260: the field is a NUCp
  AdsbCounters counters;
  const auto a = adsb_from_report(r, counters);
  ASSERT_TRUE(a.has_value());
  EXPECT_TRUE(std::isnan(a->position.height_m));
  EXPECT_TRUE(std::isnan(a->east_mps));
  EXPECT_TRUE(std::isnan(a->north_mps));
  EXPECT_TRUE(std::isnan(a->up_mps));
  EXPECT_TRUE(std::isnan(a->pressure_altitude_m));
  EXPECT_EQ(a->nic, -1);
  EXPECT_EQ(a->nacp, -1);
  r.mops_version->version = 1;
  EXPECT_EQ(adsb_from_report(r, counters)->nic, 7);
}

radbias::AdsbReport sample_adsb(double time_s, std::uint32_t address) {
  radbias::AdsbReport a;
  a.time_s = time_s;
  a.address = address;
  a.source_id = 0x1915;
  a.position.latitude_rad = 45.8123456789 / kDegPerRad;
  a.position.longitude_rad = -179.9999999 / kDegPerRad;
  a.position.height_m = 10972.8 + 1.234;
  a.pressure_altitude_m = 10668.0;
  a.nacp = 10;
  a.nic = 8;
  a.east_mps = -150.3;
  a.north_mps = 180.7;
  a.up_mps = -5.1;
  return a;
}

void expect_same_adsb(const radbias::AdsbReport& in, const radbias::AdsbReport& out) {
  EXPECT_EQ(out.address, in.address);
  EXPECT_EQ(out.source_id, in.source_id);
  EXPECT_NEAR(out.time_s, in.time_s, 0.5 / 128.0);
  const double lsb_rad = 180.0 / 1073741824.0 / kDegPerRad;
  EXPECT_NEAR(out.position.latitude_rad, in.position.latitude_rad, 0.5 * lsb_rad);
  EXPECT_NEAR(out.position.longitude_rad, in.position.longitude_rad, 0.5 * lsb_rad);
  EXPECT_NEAR(out.position.height_m, in.position.height_m, 0.5 * 6.25 * 0.3048);
  EXPECT_NEAR(out.pressure_altitude_m, in.pressure_altitude_m, 0.125 * 30.48);
  EXPECT_EQ(out.nacp, in.nacp);
  EXPECT_EQ(out.nic, in.nic);
  // Speed within half its LSB, and its direction within half of the angle's.
  const double speed_lsb = 1852.0 / 16384.0;
  EXPECT_NEAR(std::hypot(out.east_mps, out.north_mps), std::hypot(in.east_mps, in.north_mps),
              0.5 * speed_lsb + 1e-9);
  EXPECT_NEAR(std::atan2(out.east_mps, out.north_mps), std::atan2(in.east_mps, in.north_mps),
              0.5 * 2.0 * std::numbers::pi / 65536.0 + 1e-12);
  EXPECT_NEAR(out.up_mps, in.up_mps, 0.5 * 6.25 * 0.3048 / 60.0);
}

TEST(AsterixAdsb, RoundTripThroughCat021WithinLsb) {
  const radbias::AdsbReport in = sample_adsb(kMidnight + 86399.999, 0xABCDEF);
  std::vector<std::vector<std::uint8_t>> records{encode_cat021_record(report_from_adsb(in))};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(21, records, bytes);
  const Decoded d = decode(bytes, in.time_s);
  ASSERT_EQ(d.records.cat021.size(), 1u);
  EXPECT_EQ(d.counters.malformed_records(), 0u);
  AdsbCounters counters;
  const auto out = adsb_from_report(d.records.cat021[0], counters);
  ASSERT_TRUE(out.has_value());
  expect_same_adsb(in, *out);
  // Unknowns stay unknown.
  radbias::AdsbReport bare = in;
  bare.position.height_m = kNaN;
  bare.pressure_altitude_m = kNaN;
  bare.nacp = -1;
  bare.nic = -1;
  bare.east_mps = bare.north_mps = bare.up_mps = kNaN;
  records = {encode_cat021_record(report_from_adsb(bare))};
  bytes.clear();
  append_data_blocks(21, records, bytes);
  const Decoded b = decode(bytes, in.time_s);
  ASSERT_EQ(b.records.cat021.size(), 1u);
  const auto back = adsb_from_report(b.records.cat021[0], counters);
  ASSERT_TRUE(back.has_value());
  EXPECT_TRUE(std::isnan(back->position.height_m));
  EXPECT_TRUE(std::isnan(back->pressure_altitude_m));
  EXPECT_EQ(back->nacp, -1);
  EXPECT_EQ(back->nic, -1);
  EXPECT_TRUE(std::isnan(back->east_mps) && std::isnan(back->north_mps) &&
              std::isnan(back->up_mps));
}

TEST(AsterixAdsb, EncoderRoundTripOfEveryWrittenItem) {
  Cat021Report in;
  in.source = DataSource{0x19, 0x15};
  in.descriptor = AdsbDescriptor{};
  in.descriptor->altitude_reporting = 1;
  in.descriptor->has_first_extent = true;
  in.descriptor->ground = true;
  in.descriptor->confidence_level = 1;
  in.track_number = 1234;
  in.time_of_applicability_position_s = 100.0;
  in.time_of_applicability_velocity_s = 100.25;
  in.time_of_reception_position_s = 100.5;
  in.time_of_reception_velocity_s = 100.75;
  in.time_of_transmission_s = 101.0;
  in.position = Wgs84Position{-33.5, 151.25};
  in.position_high_resolution = Wgs84Position{-33.50001, 180.0};  // +180 wraps to -180
  in.air_speed = AirSpeed{false, 0.07};
  in.true_airspeed = TrueAirspeed{false, 455.0};
  in.target_address = 0x7C1234;
  in.geometric_height_ft = -1250.0;
  in.quality = AdsbQuality{};
  in.quality->nucp_nic = 6;
  in.quality->pic = 9;
  in.mops_version = MopsVersion{false, 1, 2};
  in.flight_level = -10.25;
  in.magnetic_heading_deg = 359.99;
  in.barometric_vertical_rate = VerticalRate{false, -6400.0};
  in.geometric_vertical_rate = VerticalRate{true, 3200.0};
  in.ground_vector = GroundVector{false, 0.1234, 12.34};
  in.target_id = "QFA1";
  std::vector<std::vector<std::uint8_t>> records{encode_cat021_record(in)};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(21, records, bytes);
  const Decoded d = decode(bytes, kMidnight);
  ASSERT_EQ(d.records.cat021.size(), 1u);
  const Cat021Report& r = d.records.cat021[0];
  EXPECT_EQ(r.source->radar_id(), 0x1915);
  EXPECT_EQ(r.descriptor->altitude_reporting, 1);
  EXPECT_TRUE(r.descriptor->ground);
  EXPECT_EQ(r.descriptor->confidence_level, 1);
  EXPECT_EQ(*r.track_number, 1234);
  EXPECT_EQ(*r.time_of_applicability_position_s, 100.0);
  EXPECT_EQ(*r.time_of_applicability_velocity_s, 100.25);
  EXPECT_EQ(*r.time_of_reception_position_s, 100.5);
  EXPECT_EQ(*r.time_of_reception_velocity_s, 100.75);
  EXPECT_EQ(*r.time_of_transmission_s, 101.0);
  EXPECT_NEAR(r.position->latitude_deg, -33.5, 0.5 * 180.0 / 8388608.0);
  EXPECT_NEAR(r.position->longitude_deg, 151.25, 0.5 * 180.0 / 8388608.0);
  EXPECT_NEAR(r.position_high_resolution->latitude_deg, -33.50001, 0.5 * 180.0 / 1073741824.0);
  EXPECT_EQ(r.position_high_resolution->longitude_deg, -180.0);
  EXPECT_FALSE(r.air_speed->mach);
  EXPECT_NEAR(r.air_speed->value, 0.07, 0.5 / 16384.0);
  EXPECT_EQ(r.true_airspeed->speed_kt, 455.0);
  EXPECT_EQ(*r.target_address, 0x7C1234u);
  EXPECT_EQ(*r.geometric_height_ft, -1250.0);
  EXPECT_EQ(r.quality->nucp_nic, 6);
  EXPECT_EQ(*r.quality->nacp, 0);  // the extents before PIC go out as zeros
  EXPECT_EQ(*r.quality->pic, 9);
  EXPECT_EQ(r.mops_version->version, 1);
  EXPECT_EQ(*r.flight_level, -10.25);
  EXPECT_NEAR(*r.magnetic_heading_deg, 359.99, 0.5 * 360.0 / 65536.0);
  EXPECT_EQ(r.barometric_vertical_rate->rate_ft_min, -6400.0);
  EXPECT_TRUE(r.geometric_vertical_rate->range_exceeded);
  EXPECT_EQ(r.geometric_vertical_rate->rate_ft_min, 3200.0);
  EXPECT_NEAR(r.ground_vector->ground_speed_nm_s, 0.1234, 0.5 / 16384.0);
  EXPECT_NEAR(r.ground_vector->track_angle_deg, 12.34, 0.5 * 360.0 / 65536.0);
  EXPECT_EQ(*r.target_id, "QFA1    ");
}

class AsterixAdsbFiles : public radbias::testing::OwnDirectoryTest {};

TEST_F(AsterixAdsbFiles, PcapWithPlotsAndAdsbReadsBackBoth) {
  std::vector<radbias::Plot> plots;
  std::vector<radbias::AdsbReport> adsb;
  for (int k = 0; k < 40; ++k) {
    radbias::Plot p;
    p.time_s = kMidnight + 100.0 + k;
    p.radar_id = 0x0101;
    p.target_id = 0xABCDEF;
    p.measurement.range_m = 60000.0 + 50.0 * k;
    p.measurement.azimuth_rad = 0.01 * k;
    p.measurement.elevation_rad = kNaN;
    p.measurement.altitude_m = 9144.0;
    plots.push_back(p);
    // Two aircraft, twice a second, of two ground stations; in reverse order.
    for (int half = 0; half < 2; ++half) {
      radbias::AdsbReport a = sample_adsb(kMidnight + 139.7 - k - 0.5 * half, 0xABCDEF);
      a.source_id = static_cast<std::uint16_t>(0x1501 + (k % 2));
      adsb.push_back(a);
    }
  }
  ASSERT_TRUE(write_asterix_pcap(path("both.pcap"), plots, {}, adsb).ok());
  const auto read = read_asterix_plots(path("both.pcap"));
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->decode.malformed_records() + read->decode.malformed_blocks(), 0u);
  EXPECT_EQ(read->plots.size(), plots.size());
  ASSERT_EQ(read->adsb_reports.size(), adsb.size());
  EXPECT_EQ(read->adsb.adsb_reports, adsb.size());
  EXPECT_EQ(read->duplicate_adsb_reports, 0u);
  std::vector<radbias::AdsbReport> expected(adsb.rbegin(), adsb.rend());  // in time order
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE(i);
    if (i > 0) {
      EXPECT_GE(read->adsb_reports[i].time_s, read->adsb_reports[i - 1].time_s);
    }
    expect_same_adsb(expected[i], read->adsb_reports[i]);
  }
  // The plots are written as before: write_plots_pcap's datagrams, in its
  // order, with the CAT021 ones (on their own group) between them.
  ASSERT_TRUE(write_plots_pcap(path("plots.pcap"), plots).ok());
  auto datagrams = [](const std::string& file, bool cat021) {
    std::vector<Bytes> payloads;
    CaptureCounters counters;
    EXPECT_TRUE(read_pcap_datagrams(
                    file,
                    [&](std::span<const std::uint8_t> payload, double) {
                      if ((payload[0] == 21) == cat021)
                        payloads.emplace_back(payload.begin(), payload.end());
                    },
                    counters)
                    .ok());
    return payloads;
  };
  EXPECT_EQ(datagrams(path("both.pcap"), false), datagrams(path("plots.pcap"), false));
  EXPECT_FALSE(datagrams(path("both.pcap"), true).empty());
  EXPECT_TRUE(datagrams(path("plots.pcap"), true).empty());
}

TEST_F(AsterixAdsbFiles, RepeatedAdsbReportsAreDroppedUnlessKept) {
  std::vector<radbias::AdsbReport> adsb;
  for (int k = 0; k < 10; ++k) {
    const radbias::AdsbReport a = sample_adsb(kMidnight + 100.0 + k, 0x400000 + k);
    adsb.push_back(a);
    adsb.push_back(a);  // the same report from the redundant LAN
  }
  ASSERT_TRUE(write_asterix_pcap(path("twice.pcap"), {}, {}, adsb).ok());
  const auto read = read_asterix_plots(path("twice.pcap"));
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->adsb_reports.size(), 10u);
  EXPECT_EQ(read->duplicate_adsb_reports, 10u);
  AsterixReadOptions keep;
  keep.keep_duplicates = true;
  EXPECT_EQ(read_asterix_plots(path("twice.pcap"), keep)->adsb_reports.size(), 20u);
}

TEST_F(AsterixAdsbFiles, RawCat021StreamIsRead) {
  std::vector<std::vector<std::uint8_t>> records;
  records.reserve(5);
  for (int k = 0; k < 5; ++k) {
    records.push_back(
        encode_cat021_record(report_from_adsb(sample_adsb(kMidnight + 50.0 + k, 77))));
  }
  std::vector<std::uint8_t> bytes;
  append_data_blocks(21, records, bytes);
  std::ofstream(path("adsb.ast"), std::ios::binary)
      .write(reinterpret_cast<const char*>(bytes.data()),
             static_cast<std::streamsize>(bytes.size()));
  AsterixReadOptions options;
  options.reference_utc_s = kMidnight + 60.0;
  const auto read = read_asterix_plots(path("adsb.ast"), options);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->format, InputFormat::kRawAsterix);
  ASSERT_EQ(read->adsb_reports.size(), 5u);
  EXPECT_NEAR(read->adsb_reports[4].time_s, kMidnight + 54.0, 0.5 / 128.0);
  EXPECT_TRUE(read->plots.empty());
}

}  // namespace
