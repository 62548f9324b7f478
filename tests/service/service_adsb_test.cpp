// ADS-B in the live service over real Fast DDS on loopback: the 2D network
// of scenarios/three-radar-2d-adsb.yaml (every radar's clock 0.5 s late, a
// faulty transponder), simulated as ASTERIX with its CAT021 (radbias
// simulate --asterix), sent by radbias-gateway --pcap on radbias/plots,
// radbias/sites and radbias/adsb into radbias-service with
// estimator.estimate_time. Against ADS-B the clocks are absolute: the final
// radbias/v2/biases samples find +0.5 s on every radar (time_reference
// "adsb"), every sample published is sane, the faulty address is refused
// (/metrics and the live view), and the offsets and sigmas are offline ml's
// (radbias estimate on the same capture), which the test prints: the figure
// of docs/online.md, "ADS-B". And the same plots and ADS-B reports from
// another vendor's gateway (Cyclone DDS, tests/interop/cyclone_gateway.c):
// every report arrives and the clocks come out absolute as well.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "prometheus_text.h"
#include "radbias/io/scenario_yaml.h"
#include "service_test_support.h"
#ifdef RADBIAS_CYCLONE_GATEWAY
#include "cyclone_loopback.h"
#endif
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber
using nlohmann::json;
using radbias::testing::CommandResult;
using radbias::testing::run_command;

const std::string kScenario = kSource + "/scenarios/three-radar-2d-adsb.yaml";
const std::string kGateway = RADBIAS_GATEWAY;
constexpr std::uint16_t kRadars[] = {1, 2, 3};
constexpr std::uint32_t kFaulty = 205;
constexpr double kClockLateS = 0.5;

// Every radbias/v2/biases sample, per radar, in arrival order.
class V2Subscriber {
 public:
  explicit V2Subscriber(int domain_id) : listener_(this) {
    bus::BusOptions options = loopback_options(domain_id, "adsb v2 subscriber");
    auto joined = bus::Bus::join(options);
    if (!joined) {
      error_ = joined.error();
      return;
    }
    bus_ = std::move(joined.value());
    if (!bus_->create_reader(bus::Topic::kBiasesV2, &listener_)) error_ = "no v2 reader";
  }
  ~V2Subscriber() { bus_.reset(); }
  const std::string& error() const { return error_; }

  // Until every radar's latest sample is STALE with a solution: the feed
  // ended and the last solve is in.
  bool wait_final(std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [this] {
      for (const std::uint16_t radar : kRadars) {
        const auto it = history_.find(radar);
        if (it == history_.end() || it->second.empty()) return false;
        const v2::BiasEstimate& e = it->second.back();
        if (e.status() != STALE || e.observations_used() == 0) return false;
      }
      return true;
    });
  }
  std::map<std::uint16_t, std::vector<v2::BiasEstimate>> history() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return history_;
  }

 private:
  class Listener : public dds::DataReaderListener {
   public:
    explicit Listener(V2Subscriber* owner) : owner_(owner) {}
    void on_data_available(dds::DataReader* reader) override {
      bus::take_in_writer_order<v2::BiasEstimate>(reader, [this](v2::BiasEstimate&& e) {
        {
          const std::lock_guard<std::mutex> lock(owner_->mutex_);
          owner_->history_[e.radar_id()].push_back(std::move(e));
        }
        owner_->changed_.notify_all();
      });
    }

   private:
    V2Subscriber* owner_;
  };

  Listener listener_;
  std::unique_ptr<bus::Bus> bus_;
  std::string error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::map<std::uint16_t, std::vector<v2::BiasEstimate>> history_;
};

std::size_t data_rows(const std::string& csv_path) {
  std::ifstream csv(csv_path);
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) ++rows;
  return rows > 0 ? rows - 1 : 0;
}

