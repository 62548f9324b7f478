#include "radbias/asterix/decoder.h"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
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

// A compound item's subfields, in primary-subfield bit order (bit 8 of the
// first octet first, 7 per octet); kSpare where the bit is spare. Up to four
// primary octets (I021/295 has 23 subfields); CAT048's and CAT034's define
// subfields in the first octet only.
struct SubfieldSpec {
  Format format = Format::kSpare;
  std::uint8_t size = 0;
};
constexpr std::size_t kMaxSubfields = 28;
using CompoundSpec = std::array<SubfieldSpec, kMaxSubfields>;
// Offsets of a compound item's subfields inside the item, -1 where absent.
using SubfieldOffsets = std::array<int, kMaxSubfields>;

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
// I021/220 met information: WS, WD, TMP (2 each), TRB (1).
constexpr CompoundSpec kI021_220{F2, F2, F2, F1};
// I021/110 trajectory intent: TIS (extended), TID (repetitive, 15 each).
constexpr CompoundSpec kI021_110{SubfieldSpec{Format::kExtended, 1},
                                 SubfieldSpec{Format::kRepetitive, 15}};
// I021/295 data ages: 23 subfields of one octet (AOS ... SCC).
constexpr CompoundSpec kI021_295{F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1,
                                 F1, F1, F1, F1, F1, F1, F1, F1, F1, F1, F1};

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

// CAT063 UAP, edition 1.6, FRN 1..14 (12 spare, 13 RE, 14 SP).
constexpr std::array<ItemSpec, 14> kCat063Uap{
    fixed(10, 2),         fixed(15, 1), fixed(30, 3), fixed(50, 2), extended(60),
    fixed(70, 2),         fixed(80, 4),  // FRN 1-7
    fixed(81, 2),         fixed(90, 4), fixed(91, 2), fixed(92, 2), spare(),
    explicit_length(902),
    explicit_length(901),  // 8-14
};

// CAT021 UAP, edition 2.1 and later (2.6: FRN 1..49; 43-47 spare).
// clang-format off
constexpr std::array<ItemSpec, 49> kCat021Uap{
    fixed(10, 2),  extended(40),   fixed(161, 2),  fixed(15, 1),   fixed(71, 3),
    fixed(130, 6), fixed(131, 8),                                                  // FRN 1-7
    fixed(72, 3),  fixed(150, 2),  fixed(151, 2),  fixed(80, 3),   fixed(73, 3),
    fixed(74, 4),  fixed(75, 3),                                                   // 8-14
    fixed(76, 4),  fixed(140, 2),  extended(90),   fixed(210, 1),  fixed(70, 2),
    fixed(230, 2), fixed(145, 2),                                                  // 15-21
    fixed(152, 2), fixed(200, 1),  fixed(155, 2),  fixed(157, 2),  fixed(160, 4),
    fixed(165, 2), fixed(77, 3),                                                   // 22-28
    fixed(170, 6), fixed(20, 1),   compound(220),  fixed(146, 2),  fixed(148, 2),
    compound(110), fixed(16, 1),                                                   // 29-35
    fixed(8, 1),   extended(271),  fixed(132, 1),  repetitive(250, 8), fixed(260, 7),
    fixed(400, 1), compound(295),                                                  // 36-42
    spare(),       spare(),        spare(),        spare(),        spare(),
    explicit_length(902), explicit_length(901),                                    // 43-49 (RE, SP)
};
// clang-format on

