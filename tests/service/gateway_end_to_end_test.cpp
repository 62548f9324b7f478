// radbias-gateway over real Fast DDS on loopback: the 2D network of
// scenarios/three-radar-2d.yaml, simulated as ASTERIX (radbias simulate
// --asterix), through the gateway into radbias-service, from the capture and
// live over UDP multicast on loopback (one group, and one group per radar
// over two redundant networks with a source filter); and the gateway's
// refusal of bad input.
// Each test has its own DDS domain and starts and stops its processes.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "../asterix/loopback_sender.h"
#include "../command_runner.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/pcap_writer.h"
#include "radbias/io/scenario_yaml.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber
using radbias::testing::CommandResult;
using radbias::testing::run_command;

const std::string kScenario = kSource + "/scenarios/three-radar-2d.yaml";
const std::string kGateway = RADBIAS_GATEWAY;
constexpr std::uint16_t kRadars[] = {1, 2, 3};

// Simulates the 2D network into dir/sim (plots.csv, sites.yaml, truth.json)
// and dir/sim/plots.pcap, times starting at time_origin_s; the number of plots.
std::size_t simulate_capture(const ScratchDir& dir, std::int64_t time_origin_s) {
  const CommandResult r =
      run_command(std::string(RADBIAS_CLI) + " simulate --scenario " + kScenario + " --out " +
                  dir.file("sim") + " --asterix " + dir.file("sim/plots.pcap") + " --time-origin " +
                  std::to_string(time_origin_s));
  EXPECT_EQ(r.status, 0) << r.out;
  std::ifstream csv(dir.file("sim/plots.csv"));
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  return rows > 0 ? rows - 1 : 0;
}

std::unique_ptr<Process> start_service(const ScratchDir& dir, int domain_id) {
  return service_test::start_service(dir, {.estimator_id = "gateway-" + std::to_string(domain_id),
                                           .domain_id = domain_id,
                                           .feed_silence_s = 3.0});
}

std::unique_ptr<Process> start_gateway(const ScratchDir& dir, int domain_id,
                                       std::vector<std::string> extra) {
  std::vector<std::string> args = {
      kGateway, "--sites", dir.file("sim/sites.yaml"), "--domain", std::to_string(domain_id),
      "--qos",  kQos,      "--participant-profile",    kLoopback};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<Process>("radbias-gateway", args, dir.file("gateway.log"));
}

bool all_final(const Subscriber& s) {
  for (const std::uint16_t radar : kRadars) {
    const auto e = s.latest(radar);
    if (!e || e->status() != STALE || e->observations_used() == 0) return false;
  }
  return true;
}

// The service's status once the feed is silent: every plot received, none
// rejected, none missing (the per-radar sequence numbers are contiguous).
bool received_all(const Subscriber& s, std::size_t plots) {
  if (!s.status() || !s.status()->feed_silent()) return false;
  std::uint64_t missing = 0;
  for (const RadarFeed& feed : s.status()->radars()) missing += feed.plots_missing();
  return s.status()->plots_received() == plots && s.status()->plots_rejected() == 0 &&
         missing == 0 && s.status()->radars().size() == 3;
}

void expect_within_three_sigma_of_truth(const History& seen) {
  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  for (const SimulatedRadar& radar : scenario->radars) {
    const auto e = latest_of(seen, radar.radar.id);
    ASSERT_TRUE(e.has_value()) << "radar " << radar.radar.id;
    const RadarBias& t = radar.bias;
    std::printf(
        "service radar %u: drb %.1f +- %.1f m (truth %.1f), drg %.5f +- %.5f (%.5f), "
        "da %.5f +- %.5f rad (%.5f), obs %u\n",
        e->radar_id(), e->range_offset_m(), e->std_range_offset_m(), t.range_offset_m,
        e->range_gain(), e->std_range_gain(), t.range_gain, e->azimuth_offset_rad(),
        e->std_azimuth_offset_rad(), t.azimuth_offset_rad,
        static_cast<unsigned>(e->observations_used()));
    SCOPED_TRACE("radar " + std::to_string(e->radar_id()));
    EXPECT_GT(e->std_range_offset_m(), 0.0);
    EXPECT_LT(std::abs(e->range_offset_m() - t.range_offset_m), 3.0 * e->std_range_offset_m());
    EXPECT_LT(std::abs(e->range_gain() - t.range_gain), 3.0 * e->std_range_gain());
    EXPECT_LT(std::abs(e->azimuth_offset_rad() - t.azimuth_offset_rad),
              3.0 * e->std_azimuth_offset_rad());
  }
}

