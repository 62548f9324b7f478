// CAT063 (edition 1.6, the one Wireshark knows) and I034/120 against
// Wireshark's ASTERIX dissector: sensor status messages made from radars'
// biases (sensor_status_message) with every item the encoder writes, and
// CAT034 messages with the radar's 3D position, written to a pcap one
// record a datagram, read by tshark (-T fields) and by the decoder, item by
// item; and the decoded values are the biases within half an LSB. The test
// runs tshark itself.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "../own_directory.h"
#include "../tshark_fields.h"
#include "draws.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/plots.h"
#include "radbias/asterix/sensor_status.h"

namespace {

using namespace radbias::asterix;
using radbias::RadarBias;
namespace fs = std::filesystem;
using radbias::testing::Draws;

constexpr double kMidnight = 1462406400.0;  // 2016-05-05T00:00:00Z
constexpr int kMessages = 200;
constexpr double kRadPerDeg = M_PI / 180.0;

std::vector<SensorBiases> biases() {
  Draws d(63);
  std::vector<SensorBiases> out;
  for (int k = 0; k < kMessages; ++k) {
    SensorBiases b;
    b.radar_id = static_cast<std::uint16_t>(d.integer(1, 65535));
    b.connection = static_cast<SensorConnection>(d.integer(0, 3));
    // Over the service's plausibility limits (interfaces.md section 1).
    b.bias.range_offset_m = d.uniform(-10000.0, 10000.0);
    b.bias.range_gain = d.uniform(-0.02, 0.02);
    b.bias.azimuth_offset_rad = d.uniform(-0.1, 0.1);
    b.elevation_estimated = d.chance(0.5);
    if (b.elevation_estimated) b.bias.elevation_offset_rad = d.uniform(-0.05, 0.05);
    b.time_offset_estimated = d.chance(0.5);
    if (b.time_offset_estimated) b.bias.time_offset_s = d.uniform(-10.0, 10.0);
    out.push_back(b);
  }
  return out;
}

class AsterixTsharkCat063 : public radbias::testing::OwnDirectoryTest {
 protected:
  // Writes one record a datagram of `category`, runs tshark for `fields`
  // (asterix.FIELD) and the decoder; rows_[k] is record k's fields.
  void write_and_read(std::uint8_t category, const std::vector<std::vector<std::uint8_t>>& records,
                      const std::vector<std::string>& fields) {
    const std::string pcap = (dir_ / "out.pcap").string();
    radbias::testing::write_records_pcap(pcap, category, records, kMidnight + 30000.0, 1.0);
    rows_ = radbias::testing::tshark_fields(pcap, fields);
    ASSERT_EQ(rows_.size(), records.size());
    CaptureCounters capture;
    decoded_ = {};
    counters_ = {};
    ASSERT_TRUE(read_pcap_datagrams(
                    pcap,
                    [&](std::span<const std::uint8_t> payload, double packet_time_s) {
                      decode_blocks(payload, packet_time_s, decoded_, counters_);
                    },
                    capture)
                    .ok());
    EXPECT_EQ(counters_.malformed_records() + counters_.malformed_blocks(), 0u);
  }

  // Field `name` of record k against ours (TsharkRow::number).
  void number(std::size_t k, const std::vector<std::string>& fields, const std::string& name,
              std::optional<double> ours) {
    radbias::testing::TsharkRow row(fields, rows_[k]);
    row.number(name, ours);
    compared_ += row.compared();
  }

