// Files in and out: the pcap writer read back through libpcap, pcapng
// (converted by editcap), a raw ASTERIX stream dated by its mtime or a given
// reference, the link types, and every packet class the reader skips.
#include "radbias/asterix/capture.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/time.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <vector>

#include "../command_runner.h"
#include "../own_directory.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/pcap_writer.h"

namespace {

using namespace radbias::asterix;
namespace fs = std::filesystem;
using Bytes = std::vector<std::uint8_t>;

class AsterixFiles : public radbias::testing::OwnDirectoryTest {};

// Plots of two radars over a minute across midnight UTC, one target each
// with Mode S and FL, one without either.
std::vector<radbias::Plot> simulated_plots() {
  const double midnight = 1462406400.0;
  std::vector<radbias::Plot> plots;
  for (int k = 0; k < 60; ++k) {
    for (std::uint16_t radar : {0x0101, 0x0102}) {
      radbias::Plot p;
      p.time_s = midnight - 30.0 + k + (radar & 1) * 0.37;
      p.radar_id = radar;
      p.target_id = k % 3 == 0 ? (1u << 24) + (radar << 12) + 5 : 0x400000u + radar;
      p.measurement.range_m = 50000.0 + 100.0 * k;
      p.measurement.azimuth_rad = std::fmod(0.1 * k, 2.0 * std::numbers::pi);
      p.measurement.elevation_rad = std::nan("");
      p.measurement.altitude_m = k % 3 == 0 ? std::nan("") : 9144.0;
      plots.push_back(p);
    }
  }
  // In time order, as read_asterix_plots returns them.
  std::stable_sort(plots.begin(), plots.end(),
                   [](const auto& a, const auto& b) { return a.time_s < b.time_s; });
  return plots;
}

void expect_same_plots(const std::vector<radbias::Plot>& in,
                       const std::vector<radbias::Plot>& out) {
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) {
    SCOPED_TRACE(i);
    EXPECT_EQ(out[i].radar_id, in[i].radar_id);
    EXPECT_EQ(out[i].target_id, in[i].target_id);
    EXPECT_NEAR(out[i].time_s, in[i].time_s, 0.5 / 128.0);
    EXPECT_NEAR(out[i].measurement.range_m, in[i].measurement.range_m, 0.5 * 1852.0 / 256.0);
    EXPECT_NEAR(out[i].measurement.azimuth_rad, in[i].measurement.azimuth_rad,
                0.5 * 2.0 * std::numbers::pi / 65536.0);
    EXPECT_EQ(std::isnan(out[i].measurement.altitude_m), std::isnan(in[i].measurement.altitude_m));
  }
}

TEST_F(AsterixFiles, PcapWriterReadBackThroughLibpcap) {
  const auto plots = simulated_plots();
  std::vector<Cat034Message> markers;
  for (int scan = 0; scan < 10; ++scan) {
    Cat034Message m = north_marker(DataSource{1, 1}, 0.0, 6.0);
    m.time_of_day_s.reset();
    m.time_utc_s = plots.front().time_s + 6.0 * scan;
    markers.push_back(m);
  }
  const std::string file = path("sim.pcap");
  const auto written = write_plots_pcap(file, plots, markers);
  ASSERT_TRUE(written.ok()) << written.error();
  EXPECT_TRUE(looks_like_asterix(file));
  const auto read = read_asterix_plots(file);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->format, InputFormat::kPcap);
  EXPECT_EQ(read->capture.datagrams, read->capture.packets);
  EXPECT_EQ(read->decode.malformed_blocks() + read->decode.malformed_records(), 0u);
  EXPECT_EQ(read->plot.without_mode_s, 40u);
  EXPECT_EQ(read->plot.without_mode_c, 40u);
  ASSERT_EQ(read->service_messages.size(), 10u);
  EXPECT_EQ(*read->service_messages[3].antenna_rotation_period_s, 6.0);
  EXPECT_NEAR(read->service_messages[3].time_utc_s, markers[3].time_utc_s, 0.5 / 128.0);
  // Dated by each packet's own time: the midnight wrap inside the recording.
  expect_same_plots(plots, read->plots);

  // tshark reads the writer's frames as UDP to the group.
  const auto tshark = radbias::testing::run_command(
      "tshark -r " + file + " -T fields -e ip.dst -e udp.dstport 2>/dev/null | sort -u");
  EXPECT_EQ(tshark.out, "239.1.48.1\t8600\n");
}

