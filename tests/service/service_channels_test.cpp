// PSR and SSR channels apart in the live service, over real Fast DDS on
// loopback (docs/interfaces.md section 6): scenarios/three-radar-channels.yaml
// with 2D radars (Mode C heights: CAT048 carries no elevation) simulated as
// ASTERIX (radbias simulate --asterix: radar 2's CAT048 carries
// I048/020 TYP, PSR-only, SSR-only and combined), sent by radbias-gateway
// --pcap with a sites file that says `channels: separate` for radar 2 into
// radbias-service. Both channels of radar 2 come out on
// radbias/v2/channel_biases within 4 sigma of their own truths (truth.json),
// every sample sane; radbias/v2/biases carries radar 2's SSR channel;
// /metrics labels the channels and /api/state has an entry per channel; and
// a second radbias-gateway with --cat063-out sends a CAT063 record for radar
// 2 with its SSR channel in I063/080-081 and its PSR channel in I063/090-091,
// equal to the final estimates to the items' LSBs (the repo's CAT063
// decoder). DDS domain 160, http port 18160, CAT063 on 239.255.63.160:18161.
// And channels from the service's configuration through a restart (domain
// 161).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "../command_runner.h"
#include "prometheus_text.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/udp_receiver.h"
#include "service_test_support.h"
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process
using nlohmann::json;
using radbias::testing::CommandResult;
using radbias::testing::run_command;

const std::string kScenario = kSource + "/scenarios/three-radar-channels.yaml";
const std::string kGateway = RADBIAS_GATEWAY;
constexpr int kDomain = 160;
constexpr int kHttpPort = 18160;
const std::string kGroup = "239.255.63.160";
constexpr std::uint16_t kCat063Port = 18161;
constexpr std::uint16_t kSeparate = 2;
constexpr double kNmLsbM = 1852.0 / 128.0;
constexpr double kAngleLsbRad = 2.0 * M_PI / 65536.0;

// Every sample of radbias/v2/channel_biases per (radar, channel) and of
// radbias/v2/biases per radar, in arrival order.
class ChannelSubscriber {
 public:
  explicit ChannelSubscriber(int domain_id = kDomain) : channels_(this), biases_(this) {
    bus::BusOptions options = loopback_options(domain_id, "channels subscriber");
    auto joined = bus::Bus::join(options);
    if (!joined) {
      error_ = joined.error();
      return;
    }
    bus_ = std::move(joined.value());
    if (!bus_->create_reader(bus::Topic::kChannelBiases, &channels_) ||
        !bus_->create_reader(bus::Topic::kBiasesV2, &biases_)) {
      error_ = "cannot create the readers";
    }
  }
  ~ChannelSubscriber() { bus_.reset(); }
  const std::string& error() const { return error_; }

  // Until both channels' latest samples are STALE with a solution: the feed
  // ended and the last solve is in.
  bool wait_final(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] {
      for (const std::uint8_t channel : {1, 2}) {
        const auto it = channels_seen_.find({kSeparate, channel});
        if (it == channels_seen_.end() || it->second.empty()) return false;
        if (it->second.back().status() != STALE || it->second.back().observations_used() == 0) {
          return false;
        }
      }
      return true;
    });
  }
  std::map<std::pair<std::uint16_t, std::uint8_t>, std::vector<v2::ChannelBiasEstimate>>
  channels() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return channels_seen_;
  }
  std::map<std::uint16_t, std::vector<v2::BiasEstimate>> biases() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return biases_seen_;
  }

 private:
  template <typename T>
  class Listener : public dds::DataReaderListener {
   public:
    explicit Listener(ChannelSubscriber* owner) : owner_(owner) {}
    void on_data_available(dds::DataReader* reader) override {
      bus::take_in_writer_order<T>(reader, [this](T&& e) {
        {
          const std::lock_guard<std::mutex> lock(owner_->mutex_);
          if constexpr (std::is_same_v<T, v2::ChannelBiasEstimate>) {
            owner_->channels_seen_[{e.radar_id(), e.channel()}].push_back(std::move(e));
          } else {
            owner_->biases_seen_[e.radar_id()].push_back(std::move(e));
          }
        }
        owner_->changed_.notify_all();
      });
    }

   private:
    ChannelSubscriber* owner_;
  };

  Listener<v2::ChannelBiasEstimate> channels_;
  Listener<v2::BiasEstimate> biases_;
  std::unique_ptr<bus::Bus> bus_;
  std::string error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::pair<std::uint16_t, std::uint8_t>, std::vector<v2::ChannelBiasEstimate>>
      channels_seen_;
  std::map<std::uint16_t, std::vector<v2::BiasEstimate>> biases_seen_;
};