// What every published sample must be, whatever its status: within the
// plausibility limits (docs/interfaces.md section 1), finite, its sigmas
// positive or +inf (no solution), and its clock said against "mean" or
// "adsb".
void expect_sane(const v2::BiasEstimate& e) {
  EXPECT_TRUE(std::isfinite(e.range_offset_m()) && std::abs(e.range_offset_m()) <= 10000.0);
  EXPECT_TRUE(std::isfinite(e.range_gain()) && std::abs(e.range_gain()) <= 0.02);
  EXPECT_TRUE(std::isfinite(e.azimuth_offset_rad()) && std::abs(e.azimuth_offset_rad()) <= 0.1);
  EXPECT_TRUE(std::isfinite(e.time_offset_s()) && std::abs(e.time_offset_s()) <= 10.0);
  for (const double sigma : {e.std_range_offset_m(), e.std_range_gain(), e.std_azimuth_offset_rad(),
                             e.std_time_offset_s()}) {
    EXPECT_FALSE(std::isnan(sigma));
    EXPECT_GE(sigma, 0.0);
  }
  const std::string reference = e.time_reference().to_string();
  EXPECT_TRUE(reference == "mean" || reference == "adsb") << reference;
}

// A radar's final estimate against the truth of the scenario: the clock
// absolute (against ADS-B) and every component within 3 sigma.
void expect_final_holds_truth(const v2::BiasEstimate& e, const RadarBias& truth) {
  EXPECT_EQ(e.time_reference().to_string(), "adsb");
  ASSERT_EQ(truth.time_offset_s, kClockLateS);
  EXPECT_GT(e.std_time_offset_s(), 0.0);
  EXPECT_LT(e.std_time_offset_s(), 0.05);
  EXPECT_NEAR(e.time_offset_s(), kClockLateS, 3.0 * e.std_time_offset_s());
  EXPECT_NEAR(e.range_offset_m(), truth.range_offset_m, 3.0 * e.std_range_offset_m());
  EXPECT_NEAR(e.range_gain(), truth.range_gain, 3.0 * e.std_range_gain());
  EXPECT_NEAR(e.azimuth_offset_rad(), truth.azimuth_offset_rad, 3.0 * e.std_azimuth_offset_rad());
}

// The service's ADS-B metrics, on its http port, once its last solve used
// ADS-B (the last status may trail the final estimate by its period).
Parsed adsb_metrics(int port) {
  httplib::Client http("127.0.0.1", port);
  auto metrics_of = [&http] {
    const auto got = http.Get("/metrics");
    return got ? parse(got->body) : Parsed{};
  };
  Parsed metrics = metrics_of();
  for (int i = 0; i < 20 && sample(metrics, "radbias_adsb_used").value_or(0.0) == 0.0; ++i) {
    std::this_thread::sleep_for(250ms);
    metrics = metrics_of();
  }
  return metrics;
}

