// Fuzzes the ASTERIX decoder (asterix/src/decoder.cpp) and the capture
// frame parser (udp_payload). The first byte chooses the input: even, the
// rest is a UDP payload of data blocks (CAT048, CAT034, CAT021 and CAT063 decoded;
// CAT021 as edition 0.23 when bit 1 is set, else 2.x); odd, a captured
// frame of one of the handled link types. Any input must
// decode without a crash, every counted outcome must add up, every decoded
// value must be inside its item's range, and a decoded report re-encoded
// must decode to the same values.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/plots.h"

namespace {

using namespace radbias::asterix;

void check(bool condition) {
  if (!condition) __builtin_trap();
}

constexpr double kReferenceUtcS = 1462406400.0 + 27000.0;

void check_report(const Cat048Report& r) {
  if (r.time_of_day_s) {
    check(*r.time_of_day_s >= 0.0 && *r.time_of_day_s < 86400.0);
    check(std::abs(r.time_utc_s - kReferenceUtcS) <= 43200.0);
  } else {
    check(std::isnan(r.time_utc_s));
  }
  if (r.position) {
    check(r.position->rho_nm >= 0.0 && r.position->rho_nm < 256.0);
    check(r.position->theta_deg >= 0.0 && r.position->theta_deg < 360.0);
  }
  if (r.flight_level) {
    check(r.flight_level->flight_level >= -2048.0 && r.flight_level->flight_level < 2048.0);
  }
  if (r.track_number) check(*r.track_number < 4096);
  if (r.aircraft_address) check(*r.aircraft_address < (1u << 24));
  if (r.aircraft_id) check(r.aircraft_id->size() == 8);
  if (r.mode_3a) check(r.mode_3a->code < 4096);

  // Re-encoded and decoded, the items the encoder writes come back equal.
  const std::vector<std::vector<std::uint8_t>> records{encode_cat048_record(r)};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(48, records, bytes);
  DecodedRecords again;
  DecodeCounters counters;
  decode_blocks(bytes, kReferenceUtcS, again, counters);
  const bool empty =
      !r.source && !r.time_of_day_s && !r.descriptor && !r.position && !r.mode_3a &&
      !r.flight_level && !r.height_3d_ft && !r.track_number && !r.track_status && !r.velocity &&
      !r.aircraft_address && !r.aircraft_id &&
      !(r.characteristics &&
        (r.characteristics->ssr_runlength_deg || r.characteristics->ssr_replies ||
         r.characteristics->ssr_amplitude_dbm || r.characteristics->psr_runlength_deg ||
         r.characteristics->psr_amplitude_dbm || r.characteristics->range_difference_nm ||
         r.characteristics->azimuth_difference_deg));
  if (empty) return;  // a record of skipped items only encodes to nothing
  check(again.cat048.size() == 1);
  const Cat048Report& b = again.cat048[0];
  check(b.source.has_value() == r.source.has_value());
  if (r.source) check(b.source->radar_id() == r.source->radar_id());
  if (r.time_of_day_s) check(*b.time_of_day_s == *r.time_of_day_s);
  if (r.position) {
    check(b.position->rho_nm == r.position->rho_nm);
    check(b.position->theta_deg == r.position->theta_deg);
  }
  if (r.flight_level) check(b.flight_level->flight_level == r.flight_level->flight_level);
  if (r.height_3d_ft) check(*b.height_3d_ft == *r.height_3d_ft);
  if (r.track_number) check(*b.track_number == *r.track_number);
  if (r.aircraft_address) check(*b.aircraft_address == *r.aircraft_address);
  if (r.mode_3a) check(b.mode_3a->code == r.mode_3a->code);
}

void decode_and_check(std::span<const std::uint8_t> payload, Cat021Edition edition) {
  DecodedRecords records;
  DecodeCounters counters;
  decode_blocks(payload, kReferenceUtcS, records, counters, DecodeOptions{edition});
  check(records.cat048.size() == counters.cat048_records);
  check(records.cat034.size() == counters.cat034_records);
  check(records.cat021.size() == counters.cat021_records);
  check(records.cat063.size() == counters.cat063_records);
  // A datagram stops at its first bad block header, so at most one of these.
  check(counters.truncated_block + counters.bad_block_length <= 1);
  check(counters.blocks <= payload.size() / 3);
  PlotCounters plot_counters;
  for (const Cat048Report& r : records.cat048) {
    check_report(r);
    if (const auto plot = plot_from_report(r, plot_counters)) {
      check(std::isfinite(plot->time_s) && std::isfinite(plot->measurement.range_m));
      check(plot->measurement.azimuth_rad >= 0.0 &&
            plot->measurement.azimuth_rad < 6.2831853071795865);
      check(std::isnan(plot->measurement.elevation_rad));
    }
  }
  check(plot_counters.reports == records.cat048.size());
  check(plot_counters.plots + plot_counters.without_position + plot_counters.without_source +
            plot_counters.without_time ==
        plot_counters.reports);
  AdsbCounters adsb_counters;
  for (const Cat021Report& r : records.cat021) {
    check(r.edition == edition);
    if (r.target_address) check(*r.target_address < (1u << 24));
    if (r.ground_vector) check(r.ground_vector->track_angle_deg < 360.0);
    if (const auto a = adsb_from_report(r, adsb_counters)) {
      check(std::isfinite(a->time_s) && std::abs(a->time_s - kReferenceUtcS) <= 43200.0);
      check(std::abs(a->position.latitude_rad) <= 1.5707963267948967);
      check(std::abs(a->position.longitude_rad) <= 3.1415926535897936);
      check(a->nacp >= -1 && a->nacp <= 15 && a->nic >= -1 && a->nic <= 15);
    }
  }
  check(adsb_counters.reports == records.cat021.size());
  check(adsb_counters.adsb_reports + adsb_counters.without_position + adsb_counters.without_source +
            adsb_counters.without_time + adsb_counters.without_address +
            adsb_counters.not_icao_address + adsb_counters.bad_position ==
        adsb_counters.reports);
  for (const Cat034Message& m : records.cat034) {
    if (m.time_of_day_s) check(*m.time_of_day_s >= 0.0 && *m.time_of_day_s < 86400.0);
    if (m.sector_azimuth_deg) check(*m.sector_azimuth_deg >= 0.0 && *m.sector_azimuth_deg < 360.0);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  if ((data[0] & 1) == 0) {
    decode_and_check(rest, (data[0] & 2) != 0 ? Cat021Edition::k0_23 : Cat021Edition::k2);
    return 0;
  }
  constexpr int kLinks[] = {kLinkEthernet, kLinkLinuxSll, kLinkLinuxSll2, kLinkRaw, kLinkRawIpv4};
  CaptureCounters counters;
  const auto payload = udp_payload(kLinks[(data[0] >> 1) % 5], rest, counters);
  check(counters.truncated_frames + counters.not_ipv4 + counters.not_udp + counters.ip_fragments ==
        (payload ? 0u : 1u));
  if (payload) {
    check(payload->data() >= rest.data() &&
          payload->data() + payload->size() <= rest.data() + rest.size());
    decode_and_check(*payload, Cat021Edition::k2);
  }
  return 0;
}