// Every sample, whatever its status: within the plausibility limits
// (docs/interfaces.md section 1), finite, angles in [-pi, pi), sigmas
// positive or +inf (no solution).
template <typename Estimate>
void expect_sane(const Estimate& e) {
  EXPECT_TRUE(std::isfinite(e.range_offset_m()) && std::abs(e.range_offset_m()) <= 10000.0);
  EXPECT_TRUE(std::isfinite(e.range_gain()) && std::abs(e.range_gain()) <= 0.02);
  EXPECT_TRUE(std::isfinite(e.azimuth_offset_rad()) && std::abs(e.azimuth_offset_rad()) <= 0.1);
  for (const double angle : {e.azimuth_offset_rad(), e.elevation_offset_rad()}) {
    EXPECT_GE(angle, -M_PI);
    EXPECT_LT(angle, M_PI);
  }
  for (const double sigma : {e.std_range_offset_m(), e.std_range_gain(), e.std_azimuth_offset_rad(),
                             e.std_elevation_offset_rad(), e.std_time_offset_s()}) {
    EXPECT_FALSE(std::isnan(sigma));
    EXPECT_GE(sigma, 0.0);
  }
}

void expect_within_4_sigma(const v2::ChannelBiasEstimate& e, const json& truth) {
  EXPECT_NEAR(e.range_offset_m(), truth.at("range_offset_m").get<double>(),
              4.0 * e.std_range_offset_m());
  EXPECT_NEAR(e.range_gain(), truth.at("range_gain").get<double>(), 4.0 * e.std_range_gain());
  EXPECT_NEAR(e.azimuth_offset_rad(), truth.at("azimuth_offset_rad").get<double>(),
              4.0 * e.std_azimuth_offset_rad());
}