TEST(ServiceAdsb, A2dCaptureWithLateClocksAndCat021GivesAbsoluteOffsetsAndRefusesTheFault) {
  constexpr int kDomain = 110;
  ScratchDir dir;
  const CommandResult simulated = run_command(
      std::string(RADBIAS_CLI) + " simulate --scenario " + kScenario + " --out " + dir.file("sim") +
      " --asterix " + dir.file("sim/capture.pcap") + " --time-origin 0");
  ASSERT_EQ(simulated.status, 0) << simulated.out;
  const std::size_t plots = data_rows(dir.file("sim/plots.csv"));
  const std::size_t reports = data_rows(dir.file("sim/adsb.csv"));
  ASSERT_GT(plots, 3000u);
  ASSERT_GT(reports, 3000u);

  V2Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  const int port = free_port();
  auto service = service_test::start_service(
      dir, {.estimator_id = "adsb-110",
            .domain_id = kDomain,
            .feed_silence_s = 3.0,
            .extra_yaml = "http: {port: " + std::to_string(port) + "}\n",
            .estimator_yaml = "  estimate_time: true\n"});
  ASSERT_TRUE(service->started());
  auto gateway = std::make_unique<Process>(
      "radbias-gateway",
      std::vector<std::string>{kGateway, "--sites", dir.file("sim/sites.yaml"), "--domain",
                               std::to_string(kDomain), "--qos", kQos, "--participant-profile",
                               kLoopback, "--pcap", dir.file("sim/capture.pcap"), "--rate", "max",
                               "--linger-s", "0.5"},
      dir.file("gateway.log"));
  ASSERT_EQ(gateway->wait_exit(60s), 0) << gateway->describe() << service->describe();
  const std::string said = gateway->output();
  EXPECT_NE(said.find(std::to_string(reports) + " ADS-B reports"), std::string::npos) << said;
  ASSERT_TRUE(subscriber.wait_final(30s)) << service->describe();

  // The service's own account, on the http port.
  const Parsed metrics = adsb_metrics(port);
  // The gateway's radbias/adsb writer keeps every report until it is
  // acknowledged (KEEP_ALL, deploy/radbias-qos.xml): at --rate max it waits
  // for the service instead of overwriting, so every report arrives (with a
  // keep-last writer a third were lost here). Every one is held, none
  // rejected.
  const double received = sample(metrics, "radbias_adsb_received_total").value_or(0.0);
  std::printf("ADS-B: %zu reports in the capture, %.0f received, %.0f used in the last solve\n",
              reports, received, sample(metrics, "radbias_adsb_used").value_or(0.0));
  EXPECT_EQ(received, static_cast<double>(reports));
  EXPECT_EQ(sample(metrics, "radbias_adsb_accepted_total"), received);
  for (const auto& [key, value] : metrics.samples) {
    if (key.rfind("radbias_adsb_rejected_total", 0) == 0) {
      EXPECT_EQ(value, 0.0) << key;
    }
  }
  EXPECT_GT(sample(metrics, "radbias_adsb_used").value_or(0.0), 0.6 * received);
  EXPECT_EQ(sample(metrics, "radbias_adsb_addresses_rejected"), 1.0);
  EXPECT_EQ(
      sample(metrics, "radbias_adsb_address_rejected{address=\"" + std::to_string(kFaulty) + "\"}"),
      1.0);
  httplib::Client http("127.0.0.1", port);
  const auto state_response = http.Get("/api/state");
  ASSERT_TRUE(state_response);
  const json state = json::parse(state_response->body);
  EXPECT_EQ(state.at("time_reference"), "adsb");
  EXPECT_EQ(state.at("adsb").at("addresses_rejected"), json::array({kFaulty}));
  EXPECT_EQ(state.at("adsb").at("received").get<double>(), received);

  // The same capture offline: radbias estimate takes its CAT021 too.
  const CommandResult offline_run =
      run_command(std::string(RADBIAS_CLI) + " estimate --sites " + dir.file("sim/sites.yaml") +
                      " --plots " + dir.file("sim/capture.pcap") + " --time-offset",
                  radbias::testing::Stderr::kDiscarded);
  ASSERT_EQ(offline_run.status, 0) << offline_run.out;
  const json offline = json::parse(offline_run.out);
  EXPECT_EQ(offline.at("time_reference"), "adsb");
  EXPECT_EQ(offline.at("adsb").at("addresses_rejected"), json::array({kFaulty}));

  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const auto history = subscriber.history();
  std::size_t samples = 0;
  std::printf(
      "radar  service dt +- sigma (s)   offline dt +- sigma (s)   service/offline sigma: dt  "
      "drb   drg   da   (truth dt %.1f s)\n",
      kClockLateS);
  for (std::size_t i = 0; i < std::size(kRadars); ++i) {
    const std::uint16_t id = kRadars[i];
    SCOPED_TRACE("radar " + std::to_string(id));
    const auto& seen = history.at(id);
    for (const v2::BiasEstimate& e : seen) expect_sane(e);
    samples += seen.size();
    const v2::BiasEstimate& e = seen.back();
    expect_final_holds_truth(e, scenario->radars[i].bias);
    const json& o = offline.at("radars").at(i);
    ASSERT_EQ(o.at("id"), id);
    const double ratios[] = {
        e.std_time_offset_s() / o.at("std_time_offset_s").get<double>(),
        e.std_range_offset_m() / o.at("std_range_offset_m").get<double>(),
        e.std_range_gain() / o.at("std_range_gain").get<double>(),
        e.std_azimuth_offset_rad() / o.at("std_azimuth_offset_rad").get<double>()};
    std::printf("%5u  %.4f +- %.4f          %.4f +- %.4f           %.3f %.3f %.3f %.3f\n",
                static_cast<unsigned>(id), e.time_offset_s(), e.std_time_offset_s(),
                o.at("time_offset_s").get<double>(), o.at("std_time_offset_s").get<double>(),
                ratios[0], ratios[1], ratios[2], ratios[3]);
    // The sigmas shrink as offline: the service's are offline ml's.
    for (const double ratio : ratios) {
      EXPECT_GT(ratio, 0.9);
      EXPECT_LT(ratio, 1.1);
    }
    EXPECT_NEAR(e.time_offset_s(), o.at("time_offset_s").get<double>(),
                0.5 * o.at("std_time_offset_s").get<double>());
  }
  std::printf("%zu samples on radbias/v2/biases, every one sane\n", samples);
  EXPECT_EQ(service->terminate(10s), 0) << service->describe_exit() << "\n" << service->describe();
}

