// Encoder round trips: a report encoded, then decoded, gives back the same
// values within half an LSB; plots through CAT048 and back.
#include "radbias/asterix/encoder.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "radbias/asterix/decoder.h"
#include "radbias/asterix/plots.h"

namespace {

using namespace radbias::asterix;

DecodedRecords decode_all(const std::vector<std::uint8_t>& bytes, DecodeCounters& counters,
                          double reference_utc_s = 0.0) {
  DecodedRecords records;
  decode_blocks(bytes, reference_utc_s, records, counters);
  return records;
}

Cat048Report full_report() {
  Cat048Report r;
  r.source = DataSource{0x19, 0xC9};
  r.time_of_day_s = 27354.6015625 + 0.003;  // off the 1/128 s grid
  TargetReportDescriptor d;
  d.typ = 5;
  d.spi = true;
  d.has_first_extent = true;
  d.military_id = true;
  d.foe_fri = 2;
  r.descriptor = d;
  r.position = MeasuredPolar{197.6836, 340.1368};
  r.mode_3a = Mode3A{01234, false, true, false};
  r.flight_level = FlightLevel{-1.0, false, false};
  r.height_3d_ft = -175.0;
  PlotCharacteristics c;
  c.ssr_runlength_deg = 3.78;
  c.ssr_replies = 12;
  c.ssr_amplitude_dbm = -49;
  c.range_difference_nm = -0.1;
  r.characteristics = c;
  r.track_number = 3563;
  TrackStatus s;
  s.rad = 2;
  s.climb_mode = 1;
  s.has_first_extent = true;
  s.end_of_track = true;
  r.track_status = s;
  r.velocity = TrackVelocity{0.1228, 317.4};
  r.aircraft_address = 0x3C660C;
  r.aircraft_id = "DLH4AB";
  return r;
}

TEST(AsterixEncoder, Cat048RoundTripWithinLsb) {
  const Cat048Report in = full_report();
  std::vector<std::vector<std::uint8_t>> records{encode_cat048_record(in)};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(48, records, bytes);
  DecodeCounters counters;
  const DecodedRecords out = decode_all(bytes, counters);
  ASSERT_EQ(out.cat048.size(), 1u);
  EXPECT_EQ(counters.malformed_records(), 0u);
  const Cat048Report& r = out.cat048[0];
  EXPECT_EQ(r.source->radar_id(), in.source->radar_id());
  EXPECT_NEAR(*r.time_of_day_s, *in.time_of_day_s, 0.5 / 128.0);
  EXPECT_EQ(r.descriptor->typ, 5);
  EXPECT_TRUE(r.descriptor->spi);
  EXPECT_TRUE(r.descriptor->military_id);
  EXPECT_EQ(r.descriptor->foe_fri, 2);
  EXPECT_NEAR(r.position->rho_nm, in.position->rho_nm, 0.5 / 256.0);
  EXPECT_NEAR(r.position->theta_deg, in.position->theta_deg, 0.5 * 360.0 / 65536.0);
  EXPECT_EQ(r.mode_3a->code, 01234);
  EXPECT_TRUE(r.mode_3a->garbled);
  EXPECT_EQ(r.flight_level->flight_level, -1.0);
  EXPECT_EQ(*r.height_3d_ft, -175.0);
  EXPECT_NEAR(*r.characteristics->ssr_runlength_deg, 3.78, 0.5 * 360.0 / 8192.0);
  EXPECT_EQ(*r.characteristics->ssr_replies, 12);
  EXPECT_EQ(*r.characteristics->ssr_amplitude_dbm, -49);
  EXPECT_NEAR(*r.characteristics->range_difference_nm, -0.1, 0.5 / 256.0);
  EXPECT_FALSE(r.characteristics->psr_runlength_deg.has_value());
  EXPECT_EQ(*r.track_number, 3563);
  EXPECT_EQ(r.track_status->rad, 2);
  EXPECT_EQ(r.track_status->climb_mode, 1);
  EXPECT_TRUE(r.track_status->end_of_track);
  EXPECT_NEAR(r.velocity->ground_speed_nm_s, 0.1228, 0.5 / 16384.0);
  EXPECT_NEAR(r.velocity->heading_deg, 317.4, 0.5 * 360.0 / 65536.0);
  EXPECT_EQ(*r.aircraft_address, 0x3C660Cu);
  EXPECT_EQ(*r.aircraft_id, "DLH4AB  ");
}

TEST(AsterixEncoder, Cat034NorthMarkerRoundTrip) {
  Cat034Message in = north_marker(DataSource{1, 2}, 43200.25, 4.8);
  in.sector_azimuth_deg = 45.0;
  in.configuration = SystemConfiguration{0x10, std::nullopt, 0x20, 0x1234};
  in.processing_mode = ProcessingMode{std::nullopt, 0x05, std::nullopt, 0x06};
  std::vector<std::vector<std::uint8_t>> records{encode_cat034_record(in)};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(34, records, bytes);
  DecodeCounters counters;
  const DecodedRecords out = decode_all(bytes, counters);
  ASSERT_EQ(out.cat034.size(), 1u);
  const Cat034Message& m = out.cat034[0];
  EXPECT_EQ(m.source->radar_id(), 0x0102);
  EXPECT_EQ(*m.message_type, 1);
  EXPECT_EQ(*m.time_of_day_s, 43200.25);
  EXPECT_NEAR(*m.antenna_rotation_period_s, 4.8, 0.5 / 128.0);
  EXPECT_EQ(*m.sector_azimuth_deg, 45.0);
  EXPECT_EQ(*m.configuration->com, 0x10);
  EXPECT_EQ(*m.configuration->ssr, 0x20);
  EXPECT_EQ(*m.configuration->mds, 0x1234);
  EXPECT_EQ(*m.processing_mode->psr, 0x05);
  EXPECT_EQ(*m.processing_mode->mds, 0x06);
}

TEST(AsterixEncoder, BlocksSplitAtTheMaximumSize) {
  std::vector<std::vector<std::uint8_t>> records(100, encode_cat048_record(full_report()));
  std::vector<std::uint8_t> bytes;
  append_data_blocks(48, records, bytes, 200);
  DecodeCounters counters;
  const DecodedRecords out = decode_all(bytes, counters);
  EXPECT_EQ(out.cat048.size(), 100u);
  EXPECT_GT(counters.blocks, 10u);
  EXPECT_EQ(counters.malformed_blocks() + counters.malformed_records(), 0u);
}

TEST(AsterixEncoder, PlotRoundTripThroughCat048) {
  radbias::Plot in;
  in.time_s = 1462406400.0 + 86399.99;  // rounds up across midnight on the 1/128 s grid
  in.radar_id = 0x0A0B;
  in.target_id = 0xABCDEF;
  in.measurement.range_m = 123456.7;
  in.measurement.azimuth_rad = 2.0 * std::numbers::pi - 1e-6;
  in.measurement.elevation_rad = std::nan("");
  in.measurement.altitude_m = 10363.2;  // FL 340
  std::vector<std::vector<std::uint8_t>> records{encode_cat048_record(report_from_plot(in))};
  std::vector<std::uint8_t> bytes;
  append_data_blocks(48, records, bytes);
  DecodeCounters counters;
  const DecodedRecords out = decode_all(bytes, counters, in.time_s);
  ASSERT_EQ(out.cat048.size(), 1u);
  PlotCounters plot_counters;
  const auto plot = plot_from_report(out.cat048[0], plot_counters);
  ASSERT_TRUE(plot.has_value());
  EXPECT_EQ(plot->radar_id, in.radar_id);
  EXPECT_EQ(plot->target_id, in.target_id);
  EXPECT_NEAR(plot->time_s, in.time_s, 0.5 / 128.0);
  EXPECT_NEAR(plot->measurement.range_m, in.measurement.range_m, 0.5 * 1852.0 / 256.0);
  // Azimuth within half an LSB on the circle, and still in [0, 2 pi).
  const double lsb_rad = 2.0 * std::numbers::pi / 65536.0;
  const double d = std::remainder(plot->measurement.azimuth_rad - in.measurement.azimuth_rad,
                                  2.0 * std::numbers::pi);
  EXPECT_LE(std::abs(d), 0.5 * lsb_rad);
  EXPECT_GE(plot->measurement.azimuth_rad, 0.0);
  EXPECT_LT(plot->measurement.azimuth_rad, 2.0 * std::numbers::pi);
  EXPECT_NEAR(plot->measurement.altitude_m, in.measurement.altitude_m, 0.125 * 30.48);
  EXPECT_TRUE(std::isnan(plot->measurement.elevation_rad));
}

TEST(AsterixPlots, TargetIdRules) {
  Cat048Report r;
  r.source = DataSource{1, 2};
  r.time_utc_s = 100.0;
  r.position = MeasuredPolar{10.0, 0.0};
  PlotCounters counters;
  // No Mode S, no track number: unknown.
  EXPECT_EQ(plot_from_report(r, counters)->target_id, 0u);
  // A track number: radar-local, above 2^24.
  r.track_number = 77;
  EXPECT_EQ(plot_from_report(r, counters)->target_id, (1u << 24) + (0x0102u << 12) + 77u);
  // Mode S wins.
  r.aircraft_address = 0x123456;
  EXPECT_EQ(plot_from_report(r, counters)->target_id, 0x123456u);
  EXPECT_EQ(counters.without_mode_s, 2u);
  EXPECT_EQ(counters.without_mode_c, 3u);
  // V set: no altitude.
  r.flight_level = FlightLevel{300.0, true, false};
  EXPECT_TRUE(std::isnan(plot_from_report(r, counters)->measurement.altitude_m));
  r.flight_level = FlightLevel{300.0, false, false};
  EXPECT_DOUBLE_EQ(plot_from_report(r, counters)->measurement.altitude_m, 9144.0);
  // No position: not a plot.
  r.position.reset();
  EXPECT_FALSE(plot_from_report(r, counters).has_value());
  EXPECT_EQ(counters.without_position, 1u);
  EXPECT_EQ(counters.reports, 6u);
  EXPECT_EQ(counters.plots, 5u);
}

}  // namespace