TEST(ServiceChannels, ACombinedRadarsPsrAndSsrChannelsComeOutApartOnDdsMetricsAndCat063) {
  ScratchDir dir;
  // The scenario seen by 2D radars (heights from Mode C, as
  // scenarios/three-radar-2d.yaml has them): the CAT048 of `radbias simulate
  // --asterix` carries no elevation.
  std::string scenario_2d = read_text(kScenario);
  int made_2d = 0;
  for (std::size_t at = scenario_2d.find("sigma_elevation_rad: 0.0087"); at != std::string::npos;
       at = scenario_2d.find("sigma_elevation_rad: 0.0087", at)) {
    scenario_2d.replace(at, std::strlen("sigma_elevation_rad: 0.0087"), "sigma_altitude_m: 25.0");
    ++made_2d;
  }
  ASSERT_EQ(made_2d, 3);
  const std::string scenario = dir.write("three-radar-channels-2d.yaml", scenario_2d);
  const CommandResult simulated = run_command(
      std::string(RADBIAS_CLI) + " simulate --scenario " + scenario + " --out " + dir.file("sim") +
      " --asterix " + dir.file("sim/capture.pcap") + " --time-origin 0");
  ASSERT_EQ(simulated.status, 0) << simulated.out;
  // The sites file the gateway reads says so for radar 2.
  ASSERT_NE(read_text(dir.file("sim/sites.yaml")).find("channels: separate"), std::string::npos);
  std::ifstream truth_file(dir.file("sim/truth.json"));
  const json truth = json::parse(truth_file);
  const json* truth_of_2 = nullptr;
  for (const json& radar : truth.at("radars")) {
    if (radar.at("id") == kSeparate) truth_of_2 = &radar;
  }
  ASSERT_NE(truth_of_2, nullptr);
  ASSERT_TRUE(truth_of_2->contains("psr"));

  auto receiver = asterix::UdpMulticastReceiver::open({kGroup, kCat063Port, "lo", ""});
  ASSERT_TRUE(receiver.ok()) << receiver.error();
  ChannelSubscriber subscriber;
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = service_test::start_service(
      dir, {.estimator_id = "channels-160",
            .domain_id = kDomain,
            .feed_silence_s = 3.0,
            .extra_yaml = "http: {port: " + std::to_string(kHttpPort) + "}\n"});
  ASSERT_TRUE(service->started());
  Process cat063("radbias-gateway cat063",
                 {kGateway, "--cat063-out", kGroup + ":" + std::to_string(kCat063Port) + "@lo",
                  "--cat063-sac", "25", "--cat063-sic", "160", "--domain", std::to_string(kDomain),
                  "--qos", kQos, "--participant-profile", kLoopback},
                 dir.file("cat063.log"));
  ASSERT_TRUE(cat063.started());
  auto gateway = std::make_unique<Process>(
      "radbias-gateway",
      std::vector<std::string>{kGateway, "--sites", dir.file("sim/sites.yaml"), "--domain",
                               std::to_string(kDomain), "--qos", kQos, "--participant-profile",
                               kLoopback, "--pcap", dir.file("sim/capture.pcap"), "--rate", "100",
                               "--linger-s", "0.5"},
      dir.file("gateway.log"));

  // The CAT063 records, as they come, while the feed runs and ends.
  std::vector<asterix::Cat063Message> records;
  const auto receive_for = [&](std::chrono::milliseconds span) {
    const auto end = std::chrono::steady_clock::now() + span;
    while (std::chrono::steady_clock::now() < end) {
      auto datagram = (*receiver)->receive(50);
      ASSERT_TRUE(datagram.ok()) << datagram.error();
      if (!*datagram) continue;
      asterix::DecodedRecords decoded;
      asterix::DecodeCounters counters;
      asterix::decode_blocks((*datagram)->payload, (*datagram)->arrival_utc_s, decoded, counters);
      EXPECT_EQ(counters.malformed_blocks() + counters.malformed_records(), 0u);
      for (const asterix::Cat063Message& m : decoded.cat063) records.push_back(m);
    }
  };
  const auto started = std::chrono::steady_clock::now();
  bool final = false;
  while (!final && std::chrono::steady_clock::now() - started < 40s) {
    receive_for(500ms);
    final = subscriber.wait_final(1ms);
  }
  ASSERT_TRUE(final) << gateway->describe() << service->describe();
  ASSERT_EQ(gateway->wait_exit(10s), 0) << gateway->describe();
  receive_for(1500ms);  // the final status goes out at once, any pending one within a second

  // Both channels of radar 2, each within 4 sigma of its own truth, and
  // apart from each other by far more.
  const auto channels = subscriber.channels();
  const v2::ChannelBiasEstimate& ssr = channels.at({kSeparate, 1}).back();
  const v2::ChannelBiasEstimate& psr = channels.at({kSeparate, 2}).back();
  {
    SCOPED_TRACE("ssr");
    expect_within_4_sigma(ssr, *truth_of_2);
  }
  {
    SCOPED_TRACE("psr");
    expect_within_4_sigma(psr, truth_of_2->at("psr"));
  }
  EXPECT_GT(std::abs(ssr.range_offset_m() - psr.range_offset_m()),
            10.0 * std::hypot(ssr.std_range_offset_m(), psr.std_range_offset_m()));
  std::printf(
      "radar 2 ssr: drb %.1f +- %.1f m (truth %.1f), da %.2f +- %.2f mrad (truth %.2f)\n"
      "radar 2 psr: drb %.1f +- %.1f m (truth %.1f), da %.2f +- %.2f mrad (truth %.2f)\n",
      ssr.range_offset_m(), ssr.std_range_offset_m(),
      truth_of_2->at("range_offset_m").get<double>(), 1e3 * ssr.azimuth_offset_rad(),
      1e3 * ssr.std_azimuth_offset_rad(), 1e3 * truth_of_2->at("azimuth_offset_rad").get<double>(),
      psr.range_offset_m(), psr.std_range_offset_m(),
      truth_of_2->at("psr").at("range_offset_m").get<double>(), 1e3 * psr.azimuth_offset_rad(),
      1e3 * psr.std_azimuth_offset_rad(),
      1e3 * truth_of_2->at("psr").at("azimuth_offset_rad").get<double>());
  // Only radar 2 is on the channels' topic; every sample is sane.
  std::size_t samples = 0;
  for (const auto& [key, seen] : channels) {
    EXPECT_EQ(key.first, kSeparate);
    EXPECT_TRUE(key.second == 1 || key.second == 2);
    for (const v2::ChannelBiasEstimate& e : seen) expect_sane(e);
    samples += seen.size();
  }
  EXPECT_GT(samples, 2u);
  // radbias/v2/biases: radar 2 as its SSR channel, the others as they are.
  const auto biases = subscriber.biases();
  for (const std::uint16_t id : {1, 2, 3}) {
    ASSERT_TRUE(biases.contains(id)) << id;
    for (const v2::BiasEstimate& e : biases.at(id)) expect_sane(e);
  }
  EXPECT_EQ(biases.at(kSeparate).back().range_offset_m(), ssr.range_offset_m());
  EXPECT_EQ(biases.at(kSeparate).back().azimuth_offset_rad(), ssr.azimuth_offset_rad());

  // /metrics: radar 2's series labelled by channel, radar 1's as ever;
  // /api/state: an entry per channel.
  httplib::Client http("127.0.0.1", kHttpPort);
  const auto metrics_response = http.Get("/metrics");
  ASSERT_TRUE(metrics_response);
  const Parsed metrics = parse(metrics_response->body);
  const auto metric_psr =
      sample(metrics, "radbias_range_offset_meters{radar=\"2\",channel=\"psr\"}");
  const auto metric_ssr =
      sample(metrics, "radbias_range_offset_meters{radar=\"2\",channel=\"ssr\"}");
  ASSERT_TRUE(metric_psr && metric_ssr) << metrics_response->body;
  EXPECT_NEAR(*metric_psr, psr.range_offset_m(), 1e-6);
  EXPECT_NEAR(*metric_ssr, ssr.range_offset_m(), 1e-6);
  EXPECT_TRUE(sample(metrics, "radbias_range_offset_meters{radar=\"1\"}").has_value());
  EXPECT_FALSE(sample(metrics, "radbias_range_offset_meters{radar=\"2\"}").has_value());
  const auto state_response = http.Get("/api/state");
  ASSERT_TRUE(state_response);
  const json state = json::parse(state_response->body);
  std::vector<std::string> entries;
  for (const json& radar : state.at("radars")) {
    entries.push_back(
        std::to_string(radar.at("radar_id").get<int>()) +
        (radar.contains("channel") ? " " + radar.at("channel").get<std::string>() : ""));
  }
  // Radar 2's PSR channel is after radar 3 when radbias/sites came before
  // radbias/v2/sites (the radar split), else beside its SSR channel.
  std::sort(entries.begin(), entries.end());
  EXPECT_EQ(entries, (std::vector<std::string>{"1", "2 psr", "2 ssr", "3"}));

  // CAT063: radar 2's last record carries both channels, to the LSB.
  const asterix::Cat063Message* last = nullptr;
  for (const asterix::Cat063Message& m : records) {
    if (m.sensor && m.sensor->radar_id() == kSeparate) last = &m;
    if (m.sensor && m.sensor->radar_id() == 1) {
      EXPECT_FALSE(m.psr_range.has_value());
    }
  }
  ASSERT_NE(last, nullptr) << cat063.output();
  ASSERT_TRUE(last->ssr_range && last->ssr_azimuth_bias_deg);
  ASSERT_TRUE(last->psr_range && last->psr_azimuth_bias_deg) << "no I063/090-091";
  EXPECT_NEAR(last->ssr_range->bias_nm * 1852.0, ssr.range_offset_m(), 0.5 * kNmLsbM + 1e-9);
  EXPECT_NEAR(last->ssr_range->gain, ssr.range_gain(), 0.5e-5 + 1e-15);
  EXPECT_NEAR(*last->ssr_azimuth_bias_deg * M_PI / 180.0, ssr.azimuth_offset_rad(),
              0.5 * kAngleLsbRad + 1e-15);
  EXPECT_NEAR(last->psr_range->bias_nm * 1852.0, psr.range_offset_m(), 0.5 * kNmLsbM + 1e-9);
  EXPECT_NEAR(last->psr_range->gain, psr.range_gain(), 0.5e-5 + 1e-15);
  EXPECT_NEAR(*last->psr_azimuth_bias_deg * M_PI / 180.0, psr.azimuth_offset_rad(),
              0.5 * kAngleLsbRad + 1e-15);
  EXPECT_EQ(service->terminate(10s), 0) << service->describe_exit() << "\n" << service->describe();
}