// The service's final sigmas against `radbias estimate` (offline ml) on the
// same capture: 2D radars live at the offline precision, each sigma within
// 1.15 times the offline one (docs/online.md, "2D radars").
void expect_the_offline_sigmas(const History& seen, const ScratchDir& dir) {
  const CommandResult offline =
      run_command(std::string(RADBIAS_CLI) + " estimate --sites " + dir.file("sim/sites.yaml") +
                      " --plots " + dir.file("sim/plots.pcap"),
                  radbias::testing::Stderr::kDiscarded);
  ASSERT_EQ(offline.status, 0) << offline.out;
  const auto json = nlohmann::json::parse(offline.out);
  for (const auto& radar : json.at("radars")) {
    const auto id = radar.at("id").get<std::uint16_t>();
    const auto e = latest_of(seen, id);
    ASSERT_TRUE(e.has_value()) << "radar " << id;
    const double ratios[] = {
        e->std_range_offset_m() / radar.at("std_range_offset_m").get<double>(),
        e->std_range_gain() / radar.at("std_range_gain").get<double>(),
        e->std_azimuth_offset_rad() / radar.at("std_azimuth_offset_rad").get<double>()};
    std::printf("radar %u: service sigma / offline ml sigma: drb %.3f, drg %.3f, da %.3f\n",
                static_cast<unsigned>(id), ratios[0], ratios[1], ratios[2]);
    for (const double ratio : ratios) {
      EXPECT_LT(ratio, 1.15) << "radar " << id;
      EXPECT_GT(ratio, 0.85) << "radar " << id;
    }
  }
}

// From a capture at full speed: the service's final estimate finds the
// truth, its status counts every plot; the gateway's throughput is printed.
TEST(GatewayEndToEnd, A2dNetworkCaptureThroughTheGatewayFindsTheTruthWithTheOfflineSigmas) {
  constexpr int kDomain = 101;
  ScratchDir dir;
  const std::size_t plots = simulate_capture(dir, 0);
  ASSERT_GT(plots, 3000u);
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = start_service(dir, kDomain);
  ASSERT_TRUE(service->started());
  auto gateway = start_gateway(
      dir, kDomain, {"--pcap", dir.file("sim/plots.pcap"), "--rate", "max", "--linger-s", "0.5"});
  ASSERT_EQ(gateway->wait_exit(60s), 0) << gateway->describe() << service->describe();
  const std::string said = gateway->output();
  EXPECT_NE(said.find("published " + std::to_string(plots) + " plots"), std::string::npos) << said;
  EXPECT_NE(said.find("skipped plots: none"), std::string::npos) << said;
  std::smatch throughput;
  if (std::regex_search(said, throughput, std::regex(R"(\(([0-9.e+]+) plots/s\))"))) {
    std::printf("gateway throughput from the capture (--rate max): %s plots/s over %zu plots\n",
                throughput[1].str().c_str(), plots);
  }

  ASSERT_TRUE(subscriber.wait_until(all_final, 30s)) << subscriber.summary() << service->describe();
  ASSERT_TRUE(
      subscriber.wait_until([plots](const Subscriber& s) { return received_all(s, plots); }, 10s))
      << subscriber.summary();
  expect_within_three_sigma_of_truth(subscriber.snapshot());
  const auto exit_code = service->terminate(10s);
  EXPECT_EQ(exit_code, 0) << service->describe_exit() << "\n" << service->describe();
  expect_the_offline_sigmas(subscriber.snapshot(), dir);
}

