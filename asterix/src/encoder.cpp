#include "radbias/asterix/encoder.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace radbias::asterix {
namespace {

// Builds a record: FSPEC bits by FRN, items appended in FRN order.
class RecordWriter {
 public:
  void item(int frn, std::initializer_list<std::uint8_t> octets) {
    item(frn, std::vector<std::uint8_t>(octets));
  }
  void item(int frn, const std::vector<std::uint8_t>& octets) {
    const std::size_t octet = static_cast<std::size_t>(frn - 1) / 7;
    if (fspec_.size() <= octet) fspec_.resize(octet + 1, 0);
    fspec_[octet] |= static_cast<std::uint8_t>(0x80 >> ((frn - 1) % 7));
    items_.insert(items_.end(), octets.begin(), octets.end());
  }
  std::vector<std::uint8_t> finish() {
    for (std::size_t i = 0; i + 1 < fspec_.size(); ++i) fspec_[i] |= 1;  // FX
    std::vector<std::uint8_t> record = fspec_;
    record.insert(record.end(), items_.begin(), items_.end());
    return record;
  }

 private:
  std::vector<std::uint8_t> fspec_;
  std::vector<std::uint8_t> items_;
};

// value / lsb rounded and clamped to [lo, hi].
std::int64_t quantise(double value, double lsb, std::int64_t lo, std::int64_t hi) {
  if (!std::isfinite(value)) return 0;
  const double q = std::round(value / lsb);
  if (q <= static_cast<double>(lo)) return lo;
  if (q >= static_cast<double>(hi)) return hi;
  return static_cast<std::int64_t>(q);
}

std::uint8_t b(std::uint64_t v, int shift) { return static_cast<std::uint8_t>(v >> shift); }

std::vector<std::uint8_t> u16(std::uint64_t v) { return {b(v, 8), b(v, 0)}; }
std::vector<std::uint8_t> u24(std::uint64_t v) { return {b(v, 16), b(v, 8), b(v, 0)}; }
std::vector<std::uint8_t> u32(std::uint64_t v) { return {b(v, 24), b(v, 16), b(v, 8), b(v, 0)}; }

// The low `bits` bits of a two's complement value.
std::uint64_t twos(std::int64_t v, int bits) {
  return static_cast<std::uint64_t>(v) & ((std::uint64_t{1} << bits) - 1u);
}

std::vector<std::uint8_t> time_of_day_item(double tod_s) {
  // 24 bits of 1/128 s; a time that rounds to 24 h wraps to midnight.
  std::int64_t q = quantise(tod_s, 1.0 / 128.0, 0, 86400 * 128);
  if (q == 86400 * 128) q = 0;
  return u24(static_cast<std::uint64_t>(q));
}

// An angle in degrees as an unsigned fraction of the full circle (2^bits).
std::uint64_t circle(double deg, int bits) {
  const double full = std::ldexp(1.0, bits);
  double q = std::round(deg / 360.0 * full);
  if (!std::isfinite(q)) q = 0;
  q = std::fmod(q, full);
  if (q < 0) q += full;
  return static_cast<std::uint64_t>(q) & ((1ull << bits) - 1);
}

unsigned icao_code(char c) {
  if (c >= 'A' && c <= 'Z') return static_cast<unsigned>(c - 'A' + 1);
  if (c >= 'a' && c <= 'z') return static_cast<unsigned>(c - 'a' + 1);
  if (c >= '0' && c <= '9') return static_cast<unsigned>(c - '0' + 48);
  return 32;  // space, also for characters outside the alphabet
}

// Eight characters in the ICAO 6-bit alphabet (I048/240, I021/170).
std::vector<std::uint8_t> icao_item(const std::string& text) {
  std::string id = text.substr(0, 8);
  id.resize(8, ' ');
  std::uint64_t bits = 0;
  for (char c : id) bits = bits << 6 | icao_code(c);
  return {b(bits, 40), b(bits, 32), b(bits, 24), b(bits, 16), b(bits, 8), b(bits, 0)};
}

// A latitude or longitude in degrees as `bits` bits of two's complement of
// 180/2^fraction_bits degrees (I021/130: 24 and 23, I021/131: 32 and 30);
// latitudes are clamped to +-90 deg, longitudes wrapped to [-180, 180).
std::uint64_t wgs84_angle(double deg, int bits, int fraction_bits, bool longitude) {
  const std::int64_t half_circle = std::int64_t{1} << fraction_bits;  // 180 deg
  const double lsb = 180.0 / static_cast<double>(half_circle);
  std::int64_t q = 0;
  if (longitude) {
    double wrapped = std::fmod(std::isfinite(deg) ? deg : 0.0, 360.0);
    if (wrapped >= 180.0) wrapped -= 360.0;
    if (wrapped < -180.0) wrapped += 360.0;
    q = quantise(wrapped, lsb, -half_circle, half_circle);
    if (q == half_circle) q = -half_circle;  // rounded up to +180
  } else {
    q = quantise(deg, lsb, -half_circle / 2, half_circle / 2);
  }
  return twos(q, bits);
}

// I021/155, I021/157: RE and a 15-bit two's complement rate of 6.25 ft/min.
std::vector<std::uint8_t> vertical_rate_item(const VerticalRate& v) {
  const auto q = quantise(v.rate_ft_min, 6.25, -16384, 16383);
  return u16((v.range_exceeded ? 0x8000u : 0u) | twos(q, 15));
}

// I063/080, I063/090: gain (1e-5) and bias (1/128 NM), two's complement.
std::vector<std::uint8_t> range_gain_bias_item(const RangeGainBias& r) {
  std::vector<std::uint8_t> item = u16(twos(quantise(r.gain, 1e-5, -32768, 32767), 16));
  const auto bias = u16(twos(quantise(r.bias_nm, 1.0 / 128.0, -32768, 32767), 16));
  item.insert(item.end(), bias.begin(), bias.end());
  return item;
}

// I063/081, 091, 092: an angle in degrees, wrapped to [-180, 180), as 16
// bits of two's complement of 360/2^16 degrees.
std::vector<std::uint8_t> signed_circle_item(double deg) {
  return u16(circle(deg, 16));  // the same bits as the unsigned fraction of the circle
}

}  // namespace

