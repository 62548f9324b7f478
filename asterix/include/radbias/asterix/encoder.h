// Writing ASTERIX: CAT048 target reports, CAT034 service messages, CAT021
// ADS-B target reports and CAT063 sensor status messages as records, records
// as data blocks. Values are rounded to each item's LSB
// (and clamped to its range); the decoder reads back the same within LSB/2.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "radbias/asterix/records.h"

namespace radbias::asterix {

// One CAT048 record with the items of `report` that are present, of 010,
// 140, 020 (first two octets), 040, 070, 090, 110, 130, 161, 170 (first two
// octets), 200, 220, 240 (FSPEC in UAP order).
std::vector<std::uint8_t> encode_cat048_record(const Cat048Report& report);

// One CAT034 record with the items present of 010, 000, 030, 020, 041, 050,
// 060 and 120.
std::vector<std::uint8_t> encode_cat034_record(const Cat034Message& message);

// One CAT021 record of the report's edition. 2.x: the items present of
// 010, 040 (first octet, and the first extent when has_first_extent), 161,
// 071, 130, 131, 072, 150, 151, 080, 073, 075, 140, 090 (the extents up to
// the last one with a value), 210, 145, 152, 155, 157, 160, 077 and 170.
// 0.23: 010, 040 (2.x's ATP and ARC codes mapped to 0.23's, records.h), 030
// (the time of applicability of the position), 130, 080, 140, 090 (PA: the
// NUCp), 145, 150, 151, 152, 155, 157, 160 and 170 (RE bits dropped); the
// items 0.23 lacks are not written.
std::vector<std::uint8_t> encode_cat021_record(const Cat021Report& report);

// One CAT063 record (edition 1.6) with the items present of 010, 015, 030,
// 050, 060 (first octet, and the first extent when has_first_extent), 070,
// 080, 081, 090, 091 and 092. Angles are wrapped to [-180, 180) deg; the
// other values are clamped to their items' ranges (+-32.767 s, +-0.32767,
// +-256 NM).
std::vector<std::uint8_t> encode_cat063_record(const Cat063Message& message);

// A north marker: I034/010, 000 (type 1), 030, 041.
Cat034Message north_marker(DataSource source, double time_of_day_s,
                           double antenna_rotation_period_s);

// A data block of `category` holding `records` (CAT, LEN, records), split
// into several blocks where one would pass `max_block_octets` (at most
// 65535); appended to `out`. A record longer than that on its own is left
// out (no UAP item set here makes one).
void append_data_blocks(std::uint8_t category, std::span<const std::vector<std::uint8_t>> records,
                        std::vector<std::uint8_t>& out, std::size_t max_block_octets = 1400);

}  // namespace radbias::asterix
