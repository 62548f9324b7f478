// radbias-gateway's CAT063 output over real Fast DDS and UDP multicast on
// loopback: estimates written on radbias/biases and radbias/v2/biases
// arrive as CAT063 records, one per radar, whose items equal the estimates
// to each item's LSB, the status as I063/060, the time offset (v2) as
// I063/070, the elevation as I063/092; a burst of estimates of a radar goes
// out at most once a second, a change of status at once; the gateway runs
// with --cat063-out alone until SIGTERM. And a radar the sites file lacks
// that sends I034/120 (the shared capture's 6412) is published on
// radbias/sites with that position, as tshark reads it (the issue's
// 43.5710263 N, 16.4060640 E, 780 m); --cat063-exclusive reads a
// hot-standby pair's EXCLUSIVE writers. Their own DDS domains (140-142).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "common/matched_readers.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/plots.h"
#include "radbias/asterix/sensor_status.h"
#include "radbias/asterix/udp_receiver.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process
using asterix::Cat063Message;

const std::string kGateway = RADBIAS_GATEWAY;
constexpr int kDomain = 140;
const std::string kGroup = "239.255.63.140";
constexpr std::uint16_t kPort = 28063;
constexpr double kNmLsbM = 1852.0 / 128.0;
constexpr double kAngleLsbRad = 2.0 * M_PI / 65536.0;

BiasEstimate estimate(std::uint16_t radar_id, EstimateStatus status, double k) {
  BiasEstimate e;
  e.radar_id(radar_id);
  e.time_ns(1'462'433'756'000'000'000);
  e.range_offset_m(-1234.5 + 37.3 * k);
  e.range_gain(0.0031 - 1.3e-4 * k);
  e.azimuth_offset_rad(-0.0123 + 0.0011 * k);
  e.std_range_offset_m(12.0);
  e.std_range_gain(1e-5);
  e.std_azimuth_offset_rad(2e-4);
  e.observability(1e-3);
  e.observations_used(1000);
  e.status(status);
  return e;
}

// Every CAT063 record received within `for_s`, each with its arrival time.
struct Received {
  Cat063Message message;
  std::chrono::steady_clock::time_point at;
};

void receive(asterix::UdpMulticastReceiver& receiver, double for_s, std::vector<Received>& out) {
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                       std::chrono::duration<double>(for_s));
  while (std::chrono::steady_clock::now() < end) {
    auto datagram = receiver.receive(50);
    ASSERT_TRUE(datagram.ok()) << datagram.error();
    if (!*datagram) continue;
    asterix::DecodedRecords records;
    asterix::DecodeCounters counters;
    asterix::decode_blocks((*datagram)->payload, (*datagram)->arrival_utc_s, records, counters);
    EXPECT_EQ(counters.malformed_blocks() + counters.malformed_records(), 0u);
    for (const Cat063Message& m : records.cat063)
      out.push_back({m, std::chrono::steady_clock::now()});
  }
}

// The records of one radar.
std::vector<Received> of(const std::vector<Received>& all, std::uint16_t radar_id) {
  std::vector<Received> out;
  for (const Received& r : all) {
    if (r.message.sensor && r.message.sensor->radar_id() == radar_id) out.push_back(r);
  }
  return out;
}

// The record's items against the estimate, to the LSB of each.
void expect_carries(const Cat063Message& m, const BiasEstimate& e) {
  ASSERT_TRUE(m.ssr_range.has_value());
  ASSERT_TRUE(m.ssr_azimuth_bias_deg.has_value());
  EXPECT_NEAR(m.ssr_range->bias_nm * 1852.0, e.range_offset_m(), 0.5 * kNmLsbM + 1e-9);
  EXPECT_NEAR(m.ssr_range->gain, e.range_gain(), 0.5e-5 + 1e-15);
  EXPECT_NEAR(*m.ssr_azimuth_bias_deg * M_PI / 180.0, e.azimuth_offset_rad(),
              0.5 * kAngleLsbRad + 1e-15);
  EXPECT_FALSE(m.psr_range.has_value());  // one channel, SSR / Mode S
}