// Live: the capture's datagrams sent to a multicast group on loopback, the
// gateway joined on "lo", dating each by the system clock.
TEST(GatewayEndToEnd, LiveMulticastOnLoopbackReachesTheService) {
  constexpr int kDomain = 102;
  ScratchDir dir;
  // Times of day of the last quarter hour: the gateway dates them by the
  // arrival time (within 12 h), and the service takes no plot from the future.
  const std::int64_t origin_s = static_cast<std::int64_t>(std::time(nullptr)) - 1000;
  const std::size_t plots = simulate_capture(dir, origin_s);
  ASSERT_GT(plots, 3000u);
  std::vector<std::vector<std::uint8_t>> datagrams;
  asterix::CaptureCounters capture;
  ASSERT_TRUE(asterix::read_pcap_datagrams(
                  dir.file("sim/plots.pcap"),
                  [&](std::span<const std::uint8_t> payload, double) {
                    datagrams.emplace_back(payload.begin(), payload.end());
                  },
                  capture)
                  .ok());

  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = start_service(dir, kDomain);
  const auto port = static_cast<std::uint16_t>(30000 + (::getpid() % 20000));
  const std::string group = "239.255.48.7";
  auto gateway = start_gateway(dir, kDomain,
                               {"--udp", group + ":" + std::to_string(port) + "@lo",
                                "--wait-readers", "1", "--stats-interval-s", "1"});
  // Up, joined and matched with the service: it says so once it waited.
  const Clock::time_point deadline = Clock::now() + 20s;
  while (gateway->output().find("UDP group(s)") == std::string::npos && gateway->running() &&
         Clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_NE(gateway->output().find("UDP group(s)"), std::string::npos) << gateway->describe();

  radbias::testing::LoopbackSender sender;
  ASSERT_TRUE(sender.ok());
  for (std::size_t i = 0; i < datagrams.size(); ++i) {
    ASSERT_TRUE(sender.send(group, port, datagrams[i])) << "datagram " << i;
    // Paced well below what a socket buffer holds.
    if (i % 20 == 19) std::this_thread::sleep_for(2ms);
  }
  ASSERT_TRUE(
      subscriber.wait_until([plots](const Subscriber& s) { return received_all(s, plots); }, 30s))
      << subscriber.summary() << gateway->describe() << service->describe();

  // SIGTERM ends the gateway cleanly, with its counters.
  ASSERT_EQ(gateway->terminate(10s), 0) << gateway->describe();
  const std::string said = gateway->output();
  EXPECT_NE(said.find("received " + std::to_string(datagrams.size()) + " UDP datagrams"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("published " + std::to_string(plots) + " plots"), std::string::npos) << said;
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

// The radar of a datagram (its first record's SAC/SIC).
std::uint16_t radar_of(std::span<const std::uint8_t> datagram) {
  asterix::DecodedRecords records;
  asterix::DecodeCounters counters;
  asterix::decode_blocks(datagram, 0.0, records, counters);
  if (!records.cat048.empty() && records.cat048.front().source)
    return records.cat048.front().source->radar_id();
  if (!records.cat034.empty() && records.cat034.front().source)
    return records.cat034.front().source->radar_id();
  return 0;
}

// Each radar on its own group, over two redundant networks: network A
// (groups 239.255.116.R, sent from 127.0.0.1) and network B (239.255.117.R,
// sent from 127.0.0.2 a few datagrams behind A, each joined for that source
// only). One gateway takes the six groups; every datagram reaches it twice
// and is forwarded once: the service receives every plot once, rejects none
// (no duplicate reaches it), and the gateway counts the copies. A third
// sender, 127.0.0.3, sends plots of radar 1 to network B's group of radar 1:
// filtered out by the source, they never reach the service.
TEST(GatewayEndToEnd, OneGroupPerRadarOverRedundantNetworksForwardsEachDatagramOnce) {
  constexpr int kDomain = 116;
  ScratchDir dir;
  const std::int64_t origin_s = static_cast<std::int64_t>(std::time(nullptr)) - 1000;
  const std::size_t plots = simulate_capture(dir, origin_s);
  ASSERT_GT(plots, 3000u);
  std::vector<std::vector<std::uint8_t>> datagrams;
  asterix::CaptureCounters capture;
  ASSERT_TRUE(asterix::read_pcap_datagrams(
                  dir.file("sim/plots.pcap"),
                  [&](std::span<const std::uint8_t> payload, double) {
                    datagrams.emplace_back(payload.begin(), payload.end());
                  },
                  capture)
                  .ok());
  const auto group = [](char network, std::uint16_t radar) {
    return std::string("239.255.") + (network == 'A' ? "116." : "117.") + std::to_string(radar);
  };
  const auto port = static_cast<std::uint16_t>(30000 + (::getpid() % 20000) + 1);
  std::vector<std::string> args = {"--wait-readers", "1", "--stats-interval-s", "1"};
  for (const std::uint16_t radar : kRadars) {
    args.insert(args.end(), {"--udp", group('A', radar) + ":" + std::to_string(port) + "@lo"});
    args.insert(args.end(),
                {"--udp", group('B', radar) + ":" + std::to_string(port) + "@lo/from=127.0.0.2"});
  }
  std::vector<std::uint16_t> radar_of_datagram;
  for (const auto& datagram : datagrams) {
    radar_of_datagram.push_back(radar_of(datagram));
    ASSERT_NE(radar_of_datagram.back(), 0u);
  }

  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  // The capture's quarter hour goes out in about a second: 2 s of
  // measurement time, what the service puts back in order, are a few
  // milliseconds here. The gateway's receiver hands the six groups'
  // datagrams over in their order of arrival, however far behind it runs.
  auto service = start_service(dir, kDomain);
  auto gateway = start_gateway(dir, kDomain, args);
  const Clock::time_point deadline = Clock::now() + 20s;
  while (gateway->output().find("6 UDP group(s)") == std::string::npos && gateway->running() &&
         Clock::now() < deadline) {
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_NE(gateway->output().find("6 UDP group(s)"), std::string::npos) << gateway->describe();

  radbias::testing::LoopbackSender network_a("127.0.0.1");
  radbias::testing::LoopbackSender network_b("127.0.0.2");
  radbias::testing::LoopbackSender stranger("127.0.0.3");
  ASSERT_TRUE(network_a.ok() && network_b.ok() && stranger.ok());
  // The stranger's plots: radar 1's, at times of the capture, new bytes.
  asterix::Cat048Report foreign;
  foreign.source = asterix::DataSource{0, 1};
  foreign.position = asterix::MeasuredPolar{40.0, 90.0};
  constexpr std::size_t kLag = 3;
  for (std::size_t i = 0; i < datagrams.size() + kLag; ++i) {
    if (i < datagrams.size()) {
      ASSERT_TRUE(network_a.send(group('A', radar_of_datagram[i]), port, datagrams[i])) << i;
    }
    if (i >= kLag) {
      const std::size_t j = i - kLag;
      ASSERT_TRUE(network_b.send(group('B', radar_of_datagram[j]), port, datagrams[j])) << j;
    }
    if (i % 500 == 0) {
      foreign.time_of_day_s =
          static_cast<double>((origin_s + 100) % 86400) + 0.01 * static_cast<double>(i);
      const std::vector<std::vector<std::uint8_t>> records = {
          asterix::encode_cat048_record(foreign)};
      std::vector<std::uint8_t> bytes;
      asterix::append_data_blocks(48, records, bytes);
      ASSERT_TRUE(stranger.send(group('B', 1), port, bytes));
    }
    if (i % 20 == 19) std::this_thread::sleep_for(2ms);
  }
  ASSERT_TRUE(
      subscriber.wait_until([plots](const Subscriber& s) { return received_all(s, plots); }, 30s))
      << subscriber.summary() << gateway->describe() << service->describe();

  ASSERT_EQ(gateway->terminate(10s), 0) << gateway->describe();
  const std::string said = gateway->output();
  const std::string n = std::to_string(datagrams.size());
  EXPECT_NE(said.find("received " + std::to_string(2 * datagrams.size()) + " UDP datagrams ("),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("forwarded " + n + "; dropped " + n +
                      " redundant copies, 0 from other "
                      "sources"),
            std::string::npos)
      << said;
  EXPECT_NE(said.find("published " + std::to_string(plots) + " plots"), std::string::npos) << said;
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

// A capture recorded on both redundant LANs (the shared capture: every
// datagram twice, from 232.1.x.x and 232.2.x.x) through --pcap: each
// datagram forwarded once, the copies counted, the plots published those
// `radbias decode` makes of it (which drops repeated plots itself).
TEST(GatewayEndToEnd, ACaptureOfTwoNetworksIsForwardedOnce) {
  constexpr int kDomain = 117;
  ScratchDir dir;
  const std::string capture_path = kSource + "/tests/data/cat_034_048.pcap";
  // The oracle: a datagram equal to one taken within 2 s before is a copy.
  std::vector<std::pair<double, std::vector<std::uint8_t>>> taken;
  std::size_t datagrams = 0;
  std::size_t copies = 0;
  asterix::CaptureCounters capture;
  ASSERT_TRUE(asterix::read_pcap_datagrams(
                  capture_path,
                  [&](std::span<const std::uint8_t> payload, double time_s) {
                    ++datagrams;
                    const bool copy = std::any_of(taken.begin(), taken.end(), [&](const auto& t) {
                      return time_s - t.first <= 2.0 && std::ranges::equal(t.second, payload);
                    });
                    if (copy) {
                      ++copies;
                    } else {
                      taken.emplace_back(time_s,
                                         std::vector<std::uint8_t>(payload.begin(), payload.end()));
                    }
                  },
                  capture)
                  .ok());
  ASSERT_GT(copies, 0u);
  // A site for each radar of the capture, so that every plot is published.
  const auto read = asterix::read_asterix_plots(capture_path);
  ASSERT_TRUE(read.ok()) << read.error();
  std::set<std::uint16_t> radars;
  for (const Plot& plot : read->plots) radars.insert(plot.radar_id);
  {
    std::ofstream sites(dir.file("sites.yaml"));
    sites << "radars:\n";
    for (const std::uint16_t id : radars) {
      sites << "  - {id: " << id << ", lat_deg: 43.5, lon_deg: 16.4, height_m: 780, "
            << "sigma_range_m: 70, sigma_azimuth_rad: 0.0012, scan_period_s: 4}\n";
    }
  }
  const CommandResult r = run_command(kGateway + " --sites " + dir.file("sites.yaml") +
                                      " --domain " + std::to_string(kDomain) + " --qos " + kQos +
                                      " --participant-profile " + kLoopback + " --pcap " +
                                      capture_path + " --rate max --wait-readers 0 --linger-s 0");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(
      r.out.find("read " + std::to_string(datagrams) + " packets, " + std::to_string(datagrams) +
                 " UDP datagrams, forwarded " + std::to_string(datagrams - copies) + "; dropped " +
                 std::to_string(copies) + " redundant copies"),
      std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("published " + std::to_string(read->plots.size()) + " plots"),
            std::string::npos)
      << "radbias decode's plots: " << read->plots.size() << "\n"
      << r.out;
}

// CAT021 of edition 0.23 (old ground stations): published on radbias/adsb
// with --cat021-edition 0.23 (or the configuration's cat021_edition);
// without, its records are counted as of the other edition and none is
// published; an unknown edition is refused.
TEST(GatewayEndToEnd, Cat021OfEdition023IsPublishedWhenTheEditionIsGiven) {
  constexpr int kDomain = 118;
  ScratchDir dir;
  const std::string pcap = dir.file("v023.pcap");
  const auto now_s = static_cast<double>(std::time(nullptr));
  const double midnight_s = std::floor(now_s / 86400.0) * 86400.0;
  {
    auto writer = asterix::PcapWriter::open(pcap);
    ASSERT_TRUE(writer.ok()) << writer.error();
    for (int k = 0; k < 12; ++k) {
      asterix::Cat021Report r;
      r.edition = asterix::Cat021Edition::k0_23;
      r.source = asterix::DataSource{21, 7};
      r.descriptor = asterix::AdsbDescriptor{};
      const double time_s = now_s - 600.0 + 2.0 * k;
      r.time_of_applicability_position_s = time_s - midnight_s;
      r.position = asterix::Wgs84Position{45.1 + 0.001 * k, 16.2};
      r.target_address = 0x4CA123;
      r.geometric_height_ft = 36000.0;
      const std::vector<std::vector<std::uint8_t>> records{asterix::encode_cat021_record(r)};
      std::vector<std::uint8_t> payload;
      asterix::append_data_blocks(21, records, payload);
      ASSERT_TRUE((*writer)->write_datagram(payload, time_s).ok());
    }
    ASSERT_TRUE((*writer)->close().ok());
  }
  const std::string sites = kSource + "/samples/paper-two-radar/sites.yaml";
  const std::string gateway = kGateway + " --sites " + sites + " --domain " +
                              std::to_string(kDomain) + " --qos " + kQos +
                              " --participant-profile " + kLoopback + " --pcap " + pcap +
                              " --rate max --wait-readers 0 --linger-s 0";
  CommandResult r = run_command(gateway + " --cat021-edition 0.23");
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("CAT021 edition 0.23"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("12 CAT021 records"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("published 0 plots, 12 ADS-B reports"), std::string::npos) << r.out;
  // The same from the configuration.
  std::ofstream(dir.file("gateway.yaml")) << "cat021_edition: \"0.23\"\n";
  r = run_command(gateway + " --config " + dir.file("gateway.yaml"));
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("published 0 plots, 12 ADS-B reports"), std::string::npos) << r.out;
  // Read as 2.x: refused, counted, nothing published.
  r = run_command(gateway);
  ASSERT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("CAT021 edition 2.x"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("skipped records: CAT021 of the other edition (--cat021-edition) 12"),
            std::string::npos)
      << r.out;
  EXPECT_NE(r.out.find("published 0 plots, 0 ADS-B reports"), std::string::npos) << r.out;
  r = run_command(gateway + " --cat021-edition 0.26");
  EXPECT_EQ(r.status, 2) << r.out;
  EXPECT_NE(r.out.find("the CAT021 edition must be 2.1 ... 2.6 (or 2) or 0.23 (got '0.26')"),
            std::string::npos)
      << r.out;
}

// Bad input: a clear message on stderr and exit status 1, before joining
// any bus (so at once, without the wait for readers); a usage error exits 2.
TEST(GatewayCli, BadInputExitsOneWithAMessage) {
  ScratchDir dir;
  const std::string sites = kSource + "/samples/paper-two-radar/sites.yaml";
  // A capture cut inside its file header (20 bytes), and one with a file
  // header and no packet.
  std::ifstream capture(kSource + "/tests/data/cat_034_048.pcap", std::ios::binary);
  const std::string bytes(std::istreambuf_iterator<char>(capture), {});
  std::ofstream(dir.file("cut.pcap"), std::ios::binary) << bytes.substr(0, 20);
  std::ofstream(dir.file("empty.pcap"), std::ios::binary) << bytes.substr(0, 24);
  struct Case {
    std::string arguments;
    std::string message;
  };
  const std::vector<Case> cases = {
      {"--sites " + sites + " --pcap " + dir.file("cut.pcap") + " --wait-timeout-s 60",
       "radbias-gateway: " + dir.file("cut.pcap") + ": "},
      {"--sites " + sites + " --pcap " + dir.file("empty.pcap") + " --wait-timeout-s 60",
       "radbias-gateway: " + dir.file("empty.pcap") + ": no packet in the capture"},
      {"--sites " + sites + " --pcap " + dir.file("missing.pcap"),
       "radbias-gateway: " + dir.file("missing.pcap") + ": No such file or directory"},
      {"--sites " + sites + " --pcap " + sites, "radbias-gateway: " + sites + ": not ASTERIX"},
      {"--sites " + sites + " --udp 239.1.48.1", "radbias-gateway: --udp 239.1.48.1: "},
      {"--sites " + sites + " --udp 239.1.48.1:8600@no-such-iface",
       "radbias-gateway: --udp 239.1.48.1:8600@no-such-iface: "},
      {"--sites " + sites + " --udp 239.1.48.1:8600/from=radar-1",
       "radbias-gateway: --udp 239.1.48.1:8600/from=radar-1: "
       "'239.1.48.1:8600/from=radar-1': source 'radar-1' is not an IPv4 address"},
      {"--sites " + sites + " --udp 239.1.48.1:8600@lo --udp 239.1.48.1:8600@lo",
       "radbias-gateway: --udp 239.1.48.1:8600@lo: given twice"},
      {"--sites " + sites + " --udp 239.1.48.1:8600@lo --udp 239.1.48.2:8600@no-such-iface",
       "radbias-gateway: --udp 239.1.48.2:8600@no-such-iface: "},
      {"--sites " + dir.file("missing.yaml") + " --udp 239.1.48.1:8600",
       "radbias-gateway: " + dir.file("missing.yaml")},
      {"--sites " + sites, "radbias-gateway: give either --udp"},
      {"--sites " + sites + " --pcap x.pcap --udp 239.1.48.1:8600",
       "radbias-gateway: give either --udp"},
      {"--sites " + sites + " --pcap x.pcap --rate fast", "radbias-gateway: --rate must be"},
      {"--cat063-out 239.1.63.1:8600",
       "radbias-gateway: --cat063-out needs radbias's own data source"},
      {"--cat063-out 239.1.63.1 --cat063-sac 1 --cat063-sic 2",
       "radbias-gateway: --cat063-out 239.1.63.1: "},
      {"--cat063-out 239.1.63.1:8600@no-such-iface --cat063-sac 1 --cat063-sic 2",
       "radbias-gateway: --cat063-out 239.1.63.1:8600@no-such-iface: "},
      {"--config " + dir.file("missing.yaml"), "radbias-gateway: " + dir.file("missing.yaml")},
  };
  for (const Case& c : cases) {
    const auto started = std::chrono::steady_clock::now();
    const CommandResult r = run_command(kGateway + " " + c.arguments);
    EXPECT_EQ(r.status, 1) << c.arguments << "\n" << r.out;
    EXPECT_NE(r.out.find(c.message), std::string::npos) << c.arguments << "\n" << r.out;
    EXPECT_EQ(r.out.find("no reader of"), std::string::npos) << c.arguments << "\n" << r.out;
    EXPECT_LT(std::chrono::steady_clock::now() - started, 20s) << c.arguments;
  }
  const CommandResult usage = run_command(kGateway + " --no-such-option");
  EXPECT_EQ(usage.status, 2) << usage.out;
  EXPECT_EQ(usage.out.rfind("radbias-gateway: ", 0), 0u) << usage.out;
  EXPECT_NE(usage.out.find("--no-such-option"), std::string::npos) << usage.out;
}

// gateway.yaml: its settings as keys, paths relative to the file, the
// command line winning; an unknown key refused.
TEST(GatewayCli, ConfigFileSettingsAndTheCommandLineWins) {
  ScratchDir dir;
  std::ofstream(dir.file("gateway.yaml")) << "sites: missing-sites.yaml\nudp: [239.1.48.1:8600]\n";
  // The file's sites, relative to it, are read (and fail) ...
  CommandResult r = run_command(kGateway + " --config " + dir.file("gateway.yaml"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(dir.file("missing-sites.yaml")), std::string::npos) << r.out;
  // ... unless the command line gives others.
  r = run_command(kGateway + " --config " + dir.file("gateway.yaml") + " --sites " +
                  dir.file("other.yaml"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(dir.file("other.yaml")), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("missing-sites.yaml"), std::string::npos) << r.out;
  std::ofstream(dir.file("bad.yaml")) << "sites: a.yaml\nport: 8600\n";
  r = run_command(kGateway + " --config " + dir.file("bad.yaml"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find("unknown key 'port'"), std::string::npos) << r.out;
  // The deployment's example parses (its sites file is not here).
  r = run_command(kGateway + " --config " + kSource + "/deploy/radbias-gateway.yaml --sites " +
                  dir.file("absent.yaml"));
  EXPECT_EQ(r.status, 1) << r.out;
  EXPECT_NE(r.out.find(dir.file("absent.yaml")), std::string::npos) << r.out;
}

}  // namespace
}  // namespace radbias