// CAT021 UAP, edition 0.23 (FRN 1..35; 27-33 spare). Its 040 and 090 are
// two fixed octets, 030 its only time; 165 extends by FX.
// clang-format off
constexpr std::array<ItemSpec, 35> kCat021V023Uap{
    fixed(10, 2),  fixed(40, 2),   fixed(30, 3),   fixed(130, 6),  fixed(80, 3),
    fixed(140, 2), fixed(90, 2),                                                   // FRN 1-7
    fixed(210, 1), fixed(230, 2),  fixed(145, 2),  fixed(150, 2),  fixed(151, 2),
    fixed(152, 2), fixed(155, 2),                                                  // 8-14
    fixed(157, 2), fixed(160, 4),  extended(165),  fixed(170, 6),  fixed(95, 1),
    fixed(32, 1),  fixed(200, 1),                                                  // 15-21
    fixed(20, 1),  compound(220),  fixed(146, 2),  fixed(148, 2),  compound(110),
    spare(),       spare(),                                                        // 22-28
    spare(),       spare(),        spare(),        spare(),        spare(),
    explicit_length(902), explicit_length(901),                                    // 29-35 (RE, SP)
};
// clang-format on

// The most FRNs of these UAPs.
constexpr std::size_t kMaxFrns = 49;

