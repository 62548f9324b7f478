// The decoder on hand-made blocks: every malformed-input class refused and
// counted by its reason (and what follows still decoded), items skipped by
// length per the UAP, FL -1, and the date rule at midnight.
#include "radbias/asterix/decoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "radbias/asterix/time_of_day.h"

namespace {

using namespace radbias::asterix;
using Bytes = std::vector<std::uint8_t>;

// A block of `category` around `body` (LEN computed).
Bytes block(std::uint8_t category, const Bytes& body) {
  const std::size_t len = body.size() + 3;
  Bytes b;
  b.reserve(len);
  b.push_back(category);
  b.push_back(static_cast<std::uint8_t>(len >> 8));
  b.push_back(static_cast<std::uint8_t>(len & 0xFF));
  for (std::uint8_t octet : body) b.push_back(octet);
  return b;
}

Bytes operator+(Bytes a, const Bytes& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A valid CAT048 record: 010 (SAC 1, SIC 2) and 040.
const Bytes kGoodRecord{0x90, 0x01, 0x02, 0x10, 0x00, 0x40, 0x00};

struct Decoded {
  DecodedRecords records;
  DecodeCounters counters;
};

Decoded decode(const Bytes& bytes, double reference_utc_s = 0.0) {
  Decoded d;
  decode_blocks(bytes, reference_utc_s, d.records, d.counters);
  return d;
}

TEST(AsterixDecoder, GoodRecordDecodes) {
  const Decoded d = decode(block(48, kGoodRecord + kGoodRecord));
  ASSERT_EQ(d.records.cat048.size(), 2u);
  EXPECT_EQ(d.counters.malformed_blocks() + d.counters.malformed_records(), 0u);
  EXPECT_EQ(d.records.cat048[0].source->radar_id(), 0x0102);
  EXPECT_EQ(d.records.cat048[0].position->rho_nm, 16.0);
  EXPECT_EQ(d.records.cat048[0].position->theta_deg, 90.0);
}

TEST(AsterixMalformed, FewerThanThreeOctetsIsATruncatedBlock) {
  const Decoded d = decode(block(48, kGoodRecord) + Bytes{48, 0});
  EXPECT_EQ(d.counters.truncated_block, 1u);
  EXPECT_EQ(d.records.cat048.size(), 1u);  // the block before is kept
}

TEST(AsterixMalformed, LenBeyondTheDatagramIsATruncatedBlock) {
  Bytes b = block(48, kGoodRecord);
  b[2] += 1;
  const Decoded d = decode(b);
  EXPECT_EQ(d.counters.truncated_block, 1u);
  EXPECT_TRUE(d.records.cat048.empty());
}

TEST(AsterixMalformed, LenBelowThreeIsABadBlockLength) {
  for (std::uint8_t len : {0, 1, 2}) {
    const Decoded d = decode(Bytes{48, 0, len} + block(48, kGoodRecord));
    EXPECT_EQ(d.counters.bad_block_length, 1u);
    EXPECT_TRUE(d.records.cat048.empty());  // no resynchronisation after a bad LEN
  }
}

TEST(AsterixMalformed, UnknownCategoryIsSkippedByLen) {
  const Decoded d = decode(block(62, {0xFF, 0xFF, 0xFF}) + block(48, kGoodRecord));
  EXPECT_EQ(d.counters.unknown_category, 1u);
  EXPECT_EQ(d.records.cat048.size(), 1u);
}

TEST(AsterixMalformed, EmptyBlockIsCountedNotMalformed) {
  const Decoded d = decode(block(48, {}) + block(48, kGoodRecord));
  EXPECT_EQ(d.counters.empty_blocks, 1u);
  EXPECT_EQ(d.counters.malformed_blocks(), 0u);
  EXPECT_EQ(d.records.cat048.size(), 1u);
}

TEST(AsterixMalformed, FspecRunningPastTheBlock) {
  const Decoded d = decode(block(48, kGoodRecord + Bytes{0x01, 0x01}) + block(48, kGoodRecord));
  EXPECT_EQ(d.counters.fspec_overrun, 1u);
  EXPECT_EQ(d.records.cat048.size(), 2u);  // the record before and the next block
}

TEST(AsterixMalformed, EmptyFspec) {
  const Decoded d = decode(block(48, kGoodRecord + Bytes{0x00, 0x00}));
  EXPECT_EQ(d.counters.empty_fspec, 1u);
  EXPECT_EQ(d.records.cat048.size(), 1u);
}

TEST(AsterixMalformed, ItemBeyondTheUap) {
  // CAT048 has 28 FRNs: FRN 29 (fifth FSPEC octet) does not exist.
  const Decoded d048 = decode(block(48, {0x01, 0x01, 0x01, 0x01, 0x80, 0, 0, 0, 0}));
  EXPECT_EQ(d048.counters.item_beyond_uap, 1u);
  EXPECT_TRUE(d048.records.cat048.empty());
  // CAT034 has 14: FRN 15.
  const Decoded d034 = decode(block(34, {0x01, 0x01, 0x80, 0, 0}));
  EXPECT_EQ(d034.counters.item_beyond_uap, 1u);
  EXPECT_TRUE(d034.records.cat034.empty());
}

TEST(AsterixMalformed, ItemRunningPastTheBlockIsATruncatedRecord) {
  // 010 announced, one of its two octets there.
  EXPECT_EQ(decode(block(48, {0x80, 0x01})).counters.truncated_record, 1u);
  // 020 (extended) whose FX chain never ends.
  EXPECT_EQ(decode(block(48, {0x20, 0x01, 0x01})).counters.truncated_record, 1u);
  // 250 (repetitive) announcing 2 x 8 octets, 8 there.
  EXPECT_EQ(decode(block(48, Bytes{0x01, 0x20, 2} + Bytes(8, 0))).counters.truncated_record, 1u);
  // 130 (compound) announcing SRL and SRR, one octet there.
  EXPECT_EQ(decode(block(48, {0x02, 0xC0, 0x05})).counters.truncated_record, 1u);
  // SP (explicit) of length 5, 3 octets there.
  EXPECT_EQ(decode(block(48, {0x01, 0x01, 0x01, 0x04, 5, 1, 2})).counters.truncated_record, 1u);
}

TEST(AsterixMalformed, CompoundAnnouncingASpareSubfield) {
  // I034/050 (FRN 6): bit 7 of its primary subfield is spare.
  const Decoded d = decode(block(34, {0x04, 0x40, 0x00}));
  EXPECT_EQ(d.counters.undefined_subfield, 1u);
  // A second primary octet defines nothing in these UAPs.
  EXPECT_EQ(decode(block(48, {0x02, 0x81, 0x40, 0x00, 0x00})).counters.undefined_subfield, 1u);
}

TEST(AsterixMalformed, ExplicitLengthZero) {
  // SP (FRN 27) with LEN 0 would never advance.
  const Decoded d = decode(block(48, {0x01, 0x01, 0x01, 0x04, 0x00, 0x00}));
  EXPECT_EQ(d.counters.bad_explicit_length, 1u);
}

TEST(AsterixMalformed, TimeOfDayBeyondADayIsDroppedRecordKept) {
  // 010 and 140 = 0xFFFFFF (131072 s).
  const Decoded d = decode(block(48, {0xC0, 1, 2, 0xFF, 0xFF, 0xFF}));
  EXPECT_EQ(d.counters.bad_time_of_day, 1u);
  ASSERT_EQ(d.records.cat048.size(), 1u);
  EXPECT_FALSE(d.records.cat048[0].time_of_day_s.has_value());
  EXPECT_TRUE(std::isnan(d.records.cat048[0].time_utc_s));
}

TEST(AsterixDecoder, ItemsSkippedByLengthPerTheUap) {
  // 010, then every format the decoder only skips: 250 (repetitive, 1 x 8),
  // 042 (fixed 4), 030 (extended, 2 octets), 120 (compound: CAL, RDS 1 x 6),
  // 260 (fixed 7), SP (explicit, 3), RE (explicit, 2); then a good record.
  Bytes body{0x81, 0x29, 0x45, 0x86};  // FRN 1, 10, 12, 16, 20, 22, 27, 28
  body = body + Bytes{1, 2} + Bytes{1} + Bytes(8, 0xAA) + Bytes(4, 0xBB) + Bytes{0x03, 0x02} +
         Bytes{0xC0, 0x00, 0x01, 1} + Bytes(6, 0xCC) + Bytes(7, 0xDD) + Bytes{3, 9, 9} +
         Bytes{2, 7};
  const Decoded d = decode(block(48, body + kGoodRecord));
  EXPECT_EQ(d.counters.malformed_records(), 0u);
  ASSERT_EQ(d.records.cat048.size(), 2u);
  EXPECT_EQ(d.records.cat048[0].source->radar_id(), 0x0102);
  EXPECT_EQ(d.records.cat048[1].position->rho_nm, 16.0);
}

TEST(AsterixDecoder, FlightLevelMinusOneIsTwosComplement) {
  // 010, 090 = 0x3ffc: FL -1 (0x3ffc / 4 = 4095 read unsigned).
  const Decoded d = decode(block(48, {0x84, 1, 2, 0x3F, 0xFC}));
  ASSERT_EQ(d.records.cat048.size(), 1u);
  ASSERT_TRUE(d.records.cat048[0].flight_level.has_value());
  EXPECT_EQ(d.records.cat048[0].flight_level->flight_level, -1.0);
  EXPECT_FALSE(d.records.cat048[0].flight_level->not_validated);
  // V and G set on FL 330.
  const Decoded vg = decode(block(48, {0x84, 1, 2, 0xC5, 0x28}));
  EXPECT_EQ(vg.records.cat048[0].flight_level->flight_level, 330.0);
  EXPECT_TRUE(vg.records.cat048[0].flight_level->not_validated);
  EXPECT_TRUE(vg.records.cat048[0].flight_level->garbled);
}

TEST(AsterixTime, MidnightWrapChoosesTheDayWithin12Hours) {
  const double midnight = 1462406400.0;  // 2016-05-05T00:00:00Z
  // Stamped 23:59:59, received 00:00:01: the day before.
  EXPECT_EQ(utc_from_time_of_day(86399.0, midnight + 1.0), midnight - 1.0);
  // Stamped 00:00:01, received 23:59:59: the next day.
  EXPECT_EQ(utc_from_time_of_day(1.0, midnight - 1.0), midnight + 1.0);
  EXPECT_EQ(utc_from_time_of_day(3600.0, midnight + 3000.0), midnight + 3600.0);
  EXPECT_EQ(time_of_day_from_utc(midnight - 1.0), 86399.0);
  // Through the decoder: 140 = 23:59:59.5 with a reference just after midnight.
  const auto tod = static_cast<std::uint32_t>(86399.5 * 128);
  const Decoded d =
      decode(block(48, {0xC0, 1, 2, static_cast<std::uint8_t>(tod >> 16),
                        static_cast<std::uint8_t>(tod >> 8), static_cast<std::uint8_t>(tod)}),
             midnight + 0.25);
  ASSERT_EQ(d.records.cat048.size(), 1u);
  EXPECT_EQ(d.records.cat048[0].time_utc_s, midnight - 0.5);
}

TEST(AsterixDecoder, Cat034NorthMarkerAndCompounds) {
  // 010, 000 (north marker), 030, 020, 041, 050 (COM, MDS), 060 (PSR).
  const Bytes body{0xFE, 7, 9, 1, 0, 0, 128, 64, 0x03, 0x00, 0x84, 0x11, 0x22, 0x33, 0x10, 0x44};
  const Decoded d = decode(block(34, body));
  ASSERT_EQ(d.records.cat034.size(), 1u) << d.counters.malformed_records();
  const Cat034Message& m = d.records.cat034[0];
  EXPECT_EQ(m.source->radar_id(), 0x0709);
  EXPECT_EQ(*m.message_type, 1);
  EXPECT_EQ(*m.time_of_day_s, 1.0);
  EXPECT_EQ(*m.sector_azimuth_deg, 90.0);
  EXPECT_EQ(*m.antenna_rotation_period_s, 6.0);
  EXPECT_EQ(*m.configuration->com, 0x11);
  EXPECT_EQ(*m.configuration->mds, 0x2233);
  EXPECT_FALSE(m.configuration->psr.has_value());
  EXPECT_EQ(*m.processing_mode->psr, 0x44);
}

TEST(AsterixDecoder, RawStreamDetection) {
  EXPECT_TRUE(starts_with_asterix_block(block(48, kGoodRecord)));
  EXPECT_FALSE(starts_with_asterix_block(block(62, kGoodRecord)));
  EXPECT_FALSE(starts_with_asterix_block(block(48, {0x80, 0x01})));
  EXPECT_FALSE(starts_with_asterix_block(Bytes{'t', 'i', 'm', 'e'}));
}

}  // namespace