// The channels from the service's configuration (sites.file says `channels:
// separate`, nothing learned from DDS), fed by radbias-replay (radar 2's
// plots on radbias/v2/plot_batches with their detection), and through a
// restart: the snapshot holds radar 2 apart, so a restarted service whose
// sites file no longer says so keeps its two channels (a radar's channels
// stay separate) and publishes them at once from the file, which
// radbias-echo --channels prints. DDS domain 161.
TEST(ServiceChannels, ConfiguredChannelsGoThroughARestartOfTheService) {
  constexpr int kRestartDomain = 161;
  ScratchDir dir;
  const CommandResult simulated =
      run_command(std::string(RADBIAS_CLI) + " simulate --scenario " + kScenario + " --out " +
                  dir.file("sim") + " --time-origin 0");
  ASSERT_EQ(simulated.status, 0) << simulated.out;
  const std::string sites = read_text(dir.file("sim/sites.yaml"));
  const std::string separate = "    channels: separate\n";
  ASSERT_NE(sites.find(separate), std::string::npos);
  std::string combined = sites;
  combined.erase(combined.find(separate), separate.size());
  dir.write("combined-sites.yaml", combined);
  const auto config = [&](const std::string& sites_file) {
    return TestServiceConfig{.estimator_id = "channels-161",
                             .domain_id = kRestartDomain,
                             .feed_silence_s = 2.0,
                             .extra_yaml = "sites:\n  file: " + sites_file +
                                           "\n  learn_from_dds: false\n"
                                           "persistence:\n  file: state.snapshot\n"
                                           "  period_s: 0.5\n"};
  };

  ChannelSubscriber subscriber(kRestartDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = service_test::start_service(dir, config(dir.file("sim/sites.yaml")));
  ASSERT_TRUE(service->started());
  auto replay = start_replay(dir, kRestartDomain,
                             {"--plots", dir.file("sim/plots.csv"), "--sites",
                              dir.file("sim/sites.yaml"), "--rate", "max", "--linger-s", "0"});
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service->describe();
  ASSERT_TRUE(subscriber.wait_final(30s)) << service->describe();
  std::this_thread::sleep_for(1s);  // two snapshot periods: the file holds the final state
  const auto before = subscriber.channels();
  const v2::ChannelBiasEstimate ssr = before.at({kSeparate, 1}).back();
  const v2::ChannelBiasEstimate psr = before.at({kSeparate, 2}).back();
  ASSERT_EQ(service->terminate(10s), 0) << service->describe();

  // Restarted with a sites file that says nothing of channels, no plots.
  auto restarted = service_test::start_service(dir, config(dir.file("combined-sites.yaml")));
  ASSERT_TRUE(restarted->started());
  ChannelSubscriber late(kRestartDomain);
  ASSERT_TRUE(late.error().empty()) << late.error();
  ASSERT_TRUE(late.wait_final(20s)) << restarted->describe();
  const auto after = late.channels();
  EXPECT_EQ(after.at({kSeparate, 1}).back().range_offset_m(), ssr.range_offset_m());
  EXPECT_EQ(after.at({kSeparate, 2}).back().range_offset_m(), psr.range_offset_m());
  EXPECT_EQ(after.at({kSeparate, 2}).back().azimuth_offset_rad(), psr.azimuth_offset_rad());
  // radbias-echo --channels prints them, one JSON line a channel.
  Process echo("radbias-echo",
               {RADBIAS_ECHO, "--domain", std::to_string(kRestartDomain), "--qos", kQos,
                "--participant-profile", kLoopback, "--channels", "--json", "--biases-only",
                "--exit-after-s", "2"},
               dir.file("echo.log"));
  ASSERT_EQ(echo.wait_exit(10s), 0) << echo.describe();
  std::map<std::string, double> printed;
  std::istringstream lines(echo.output());
  for (std::string line; std::getline(lines, line);) {
    const json sample = json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!sample.is_object() || !sample.contains("channel")) continue;
    EXPECT_EQ(sample.at("topic"), "radbias/v2/channel_biases");
    EXPECT_EQ(sample.at("radar_id"), kSeparate);
    printed[sample.at("channel").get<std::string>()] = sample.at("range_offset_m").get<double>();
  }
  EXPECT_EQ(printed, (std::map<std::string, double>{{"psr", psr.range_offset_m()},
                                                    {"ssr", ssr.range_offset_m()}}))
      << echo.output();
  EXPECT_TRUE(restarted->running()) << restarted->describe();
  EXPECT_EQ(restarted->terminate(10s), 0) << restarted->describe();
}

}  // namespace
}  // namespace radbias