const CompoundSpec* compound_spec(int category, int item) {
  if (category == 48 && item == 130) return &kI048_130;
  if (category == 48 && item == 120) return &kI048_120;
  if (category == 34 && item == 50) return &kI034_050;
  if (category == 34 && item == 60) return &kI034_060;
  if (category == 21 && item == 220) return &kI021_220;
  if (category == 21 && item == 110) return &kI021_110;
  if (category == 21 && item == 295) return &kI021_295;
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
                             std::size_t& length, SubfieldOffsets& offsets) {
  offsets.fill(-1);
  std::size_t primary = 0;
  do {
    if (primary >= bytes.size()) return RecordError::kTruncated;
    // A later primary octet may only announce subfields the item defines
    // (none in CAT048 and CAT034); checked as the chain is read.
    for (std::size_t bit = 0; primary > 0 && bit < 7; ++bit) {
      const std::size_t i = primary * 7 + bit;
      if ((bytes[primary] & (0x80 >> bit)) != 0 &&
          (i >= kMaxSubfields || spec[i].format == Format::kSpare)) {
        return RecordError::kUndefinedSubfield;
      }
    }
  } while ((bytes[primary++] & 1) != 0);
  std::size_t pos = primary;
  for (std::size_t i = 0; i < std::min(primary * 7, kMaxSubfields); ++i) {
    if ((bytes[i / 7] & (0x80 >> (i % 7))) == 0) continue;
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

// Two's complement of the low `bits` bits of v (bits 1..32).
std::int64_t signed_bits(std::uint32_t v, int bits) {
  const std::uint64_t mask = (std::uint64_t{1} << bits) - 1u;
  const std::int64_t sign = std::int64_t{1} << (bits - 1);
  return static_cast<std::int64_t>((v & mask) ^ static_cast<std::uint64_t>(sign)) - sign;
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

std::string icao_string(std::span<const std::uint8_t> b) {
  std::string id(8, ' ');
  std::uint64_t bits = 0;
  for (int i = 0; i < 6; ++i) bits = bits << 8 | b[static_cast<std::size_t>(i)];
  for (int i = 0; i < 8; ++i) id[i] = icao_char((bits >> (42 - 6 * i)) & 0x3F);
  return id;
}

void decode_cat048_item(int item, std::span<const std::uint8_t> b, const SubfieldOffsets& sub,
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
      r.flight_level = FlightLevel{static_cast<double>(signed_bits(be(b, 2), 14)) / 4.0,
                                   (b[0] & 0x80) != 0, (b[0] & 0x40) != 0};
      break;
    case 110:
      r.height_3d_ft = static_cast<double>(signed_bits(be(b, 2), 14)) * 25.0;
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
    case 240:
      r.aircraft_id = icao_string(b);
      break;
    default:
      break;  // skipped by its length
  }
}

void decode_cat034_item(int item, std::span<const std::uint8_t> b, const SubfieldOffsets& sub,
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
    case 120:
      m.position = SourcePosition{
          static_cast<double>(signed_bits(be(b, 2), 16)),
          static_cast<double>(signed_bits(be(b.subspan(2), 3), 24)) * (180.0 / 8388608.0),
          static_cast<double>(signed_bits(be(b.subspan(5), 3), 24)) * (180.0 / 8388608.0)};
      break;
    default:
      break;
  }
}

// A two's complement angle of 360/2^16 degrees (I063/081, 091, 092).
double signed_circle_deg(std::span<const std::uint8_t> b) {
  return static_cast<double>(signed_bits(be(b, 2), 16)) * (360.0 / 65536.0);
}

RangeGainBias range_gain_bias(std::span<const std::uint8_t> b) {
  return RangeGainBias{static_cast<double>(signed_bits(be(b, 2), 16)) * 1e-5,
                       static_cast<double>(signed_bits(be(b.subspan(2), 2), 16)) / 128.0};
}

void decode_cat063_item(int item, std::span<const std::uint8_t> b, Cat063Message& m,
                        DecodeCounters& counters) {
  switch (item) {
    case 10:
      m.source = DataSource{b[0], b[1]};
      break;
    case 15:
      m.service_id = b[0];
      break;
    case 30:
      m.time_of_day_s = time_of_day(b, counters);
      break;
    case 50:
      m.sensor = DataSource{b[0], b[1]};
      break;
    case 60: {
      SensorStatus s;
      s.connection = b[0] >> 6;
      s.psr_nogo = (b[0] & 0x20) != 0;
      s.ssr_nogo = (b[0] & 0x10) != 0;
      s.mds_nogo = (b[0] & 0x08) != 0;
      s.ads_nogo = (b[0] & 0x04) != 0;
      s.mlt_nogo = (b[0] & 0x02) != 0;
      if (b.size() > 1) {
        s.has_first_extent = true;
        s.operational_release = (b[1] & 0x80) != 0;
        s.processor_overload = (b[1] & 0x40) != 0;
        s.transmission_overload = (b[1] & 0x20) != 0;
        s.monitoring_disconnected = (b[1] & 0x10) != 0;
        s.time_source_invalid = (b[1] & 0x08) != 0;
        s.no_plot_warning = (b[1] & 0x04) != 0;
      }
      m.status = s;
      break;
    }
    case 70:
      m.time_stamping_bias_ms = static_cast<double>(signed_bits(be(b, 2), 16));
      break;
    case 80:
      m.ssr_range = range_gain_bias(b);
      break;
    case 81:
      m.ssr_azimuth_bias_deg = signed_circle_deg(b);
      break;
    case 90:
      m.psr_range = range_gain_bias(b);
      break;
    case 91:
      m.psr_azimuth_bias_deg = signed_circle_deg(b);
      break;
    case 92:
      m.psr_elevation_bias_deg = signed_circle_deg(b);
      break;
    default:
      break;  // RE, SP: skipped by their length
  }
}

VerticalRate vertical_rate(std::span<const std::uint8_t> b) {
  return VerticalRate{(b[0] & 0x80) != 0, static_cast<double>(signed_bits(be(b, 2), 15)) * 6.25};
}

void decode_cat021_item(int item, std::span<const std::uint8_t> b, Cat021Report& r,
                        DecodeCounters& counters) {
  switch (item) {
    case 10:
      r.source = DataSource{b[0], b[1]};
      break;
    case 40: {
      AdsbDescriptor d;
      d.address_type = b[0] >> 5;
      d.altitude_reporting = (b[0] >> 3) & 0x03;
      d.range_check = (b[0] & 0x04) != 0;
      d.fixed_transponder = (b[0] & 0x02) != 0;
      if (b.size() > 1) {
        d.has_first_extent = true;
        d.differential_correction = (b[1] & 0x80) != 0;
        d.ground = (b[1] & 0x40) != 0;
        d.simulated = (b[1] & 0x20) != 0;
        d.test_target = (b[1] & 0x10) != 0;
        d.no_selected_altitude = (b[1] & 0x08) != 0;
        d.confidence_level = (b[1] >> 1) & 0x03;
      }
      r.descriptor = d;
      break;
    }
    case 161:
      r.track_number = static_cast<std::uint16_t>(be(b, 2) & 0x0FFF);
      break;
    case 71:
      r.time_of_applicability_position_s = time_of_day(b, counters);
      break;
    case 72:
      r.time_of_applicability_velocity_s = time_of_day(b, counters);
      break;
    case 73:
      r.time_of_reception_position_s = time_of_day(b, counters);
      break;
    case 75:
      r.time_of_reception_velocity_s = time_of_day(b, counters);
      break;
    case 77:
      r.time_of_transmission_s = time_of_day(b, counters);
      break;
    case 130:
      r.position = Wgs84Position{
          static_cast<double>(signed_bits(be(b, 3), 24)) * (180.0 / 8388608.0),
          static_cast<double>(signed_bits(be(b.subspan(3), 3), 24)) * (180.0 / 8388608.0)};
      break;
    case 131:
      r.position_high_resolution = Wgs84Position{
          static_cast<double>(signed_bits(be(b, 4), 32)) * (180.0 / 1073741824.0),
          static_cast<double>(signed_bits(be(b.subspan(4), 4), 32)) * (180.0 / 1073741824.0)};
      break;
    case 150: {
      const bool mach = (b[0] & 0x80) != 0;
      const double value = be(b, 2) & 0x7FFF;
      r.air_speed = AirSpeed{mach, mach ? value * 0.001 : value / 16384.0};
      break;
    }
    case 151:
      r.true_airspeed = TrueAirspeed{(b[0] & 0x80) != 0, static_cast<double>(be(b, 2) & 0x7FFF)};
      break;
    case 80:
      r.target_address = be(b, 3);
      break;
    case 140:
      r.geometric_height_ft = static_cast<double>(signed_bits(be(b, 2), 16)) * 6.25;
      break;
    case 90: {
      AdsbQuality q;
      q.nucr_nacv = b[0] >> 5;
      q.nucp_nic = (b[0] >> 1) & 0x0F;
      if (b.size() > 1) {
        q.nic_baro = b[1] >> 7;
        q.sil = (b[1] >> 5) & 0x03;
        q.nacp = (b[1] >> 1) & 0x0F;
      }
      if (b.size() > 2) {
        q.sil_supplement = (b[2] >> 5) & 0x01;
        q.sda = (b[2] >> 3) & 0x03;
        q.gva = (b[2] >> 1) & 0x03;
      }
      if (b.size() > 3) q.pic = b[3] >> 4;
      r.quality = q;
      break;
    }
    case 210:
      r.mops_version =
          MopsVersion{(b[0] & 0x40) != 0, static_cast<std::uint8_t>((b[0] >> 3) & 0x07),
                      static_cast<std::uint8_t>(b[0] & 0x07)};
      break;
    case 145:
      r.flight_level = static_cast<double>(signed_bits(be(b, 2), 16)) / 4.0;
      break;
    case 152:
      r.magnetic_heading_deg = be(b, 2) * (360.0 / 65536.0);
      break;
    case 155:
      r.barometric_vertical_rate = vertical_rate(b);
      break;
    case 157:
      r.geometric_vertical_rate = vertical_rate(b);
      break;
    case 160:
      r.ground_vector = GroundVector{(b[0] & 0x80) != 0, (be(b, 2) & 0x7FFF) / 16384.0,
                                     be(b.subspan(2), 2) * (360.0 / 65536.0)};
      break;
    case 170:
      r.target_id = icao_string(b);
      break;
    default:
      break;  // skipped by its length
  }
}

// CAT021 edition 0.23, into the 2.x fields (records.h). Its ATP and ARC
// codes differ from 2.x's and are mapped to them: ATP 1 (24-bit ICAO) is
// 2.x's 0, ATP 0 (non-unique) 2.x's 1 (duplicate), 2 and 3 alike; ARC 0
// (unknown) is 2.x's 2, 1 (25 ft) 0, 2 (100 ft) 1. I021/090's PA is a NUCp;
// 155, 157 and the ground speed of 160 have no RE bit (16-bit two's
// complement); 151 is 16 bits of 1 kt; 210 is not a MOPS version (link
// technology) and is skipped.
void decode_cat021_v023_item(int item, std::span<const std::uint8_t> b, Cat021Report& r,
                             DecodeCounters& counters) {
  switch (item) {
    case 40: {
      AdsbDescriptor d;
      constexpr std::uint8_t kAddressType[8] = {1, 0, 2, 3, 4, 5, 6, 7};
      constexpr std::uint8_t kAltitudeReporting[4] = {2, 0, 1, 3};
      d.differential_correction = (b[0] & 0x80) != 0;
      d.ground = (b[0] & 0x40) != 0;
      d.simulated = (b[0] & 0x20) != 0;
      d.test_target = (b[0] & 0x10) != 0;
      d.fixed_transponder = (b[0] & 0x08) != 0;
      d.no_selected_altitude = (b[0] & 0x04) != 0;
      d.has_first_extent = true;
      d.address_type = kAddressType[b[1] >> 5];
      d.altitude_reporting = kAltitudeReporting[(b[1] >> 3) & 0x03];
      r.descriptor = d;
      break;
    }
    case 30:
      r.time_of_applicability_position_s = time_of_day(b, counters);
      break;
    case 90: {
      AdsbQuality q;
      q.nucp_nic = b[1] & 0x0F;
      r.quality = q;
      break;
    }
    case 151:
      r.true_airspeed = TrueAirspeed{false, static_cast<double>(be(b, 2))};
      break;
    case 155:
      r.barometric_vertical_rate =
          VerticalRate{false, static_cast<double>(signed_bits(be(b, 2), 16)) * 6.25};
      break;
    case 157:
      r.geometric_vertical_rate =
          VerticalRate{false, static_cast<double>(signed_bits(be(b, 2), 16)) * 6.25};
      break;
    case 160:
      r.ground_vector =
          GroundVector{false, static_cast<double>(signed_bits(be(b, 2), 16)) / 16384.0,
                       be(b.subspan(2), 2) * (360.0 / 65536.0)};
      break;
    case 210:
      break;  // link technology, not 2.x's MOPS version
    default:
      // 010, 130, 080, 140, 145, 150, 152, 170 are 2.x's; the rest skipped.
      decode_cat021_item(item, b, r, counters);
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
    SubfieldOffsets sub;
  };
  std::array<Located, kMaxFrns> located{};  // one per FRN of the UAP at most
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
    } else if constexpr (std::is_same_v<Record, Cat021Report>) {
      if (record.edition == Cat021Edition::k0_23) {
        decode_cat021_v023_item(l.item, item, record, counters);
      } else {
        decode_cat021_item(l.item, item, record, counters);
      }
    } else if constexpr (std::is_same_v<Record, Cat063Message>) {
      decode_cat063_item(l.item, item, record, counters);
    } else {
      decode_cat034_item(l.item, item, l.sub, record, counters);
    }
  }
  length = pos;
  return RecordError::kNone;
}

