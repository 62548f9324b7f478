// radbias-gateway's ADS-B over real Fast DDS on loopback: a capture of one
// radar's plots and two ground stations' CAT021 reports, replayed by the
// gateway, arrives on radbias/adsb (keyed by aircraft address) beside the
// plots, every report with its values; and the wire conversion of an ADS-B
// report. Its own DDS domain (103).
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "radbias/asterix/pcap_writer.h"
#include "radbias/geodesy.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process

const std::string kGateway = RADBIAS_GATEWAY;
constexpr double kMidnight = 1462406400.0;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(AdsbWire, RoundTripKeepsEveryFieldAndItsUnknowns) {
  AdsbReport a;
  a.time_s = 27354.6015625;
  a.address = 0x3C660C;
  a.source_id = 0x1901;
  a.position = {deg_to_rad(45.5), deg_to_rad(-22.25), 10972.8};
  a.pressure_altitude_m = kNaN;
  a.nacp = 9;
  a.nic = -1;
  a.east_mps = -231.5;
  a.north_mps = 0.25;
  a.up_mps = kNaN;
  const auto epoch = wire::MeasurementEpoch::day_of(1'462'406'400'000'000'000);
  const AdsbTargetReport w = wire::adsb_to_wire(a, epoch.time_ns(a.time_s));
  EXPECT_EQ(w.address(), 0x3C660Cu);
  EXPECT_EQ(w.source_id(), 0x1901);
  EXPECT_DOUBLE_EQ(w.latitude_deg(), 45.5);
  EXPECT_DOUBLE_EQ(w.longitude_deg(), -22.25);
  EXPECT_EQ(w.nacp(), 9);
  EXPECT_EQ(w.nic(), -1);
  EXPECT_TRUE(std::isnan(w.pressure_altitude_m()));
  const AdsbReport b = wire::adsb_from_wire(w, epoch);
  EXPECT_EQ(b.time_s, a.time_s);
  EXPECT_EQ(b.address, a.address);
  EXPECT_EQ(b.source_id, a.source_id);
  EXPECT_NEAR(b.position.latitude_rad, a.position.latitude_rad, 1e-15);
  EXPECT_NEAR(b.position.longitude_rad, a.position.longitude_rad, 1e-15);
  EXPECT_EQ(b.position.height_m, a.position.height_m);
  EXPECT_TRUE(std::isnan(b.pressure_altitude_m));
  EXPECT_EQ(b.nacp, 9);
  EXPECT_EQ(b.nic, -1);
  EXPECT_EQ(b.east_mps, a.east_mps);
  EXPECT_TRUE(std::isnan(b.up_mps));
}

// The test's reader of radbias/adsb (and of the plots and sites, which the
// gateway waits for).
class AdsbListener : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    AdsbTargetReport sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard lock(mutex_);
      received_.push_back(sample);
    }
  }
  std::vector<AdsbTargetReport> received() {
    std::lock_guard lock(mutex_);
    return received_;
  }

 private:
  std::mutex mutex_;
  std::vector<AdsbTargetReport> received_;
};

class CountingListener : public dds::DataReaderListener {
 public:
  void on_data_available(dds::DataReader* reader) override {
    RadarPlot sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) ++count;
    }
  }
  std::atomic<int> count{0};
};