#ifdef RADBIAS_CYCLONE_GATEWAY
// The plots CSV and ADS-B CSV of the same scenario from a Cyclone DDS
// gateway (KEEP_ALL writers: nothing may be lost), each report sent before
// the first plot of a later time, at 2000 plots/s of wall clock.
TEST(ServiceAdsb, ACycloneGatewaysPlotsAndReportsGiveAbsoluteOffsetsAndLoseNoReport) {
  constexpr int kDomain = 144;
  ScratchDir dir;
  const CommandResult simulated = run_command(std::string(RADBIAS_CLI) + " simulate --scenario " +
                                              kScenario + " --out " + dir.file("sim"));
  ASSERT_EQ(simulated.status, 0) << simulated.out;
  const std::size_t plots = data_rows(dir.file("sim/plots.csv"));
  const std::size_t reports = data_rows(dir.file("sim/adsb.csv"));
  ASSERT_GT(reports, 3000u);

  V2Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  const int port = free_port();
  auto service = service_test::start_service(
      dir, {.estimator_id = "adsb-144",
            .domain_id = kDomain,
            .feed_silence_s = 3.0,
            .extra_yaml = "http: {port: " + std::to_string(port) + "}\n",
            .estimator_yaml = "  estimate_time: true\n"});
  ASSERT_TRUE(service->started());
  ::setenv("CYCLONEDDS_URI", kCycloneLoopback, 1);
  Process gateway(
      "cyclone gateway",
      {RADBIAS_CYCLONE_GATEWAY, "--domain", std::to_string(kDomain), "--sites",
       write_sites_text(dir, dir.file("sim/sites.yaml")), "--plots", dir.file("sim/plots.csv"),
       "--adsb", dir.file("sim/adsb.csv"), "--rate", "2000", "--linger-s", "0.5"},
      dir.file("gateway.log"));
  ASSERT_EQ(gateway.wait_exit(60s), 0) << gateway.describe() << service->describe();
  const std::string said = gateway.output();
  EXPECT_NE(said.find("sent " + std::to_string(plots) + " plots"), std::string::npos) << said;
  EXPECT_NE(said.find(std::to_string(reports) + " ADS-B reports"), std::string::npos) << said;
  ASSERT_TRUE(subscriber.wait_final(30s)) << service->describe();

  const Parsed metrics = adsb_metrics(port);
  EXPECT_EQ(sample(metrics, "radbias_adsb_received_total"), static_cast<double>(reports));
  EXPECT_EQ(sample(metrics, "radbias_adsb_accepted_total"), static_cast<double>(reports));
  EXPECT_EQ(
      sample(metrics, "radbias_adsb_address_rejected{address=\"" + std::to_string(kFaulty) + "\"}"),
      1.0);
  EXPECT_EQ(sample(metrics, "radbias_adsb_addresses_rejected"), 1.0);

  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const auto history = subscriber.history();
  std::size_t samples = 0;
  for (std::size_t i = 0; i < std::size(kRadars); ++i) {
    SCOPED_TRACE("radar " + std::to_string(kRadars[i]));
    const auto& seen = history.at(kRadars[i]);
    for (const v2::BiasEstimate& e : seen) expect_sane(e);
    samples += seen.size();
    expect_final_holds_truth(seen.back(), scenario->radars[i].bias);
    std::printf("radar %u: dt %.4f +- %.4f s\n", static_cast<unsigned>(kRadars[i]),
                seen.back().time_offset_s(), seen.back().std_time_offset_s());
  }
  std::printf(
      "Cyclone: %zu plots and %zu ADS-B reports, all received; %zu samples, every one sane\n",
      plots, reports, samples);
  EXPECT_EQ(service->terminate(10s), 0) << service->describe_exit() << "\n" << service->describe();
}
#endif

}  // namespace
}  // namespace radbias