bool decoded_category(int category) {
  return category == 48 || category == 34 || category == 21 || category == 63;
}

// A CAT021 record of `edition` at the start of `bytes`.
RecordError decode_cat021_record(Cat021Edition edition, std::span<const std::uint8_t> bytes,
                                 Cat021Report& report, std::size_t& length,
                                 DecodeCounters& counters) {
  report.edition = edition;
  return edition == Cat021Edition::k0_23
             ? decode_record(21, kCat021V023Uap, bytes, report, length, counters)
             : decode_record(21, kCat021Uap, bytes, report, length, counters);
}

// True when every record of `block` decodes with `edition`'s UAP.
bool cat021_block_reads_as(Cat021Edition edition, std::span<const std::uint8_t> block) {
  DecodeCounters scratch;
  std::size_t at = 0;
  while (at < block.size()) {
    Cat021Report report;
    std::size_t length = 0;
    if (decode_cat021_record(edition, block.subspan(at), report, length, scratch) !=
        RecordError::kNone) {
      return false;
    }
    at += length;
  }
  return true;
}

}  // namespace

DecodeCounters& DecodeCounters::operator+=(const DecodeCounters& o) {
  blocks += o.blocks;
  cat048_records += o.cat048_records;
  cat034_records += o.cat034_records;
  cat021_records += o.cat021_records;
  cat063_records += o.cat063_records;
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
  cat021_other_edition += o.cat021_other_edition;
  bad_time_of_day += o.bad_time_of_day;
  return *this;
}