TEST(GatewayCat063, EstimatesGoOutAsCat063ToTheLsbPacedAndOnEveryStatusChange) {
  ScratchDir dir;
  auto receiver = asterix::UdpMulticastReceiver::open({kGroup, kPort, "lo", ""});
  ASSERT_TRUE(receiver.ok()) << receiver.error();

  bus::BusOptions options = loopback_options(kDomain);
  auto joined = bus::Bus::join(options);
  ASSERT_TRUE(joined.ok()) << joined.error();
  auto v1 = (*joined)->create_writer(bus::Topic::kBiases);
  auto v2 = (*joined)->create_writer(bus::Topic::kBiasesV2);
  ASSERT_TRUE(v1.ok() && v2.ok());

  Process gateway(
      "radbias-gateway",
      {kGateway, "--cat063-out", kGroup + ":" + std::to_string(kPort) + "@lo", "--cat063-sac", "25",
       "--cat063-sic", "200", "--cat063-service-id", "7", "--domain", std::to_string(kDomain),
       "--qos", kQos, "--participant-profile", kLoopback, "--stats-interval-s", "1"},
      dir.file("gateway.log"));
  ASSERT_TRUE(gateway.started());
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  const auto died = [&] { return !gateway.running(); };
  ASSERT_TRUE(tools::wait_for_matched_readers(*v1, 1, deadline, died)) << gateway.output();
  ASSERT_TRUE(tools::wait_for_matched_readers(*v2, 1, deadline, died)) << gateway.output();

  // Four radars, one per status; 0x1904's on radbias/v2/biases with a time
  // offset and an elevation.
  const BiasEstimate valid = estimate(0x1901, EstimateStatus::VALID, 0);
  const BiasEstimate stale = estimate(0x1902, EstimateStatus::STALE, 1);
  const BiasEstimate converging = estimate(0x1903, EstimateStatus::CONVERGING, 2);
  const BiasEstimate unobservable = estimate(0x1904, EstimateStatus::UNOBSERVABLE, 3);
  v2::BiasEstimate with_time;
  with_time.radar_id(unobservable.radar_id());
  with_time.range_offset_m(unobservable.range_offset_m());
  with_time.range_gain(unobservable.range_gain());
  with_time.azimuth_offset_rad(unobservable.azimuth_offset_rad());
  with_time.elevation_offset_rad(0.0042);
  with_time.std_elevation_offset_rad(1e-4);
  with_time.status(EstimateStatus::UNOBSERVABLE);
  with_time.time_offset_s(-1.2345);
  with_time.std_time_offset_s(0.01);
  with_time.time_reference("mean");
  for (const BiasEstimate& e : {valid, stale, converging}) {
    BiasEstimate copy = e;
    ASSERT_TRUE((*v1)->write(&copy));
  }
  ASSERT_TRUE((*v2)->write(&with_time));
  const double sent_utc_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();

  std::vector<Received> first;
  receive(**receiver, 3.0, first);
  const std::map<std::uint16_t, std::pair<BiasEstimate, asterix::SensorConnection>> expected{
      {0x1901, {valid, asterix::SensorConnection::kOperational}},
      {0x1902, {stale, asterix::SensorConnection::kDegraded}},
      {0x1903, {converging, asterix::SensorConnection::kInitialization}},
      {0x1904, {unobservable, asterix::SensorConnection::kDegraded}}};
  for (const auto& [radar_id, pair] : expected) {
    SCOPED_TRACE(radar_id);
    const std::vector<Received> records = of(first, radar_id);
    ASSERT_EQ(records.size(), 1u) << gateway.output();
    const Cat063Message& m = records[0].message;
    ASSERT_TRUE(m.source && m.service_id && m.time_of_day_s && m.status);
    EXPECT_EQ(m.source->sac, 25);
    EXPECT_EQ(m.source->sic, 200);
    EXPECT_EQ(*m.service_id, 7);
    EXPECT_NEAR(m.time_utc_s, sent_utc_s, 3.0);
    EXPECT_EQ(m.status->connection, static_cast<std::uint8_t>(pair.second));
    expect_carries(m, pair.first);
    if (radar_id == 0x1904) {
      ASSERT_TRUE(m.time_stamping_bias_ms.has_value());
      EXPECT_EQ(*m.time_stamping_bias_ms, -1235.0);  // -1.2345 s to the ms
      ASSERT_TRUE(m.psr_elevation_bias_deg.has_value());
      EXPECT_NEAR(*m.psr_elevation_bias_deg * M_PI / 180.0, 0.0042, 0.5 * kAngleLsbRad);
    } else {
      EXPECT_FALSE(m.time_stamping_bias_ms.has_value());
      EXPECT_FALSE(m.psr_elevation_bias_deg.has_value());
    }
  }

  // A burst of ten VALID estimates of 0x1901: at most one record a second,
  // the last one the newest; then a change to STALE goes out at once.
  BiasEstimate newest;
  for (int k = 1; k <= 10; ++k) {
    newest = estimate(0x1901, EstimateStatus::VALID, 0.1 * k);
    ASSERT_TRUE((*v1)->write(&newest));
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
  }
  std::vector<Received> burst;
  receive(**receiver, 2.0, burst);
  const std::vector<Received> paced = of(burst, 0x1901);
  ASSERT_GE(paced.size(), 1u);
  EXPECT_LE(paced.size(), 2u);
  expect_carries(paced.back().message, newest);
  BiasEstimate now_stale = estimate(0x1901, EstimateStatus::STALE, 5);
  ASSERT_TRUE((*v1)->write(&now_stale));
  const auto written = std::chrono::steady_clock::now();
  std::vector<Received> change;
  receive(**receiver, 0.8, change);
  const std::vector<Received> changed = of(change, 0x1901);
  ASSERT_EQ(changed.size(), 1u) << "a change of status waits for no second";
  EXPECT_LT(changed[0].at - written, std::chrono::milliseconds(700));
  EXPECT_EQ(changed[0].message.status->connection,
            static_cast<std::uint8_t>(asterix::SensorConnection::kDegraded));
  expect_carries(changed[0].message, now_stale);

  const std::optional<int> status = gateway.terminate(10s);
  ASSERT_TRUE(status.has_value()) << gateway.output();
  EXPECT_EQ(*status, 0) << gateway.output();
  EXPECT_NE(gateway.output().find("CAT063: "), std::string::npos) << gateway.output();
}

