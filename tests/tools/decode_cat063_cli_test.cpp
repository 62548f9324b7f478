// `radbias decode --cat063-out` as a user runs it: a capture of a tracker's
// CAT063 sensor status messages (written with the encoder, from known
// biases) to JSON lines, one per record, whose items are tshark's reading of
// the same capture and whose SI biases are the encoded ones within half an
// LSB. The test runs tshark itself.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "../own_directory.h"
#include "../tshark_fields.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/sensor_status.h"

namespace {

namespace fs = std::filesystem;
using namespace radbias::asterix;
using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

constexpr double kMidnight = 1462406400.0;  // 2016-05-05T00:00:00Z

class DecodeCat063Cli : public radbias::testing::OwnDirectoryTest {};

TEST_F(DecodeCat063Cli, WritesEveryRecordAsAJsonLineAsTsharkReadsIt) {
  std::vector<SensorBiases> in;
  for (int k = 0; k < 12; ++k) {
    SensorBiases b;
    b.radar_id = static_cast<std::uint16_t>(0x1901 + k);
    b.connection = static_cast<SensorConnection>(k % 4);
    b.bias.range_offset_m = -900.0 + 171.3 * k;
    b.bias.range_gain = 0.0012 - 3.1e-4 * k;
    b.bias.azimuth_offset_rad = -0.004 + 7.7e-4 * k;
    b.elevation_estimated = k % 3 == 0;
    if (b.elevation_estimated) b.bias.elevation_offset_rad = 0.001 * k - 0.005;
    b.time_offset_estimated = k % 2 == 0;
    if (b.time_offset_estimated) b.bias.time_offset_s = 0.137 * k - 0.5;
    in.push_back(b);
  }
  std::vector<std::vector<std::uint8_t>> records;
  for (std::size_t k = 0; k < in.size(); ++k) {
    const SensorStatusHeader header{DataSource{25, 200}, 1, 27000.0 + 1.5 * static_cast<double>(k)};
    records.push_back(encode_cat063_record(sensor_status_message(
        header, in[k], k == 5 ? SensorChannel::kPsr : SensorChannel::kSsrModeS)));
  }
  radbias::testing::write_records_pcap(path("cat063.pcap"), 63, records, kMidnight + 27000.0, 1.5);
  if (HasFatalFailure()) return;
  const CommandResult r = run_radbias("decode " + path("cat063.pcap") + " --out " + path("p.csv") +
                                      " --cat063-out " + path("cat063.jsonl"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("12 CAT063 records"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wrote 12 CAT063 records to " + path("cat063.jsonl")), std::string::npos)
      << r.out;

  std::vector<nlohmann::json> lines;
  std::ifstream jsonl(path("cat063.jsonl"));
  for (std::string line; std::getline(jsonl, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), in.size());

  const std::vector<std::string> fields{"063_050_SAC",   "063_050_SIC",   "063_060_CON",
                                        "063_070_VALUE", "063_080_SRG",   "063_080_SRB",
                                        "063_081_VALUE", "063_090_PRG",   "063_090_PRB",
                                        "063_091_VALUE", "063_092_VALUE", "063_030_VALUE"};
  const std::vector<std::string> keys{"sensor_sac",
                                      "sensor_sic",
                                      "con",
                                      "time_stamping_bias_ms",
                                      "ssr_range_gain",
                                      "ssr_range_bias_nm",
                                      "ssr_azimuth_bias_deg",
                                      "psr_range_gain",
                                      "psr_range_bias_nm",
                                      "psr_azimuth_bias_deg",
                                      "psr_elevation_bias_deg",
                                      "time_of_day_s"};
  const std::vector<std::vector<std::string>> rows =
      radbias::testing::tshark_fields(path("cat063.pcap"), fields);
  ASSERT_EQ(rows.size(), lines.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    SCOPED_TRACE("record " + std::to_string(k));
    radbias::testing::TsharkRow row(fields, rows[k]);
    const nlohmann::json& j = lines[k];
    for (std::size_t i = 0; i < fields.size(); ++i) {
      row.number(fields[i],
                 j.contains(keys[i]) ? std::optional(j[keys[i]].get<double>()) : std::nullopt);
    }
    // The SI biases, radbias's names, within half an LSB of what was encoded.
    const SensorBiases& b = in[k];
    EXPECT_EQ(j["radar_id"], b.radar_id);
    EXPECT_NEAR(j["range_offset_m"].get<double>(), b.bias.range_offset_m, 0.5 * 1852.0 / 128.0);
    EXPECT_NEAR(j["range_gain"].get<double>(), b.bias.range_gain, 0.5e-5 + 1e-15);
    EXPECT_NEAR(j["azimuth_offset_rad"].get<double>(), b.bias.azimuth_offset_rad,
                0.5 * 2.0 * M_PI / 65536.0);
    EXPECT_EQ(j.contains("elevation_offset_rad"), b.elevation_estimated);
    if (b.elevation_estimated) {
      EXPECT_NEAR(j["elevation_offset_rad"].get<double>(), b.bias.elevation_offset_rad,
                  0.5 * 2.0 * M_PI / 65536.0);
    }
    EXPECT_EQ(j.contains("time_offset_s"), b.time_offset_estimated);
    if (b.time_offset_estimated) {
      EXPECT_NEAR(j["time_offset_s"].get<double>(), b.bias.time_offset_s, 0.5e-3 + 1e-12);
    }
    EXPECT_NEAR(j["time_utc_s"].get<double>(), kMidnight + 27000.0 + 1.5 * k, 1e-6);
    EXPECT_EQ(j["sac"], 25);
    EXPECT_EQ(j["sic"], 200);
  }
}

}  // namespace