std::optional<Cat021Edition> parse_cat021_edition(std::string_view text) {
  for (const std::string_view two : {"2", "2.1", "2.2", "2.3", "2.4", "2.5", "2.6"}) {
    if (text == two) return Cat021Edition::k2;
  }
  if (text == "0.23") return Cat021Edition::k0_23;
  return std::nullopt;
}

const char* to_string(Cat021Edition edition) {
  return edition == Cat021Edition::k0_23 ? "0.23" : "2.x";
}

void decode_blocks(std::span<const std::uint8_t> bytes, double reference_utc_s, DecodedRecords& out,
                   DecodeCounters& counters, const DecodeOptions& options) {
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
    if (!decoded_category(category)) {
      ++counters.unknown_category;
      continue;
    }
    // A CAT021 block is undone whole when it turns out to be of the other
    // edition.
    const std::size_t cat021_before = out.cat021.size();
    const DecodeCounters counters_before = counters;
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
      } else if (category == 63) {
        Cat063Message message;
        error = decode_record(63, kCat063Uap, rest, message, length, counters);
        if (error == RecordError::kNone) {
          if (message.time_of_day_s) {
            message.time_utc_s = utc_from_time_of_day(*message.time_of_day_s, reference_utc_s);
          }
          out.cat063.push_back(message);
          ++counters.cat063_records;
        }
      } else if (category == 21) {
        Cat021Report report;
        error = decode_cat021_record(options.cat021_edition, rest, report, length, counters);
        const Cat021Edition other =
            options.cat021_edition == Cat021Edition::k2 ? Cat021Edition::k0_23 : Cat021Edition::k2;
        if (error != RecordError::kNone && cat021_block_reads_as(other, block)) {
          // The block is of the other edition: what its first records made
          // of it with this one (they may have fitted by chance) is undone.
          out.cat021.resize(cat021_before);
          counters = counters_before;
          ++counters.cat021_other_edition;
          break;
        }
        if (error == RecordError::kNone) {
          const auto& tod = report.time_of_applicability_position_s
                                ? report.time_of_applicability_position_s
                                : report.time_of_reception_position_s;
          if (tod) report.time_utc_s = utc_from_time_of_day(*tod, reference_utc_s);
          out.cat021.push_back(std::move(report));
          ++counters.cat021_records;
        }
      } else {
        Cat034Message message;
        error = decode_record(34, kCat034Uap, rest, message, length, counters);
        if (error == RecordError::kNone) {
          if (message.time_of_day_s) {
            message.time_utc_s = utc_from_time_of_day(*message.time_of_day_s, reference_utc_s);
          }
          out.cat034.push_back(message);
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
  if (!decoded_category(category) || len < 4 || len > bytes.size()) {
    return false;
  }
  // Either CAT021 edition: a raw stream of edition 0.23 is ASTERIX too.
  for (const Cat021Edition edition : {Cat021Edition::k2, Cat021Edition::k0_23}) {
    DecodedRecords records;
    DecodeCounters counters;
    decode_blocks(bytes.first(len), 0.0, records, counters, DecodeOptions{edition});
    if (counters.malformed_blocks() == 0 && counters.malformed_records() == 0 &&
        records.cat048.size() + records.cat034.size() + records.cat021.size() +
                records.cat063.size() >
            0) {
      return true;
    }
  }
  return false;
}

}  // namespace radbias::asterix
