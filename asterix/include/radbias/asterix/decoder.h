// Decoding ASTERIX data blocks: CAT (1 octet), LEN (2 octets, the block's
// whole length), then records, each an FSPEC and the items it announces in
// the order of the category's UAP. Several records per block and several
// blocks per datagram. CAT048, CAT034, CAT021 and CAT063 are decoded; a
// block of another category is skipped by its LEN.
//
// A malformed block or record is counted by reason and skipped, never
// trusted: records carry no length, so after a bad record the rest of its
// block is lost, and after a bad block header the rest of the datagram.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "radbias/asterix/records.h"

namespace radbias::asterix {

// What the decoder saw, by outcome. Each malformed block or record
// increments exactly one reason.
struct DecodeCounters {
  std::uint64_t blocks = 0;          // block headers read whose LEN fits
  std::uint64_t cat048_records = 0;  // records decoded
  std::uint64_t cat034_records = 0;
  std::uint64_t cat021_records = 0;
  std::uint64_t cat063_records = 0;
  std::uint64_t empty_blocks = 0;  // LEN = 3: a header and nothing else
  // Malformed blocks (the rest of the datagram is skipped, except for
  // unknown_category, which is skipped by LEN):
  std::uint64_t truncated_block = 0;   // fewer than 3 octets left, or LEN beyond the datagram
  std::uint64_t bad_block_length = 0;  // LEN < 3
  std::uint64_t unknown_category = 0;  // a category other than 048, 034, 021 and 063
  // Malformed records (the rest of the block is skipped):
  std::uint64_t fspec_overrun = 0;        // the FSPEC's FX chain runs past the block
  std::uint64_t empty_fspec = 0;          // an FSPEC announcing no item (e.g. zero padding)
  std::uint64_t item_beyond_uap = 0;      // an FSPEC bit for a spare or non-existent FRN
  std::uint64_t truncated_record = 0;     // an item runs past the block
  std::uint64_t undefined_subfield = 0;   // a compound item announcing a spare subfield
  std::uint64_t bad_explicit_length = 0;  // an SP/RE item whose length octet is 0
  // A CAT021 record the selected edition's UAP refuses (any reason above)
  // whose block the other edition reads whole: most likely a feed of the
  // other edition (--cat021-edition), counted here instead.
  std::uint64_t cat021_other_edition = 0;
  // Items decoded but out of their range (the item is dropped, the record kept):
  std::uint64_t bad_time_of_day = 0;  // a time of day >= 86400 s (I048/140, I034/030, I021/07x)

  std::uint64_t malformed_blocks() const {
    return truncated_block + bad_block_length + unknown_category;
  }
  std::uint64_t malformed_records() const {
    return fspec_overrun + empty_fspec + item_beyond_uap + truncated_record + undefined_subfield +
           bad_explicit_length + cat021_other_edition;
  }
  DecodeCounters& operator+=(const DecodeCounters& other);
};

// The records of one or more data blocks.
struct DecodedRecords {
  std::vector<Cat048Report> cat048;
  std::vector<Cat034Message> cat034;
  std::vector<Cat021Report> cat021;
  std::vector<Cat063Message> cat063;
};

// The editions to read where the data cannot tell (records.h).
struct DecodeOptions {
  Cat021Edition cat021_edition = Cat021Edition::k2;
};

// "2.1" ... "2.6" (one UAP) and "2" name k2, "0.23" k0_23; else empty.
std::optional<Cat021Edition> parse_cat021_edition(std::string_view text);
// "2.x" or "0.23".
const char* to_string(Cat021Edition edition);
// What --cat021-edition takes, for messages: "2.1 ... 2.6 (or 2) or 0.23".
inline constexpr const char* kCat021Editions = "2.1 ... 2.6 (or 2) or 0.23";

// Decodes every data block in `bytes` (one UDP datagram, or a whole raw
// ASTERIX stream of concatenated blocks) and appends the records to `out`.
// Times of day are placed on the day of `reference_utc_s` (time_of_day.h).
// Reads only inside `bytes`, for any content.
void decode_blocks(std::span<const std::uint8_t> bytes, double reference_utc_s, DecodedRecords& out,
                   DecodeCounters& counters, const DecodeOptions& options = {});

// True if `bytes` starts with a well-formed CAT048, CAT034, CAT021 or CAT063 block whose
// records all decode: the content test for a raw ASTERIX stream.
bool starts_with_asterix_block(std::span<const std::uint8_t> bytes);

}  // namespace radbias::asterix
