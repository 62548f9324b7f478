// The decoder against Wireshark's ASTERIX dissector: every CAT048 report of
// the shared capture (tests/data/cat_034_048.pcap) as tshark reads it, field
// by field. The test runs tshark itself (PDML output).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "radbias/asterix/capture.h"

namespace {

using namespace radbias::asterix;

const std::string kCapture = std::string(RADBIAS_SOURCE_DIR) + "/tests/data/cat_034_048.pcap";

// One CAT048 record as tshark shows it.
struct TsharkReport {
  std::optional<int> sac, sic;
  std::optional<double> time_of_day_s, rho_nm, theta_deg, flight_level;
  std::optional<unsigned> fl_raw;  // the item's two octets, as tshark gives them
  std::optional<std::uint32_t> address;
  std::optional<int> track_number;
};

// The value of attribute `name` in a PDML line.
std::optional<std::string> attribute(const std::string& line, const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = line.find(key);
  if (at == std::string::npos) return std::nullopt;
  const auto begin = at + key.size();
  const auto end = line.find('"', begin);
  if (end == std::string::npos) return std::nullopt;
  return line.substr(begin, end - begin);
}

std::vector<TsharkReport> tshark_reports(std::string* failure) {
  // The capture's UDP ports are not ASTERIX's registered one: decode each as ASTERIX.
  const auto ports = radbias::testing::run_command(
      "tshark -r " + kCapture + " -T fields -e udp.dstport 2>/dev/null | sort -u",
      radbias::testing::Stderr::kDiscarded);
  if (ports.status != 0 || ports.out.empty()) {
    *failure = "tshark did not run (Debian package tshark, deploy/install-deps.sh)";
    return {};
  }
  std::string decode_as;
  std::istringstream port_lines(ports.out);
  for (std::string port; std::getline(port_lines, port);) {
    if (!port.empty()) decode_as += " -d udp.port==" + port + ",asterix";
  }
  const auto pdml = radbias::testing::run_command("tshark -r " + kCapture + decode_as + " -T pdml",
                                                  radbias::testing::Stderr::kDiscarded);
  if (pdml.status != 0) {
    *failure = "tshark -T pdml failed";
    return {};
  }
  std::vector<TsharkReport> reports;
  int category = -1;
  std::istringstream lines(pdml.out);
  for (std::string line; std::getline(lines, line);) {
    const auto name = attribute(line, "name");
    if (!name) continue;
    if (*name == "asterix") {
      category = -1;  // a new data block
      continue;
    }
    if (name->rfind("asterix.", 0) != 0) continue;
    const std::string show = attribute(line, "show").value_or("");
    if (*name == "asterix.category") {
      category = std::stoi(show);
      continue;
    }
    if (category != 48) continue;
    if (*name == "asterix.message") {
      reports.emplace_back();
      continue;
    }
    if (reports.empty()) continue;
    TsharkReport& r = reports.back();
    if (*name == "asterix.048_010_SAC") r.sac = std::stoi(show, nullptr, 0);
    if (*name == "asterix.048_010_SIC") r.sic = std::stoi(show, nullptr, 0);
    if (*name == "asterix.048_140_VALUE") r.time_of_day_s = std::stod(show);
    if (*name == "asterix.048_040_RHO") r.rho_nm = std::stod(show);
    if (*name == "asterix.048_040_THETA") r.theta_deg = std::stod(show);
    if (*name == "asterix.048_090_FL") {
      r.flight_level = std::stod(show);
      r.fl_raw = std::stoul(attribute(line, "value").value_or("0"), nullptr, 16);
    }
    if (*name == "asterix.048_220_VALUE") r.address = std::stoul(show, nullptr, 0);
    if (*name == "asterix.048_161_TRN") r.track_number = std::stoi(show);
  }
  return reports;
}

TEST(AsterixTshark, EveryCat048ReportOfTheCaptureAsWiresharkReadsIt) {
  std::string failure;
  const std::vector<TsharkReport> expected = tshark_reports(&failure);
  ASSERT_TRUE(failure.empty()) << failure;
  ASSERT_FALSE(expected.empty());

  DecodedRecords decoded;
  DecodeCounters decode;
  CaptureCounters capture;
  const auto read = read_pcap_datagrams(
      kCapture,
      [&](std::span<const std::uint8_t> payload, double packet_time_s) {
        decode_blocks(payload, packet_time_s, decoded, decode);
      },
      capture);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(decode.malformed_blocks() + decode.malformed_records(), 0u);
  ASSERT_EQ(decoded.cat048.size(), expected.size());

  double max_tod_s = 0, max_rho_nm = 0, max_theta_deg = 0, max_fl = 0;
  int negative_fl = 0, tshark_unsigned_fl = 0, with_position = 0, with_address = 0, with_fl = 0;
  for (std::size_t i = 0; i < expected.size(); ++i) {
    SCOPED_TRACE("CAT048 record " + std::to_string(i));
    const TsharkReport& t = expected[i];
    const Cat048Report& r = decoded.cat048[i];
    ASSERT_EQ(r.source.has_value(), t.sac.has_value());
    if (t.sac) {
      EXPECT_EQ(r.source->sac, *t.sac);
      EXPECT_EQ(r.source->sic, *t.sic);
    }
    ASSERT_EQ(r.time_of_day_s.has_value(), t.time_of_day_s.has_value());
    if (t.time_of_day_s)
      max_tod_s = std::max(max_tod_s, std::abs(*r.time_of_day_s - *t.time_of_day_s));
    ASSERT_EQ(r.position.has_value(), t.rho_nm.has_value());
    if (t.rho_nm) {
      ++with_position;
      max_rho_nm = std::max(max_rho_nm, std::abs(r.position->rho_nm - *t.rho_nm));
      max_theta_deg = std::max(max_theta_deg, std::abs(r.position->theta_deg - *t.theta_deg));
    }
    ASSERT_EQ(r.flight_level.has_value(), t.flight_level.has_value());
    if (t.flight_level) {
      ++with_fl;
      // tshark 4.0 shows I048/090 unsigned (0x3ffc as FL 4095); the standard
      // makes it 14-bit two's complement (FL -1). Compare with tshark's
      // number taken modulo 2^14 quarter levels, and count where they part.
      double tshark_fl = *t.flight_level;
      if (tshark_fl >= 2048.0) {
        tshark_fl -= 4096.0;
        ++tshark_unsigned_fl;
      }
      if (r.flight_level->flight_level < 0) ++negative_fl;
      max_fl = std::max(max_fl, std::abs(r.flight_level->flight_level - tshark_fl));
    }
    ASSERT_EQ(r.aircraft_address.has_value(), t.address.has_value());
    if (t.address) {
      ++with_address;
      EXPECT_EQ(*r.aircraft_address, *t.address);
    }
    ASSERT_EQ(r.track_number.has_value(), t.track_number.has_value());
    if (t.track_number) {
      EXPECT_EQ(*r.track_number, *t.track_number);
    }
  }
  // tshark prints about 15 significant digits: THETA's exact value (a
  // multiple of 360/2^16) can differ in the last printed digit.
  EXPECT_EQ(max_tod_s, 0.0);
  EXPECT_EQ(max_rho_nm, 0.0);
  EXPECT_LE(max_theta_deg, 1e-11);
  EXPECT_EQ(max_fl, 0.0);
  EXPECT_GE(negative_fl, 1);  // the capture's FL -1
  std::ostringstream figures;
  figures << expected.size() << " CAT048 reports (" << with_position << " with I048/040, "
          << with_fl << " with I048/090, " << with_address << " with I048/220), "
          << decoded.cat034.size() << " CAT034 messages; largest differences: time of day "
          << max_tod_s << " s, RHO " << max_rho_nm << " NM, THETA " << max_theta_deg << " deg, FL "
          << max_fl << " (after reading tshark's " << tshark_unsigned_fl
          << " unsigned FL values as 14-bit two's complement); " << negative_fl << " negative FL";
  std::cout << "tshark comparison: " << figures.str() << "\n";
  ::testing::Test::RecordProperty("tshark_comparison", figures.str());
}

TEST(AsterixTshark, CapturePlotsCarryTheRadarTimeAndAddress) {
  const auto read = read_asterix_plots(kCapture);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->format, InputFormat::kPcap);
  EXPECT_EQ(read->capture.packets, 100u);
  EXPECT_EQ(read->plot.plots + read->plot.without_position + read->plot.without_source +
                read->plot.without_time,
            read->plot.reports);
  ASSERT_FALSE(read->plots.empty());
  for (std::size_t i = 0; i < read->plots.size(); ++i) {
    const radbias::Plot& p = read->plots[i];
    if (i > 0) {
      EXPECT_GE(p.time_s, read->plots[i - 1].time_s);
    }
    // 2016-05-05, the day of the packets.
    EXPECT_GE(p.time_s, 1462406400.0);
    EXPECT_LT(p.time_s, 1462406400.0 + 86400.0);
    EXPECT_EQ(p.radar_id >> 8, 0x19);
    EXPECT_TRUE(std::isnan(p.measurement.elevation_rad));
    EXPECT_GE(p.measurement.azimuth_rad, 0.0);
    EXPECT_LT(p.measurement.azimuth_rad, 2.0 * M_PI);
  }
  // The FL -1 plot keeps a negative altitude.
  EXPECT_TRUE(std::any_of(read->plots.begin(), read->plots.end(), [](const radbias::Plot& p) {
    return p.measurement.altitude_m == -30.48;
  }));
}

}  // namespace
