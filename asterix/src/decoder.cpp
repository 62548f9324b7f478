#include "radbias/asterix/decoder.h"

#include <array>
#include <optional>
#include <type_traits>

#include "radbias/asterix/time_of_day.h"

namespace radbias::asterix {
namespace {

// How an item's length is found (UAP "format" column).
enum class Format : std::uint8_t {
  kSpare,       // no item at this FRN
  kFixed,       // `size` octets
  kExtended,    // octets of `size` until one whose FX (lowest) bit is 0
  kRepetitive,  // REP octet, then REP x `size` octets
  kCompound,    // primary subfield (FX chain), then the announced subfields
  kExplicit,    // a length octet counting itself (SP, RE)
};

struct ItemSpec {
  Format format = Format::kSpare;
  std::uint8_t size = 0;
  int item = 0;  // the item's number (I048/xxx), 0 for spare
};

// A compound item's subfields, in primary-subfield bit order (bit 8 first);
// kSpare where the bit is spare. Only the first primary octet defines any.
struct SubfieldSpec {
  Format format = Format::kSpare;
  std::uint8_t size = 0;
};
using CompoundSpec = std::array<SubfieldSpec, 7>;

constexpr SubfieldSpec F1{Format::kFixed, 1};
constexpr SubfieldSpec F2{Format::kFixed, 2};
constexpr SubfieldSpec SP{};

// I048/130: SRL, SRR, SAM, PRL, PAM, RPD, APD, one octet each.
constexpr CompoundSpec kI048_130{F1, F1, F1, F1, F1, F1, F1};
// I048/120: CAL (2), RDS (repetitive, 6 each).
constexpr CompoundSpec kI048_120{F2, SubfieldSpec{Format::kRepetitive, 6}, SP, SP, SP, SP, SP};
// I034/050: COM, spare, spare, PSR, SSR, MDS (2), spare.
constexpr CompoundSpec kI034_050{F1, SP, SP, F1, F1, F2, SP};
// I034/060: COM, spare, spare, PSR, SSR, MDS, spare.
constexpr CompoundSpec kI034_060{F1, SP, SP, F1, F1, F1, SP};

constexpr ItemSpec fixed(int item, std::uint8_t n) { return {Format::kFixed, n, item}; }
constexpr ItemSpec extended(int item) { return {Format::kExtended, 1, item}; }
constexpr ItemSpec repetitive(int item, std::uint8_t n) { return {Format::kRepetitive, n, item}; }
constexpr ItemSpec compound(int item) { return {Format::kCompound, 0, item}; }
constexpr ItemSpec explicit_length(int item) { return {Format::kExplicit, 0, item}; }
constexpr ItemSpec spare() { return {}; }

// CAT048 UAP, FRN 1..28 (index FRN - 1). SP and RE are numbered 901/902.
constexpr std::array<ItemSpec, 28> kCat048Uap{
    fixed(10, 2),         fixed(140, 3),        extended(20),       fixed(40, 4),
    fixed(70, 2),         fixed(90, 2),
    compound(130),  // FRN 1-7
    fixed(220, 3),        fixed(240, 6),        repetitive(250, 8), fixed(161, 2),
    fixed(42, 4),         fixed(200, 4),
    extended(170),  // 8-14
    fixed(210, 4),        extended(30),         fixed(80, 2),       fixed(100, 4),
    fixed(110, 2),        compound(120),        fixed(230, 2),  // 15-21
    fixed(260, 7),        fixed(55, 1),         fixed(50, 2),       fixed(65, 1),
    fixed(60, 2),         explicit_length(901),
    explicit_length(902),  // 22-28
};

// CAT034 UAP, FRN 1..14.
constexpr std::array<ItemSpec, 14> kCat034Uap{
    fixed(10, 2),      fixed(0, 1),          fixed(30, 3),         fixed(20, 1),
    fixed(41, 2),      compound(50),
    compound(60),  // 1-7
    repetitive(70, 2), fixed(100, 8),        fixed(110, 1),        fixed(120, 8),
    fixed(90, 2),      explicit_length(902), explicit_length(901),  // 8-14
};

const CompoundSpec* compound_spec(int category, int item) {
  if (category == 48 && item == 130) return &kI048_130;
  if (category == 48 && item == 120) return &kI048_120;
  if (category == 34 && item == 50) return &kI034_050;
  if (category == 34 && item == 60) return &kI034_060;
  return nullptr;
}

enum class RecordError {
  kNone,
  kFspecOverrun,
  kEmptyFspec,
  kBeyondUap,
  kTruncated,
  kUndefinedSubfield,
  kBadExplicitLength,
};

void count(RecordError error, DecodeCounters& counters) {
  switch (error) {
    case RecordError::kNone:
      break;
    case RecordError::kFspecOverrun:
      ++counters.fspec_overrun;
      break;
    case RecordError::kEmptyFspec:
      ++counters.empty_fspec;
      break;
    case RecordError::kBeyondUap:
      ++counters.item_beyond_uap;
      break;
    case RecordError::kTruncated:
      ++counters.truncated_record;
      break;
    case RecordError::kUndefinedSubfield:
      ++counters.undefined_subfield;
      break;
    case RecordError::kBadExplicitLength:
      ++counters.bad_explicit_length;
      break;
  }
}

// Octets of a subfield or item of `format` at the start of `bytes`, or an error.
RecordError measure(Format format, std::size_t size, std::span<const std::uint8_t> bytes,
                    std::size_t& length) {
  switch (format) {
    case Format::kFixed:
      length = size;
      break;
    case Format::kExtended: {
      std::size_t n = 0;
      do {
        if (n >= bytes.size()) return RecordError::kTruncated;
      } while ((bytes[n++] & 1) != 0);
      length = n;
      break;
    }
    case Format::kRepetitive:
      if (bytes.empty()) return RecordError::kTruncated;
      length = 1 + static_cast<std::size_t>(bytes[0]) * size;
      break;
    case Format::kExplicit:
      if (bytes.empty()) return RecordError::kTruncated;
      if (bytes[0] == 0) return RecordError::kBadExplicitLength;
      length = bytes[0];
      break;
    case Format::kSpare:
    case Format::kCompound:
      return RecordError::kBeyondUap;  // not reached: handled by the caller
  }
  return length <= bytes.size() ? RecordError::kNone : RecordError::kTruncated;
}

// A compound item: its primary subfield, then the subfields it announces.
// `offsets[i]` receives the offset of subfield i inside the item, or -1.
RecordError measure_compound(const CompoundSpec& spec, std::span<const std::uint8_t> bytes,
                             std::size_t& length, std::array<int, 7>& offsets) {
  offsets.fill(-1);
  std::size_t primary = 0;
  do {
    if (primary >= bytes.size()) return RecordError::kTruncated;
    // Only the first primary octet names subfields in these UAPs.
    if (primary > 0 && (bytes[primary] & 0xFE) != 0) return RecordError::kUndefinedSubfield;
  } while ((bytes[primary++] & 1) != 0);
  std::size_t pos = primary;
  for (int i = 0; i < 7; ++i) {
    if ((bytes[0] & (0x80 >> i)) == 0) continue;
    if (spec[i].format == Format::kSpare) return RecordError::kUndefinedSubfield;
    std::size_t n = 0;
    const RecordError e = measure(spec[i].format, spec[i].size, bytes.subspan(pos), n);
    if (e != RecordError::kNone) return e;
    offsets[i] = static_cast<int>(pos);
    pos += n;
  }
  length = pos;
  return RecordError::kNone;
}

std::uint32_t be(std::span<const std::uint8_t> b, std::size_t n) {
  std::uint32_t v = 0;
  for (std::size_t i = 0; i < n; ++i) v = v << 8 | b[i];
  return v;
}

// Two's complement of the low `bits` bits of v.
std::int32_t signed_bits(std::uint32_t v, int bits) {
  v &= (1u << bits) - 1u;
  const std::uint32_t sign = 1u << (bits - 1);
  return static_cast<std::int32_t>(v ^ sign) - static_cast<std::int32_t>(sign);
}

char icao_char(unsigned six_bits) {
  if (six_bits >= 1 && six_bits <= 26) return static_cast<char>('A' + six_bits - 1);
  if (six_bits >= 48 && six_bits <= 57) return static_cast<char>('0' + six_bits - 48);
  if (six_bits == 32) return ' ';
  return '?';  // not in the ICAO 6-bit alphabet
}

std::optional<double> time_of_day(std::span<const std::uint8_t> item, DecodeCounters& counters) {
  const double tod_s = be(item, 3) / 128.0;
  if (tod_s >= kSecondsPerDay) {
    ++counters.bad_time_of_day;
    return std::nullopt;
  }
  return tod_s;
}

void decode_cat048_item(int item, std::span<const std::uint8_t> b, const std::array<int, 7>& sub,
                        Cat048Report& r, DecodeCounters& counters) {
  switch (item) {
    case 10:
      r.source = DataSource{b[0], b[1]};
      break;
    case 140:
      r.time_of_day_s = time_of_day(b, counters);
      break;
    case 20: {
      TargetReportDescriptor d;
      d.typ = b[0] >> 5;
      d.simulated = (b[0] & 0x10) != 0;
      d.rdp_chain_2 = (b[0] & 0x08) != 0;
      d.spi = (b[0] & 0x04) != 0;
      d.fixed_transponder = (b[0] & 0x02) != 0;
      if (b.size() > 1) {
        d.has_first_extent = true;
        d.test_target = (b[1] & 0x80) != 0;
        d.extended_range = (b[1] & 0x40) != 0;
        d.x_pulse = (b[1] & 0x20) != 0;
        d.military_emergency = (b[1] & 0x10) != 0;
        d.military_id = (b[1] & 0x08) != 0;
        d.foe_fri = (b[1] >> 1) & 0x03;
      }
      r.descriptor = d;
      break;
    }
    case 40:
      r.position = MeasuredPolar{be(b, 2) / 256.0, be(b.subspan(2), 2) * (360.0 / 65536.0)};
      break;
    case 70:
      r.mode_3a = Mode3A{static_cast<std::uint16_t>(be(b, 2) & 0x0FFF), (b[0] & 0x80) != 0,
                         (b[0] & 0x40) != 0, (b[0] & 0x20) != 0};
      break;
    case 90:
      r.flight_level =
          FlightLevel{signed_bits(be(b, 2), 14) / 4.0, (b[0] & 0x80) != 0, (b[0] & 0x40) != 0};
      break;
    case 110:
      r.height_3d_ft = signed_bits(be(b, 2), 14) * 25.0;
      break;
    case 130: {
      PlotCharacteristics c;
      auto at = [&](int i) { return b[static_cast<std::size_t>(sub[i])]; };
      auto s8 = [&](int i) { return static_cast<int>(static_cast<std::int8_t>(at(i))); };
      if (sub[0] >= 0) c.ssr_runlength_deg = at(0) * (360.0 / 8192.0);
      if (sub[1] >= 0) c.ssr_replies = at(1);
      if (sub[2] >= 0) c.ssr_amplitude_dbm = s8(2);
      if (sub[3] >= 0) c.psr_runlength_deg = at(3) * (360.0 / 8192.0);
      if (sub[4] >= 0) c.psr_amplitude_dbm = s8(4);
      if (sub[5] >= 0) c.range_difference_nm = s8(5) / 256.0;
      if (sub[6] >= 0) c.azimuth_difference_deg = s8(6) * (360.0 / 16384.0);
      r.characteristics = c;
      break;
    }
    case 161:
      r.track_number = static_cast<std::uint16_t>(be(b, 2) & 0x0FFF);
      break;
    case 170: {
      TrackStatus s;
      s.tentative = (b[0] & 0x80) != 0;
      s.rad = (b[0] >> 5) & 0x03;
      s.doubtful = (b[0] & 0x10) != 0;
      s.manoeuvre = (b[0] & 0x08) != 0;
      s.climb_mode = (b[0] >> 1) & 0x03;
      if (b.size() > 1) {
        s.has_first_extent = true;
        s.end_of_track = (b[1] & 0x80) != 0;
        s.ghost = (b[1] & 0x40) != 0;
        s.neighbour_supported = (b[1] & 0x20) != 0;
        s.slant_corrected = (b[1] & 0x10) != 0;
      }
      r.track_status = s;
      break;
    }
    case 200:
      r.velocity = TrackVelocity{be(b, 2) / 16384.0, be(b.subspan(2), 2) * (360.0 / 65536.0)};
      break;
    case 220:
      r.aircraft_address = be(b, 3);
      break;
    case 240: {
      std::string id(8, ' ');
      std::uint64_t bits = 0;
      for (int i = 0; i < 6; ++i) bits = bits << 8 | b[static_cast<std::size_t>(i)];
      for (int i = 0; i < 8; ++i) id[i] = icao_char((bits >> (42 - 6 * i)) & 0x3F);
      r.aircraft_id = id;
      break;
    }
    default:
      break;  // skipped by its length
  }
}

void decode_cat034_item(int item, std::span<const std::uint8_t> b, const std::array<int, 7>& sub,
                        Cat034Message& m, DecodeCounters& counters) {
  auto at = [&](int i) { return b[static_cast<std::size_t>(sub[i])]; };
  switch (item) {
    case 10:
      m.source = DataSource{b[0], b[1]};
      break;
    case 0:
      m.message_type = b[0];
      break;
    case 30:
      m.time_of_day_s = time_of_day(b, counters);
      break;
    case 20:
      m.sector_azimuth_deg = b[0] * (360.0 / 256.0);
      break;
    case 41:
      m.antenna_rotation_period_s = be(b, 2) / 128.0;
      break;
    case 50: {
      SystemConfiguration c;
      if (sub[0] >= 0) c.com = at(0);
      if (sub[3] >= 0) c.psr = at(3);
      if (sub[4] >= 0) c.ssr = at(4);
      if (sub[5] >= 0) c.mds = static_cast<std::uint16_t>(be(b.subspan(sub[5]), 2));
      m.configuration = c;
      break;
    }
    case 60: {
      ProcessingMode p;
      if (sub[0] >= 0) p.com = at(0);
      if (sub[3] >= 0) p.psr = at(3);
      if (sub[4] >= 0) p.ssr = at(4);
      if (sub[5] >= 0) p.mds = at(5);
      m.processing_mode = p;
      break;
    }
    default:
      break;
  }
}

// Decodes the record at the start of `bytes` (the rest of its block); on
// success `length` is its size in octets.
template <typename Record, typename Uap>
RecordError decode_record(int category, const Uap& uap, std::span<const std::uint8_t> bytes,
                          Record& record, std::size_t& length, DecodeCounters& counters) {
  std::size_t fspec = 0;
  do {
    if (fspec >= bytes.size()) return RecordError::kFspecOverrun;
  } while ((bytes[fspec++] & 1) != 0);
  std::size_t pos = fspec;
  bool any = false;
  // First pass: every item measured and checked before anything is decoded,
  // so that a bad record leaves no partial values behind.
  struct Located {
    int item;
    std::size_t offset, length;
    std::array<int, 7> sub;
  };
  std::array<Located, 7 * 5> located{};  // 28 or 14 FRNs at most
  std::size_t n_located = 0;
  for (std::size_t octet = 0; octet < fspec; ++octet) {
    for (int bit = 0; bit < 7; ++bit) {
      if ((bytes[octet] & (0x80 >> bit)) == 0) continue;
      any = true;
      const std::size_t frn = octet * 7 + static_cast<std::size_t>(bit) + 1;
      if (frn > uap.size() || uap[frn - 1].format == Format::kSpare) return RecordError::kBeyondUap;
      const ItemSpec& spec = uap[frn - 1];
      Located l{spec.item, pos, 0, {}};
      l.sub.fill(-1);
      RecordError e = RecordError::kNone;
      if (spec.format == Format::kCompound) {
        e = measure_compound(*compound_spec(category, spec.item), bytes.subspan(pos), l.length,
                             l.sub);
      } else {
        e = measure(spec.format, spec.size, bytes.subspan(pos), l.length);
      }
      if (e != RecordError::kNone) return e;
      pos += l.length;
      located[n_located++] = l;
    }
  }
  if (!any) return RecordError::kEmptyFspec;
  for (std::size_t i = 0; i < n_located; ++i) {
    const Located& l = located[i];
    const auto item = bytes.subspan(l.offset, l.length);
    if constexpr (std::is_same_v<Record, Cat048Report>) {
      decode_cat048_item(l.item, item, l.sub, record, counters);
    } else {
      decode_cat034_item(l.item, item, l.sub, record, counters);
    }
  }
  length = pos;
  return RecordError::kNone;
}

}  // namespace

DecodeCounters& DecodeCounters::operator+=(const DecodeCounters& o) {
  blocks += o.blocks;
  cat048_records += o.cat048_records;
  cat034_records += o.cat034_records;
  empty_blocks += o.empty_blocks;
  truncated_block += o.truncated_block;
  bad_block_length += o.bad_block_length;
  unknown_category += o.unknown_category;
  fspec_overrun += o.fspec_overrun;
  empty_fspec += o.empty_fspec;
  item_beyond_uap += o.item_beyond_uap;
  truncated_record += o.truncated_record;
  undefined_subfield += o.undefined_subfield;
  bad_explicit_length += o.bad_explicit_length;
  bad_time_of_day += o.bad_time_of_day;
  return *this;
}

void decode_blocks(std::span<const std::uint8_t> bytes, double reference_utc_s, DecodedRecords& out,
                   DecodeCounters& counters) {
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t left = bytes.size() - pos;
    if (left < 3) {
      ++counters.truncated_block;
      return;
    }
    const int category = bytes[pos];
    const std::size_t len = static_cast<std::size_t>(bytes[pos + 1]) << 8 | bytes[pos + 2];
    if (len < 3) {
      ++counters.bad_block_length;
      return;
    }
    if (len > left) {
      ++counters.truncated_block;
      return;
    }
    ++counters.blocks;
    const auto block = bytes.subspan(pos + 3, len - 3);
    pos += len;
    if (block.empty()) {
      ++counters.empty_blocks;
      continue;
    }
    if (category != 48 && category != 34) {
      ++counters.unknown_category;
      continue;
    }
    std::size_t at = 0;
    while (at < block.size()) {
      std::size_t length = 0;
      RecordError error = RecordError::kNone;
      const auto rest = block.subspan(at);
      if (category == 48) {
        Cat048Report report;
        error = decode_record(48, kCat048Uap, rest, report, length, counters);
        if (error == RecordError::kNone) {
          if (report.time_of_day_s) {
            report.time_utc_s = utc_from_time_of_day(*report.time_of_day_s, reference_utc_s);
          }
          out.cat048.push_back(std::move(report));
          ++counters.cat048_records;
        }
      } else {
        Cat034Message message;
        error = decode_record(34, kCat034Uap, rest, message, length, counters);
        if (error == RecordError::kNone) {
          if (message.time_of_day_s) {
            message.time_utc_s = utc_from_time_of_day(*message.time_of_day_s, reference_utc_s);
          }
          out.cat034.push_back(std::move(message));
          ++counters.cat034_records;
        }
      }
      if (error != RecordError::kNone) {
        count(error, counters);
        break;
      }
      at += length;
    }
  }
}

bool starts_with_asterix_block(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 3) return false;
  const int category = bytes[0];
  const std::size_t len = static_cast<std::size_t>(bytes[1]) << 8 | bytes[2];
  if ((category != 48 && category != 34) || len < 4 || len > bytes.size()) return false;
  DecodedRecords records;
  DecodeCounters counters;
  decode_blocks(bytes.first(len), 0.0, records, counters);
  return counters.malformed_blocks() == 0 && counters.malformed_records() == 0 &&
         records.cat048.size() + records.cat034.size() > 0;
}

}  // namespace radbias::asterix