  std::vector<std::vector<std::string>> rows_;
  DecodedRecords decoded_;
  DecodeCounters counters_;
  int compared_ = 0;
};

const std::vector<std::string> kCat063Fields = {
    "063_010_SAC", "063_010_SIC", "063_015_VALUE", "063_030_VALUE", "063_050_SAC", "063_050_SIC",
    "063_060_CON", "063_060_PSR", "063_060_SSR",   "063_060_MDS",   "063_060_ADS", "063_060_MLT",
    "063_060_OPS", "063_060_NPW", "063_070_VALUE", "063_080_SRG",   "063_080_SRB", "063_081_VALUE",
    "063_090_PRG", "063_090_PRB", "063_091_VALUE", "063_092_VALUE"};

std::optional<double> as_number(std::optional<std::uint8_t> v) {
  return v ? std::optional<double>(*v) : std::nullopt;
}

TEST_F(AsterixTsharkCat063, EveryItemTheEncoderWritesAsWiresharkReadsIt) {
  const std::vector<SensorBiases> in = biases();
  std::vector<Cat063Message> messages;
  std::vector<std::vector<std::uint8_t>> records;
  for (std::size_t k = 0; k < in.size(); ++k) {
    SensorStatusHeader header{DataSource{static_cast<std::uint8_t>(k), 200},
                              static_cast<std::uint8_t>(k % 7),
                              30000.0 + static_cast<double>(k) * 0.37};
    // Half on the PSR channel's items, so that 090 and 091 are read too;
    // a few with the 060 extent.
    Cat063Message m = sensor_status_message(header, in[k],
                                            k % 2 ? SensorChannel::kPsr : SensorChannel::kSsrModeS);
    if (k % 5 == 0) {
      m.status->has_first_extent = true;
      m.status->operational_release = k % 10 == 0;
      m.status->no_plot_warning = true;
      m.status->ssr_nogo = true;
    }
    messages.push_back(m);
    records.push_back(encode_cat063_record(m));
  }
  write_and_read(63, records, kCat063Fields);
  ASSERT_EQ(decoded_.cat063.size(), in.size());
  EXPECT_EQ(counters_.cat063_records, in.size());

  for (std::size_t k = 0; k < in.size(); ++k) {
    SCOPED_TRACE("CAT063 record " + std::to_string(k));
    const Cat063Message& r = decoded_.cat063[k];
    const auto& f = kCat063Fields;
    number(k, f, "063_010_SAC", r.source->sac);
    number(k, f, "063_010_SIC", r.source->sic);
    number(k, f, "063_015_VALUE", as_number(r.service_id));
    number(k, f, "063_030_VALUE", r.time_of_day_s);
    number(k, f, "063_050_SAC", r.sensor->sac);
    number(k, f, "063_050_SIC", r.sensor->sic);
    number(k, f, "063_060_CON", r.status->connection);
    number(k, f, "063_060_PSR", r.status->psr_nogo);
    number(k, f, "063_060_SSR", r.status->ssr_nogo);
    number(k, f, "063_060_MDS", r.status->mds_nogo);
    number(k, f, "063_060_ADS", r.status->ads_nogo);
    number(k, f, "063_060_MLT", r.status->mlt_nogo);
    EXPECT_EQ(r.status->has_first_extent, messages[k].status->has_first_extent);
    const bool ext = r.status->has_first_extent;
    number(k, f, "063_060_OPS",
           ext ? std::optional<double>(r.status->operational_release) : std::nullopt);
    number(k, f, "063_060_NPW",
           ext ? std::optional<double>(r.status->no_plot_warning) : std::nullopt);
    number(k, f, "063_070_VALUE", r.time_stamping_bias_ms);
    number(k, f, "063_080_SRG",
           r.ssr_range ? std::optional<double>(r.ssr_range->gain) : std::nullopt);
    number(k, f, "063_080_SRB",
           r.ssr_range ? std::optional<double>(r.ssr_range->bias_nm) : std::nullopt);
    number(k, f, "063_081_VALUE", r.ssr_azimuth_bias_deg);
    number(k, f, "063_090_PRG",
           r.psr_range ? std::optional<double>(r.psr_range->gain) : std::nullopt);
    number(k, f, "063_090_PRB",
           r.psr_range ? std::optional<double>(r.psr_range->bias_nm) : std::nullopt);
    number(k, f, "063_091_VALUE", r.psr_azimuth_bias_deg);
    number(k, f, "063_092_VALUE", r.psr_elevation_bias_deg);

    // The header as given, the biases within half an LSB of each item.
    EXPECT_EQ(r.source->sac, messages[k].source->sac);
    EXPECT_EQ(r.service_id, messages[k].service_id);
    EXPECT_NEAR(*r.time_of_day_s, *messages[k].time_of_day_s, 0.5 / 128.0);
    EXPECT_EQ(r.sensor->radar_id(), in[k].radar_id);
    EXPECT_EQ(r.status->connection, static_cast<std::uint8_t>(in[k].connection));
    const std::optional<SensorBiases> b = sensor_biases_from_message(r);
    ASSERT_TRUE(b.has_value());
    EXPECT_EQ(b->radar_id, in[k].radar_id);
    EXPECT_NEAR(b->bias.range_offset_m, in[k].bias.range_offset_m,
                0.5 * kMetresPerNauticalMile / 128.0 + 1e-9);
    EXPECT_NEAR(b->bias.range_gain, in[k].bias.range_gain, 0.5e-5 + 1e-15);
    EXPECT_NEAR(b->bias.azimuth_offset_rad, in[k].bias.azimuth_offset_rad,
                0.5 * 360.0 / 65536.0 * kRadPerDeg + 1e-15);
    EXPECT_EQ(b->elevation_estimated, in[k].elevation_estimated);
    EXPECT_NEAR(b->bias.elevation_offset_rad, in[k].bias.elevation_offset_rad,
                0.5 * 360.0 / 65536.0 * kRadPerDeg + 1e-15);
    EXPECT_EQ(b->time_offset_estimated, in[k].time_offset_estimated);
    EXPECT_NEAR(b->bias.time_offset_s, in[k].bias.time_offset_s, 0.5e-3 + 1e-12);
    // The channel chosen is the one written.
    EXPECT_EQ(r.ssr_range.has_value(), k % 2 == 0);
    EXPECT_EQ(r.psr_range.has_value(), k % 2 == 1);
  }
  std::cout << "tshark CAT063 comparison: " << in.size() << " messages, " << compared_
            << " values compared with tshark\n";
}

TEST_F(AsterixTsharkCat063, ValuesBeyondAnItemAreClampedOrWrapped) {
  Cat063Message m;
  m.sensor = DataSource{1, 2};
  m.time_stamping_bias_ms = 1e9;
  m.ssr_range = RangeGainBias{-1.0, 1e6};
  m.ssr_azimuth_bias_deg = 190.0;  // is -170
  m.psr_elevation_bias_deg = -180.0;
  write_and_read(63, {encode_cat063_record(m)},
                 {"063_070_VALUE", "063_080_SRG", "063_080_SRB", "063_081_VALUE", "063_092_VALUE"});
  ASSERT_EQ(decoded_.cat063.size(), 1u);
  const Cat063Message& r = decoded_.cat063[0];
  EXPECT_EQ(*r.time_stamping_bias_ms, 32767.0);
  EXPECT_DOUBLE_EQ(r.ssr_range->gain, -0.32768);
  EXPECT_DOUBLE_EQ(r.ssr_range->bias_nm, 32767.0 / 128.0);
  EXPECT_NEAR(*r.ssr_azimuth_bias_deg, -170.0, 0.5 * 360.0 / 65536.0);
  EXPECT_DOUBLE_EQ(*r.psr_elevation_bias_deg, -180.0);
  const std::vector<std::string> f{"063_070_VALUE", "063_080_SRG", "063_080_SRB", "063_081_VALUE",
                                   "063_092_VALUE"};
  number(0, f, "063_070_VALUE", r.time_stamping_bias_ms);
  number(0, f, "063_080_SRG", r.ssr_range->gain);
  number(0, f, "063_080_SRB", r.ssr_range->bias_nm);
  number(0, f, "063_081_VALUE", r.ssr_azimuth_bias_deg);
  number(0, f, "063_092_VALUE", r.psr_elevation_bias_deg);
}

TEST_F(AsterixTsharkCat063, Cat034RadarPositionAsWiresharkReadsIt) {
  Draws d(63);
  std::vector<Cat034Message> in;
  std::vector<std::vector<std::uint8_t>> records;
  for (int k = 0; k < 50; ++k) {
    Cat034Message m = north_marker(DataSource{25, static_cast<std::uint8_t>(k)}, 30000.0 + k, 4.0);
    m.position =
        SourcePosition{d.uniform(-400.0, 5000.0), d.uniform(-90.0, 90.0), d.uniform(-180.0, 180.0)};
    in.push_back(m);
    records.push_back(encode_cat034_record(m));
  }
  const std::vector<std::string> f{"034_010_SIC", "034_041_VALUE", "034_120_HGT", "034_120_LAT",
                                   "034_120_LON"};
  write_and_read(34, records, f);
  ASSERT_EQ(decoded_.cat034.size(), in.size());
  for (std::size_t k = 0; k < in.size(); ++k) {
    SCOPED_TRACE("CAT034 record " + std::to_string(k));
    const Cat034Message& r = decoded_.cat034[k];
    ASSERT_TRUE(r.position.has_value());
    number(k, f, "034_010_SIC", r.source->sic);
    number(k, f, "034_041_VALUE", r.antenna_rotation_period_s);
    // tshark 4.0 shows HGT unsigned (65257 m for -279 m); the standard
    // makes it 16-bit two's complement (a site below the ellipsoid).
    number(k, f, "034_120_HGT",
           r.position->height_m < 0 ? r.position->height_m + 65536.0 : r.position->height_m);
    number(k, f, "034_120_LAT", r.position->latitude_deg);
    number(k, f, "034_120_LON", r.position->longitude_deg);
    EXPECT_NEAR(r.position->height_m, in[k].position->height_m, 0.5);
    EXPECT_NEAR(r.position->latitude_deg, in[k].position->latitude_deg, 0.5 * 180.0 / 8388608.0);
    EXPECT_NEAR(r.position->longitude_deg, in[k].position->longitude_deg, 0.5 * 180.0 / 8388608.0);
  }
}

}  // namespace