std::vector<std::uint8_t> encode_cat048_record(const Cat048Report& r) {
  RecordWriter w;
  if (r.source) w.item(1, {r.source->sac, r.source->sic});
  if (r.time_of_day_s) w.item(2, time_of_day_item(*r.time_of_day_s));
  if (r.descriptor) {
    const auto& d = *r.descriptor;
    const auto first = static_cast<std::uint8_t>(
        (d.typ & 7) << 5 | d.simulated << 4 | d.rdp_chain_2 << 3 | d.spi << 2 |
        d.fixed_transponder << 1 | (d.has_first_extent ? 1 : 0));
    if (d.has_first_extent) {
      w.item(3, {first, static_cast<std::uint8_t>(d.test_target << 7 | d.extended_range << 6 |
                                                  d.x_pulse << 5 | d.military_emergency << 4 |
                                                  d.military_id << 3 | (d.foe_fri & 3) << 1)});
    } else {
      w.item(3, {first});
    }
  }
  if (r.position) {
    const auto rho = quantise(r.position->rho_nm, 1.0 / 256.0, 0, 0xFFFF);
    const auto theta = circle(r.position->theta_deg, 16);
    w.item(4, {b(rho, 8), b(rho, 0), b(theta, 8), b(theta, 0)});
  }
  if (r.mode_3a) {
    const std::uint64_t v = (r.mode_3a->not_validated ? 0x8000u : 0u) |
                            (r.mode_3a->garbled ? 0x4000u : 0u) |
                            (r.mode_3a->smoothed ? 0x2000u : 0u) | (r.mode_3a->code & 0x0FFFu);
    w.item(5, u16(v));
  }
  if (r.flight_level) {
    const auto q = quantise(r.flight_level->flight_level, 0.25, -8192, 8191);
    const std::uint64_t v = (r.flight_level->not_validated ? 0x8000u : 0u) |
                            (r.flight_level->garbled ? 0x4000u : 0u) |
                            (static_cast<std::uint64_t>(q) & 0x3FFFu);
    w.item(6, u16(v));
  }
  if (r.characteristics) {
    const auto& c = *r.characteristics;
    std::vector<std::uint8_t> item{0};
    auto sub = [&](int i, std::int64_t value) {
      item[0] |= static_cast<std::uint8_t>(0x80 >> i);
      item.push_back(static_cast<std::uint8_t>(value & 0xFF));
    };
    if (c.ssr_runlength_deg) sub(0, quantise(*c.ssr_runlength_deg, 360.0 / 8192.0, 0, 255));
    if (c.ssr_replies) sub(1, std::clamp(*c.ssr_replies, 0, 255));
    if (c.ssr_amplitude_dbm) sub(2, std::clamp(*c.ssr_amplitude_dbm, -128, 127));
    if (c.psr_runlength_deg) sub(3, quantise(*c.psr_runlength_deg, 360.0 / 8192.0, 0, 255));
    if (c.psr_amplitude_dbm) sub(4, std::clamp(*c.psr_amplitude_dbm, -128, 127));
    if (c.range_difference_nm) sub(5, quantise(*c.range_difference_nm, 1.0 / 256.0, -128, 127));
    if (c.azimuth_difference_deg) {
      sub(6, quantise(*c.azimuth_difference_deg, 360.0 / 16384.0, -128, 127));
    }
    if (item[0] != 0) w.item(7, item);
  }
  if (r.aircraft_address) w.item(8, u24(*r.aircraft_address & 0xFFFFFFu));
  if (r.aircraft_id) w.item(9, icao_item(*r.aircraft_id));
  if (r.track_number) w.item(11, u16(*r.track_number & 0x0FFFu));
  if (r.velocity) {
    const auto speed = quantise(r.velocity->ground_speed_nm_s, 1.0 / 16384.0, 0, 0xFFFF);
    const auto heading = circle(r.velocity->heading_deg, 16);
    w.item(13, {b(speed, 8), b(speed, 0), b(heading, 8), b(heading, 0)});
  }
  if (r.track_status) {
    const auto& s = *r.track_status;
    const auto first = static_cast<std::uint8_t>(
        s.tentative << 7 | (s.rad & 3) << 5 | s.doubtful << 4 | s.manoeuvre << 3 |
        (s.climb_mode & 3) << 1 | (s.has_first_extent ? 1 : 0));
    if (s.has_first_extent) {
      w.item(14, {first,
                  static_cast<std::uint8_t>(s.end_of_track << 7 | s.ghost << 6 |
                                            s.neighbour_supported << 5 | s.slant_corrected << 4)});
    } else {
      w.item(14, {first});
    }
  }
  if (r.height_3d_ft) {
    const auto q = quantise(*r.height_3d_ft, 25.0, -8192, 8191);
    w.item(19, u16(static_cast<std::uint64_t>(q) & 0x3FFFu));
  }
  return w.finish();
}