// --cat063-exclusive: the corrections of a hot-standby pair's EXCLUSIVE
// writers, which a shared reader does not match.
TEST(GatewayCat063, ExclusiveReadsAHotStandbyPairsCorrections) {
  constexpr int kExclusiveDomain = 142;
  constexpr std::uint16_t kExclusivePort = kPort + 1;
  ScratchDir dir;
  auto receiver = asterix::UdpMulticastReceiver::open({kGroup, kExclusivePort, "lo", ""});
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  bus::BusOptions options = loopback_options(kExclusiveDomain);
  auto joined = bus::Bus::join(options);
  ASSERT_TRUE(joined.ok()) << joined.error();
  auto writer = (*joined)->create_exclusive_writer(bus::Topic::kBiases, 7);
  ASSERT_TRUE(writer.ok()) << writer.error();
  Process gateway(
      "radbias-gateway",
      {kGateway, "--cat063-out", kGroup + ":" + std::to_string(kExclusivePort) + "@lo",
       "--cat063-sac", "25", "--cat063-sic", "201", "--cat063-exclusive", "--domain",
       std::to_string(kExclusiveDomain), "--qos", kQos, "--participant-profile", kLoopback},
      dir.file("gateway.log"));
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  ASSERT_TRUE(tools::wait_for_matched_readers(*writer, 1, deadline, [&] {
    return !gateway.running();
  })) << gateway.output();
  BiasEstimate e = estimate(0x1A01, EstimateStatus::VALID, 4);
  ASSERT_TRUE((*writer)->write(&e));
  std::vector<Received> got;
  receive(**receiver, 3.0, got);
  const std::vector<Received> records = of(got, 0x1A01);
  ASSERT_EQ(records.size(), 1u) << gateway.output();
  EXPECT_EQ(records[0].message.source->sic, 201);
  expect_carries(records[0].message, e);
  EXPECT_EQ(gateway.terminate(10s), std::optional<int>(0)) << gateway.output();
}