TEST(GatewayAdsb, Cat021ReportsArriveOnRadbiasAdsb) {
  constexpr int kDomain = 103;
  ScratchDir dir;
  std::ofstream(dir.file("sites.yaml")) << "radars:\n"
                                           "  - id: 257\n"
                                           "    lat_deg: 45.0\n"
                                           "    lon_deg: 16.0\n"
                                           "    height_m: 100.0\n"
                                           "    sigma_range_m: 50.0\n"
                                           "    sigma_azimuth_rad: 0.001\n"
                                           "    scan_period_s: 4.0\n";
  std::vector<Plot> plots;
  std::vector<AdsbReport> adsb;
  for (int k = 0; k < 50; ++k) {
    Plot p;
    p.time_s = kMidnight + 36000.0 + 0.2 * k;
    p.radar_id = 257;
    p.target_id = 0x3C660C;
    p.measurement.range_m = 80000.0 + 10.0 * k;
    p.measurement.azimuth_rad = 1.0;
    p.measurement.elevation_rad = kNaN;
    p.measurement.altitude_m = 10668.0;
    plots.push_back(p);
    for (std::uint32_t address : {0x3C660Cu, 0x4CA123u, 0x400001u}) {
      AdsbReport a;
      a.time_s = p.time_s + 0.05 * (address & 3);
      a.address = address;
      a.source_id = static_cast<std::uint16_t>(0x1501 + (k % 2));
      a.position = {deg_to_rad(45.2 + 1e-3 * k), deg_to_rad(16.3), 10972.8};
      a.pressure_altitude_m = 10668.0;
      a.nacp = static_cast<int>(address % 12);
      a.nic = 8;
      a.east_mps = 200.0;
      a.north_mps = -10.0;
      a.up_mps = 1.5;
      adsb.push_back(a);
    }
  }
  ASSERT_TRUE(asterix::write_asterix_pcap(dir.file("net.pcap"), plots, {}, adsb).ok());

  bus::BusOptions options = loopback_options(kDomain);
  auto joined = bus::Bus::join(options);
  ASSERT_TRUE(joined.ok()) << joined.error();
  AdsbListener adsb_listener;
  CountingListener plot_listener;
  ASSERT_TRUE((*joined)->create_reader(bus::Topic::kAdsb, &adsb_listener).ok());
  ASSERT_TRUE((*joined)->create_reader(bus::Topic::kPlots, &plot_listener).ok());
  ASSERT_TRUE((*joined)->create_reader(bus::Topic::kSites).ok());

  Process gateway("radbias-gateway",
                  {kGateway, "--sites", dir.file("sites.yaml"), "--domain", std::to_string(kDomain),
                   "--qos", kQos, "--participant-profile", kLoopback, "--pcap",
                   dir.file("net.pcap"), "--rate", "5", "--linger-s", "0.5"},
                  dir.file("gateway.log"));
  ASSERT_EQ(gateway.wait_exit(60s), 0) << gateway.describe();
  const std::string said = gateway.output();
  EXPECT_NE(said.find("150 CAT021 records"), std::string::npos) << said;
  EXPECT_NE(said.find("published 50 plots, 150 ADS-B reports"), std::string::npos) << said;
  EXPECT_NE(said.find("ADS-B reports: 150 (without geometric height 0, without NACp 0)"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("skipped ADS-B reports: none"), std::string::npos) << said;

  const Clock::time_point deadline = Clock::now() + 10s;
  while (adsb_listener.received().size() < adsb.size() && Clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  const std::vector<AdsbTargetReport> received = adsb_listener.received();
  ASSERT_EQ(received.size(), adsb.size()) << said;
  EXPECT_EQ(plot_listener.count.load(), 50);
  // Each aircraft's reports in the order sent, with their values.
  std::map<std::uint32_t, std::vector<AdsbTargetReport>> by_address;
  for (const AdsbTargetReport& r : received) by_address[r.address()].push_back(r);
  ASSERT_EQ(by_address.size(), 3u);
  for (const AdsbReport& a : adsb) {
    SCOPED_TRACE(a.address);
    auto& list = by_address[a.address];
    ASSERT_FALSE(list.empty());
    const AdsbTargetReport r = list.front();
    list.erase(list.begin());
    EXPECT_EQ(r.source_id(), a.source_id);
    EXPECT_NEAR(static_cast<double>(r.time_ns()) * 1e-9, a.time_s, 0.5 / 128.0);
    EXPECT_NEAR(r.latitude_deg(), rad_to_deg(a.position.latitude_rad), 1e-7);
    EXPECT_NEAR(r.longitude_deg(), rad_to_deg(a.position.longitude_rad), 1e-7);
    EXPECT_NEAR(r.height_m(), a.position.height_m, 0.5 * 6.25 * 0.3048);
    EXPECT_NEAR(r.pressure_altitude_m(), a.pressure_altitude_m, 0.125 * 30.48);
    EXPECT_EQ(r.nacp(), a.nacp);
    EXPECT_EQ(r.nic(), a.nic);
    EXPECT_NEAR(r.east_mps(), a.east_mps, 0.1);
    EXPECT_NEAR(r.north_mps(), a.north_mps, 0.1);
    EXPECT_NEAR(r.up_mps(), a.up_mps, 0.02);
  }
}

}  // namespace
}  // namespace radbias