std::vector<std::uint8_t> encode_cat034_record(const Cat034Message& m) {
  RecordWriter w;
  if (m.source) w.item(1, {m.source->sac, m.source->sic});
  if (m.message_type) w.item(2, {*m.message_type});
  if (m.time_of_day_s) w.item(3, time_of_day_item(*m.time_of_day_s));
  if (m.sector_azimuth_deg)
    w.item(4, {static_cast<std::uint8_t>(circle(*m.sector_azimuth_deg, 8))});
  if (m.antenna_rotation_period_s) {
    w.item(5, u16(static_cast<std::uint64_t>(
                  quantise(*m.antenna_rotation_period_s, 1.0 / 128.0, 0, 0xFFFF))));
  }
  if (m.configuration) {
    const auto& c = *m.configuration;
    std::vector<std::uint8_t> item{0};
    if (c.com) {
      item[0] |= 0x80;
      item.push_back(*c.com);
    }
    if (c.psr) {
      item[0] |= 0x10;
      item.push_back(*c.psr);
    }
    if (c.ssr) {
      item[0] |= 0x08;
      item.push_back(*c.ssr);
    }
    if (c.mds) {
      item[0] |= 0x04;
      item.push_back(b(*c.mds, 8));
      item.push_back(b(*c.mds, 0));
    }
    if (item[0] != 0) w.item(6, item);
  }
  if (m.processing_mode) {
    const auto& p = *m.processing_mode;
    std::vector<std::uint8_t> item{0};
    if (p.com) {
      item[0] |= 0x80;
      item.push_back(*p.com);
    }
    if (p.psr) {
      item[0] |= 0x10;
      item.push_back(*p.psr);
    }
    if (p.ssr) {
      item[0] |= 0x08;
      item.push_back(*p.ssr);
    }
    if (p.mds) {
      item[0] |= 0x04;
      item.push_back(*p.mds);
    }
    if (item[0] != 0) w.item(7, item);
  }
  if (m.position) {
    std::vector<std::uint8_t> item =
        u16(twos(quantise(m.position->height_m, 1.0, -32768, 32767), 16));
    const auto lat = u24(wgs84_angle(m.position->latitude_deg, 24, 23, false));
    const auto lon = u24(wgs84_angle(m.position->longitude_deg, 24, 23, true));
    item.insert(item.end(), lat.begin(), lat.end());
    item.insert(item.end(), lon.begin(), lon.end());
    w.item(11, item);
  }
  return w.finish();
}