class SiteListener : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    RadarSite sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard lock(mutex_);
      sites_[sample.radar_id()] = sample;
    }
  }
  std::map<std::uint16_t, RadarSite> sites() {
    std::lock_guard lock(mutex_);
    return sites_;
  }

 private:
  std::mutex mutex_;
  std::map<std::uint16_t, RadarSite> sites_;
};

TEST(GatewaySites, ARadarMissingFromTheSitesFileIsPublishedAtItsI034_120) {
  constexpr int kSitesDomain = 141;
  ScratchDir dir;
  std::ofstream(dir.file("sites.yaml")) << "radars:\n"
                                           "  - id: 6411\n"
                                           "    lat_deg: 44.0\n"
                                           "    lon_deg: 16.0\n"
                                           "    height_m: 500.0\n"
                                           "    sigma_range_m: 70.0\n"
                                           "    sigma_azimuth_rad: 0.0012\n"
                                           "    scan_period_s: 5.0\n";
  bus::BusOptions options = loopback_options(kSitesDomain);
  auto joined = bus::Bus::join(options);
  ASSERT_TRUE(joined.ok()) << joined.error();
  SiteListener listener;
  ASSERT_TRUE((*joined)->create_reader(bus::Topic::kSites, &listener).ok());
  ASSERT_TRUE((*joined)->create_reader(bus::Topic::kPlots).ok());
  Process gateway(
      "radbias-gateway",
      {kGateway, "--sites", dir.file("sites.yaml"), "--domain", std::to_string(kSitesDomain),
       "--qos", kQos, "--participant-profile", kLoopback, "--pcap",
       kSource + "/tests/data/cat_034_048.pcap", "--rate", "max", "--linger-s", "0.5"},
      dir.file("gateway.log"));
  ASSERT_EQ(gateway.wait_exit(60s), 0) << gateway.output();
  const std::string said = gateway.output();
  EXPECT_NE(said.find("radbias-gateway: warning: radar 6412 (SAC 25 SIC 12) is not in the sites "
                      "file: its site is taken from I034/120 (43.5710263, 16.4060640, 780.0 m)"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("sites from I034/120: 6412"), std::string::npos) << said;
  const Clock::time_point deadline = Clock::now() + 10s;
  while (listener.sites().size() < 2 && Clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  const auto sites = listener.sites();
  ASSERT_EQ(sites.count(6412), 1u) << said;
  const RadarSite& site = sites.at(6412);
  // tshark 4.0 prints I034/120 of the shared capture as 780, 43.5710263252258,
  // 16.4060640335083 (tests/tools/site_position_cli_test.cpp reads it).
  EXPECT_NEAR(site.latitude_deg(), 43.5710263252258, 1e-12);
  EXPECT_NEAR(site.longitude_deg(), 16.4060640335083, 1e-12);
  EXPECT_EQ(site.height_m(), 780.0);
  EXPECT_TRUE(std::isnan(site.sigma_elevation_rad()));  // 2D
  EXPECT_NEAR(site.scan_period_s(), 4.9453125, 1e-12);
  EXPECT_EQ(sites.count(6413), 0u);  // sends no position: not published
}

}  // namespace
}  // namespace radbias