TEST_F(AsterixFiles, PcapngThroughLibpcap) {
  const std::string pcap = path("sim.pcap");
  const std::string pcapng = path("sim.pcapng");
  const auto plots = simulated_plots();
  ASSERT_TRUE(write_plots_pcap(pcap, plots).ok());
  const auto convert = radbias::testing::run_command("editcap -F pcapng " + pcap + " " + pcapng);
  ASSERT_EQ(convert.status, 0) << convert.out;
  const auto format = detect_format(pcapng);
  ASSERT_TRUE(format.ok()) << format.error();
  EXPECT_EQ(*format, InputFormat::kPcapng);
  const auto read = read_asterix_plots(pcapng);
  ASSERT_TRUE(read.ok()) << read.error();
  expect_same_plots(plots, read->plots);
}

TEST_F(AsterixFiles, RawStreamDatedByMtimeOrReference) {
  auto plots = simulated_plots();
  plots.resize(20);  // 20 s before midnight, all on one day
  std::vector<std::vector<std::uint8_t>> records;
  records.reserve(plots.size());
  for (const auto& p : plots) records.push_back(encode_cat048_record(report_from_plot(p)));
  Bytes stream;
  append_data_blocks(48, records, stream, 120);  // several blocks
  const std::string file = path("stream.ast");
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(stream.data()),
             static_cast<std::streamsize>(stream.size()));
  const auto format = detect_format(file);
  ASSERT_TRUE(format.ok()) << format.error();
  EXPECT_EQ(*format, InputFormat::kRawAsterix);

  // Given a reference: 2 h after the recording.
  AsterixReadOptions options;
  options.reference_utc_s = plots.front().time_s + 7200.0;
  const auto given = read_asterix_plots(file, options);
  ASSERT_TRUE(given.ok()) << given.error();
  EXPECT_GT(given->decode.blocks, 1u);
  expect_same_plots(plots, given->plots);

  // Without one: the file's mtime, set here to 1 h after the recording.
  const double mtime = plots.front().time_s + 3600.0;
  timeval times[2]{};
  times[0].tv_sec = times[1].tv_sec = static_cast<time_t>(mtime);
  ASSERT_EQ(utimes(file.c_str(), times), 0);
  const auto dated = read_asterix_plots(file);
  ASSERT_TRUE(dated.ok()) << dated.error();
  expect_same_plots(plots, dated->plots);

  // A stream cut inside its last block: the blocks before it are kept.
  std::ofstream(file, std::ios::binary)
      .write(reinterpret_cast<const char*>(stream.data()),
             static_cast<std::streamsize>(stream.size() - 5));
  const auto cut = read_asterix_plots(file, options);
  ASSERT_TRUE(cut.ok()) << cut.error();
  EXPECT_EQ(cut->decode.truncated_block, 1u);
  EXPECT_LT(cut->plots.size(), plots.size());
  EXPECT_GT(cut->plots.size(), 0u);
}

TEST_F(AsterixFiles, NotAsterixIsRefusedWithAReason) {
  const std::string csv = path("plots.csv");
  std::ofstream(csv) << "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad\n";
  EXPECT_FALSE(looks_like_asterix(csv));
  EXPECT_NE(read_asterix_plots(csv).error().find("not ASTERIX"), std::string::npos);
  EXPECT_EQ(read_asterix_plots(path("none")).error(), "No such file or directory");
  { std::ofstream empty(path("empty")); }  // an empty file
  EXPECT_EQ(read_asterix_plots(path("empty")).error(), "empty file");
  // A pcap magic and nothing else.
  std::ofstream(path("magic.pcap"), std::ios::binary) << "\xd4\xc3\xb2\xa1";
  EXPECT_FALSE(read_asterix_plots(path("magic.pcap")).ok());
}

// IPv4/UDP around `payload`, with `protocol` and fragment field.
Bytes ipv4_udp(const Bytes& payload, std::uint8_t protocol = 17, std::uint16_t fragment = 0x4000) {
  const std::size_t total = 28 + payload.size();
  Bytes ip{0x45,
           0,
           static_cast<std::uint8_t>(total >> 8),
           static_cast<std::uint8_t>(total),
           0,
           1,
           static_cast<std::uint8_t>(fragment >> 8),
           static_cast<std::uint8_t>(fragment),
           16,
           protocol,
           0,
           0,
           10,
           0,
           0,
           1,
           239,
           1,
           1,
           1};
  const std::size_t udp_length = 8 + payload.size();
  const Bytes udp{0x21,
                  0x98,
                  0x21,
                  0x98,
                  static_cast<std::uint8_t>(udp_length >> 8),
                  static_cast<std::uint8_t>(udp_length),
                  0,
                  0};
  ip.insert(ip.end(), udp.begin(), udp.end());
  ip.insert(ip.end(), payload.begin(), payload.end());
  return ip;
}