std::vector<std::uint8_t> encode_cat063_record(const Cat063Message& m) {
  RecordWriter w;
  if (m.source) w.item(1, {m.source->sac, m.source->sic});
  if (m.service_id) w.item(2, {*m.service_id});
  if (m.time_of_day_s) w.item(3, time_of_day_item(*m.time_of_day_s));
  if (m.sensor) w.item(4, {m.sensor->sac, m.sensor->sic});
  if (m.status) {
    const auto& s = *m.status;
    const auto first = static_cast<std::uint8_t>(
        (s.connection & 3) << 6 | s.psr_nogo << 5 | s.ssr_nogo << 4 | s.mds_nogo << 3 |
        s.ads_nogo << 2 | s.mlt_nogo << 1 | (s.has_first_extent ? 1 : 0));
    if (s.has_first_extent) {
      w.item(5, {first, static_cast<std::uint8_t>(
                            s.operational_release << 7 | s.processor_overload << 6 |
                            s.transmission_overload << 5 | s.monitoring_disconnected << 4 |
                            s.time_source_invalid << 3 | s.no_plot_warning << 2)});
    } else {
      w.item(5, {first});
    }
  }
  if (m.time_stamping_bias_ms) {
    w.item(6, u16(twos(quantise(*m.time_stamping_bias_ms, 1.0, -32768, 32767), 16)));
  }
  if (m.ssr_range) w.item(7, range_gain_bias_item(*m.ssr_range));
  if (m.ssr_azimuth_bias_deg) w.item(8, signed_circle_item(*m.ssr_azimuth_bias_deg));
  if (m.psr_range) w.item(9, range_gain_bias_item(*m.psr_range));
  if (m.psr_azimuth_bias_deg) w.item(10, signed_circle_item(*m.psr_azimuth_bias_deg));
  if (m.psr_elevation_bias_deg) w.item(11, signed_circle_item(*m.psr_elevation_bias_deg));
  return w.finish();
}

namespace {

// CAT021 edition 0.23 (its UAP: decoder.cpp, kCat021V023Uap).
std::vector<std::uint8_t> encode_cat021_v023_record(const Cat021Report& r) {
  RecordWriter w;
  if (r.source) w.item(1, {r.source->sac, r.source->sic});
  if (r.descriptor) {
    const auto& d = *r.descriptor;
    // 2.x's ATP and ARC codes to 0.23's (the decoder's mapping, inverted).
    constexpr std::uint8_t kAddressType[8] = {1, 0, 2, 3, 4, 5, 6, 7};
    constexpr std::uint8_t kAltitudeReporting[4] = {1, 2, 0, 3};
    w.item(2, {static_cast<std::uint8_t>(d.differential_correction << 7 | d.ground << 6 |
                                         d.simulated << 5 | d.test_target << 4 |
                                         d.fixed_transponder << 3 | d.no_selected_altitude << 2),
               static_cast<std::uint8_t>(kAddressType[d.address_type & 7] << 5 |
                                         kAltitudeReporting[d.altitude_reporting & 3] << 3)});
  }
  if (r.time_of_applicability_position_s) {
    w.item(3, time_of_day_item(*r.time_of_applicability_position_s));
  }
  if (r.position) {
    const auto lat = wgs84_angle(r.position->latitude_deg, 24, 23, false);
    const auto lon = wgs84_angle(r.position->longitude_deg, 24, 23, true);
    w.item(4, {b(lat, 16), b(lat, 8), b(lat, 0), b(lon, 16), b(lon, 8), b(lon, 0)});
  }
  if (r.target_address) w.item(5, u24(*r.target_address & 0xFFFFFFu));
  if (r.geometric_height_ft) {
    w.item(6, u16(twos(quantise(*r.geometric_height_ft, 6.25, -32768, 32767), 16)));
  }
  if (r.quality) w.item(7, {0, static_cast<std::uint8_t>(r.quality->nucp_nic & 0x0F)});
  if (r.flight_level) w.item(10, u16(twos(quantise(*r.flight_level, 0.25, -32768, 32767), 16)));
  if (r.air_speed) {
    const auto q = r.air_speed->mach ? quantise(r.air_speed->value, 0.001, 0, 0x7FFF)
                                     : quantise(r.air_speed->value, 1.0 / 16384.0, 0, 0x7FFF);
    w.item(11, u16((r.air_speed->mach ? 0x8000u : 0u) | static_cast<std::uint64_t>(q)));
  }
  if (r.true_airspeed) {
    w.item(12,
           u16(static_cast<std::uint64_t>(quantise(r.true_airspeed->speed_kt, 1.0, 0, 0xFFFF))));
  }
  if (r.magnetic_heading_deg) w.item(13, u16(circle(*r.magnetic_heading_deg, 16)));
  const auto rate = [](const VerticalRate& v) {
    return u16(twos(quantise(v.rate_ft_min, 6.25, -32768, 32767), 16));
  };
  if (r.barometric_vertical_rate) w.item(14, rate(*r.barometric_vertical_rate));
  if (r.geometric_vertical_rate) w.item(15, rate(*r.geometric_vertical_rate));
  if (r.ground_vector) {
    const auto& g = *r.ground_vector;
    const auto speed = twos(quantise(g.ground_speed_nm_s, 1.0 / 16384.0, -32768, 32767), 16);
    const auto track = circle(g.track_angle_deg, 16);
    w.item(16, {b(speed, 8), b(speed, 0), b(track, 8), b(track, 0)});
  }
  if (r.target_id) w.item(18, icao_item(*r.target_id));
  return w.finish();
}

}  // namespace