// I048/020 TYP (CAT048 edition 1.x: 0 no detection, 1 single PSR, 2 single
// SSR, 3 SSR + PSR, 4 single Mode S all-call, 5 single Mode S roll-call, 6
// Mode S all-call + PSR, 7 Mode S roll-call + PSR) as the channel a plot of
// a radar with separate channels goes to, and back through CAT048.
TEST(AsterixPlots, DetectionFromTyp) {
  using radbias::Detection;
  const Detection expected[8] = {Detection::kUnknown,  Detection::kPsr,     Detection::kSsr,
                                 Detection::kCombined, Detection::kSsr,     Detection::kSsr,
                                 Detection::kCombined, Detection::kCombined};
  for (std::uint8_t typ = 0; typ < 8; ++typ) {
    SCOPED_TRACE("TYP " + std::to_string(typ));
    EXPECT_EQ(detection_of_typ(typ), expected[typ]);
    Cat048Report r;
    r.source = DataSource{1, 2};
    r.time_utc_s = 100.0;
    r.position = MeasuredPolar{10.0, 20.0};
    TargetReportDescriptor d;
    d.typ = typ;
    r.descriptor = d;
    PlotCounters counters;
    EXPECT_EQ(plot_from_report(r, counters)->detection, expected[typ]);
  }
  Cat048Report without;
  without.source = DataSource{1, 2};
  without.time_utc_s = 100.0;
  without.position = MeasuredPolar{10.0, 20.0};
  PlotCounters counters;
  EXPECT_EQ(plot_from_report(without, counters)->detection, Detection::kUnknown);

  for (const Detection detection : {Detection::kPsr, Detection::kSsr, Detection::kCombined}) {
    for (const std::uint32_t target : {0xABCDEFu, (1u << 24) + 5u}) {
      radbias::Plot in;
      in.time_s = 1462406400.0;
      in.radar_id = 0x0A0B;
      in.target_id = target;
      in.measurement.range_m = 50000.0;
      in.measurement.azimuth_rad = 1.0;
      in.detection = detection;
      const Cat048Report report = report_from_plot(in);
      const bool mode_s = target < (1u << 24);
      EXPECT_EQ(report.descriptor->typ, typ_of_detection(detection, mode_s));
      std::vector<std::vector<std::uint8_t>> records{encode_cat048_record(report)};
      std::vector<std::uint8_t> bytes;
      append_data_blocks(48, records, bytes);
      DecodeCounters decode_counters;
      const DecodedRecords out = decode_all(bytes, decode_counters, in.time_s);
      ASSERT_EQ(out.cat048.size(), 1u);
      EXPECT_EQ(plot_from_report(out.cat048[0], counters)->detection, detection);
    }
  }
  // A plot of unknown detection is written as before: Mode S roll-call or SSR.
  EXPECT_EQ(typ_of_detection(Detection::kUnknown, true), 5);
  EXPECT_EQ(typ_of_detection(Detection::kUnknown, false), 2);
}