Bytes with_prefix(Bytes prefix, const Bytes& rest) {
  prefix.insert(prefix.end(), rest.begin(), rest.end());
  return prefix;
}

TEST(AsterixFrames, LinkTypesGiveTheUdpPayload) {
  const Bytes payload{48, 0, 3};
  const Bytes ip = ipv4_udp(payload);
  const Bytes macs(12, 0xEE);
  CaptureCounters c;
  auto check = [&](int link, const Bytes& frame) {
    const auto got = udp_payload(link, frame, c);
    ASSERT_TRUE(got.has_value()) << link;
    EXPECT_EQ(Bytes(got->begin(), got->end()), payload);
  };
  check(kLinkEthernet, with_prefix(with_prefix(macs, {0x08, 0x00}), ip));
  // 802.1Q, and 802.1ad + 802.1Q.
  check(kLinkEthernet, with_prefix(with_prefix(macs, {0x81, 0x00, 0x00, 0x05, 0x08, 0x00}), ip));
  check(kLinkEthernet,
        with_prefix(with_prefix(macs, {0x88, 0xA8, 0, 1, 0x81, 0x00, 0, 2, 0x08, 0x00}), ip));
  // Ethernet padding after a short IP packet is ignored.
  Bytes padded = with_prefix(with_prefix(macs, {0x08, 0x00}), ip);
  padded.resize(padded.size() + 10, 0);
  check(kLinkEthernet, padded);
  Bytes sll(16, 0);
  sll[14] = 0x08;
  check(kLinkLinuxSll, with_prefix(sll, ip));
  Bytes sll2(20, 0);
  sll2[0] = 0x08;
  check(kLinkLinuxSll2, with_prefix(sll2, ip));
  check(kLinkRaw, ip);
  check(kLinkRawIpv4, ip);
  EXPECT_EQ(c.truncated_frames + c.not_ipv4 + c.not_udp + c.ip_fragments, 0u);
}

TEST(AsterixFrames, SkippedPacketsAreCountedByReason) {
  const Bytes payload{48, 0, 3};
  const Bytes ip = ipv4_udp(payload);
  const Bytes eth = with_prefix(Bytes(12, 0), {0x08, 0x00});
  CaptureCounters c;
  EXPECT_FALSE(udp_payload(kLinkEthernet, with_prefix(Bytes(12, 0), {0x86, 0xDD}), c));  // IPv6
  EXPECT_EQ(c.not_ipv4, 1u);
  EXPECT_FALSE(udp_payload(kLinkEthernet, with_prefix(eth, ipv4_udp(payload, 2)), c));  // IGMP
  EXPECT_EQ(c.not_udp, 1u);
  EXPECT_FALSE(udp_payload(kLinkEthernet, with_prefix(eth, ipv4_udp(payload, 17, 0x2000)), c));
  EXPECT_FALSE(udp_payload(kLinkEthernet, with_prefix(eth, ipv4_udp(payload, 17, 0x0010)), c));
  EXPECT_EQ(c.ip_fragments, 2u);
  // Cut inside the Ethernet header, the IP header, the UDP payload.
  EXPECT_FALSE(udp_payload(kLinkEthernet, Bytes(13, 0), c));
  EXPECT_FALSE(udp_payload(kLinkEthernet, with_prefix(eth, Bytes(ip.begin(), ip.begin() + 10)), c));
  EXPECT_FALSE(udp_payload(kLinkEthernet, with_prefix(eth, Bytes(ip.begin(), ip.end() - 1)), c));
  // An IHL below 5, a UDP length above the IP packet.
  Bytes bad_ihl = ip;
  bad_ihl[0] = 0x44;
  EXPECT_FALSE(udp_payload(kLinkRaw, bad_ihl, c));
  Bytes bad_udp = ip;
  bad_udp[25] += 1;
  EXPECT_FALSE(udp_payload(kLinkRaw, bad_udp, c));
  EXPECT_EQ(c.truncated_frames, 5u);
  EXPECT_FALSE(udp_payload(kLinkRaw, Bytes{0x60, 0, 0, 0}, c));  // raw IPv6
  EXPECT_EQ(c.not_ipv4, 2u);
}

}  // namespace