std::vector<std::uint8_t> encode_cat021_record(const Cat021Report& r) {
  if (r.edition == Cat021Edition::k0_23) return encode_cat021_v023_record(r);
  RecordWriter w;
  if (r.source) w.item(1, {r.source->sac, r.source->sic});
  if (r.descriptor) {
    const auto& d = *r.descriptor;
    const auto first = static_cast<std::uint8_t>(
        (d.address_type & 7) << 5 | (d.altitude_reporting & 3) << 3 | d.range_check << 2 |
        d.fixed_transponder << 1 | (d.has_first_extent ? 1 : 0));
    if (d.has_first_extent) {
      w.item(2, {first, static_cast<std::uint8_t>(d.differential_correction << 7 | d.ground << 6 |
                                                  d.simulated << 5 | d.test_target << 4 |
                                                  d.no_selected_altitude << 3 |
                                                  (d.confidence_level & 3) << 1)});
    } else {
      w.item(2, {first});
    }
  }
  if (r.track_number) w.item(3, u16(*r.track_number & 0x0FFFu));
  if (r.time_of_applicability_position_s) {
    w.item(5, time_of_day_item(*r.time_of_applicability_position_s));
  }
  if (r.position) {
    const auto lat = wgs84_angle(r.position->latitude_deg, 24, 23, false);
    const auto lon = wgs84_angle(r.position->longitude_deg, 24, 23, true);
    w.item(6, {b(lat, 16), b(lat, 8), b(lat, 0), b(lon, 16), b(lon, 8), b(lon, 0)});
  }
  if (r.position_high_resolution) {
    std::vector<std::uint8_t> item =
        u32(wgs84_angle(r.position_high_resolution->latitude_deg, 32, 30, false));
    const auto lon = u32(wgs84_angle(r.position_high_resolution->longitude_deg, 32, 30, true));
    item.insert(item.end(), lon.begin(), lon.end());
    w.item(7, item);
  }
  if (r.time_of_applicability_velocity_s) {
    w.item(8, time_of_day_item(*r.time_of_applicability_velocity_s));
  }
  if (r.air_speed) {
    const auto q = r.air_speed->mach ? quantise(r.air_speed->value, 0.001, 0, 0x7FFF)
                                     : quantise(r.air_speed->value, 1.0 / 16384.0, 0, 0x7FFF);
    w.item(9, u16((r.air_speed->mach ? 0x8000u : 0u) | static_cast<std::uint64_t>(q)));
  }
  if (r.true_airspeed) {
    const auto q = quantise(r.true_airspeed->speed_kt, 1.0, 0, 0x7FFF);
    w.item(10,
           u16((r.true_airspeed->range_exceeded ? 0x8000u : 0u) | static_cast<std::uint64_t>(q)));
  }
  if (r.target_address) w.item(11, u24(*r.target_address & 0xFFFFFFu));
  if (r.time_of_reception_position_s) w.item(12, time_of_day_item(*r.time_of_reception_position_s));
  if (r.time_of_reception_velocity_s) w.item(14, time_of_day_item(*r.time_of_reception_velocity_s));
  if (r.geometric_height_ft) {
    w.item(16, u16(twos(quantise(*r.geometric_height_ft, 6.25, -32768, 32767), 16)));
  }
  if (r.quality) {
    const auto& q = *r.quality;
    // The extents up to the last that carries a value, FX set on all but it.
    const int extents = q.pic                                  ? 3
                        : (q.sil_supplement || q.sda || q.gva) ? 2
                        : (q.nic_baro || q.sil || q.nacp)      ? 1
                                                               : 0;
    std::vector<std::uint8_t> item{
        static_cast<std::uint8_t>((q.nucr_nacv & 7) << 5 | (q.nucp_nic & 0x0F) << 1)};
    if (extents >= 1) {
      item.push_back(static_cast<std::uint8_t>((q.nic_baro.value_or(0) & 1) << 7 |
                                               (q.sil.value_or(0) & 3) << 5 |
                                               (q.nacp.value_or(0) & 0x0F) << 1));
    }
    if (extents >= 2) {
      item.push_back(static_cast<std::uint8_t>((q.sil_supplement.value_or(0) & 1) << 5 |
                                               (q.sda.value_or(0) & 3) << 3 |
                                               (q.gva.value_or(0) & 3) << 1));
    }
    if (extents >= 3) item.push_back(static_cast<std::uint8_t>((*q.pic & 0x0F) << 4));
    for (std::size_t i = 0; i + 1 < item.size(); ++i) item[i] |= 1;
    w.item(17, item);
  }
  if (r.mops_version) {
    const auto& m = *r.mops_version;
    w.item(18,
           {static_cast<std::uint8_t>(m.not_supported << 6 | (m.version & 7) << 3 | (m.link & 7))});
  }
  if (r.flight_level) w.item(21, u16(twos(quantise(*r.flight_level, 0.25, -32768, 32767), 16)));
  if (r.magnetic_heading_deg) w.item(22, u16(circle(*r.magnetic_heading_deg, 16)));
  if (r.barometric_vertical_rate) w.item(24, vertical_rate_item(*r.barometric_vertical_rate));
  if (r.geometric_vertical_rate) w.item(25, vertical_rate_item(*r.geometric_vertical_rate));
  if (r.ground_vector) {
    const auto& g = *r.ground_vector;
    const auto speed = quantise(g.ground_speed_nm_s, 1.0 / 16384.0, 0, 0x7FFF);
    const auto track = circle(g.track_angle_deg, 16);
    const std::uint64_t first =
        (g.range_exceeded ? 0x8000u : 0u) | static_cast<std::uint64_t>(speed);
    w.item(26, {b(first, 8), b(first, 0), b(track, 8), b(track, 0)});
  }
  if (r.time_of_transmission_s) w.item(28, time_of_day_item(*r.time_of_transmission_s));
  if (r.target_id) w.item(29, icao_item(*r.target_id));
  return w.finish();
}

Cat034Message north_marker(DataSource source, double time_of_day_s,
                           double antenna_rotation_period_s) {
  Cat034Message m;
  m.source = source;
  m.message_type = static_cast<std::uint8_t>(Cat034MessageType::kNorthMarker);
  m.time_of_day_s = time_of_day_s;
  m.antenna_rotation_period_s = antenna_rotation_period_s;
  return m;
}

void append_data_blocks(std::uint8_t category, std::span<const std::vector<std::uint8_t>> records,
                        std::vector<std::uint8_t>& out, std::size_t max_block_octets) {
  max_block_octets = std::clamp<std::size_t>(max_block_octets, 4, 65535);
  std::size_t header = 0;  // offset of the open block's CAT octet, or npos
  bool open = false;
  auto close = [&] {
    if (!open) return;
    const std::size_t len = out.size() - header;
    out[header + 1] = b(len, 8);
    out[header + 2] = b(len, 0);
    open = false;
  };
  for (const auto& record : records) {
    if (record.size() + 3 > max_block_octets) continue;
    if (open && out.size() - header + record.size() > max_block_octets) close();
    if (!open) {
      header = out.size();
      out.insert(out.end(), {category, 0, 0});
      open = true;
    }
    out.insert(out.end(), record.begin(), record.end());
  }
  close();
}

}  // namespace radbias::asterix
