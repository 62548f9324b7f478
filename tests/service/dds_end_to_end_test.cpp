// End to end over real Fast DDS on loopback (UDPv4 on 127.0.0.1): the test
// starts radbias-service, radbias-replay and radbias-echo as processes and
// subscribes (or publishes, as a foreign gateway) itself. Each test has its
// own DDS domain; every wait is bounded and says what it waited for.
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fcntl.h>
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../core/clocks_scenario.h"
#include "radbias/estimator.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_typesPubSubTypes.h"
#include "radbias/idl/wire.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/io/truth_json.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber, offline_estimate
const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";
// These tests judge the plumbing, not the estimator's statistics
// (tests/core/calibration_test.cpp does). Seed 3's single-pass WLS estimate
// lies within 1.3 reported sigma of the truth for every bias, on all its data
// and whichever of its first 300 s a late service misses. The scenario's own
// seed 1 puts radar 2's azimuth offset at -3.0 sigma on all data (WLS leaves
// azimuth about 1 % low, method.md section 7; over seeds 1-12 that z-score
// averages -0.75), which would make a 3-sigma check a coin toss.
const std::string kSeed = "3";
const std::string kSample = kSource + "/samples/paper-two-radar";

// The service for a test: loopback, its domain, fast solves.
std::unique_ptr<Process> start_service(const ScratchDir& dir, int domain_id,
                                       double feed_silence_s) {
  return service_test::start_service(dir, {.estimator_id = "e2e-" + std::to_string(domain_id),
                                           .domain_id = domain_id,
                                           .feed_silence_s = feed_silence_s});
}

bool both_final(const Subscriber& s) { return all_final(s, {1, 2}); }

std::vector<io::TruthEntry> scenario_truth() {
  const auto scenario = io::read_scenario_yaml(kScenario);
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  std::vector<io::TruthEntry> truth;
  for (const SimulatedRadar& radar : scenario->radars)
    truth.push_back({radar.radar.id, radar.bias});
  return truth;
}

// |estimate - truth| < 3 reported standard deviations, for drb, drg and da.
void expect_within_three_sigma(const BiasEstimate& e, const RadarBias& truth) {
  SCOPED_TRACE("radar " + std::to_string(e.radar_id()));
  EXPECT_GT(e.std_range_offset_m(), 0.0);
  EXPECT_LT(std::abs(e.range_offset_m() - truth.range_offset_m), 3.0 * e.std_range_offset_m())
      << e.range_offset_m() << " +- " << e.std_range_offset_m();
  EXPECT_LT(std::abs(e.range_gain() - truth.range_gain), 3.0 * e.std_range_gain())
      << e.range_gain() << " +- " << e.std_range_gain();
  EXPECT_LT(std::abs(e.azimuth_offset_rad() - truth.azimuth_offset_rad),
            3.0 * e.std_azimuth_offset_rad())
      << e.azimuth_offset_rad() << " +- " << e.std_azimuth_offset_rad();
}

void expect_same_as_offline(const BiasEstimate& e, const Estimate& offline) {
  SCOPED_TRACE("radar " + std::to_string(e.radar_id()));
  const RadarEstimate* match = nullptr;
  for (const RadarEstimate& r : offline.radars) {
    if (r.id == e.radar_id()) match = &r;
  }
  ASSERT_NE(match, nullptr);
  // Same plots, same likelihood: the service cuts each trajectory into
  // segments of 300 s where the offline solve fits one spline per track, which
  // moves the estimate by a few hundredths of a sigma (docs/online.md).
  EXPECT_NEAR(e.range_offset_m(), match->bias.range_offset_m, 0.1 * match->std.range_offset_m);
  EXPECT_NEAR(e.range_gain(), match->bias.range_gain, 0.1 * match->std.range_gain);
  EXPECT_NEAR(e.azimuth_offset_rad(), match->bias.azimuth_offset_rad,
              0.1 * match->std.azimuth_offset_rad);
  EXPECT_NEAR(e.std_range_offset_m(), match->std.range_offset_m, 0.03 * match->std.range_offset_m);
  // Two radars: every plot of a segment is an observation of both.
  EXPECT_NEAR(e.observations_used(), offline.plots_used, 0.02 * offline.plots_used);
}

TEST(DdsEndToEnd, APaperScenarioReplayedFastConvergesWithinThreeSigmaOfTheTruth) {
  constexpr int kDomain = 41;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = start_service(dir, kDomain, /*feed_silence_s=*/3.0);
  ASSERT_TRUE(service->started());
  Process echo("radbias-echo",
               {RADBIAS_ECHO, "--domain", std::to_string(kDomain), "--qos", kQos,
                "--participant-profile", kLoopback},
               dir.file("echo.log"));
  // 900 s of traffic at 300 times real time: 3 s, a solve every 0.1 s.
  auto replay = start_replay(dir, kDomain,
                             {"--scenario", kScenario, "--seed", kSeed, "--rate", "300", "--record",
                              dir.file("sent"), "--wait-readers", "1", "--linger-s", "0.5"});
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service->describe();

  // Converged: both radars VALID, then (the feed silent for 3 s) STALE with
  // the estimate of everything sent.
  ASSERT_TRUE(subscriber.wait_until(both_final, 20s))
      << subscriber.summary() << service->describe();
  const auto truth = scenario_truth();
  const Estimate offline =
      offline_estimate(dir.file("sent/sites.yaml"), dir.file("sent/plots.csv"));
  const History seen = subscriber.snapshot();
  for (const io::TruthEntry& t : truth) {
    const auto valid = last_with(seen, t.id, VALID);
    ASSERT_TRUE(valid.has_value()) << "radar " << t.id << " was never VALID\n"
                                   << subscriber.summary();
    expect_within_three_sigma(*valid, t.bias);
    const auto final_estimate = latest_of(seen, t.id);
    expect_within_three_sigma(*final_estimate, t.bias);
    expect_same_as_offline(*final_estimate, offline);
    // CONVERGING before VALID, never UNOBSERVABLE on this geometry.
    const auto& history = seen.at(t.id);
    const auto first_valid = std::find_if(history.begin(), history.end(),
                                          [](const auto& e) { return e.status() == VALID; });
    EXPECT_TRUE(std::any_of(history.begin(), first_valid,
                            [](const auto& e) { return e.status() == CONVERGING; }));
    for (const BiasEstimate& e : history) EXPECT_NE(e.status(), UNOBSERVABLE);
  }
  // Every plot arrived, none was rejected, none went missing.
  const std::uint64_t sent = offline.sync.plots;
  ASSERT_GT(sent, 3000u);
  ASSERT_TRUE(subscriber.wait_until(
      [sent](const Subscriber& s) {
        if (!s.status() || !s.status()->feed_silent()) return false;
        std::uint64_t missing = 0;
        for (const RadarFeed& feed : s.status()->radars()) missing += feed.plots_missing();
        return s.status()->plots_received() == sent && s.status()->plots_rejected() == 0 &&
               missing == 0 && s.status()->radars().size() == 2;
      },
      5s))
      << subscriber.summary();

  // radbias-echo printed the convergence for people; SIGTERM ends it cleanly.
  EXPECT_EQ(echo.terminate(5s), 0) << echo.describe();
  const std::string printed = echo.output();
  EXPECT_NE(printed.find("radar 1     VALID"), std::string::npos) << printed;
  EXPECT_NE(printed.find("radar 2     VALID"), std::string::npos) << printed;
  EXPECT_NE(printed.find("status e2e-41: plots " + std::to_string(sent) + ", rejected 0"),
            std::string::npos)
      << printed;

  // SIGTERM shuts the service down cleanly.
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
  EXPECT_NE(service->output().find("SIGTERM: shutting down"), std::string::npos);
}

// estimator.estimate_time on three radars whose clocks are off
// (scenarios/three-radar-clocks.yaml): radbias/v2/biases carries each
// radar's time offset against the mean of the three, within three sigma of
// the scenario's clocks, beside biases equal to radbias/biases's, which a
// subscriber built for today's types keeps receiving. radbias-echo --v2
// prints them.
TEST(DdsEndToEnd, TimeOffsetsReachSubscribersOnV2BesideTheUnchangedBiases) {
  constexpr int kDomain = 48;
  const std::vector<std::uint16_t> radars = {1, 2, 3};
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  Process service(
      "radbias-service",
      {RADBIAS_SERVICE, "--config",
       service_test::write_service_config(dir, {.estimator_id = "e2e-48",
                                                .domain_id = kDomain,
                                                .feed_silence_s = 3.0,
                                                .estimator_yaml = "  estimate_time: true\n"})},
      dir.file("service.log"));
  ASSERT_TRUE(service.started());
  Process echo("radbias-echo",
               {RADBIAS_ECHO, "--domain", std::to_string(kDomain), "--qos", kQos,
                "--participant-profile", kLoopback, "--v2", "--json", "--biases-only"},
               dir.file("echo.log"));
  // 1200 s of traffic at 300 times real time; seed 6 as TimeOffset's
  // TheServicesEstimatorFindsTheClocksAsOfflineMlDoes (tests/core).
  auto replay =
      start_replay(dir, kDomain,
                   {"--scenario", kSource + "/scenarios/three-radar-clocks.yaml", "--seed", "6",
                    "--rate", "300", "--wait-readers", "1", "--linger-s", "0.5"});
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service.describe();
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        return all_final(s, {1, 2, 3});
      },
      30s))
      << subscriber.summary() << service.describe();
  // The echo has had the last estimates when the subscriber has: give the
  // samples a moment in flight, then end it.
  std::this_thread::sleep_for(1s);
  ASSERT_EQ(echo.terminate(5s), 0) << echo.describe();
  std::map<std::uint16_t, nlohmann::json> last_v2;
  std::istringstream lines(echo.output());
  for (std::string line; std::getline(lines, line);) {
    if (line.empty() || line.front() != '{') continue;
    const nlohmann::json sample = nlohmann::json::parse(line);
    EXPECT_EQ(sample.at("topic"), "radbias/v2/biases");
    last_v2[sample.at("radar_id").get<std::uint16_t>()] = sample;
  }
  const auto scenario = io::read_scenario_yaml(kSource + "/scenarios/three-radar-clocks.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const std::vector<double> truth = testing::true_offsets_about_mean(*scenario);
  ASSERT_EQ(truth.size(), radars.size());
  const History seen = subscriber.snapshot();
  double sum = 0.0;
  for (std::size_t i = 0; i < radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(radars[i]));
    ASSERT_EQ(last_v2.count(radars[i]), 1u) << echo.output();
    const nlohmann::json& v2 = last_v2.at(radars[i]);
    const auto v1 = latest_of(seen, radars[i]);
    ASSERT_TRUE(v1.has_value());
    // One estimate on two topics.
    EXPECT_EQ(v2.at("status"), "STALE");
    EXPECT_EQ(v2.at("range_offset_m").get<double>(), v1->range_offset_m());
    EXPECT_EQ(v2.at("range_gain").get<double>(), v1->range_gain());
    EXPECT_EQ(v2.at("azimuth_offset_rad").get<double>(), v1->azimuth_offset_rad());
    EXPECT_EQ(v2.at("std_range_offset_m").get<double>(), v1->std_range_offset_m());
    EXPECT_EQ(v2.at("observations_used").get<std::uint32_t>(), v1->observations_used());
    // The clock, against the mean of the solved radars.
    EXPECT_EQ(v2.at("time_reference"), "mean");
    const double dt = v2.at("time_offset_s").get<double>();
    const double sigma = v2.at("std_time_offset_s").get<double>();
    EXPECT_GT(sigma, 0.0);
    EXPECT_LT(sigma, 0.05);
    EXPECT_NEAR(dt, truth[i], 3.0 * sigma);
    sum += dt;
  }
  EXPECT_NEAR(sum, 0.0, 1e-9);
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

// Plots in batches (radbias/plot_batches) at full speed, into a service whose
// hand-over queue holds only two batches: the batches wait for room (the
// KEEP_ALL writer waits in write()) instead of being dropped, and the service
// ends on the offline estimate of every plot sent. With the queue's ordinary
// drop-when-full, a replay at full speed loses plots here (queue full).
TEST(DdsEndToEnd, BatchesAtFullSpeedIntoASmallQueueWaitAndLoseNothing) {
  constexpr int kDomain = 47;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  Process service(
      "radbias-service",
      {RADBIAS_SERVICE, "--config",
       service_test::write_service_config(dir, {.estimator_id = "e2e-" + std::to_string(kDomain),
                                                .domain_id = kDomain,
                                                .feed_silence_s = 3.0,
                                                .extra_yaml = "max_queued_samples: 256\n"})},
      dir.file("service.log"));
  ASSERT_TRUE(service.started());
  auto replay =
      start_replay(dir, kDomain,
                   {"--scenario", kScenario, "--seed", kSeed, "--rate", "max", "--batch", "128",
                    "--record", dir.file("sent"), "--wait-readers", "1", "--linger-s", "0.5"});
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service.describe();
  EXPECT_NE(replay->output().find("batches of up to 128 on radbias/plot_batches"),
            std::string::npos)
      << replay->output();

  ASSERT_TRUE(subscriber.wait_until(both_final, 20s)) << subscriber.summary() << service.describe();
  const Estimate offline =
      offline_estimate(dir.file("sent/sites.yaml"), dir.file("sent/plots.csv"));
  const std::uint64_t sent = offline.sync.plots;
  ASSERT_GT(sent, 3000u);
  ASSERT_TRUE(subscriber.wait_until(
      [sent](const Subscriber& s) {
        if (!s.status() || !s.status()->feed_silent()) return false;
        std::uint64_t missing = 0, processed = 0;
        for (const RadarFeed& feed : s.status()->radars()) {
          missing += feed.plots_missing() + feed.sequence_repeats();
          processed += feed.plots_received();
        }
        return s.status()->plots_received() == sent && processed == sent &&
               s.status()->plots_rejected() == 0 && missing == 0;
      },
      5s))
      << subscriber.summary();
  for (const std::uint16_t radar : {1, 2}) {
    const auto final_estimate = subscriber.latest(radar);
    ASSERT_TRUE(final_estimate.has_value());
    expect_same_as_offline(*final_estimate, offline);
  }
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

TEST(DdsEndToEnd, ALateSubscriberGetsTheCurrentEstimateAtOnce) {
  constexpr int kDomain = 42;
  ScratchDir dir;
  Subscriber first(kDomain);
  ASSERT_TRUE(first.error().empty()) << first.error();
  // A long silence: the estimates stay VALID while the late subscriber joins.
  auto service = start_service(dir, kDomain, /*feed_silence_s=*/120.0);
  auto replay = start_replay(
      dir, kDomain, {"--scenario", kScenario, "--seed", kSeed, "--rate", "max", "--linger-s", "0"});
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service->describe();
  // The last solve of the replay (its plots end at 900 s; solves every 30 s).
  ASSERT_TRUE(first.wait_until(
      [](const Subscriber& s) {
        const auto one = s.latest(1);
        const auto two = s.latest(2);
        return one && two && one->status() == VALID && two->status() == VALID &&
               one->time_ns() > 840'000'000'000 && two->time_ns() > 840'000'000'000;
      },
      20s))
      << first.summary() << service->describe();
  std::this_thread::sleep_for(500ms);  // nothing more is coming: the feed ended
  const auto seen = first.snapshot();

  const Clock::time_point joined = Clock::now();
  Subscriber late(kDomain);
  ASSERT_TRUE(late.error().empty()) << late.error();
  ASSERT_TRUE(late.wait_until(
      [](const Subscriber& s) { return s.latest(1).has_value() && s.latest(2).has_value(); }, 5s))
      << "a late subscriber got no estimate within 5 s\n"
      << late.summary();
  const double waited_s = std::chrono::duration<double>(Clock::now() - joined).count();
  RecordProperty("late_subscriber_wait_ms", static_cast<int>(1000 * waited_s));
  for (const std::uint16_t radar : {1, 2}) {
    const auto late_sample = late.snapshot()[radar];
    ASSERT_EQ(late_sample.size(), 1u) << "transient-local keep-last 1: one sample per radar";
    EXPECT_EQ(late_sample.front(), seen.at(radar).back());
    EXPECT_EQ(late_sample.front().status(), VALID);
  }
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

TEST(DdsEndToEnd, AServiceStartedAfterTheReplayBeganStillConverges) {
  constexpr int kDomain = 43;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  // 900 s at 100 times real time: 9 s; the service joins after 2 s.
  auto replay = start_replay(dir, kDomain,
                             {"--scenario", kScenario, "--seed", kSeed, "--rate", "100",
                              "--wait-readers", "0", "--linger-s", "0.5"});
  std::this_thread::sleep_for(2s);
  ASSERT_TRUE(replay->running()) << replay->describe();
  auto service = start_service(dir, kDomain, /*feed_silence_s=*/3.0);
  ASSERT_EQ(replay->wait_exit(40s), 0) << replay->describe() << service->describe();
  ASSERT_TRUE(subscriber.wait_until(both_final, 20s))
      << subscriber.summary() << service->describe();
  const History seen = subscriber.snapshot();
  for (const io::TruthEntry& t : scenario_truth()) {
    const auto valid = last_with(seen, t.id, VALID);
    ASSERT_TRUE(valid.has_value()) << "radar " << t.id << " was never VALID\n"
                                   << subscriber.summary() << service->describe();
    expect_within_three_sigma(*valid, t.bias);
  }
  // It missed the start of the traffic (plots are volatile) but learned the
  // sites, which are transient-local.
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        return s.status() && s.status()->feed_silent() && s.status()->plots_received() > 1000 &&
               s.status()->plots_received() < 3300;
      },
      5s))
      << subscriber.summary();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

// Another team's gateway: its own participant and QoS set in code (not our
// XML), one writer per radar, and real UTC epoch times. The service serves
// it exactly like our replay: after the feed ends it holds the offline
// estimate of the same plots.
TEST(DdsEndToEnd, AForeignGatewayWithItsOwnQosAndEpochTimesIsServedLikeOurTools) {
  constexpr int kDomain = 44;
  // 2024-05-01T12:00:00Z: a multiple of the 120 s cluster buckets after
  // midnight, so the service's clusters are the offline ones.
  constexpr std::int64_t kStartNs = 1'714'564'800'000'000'000;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto service = start_service(dir, kDomain, /*feed_silence_s=*/3.0);

  auto radars = io::read_sites_yaml(kSample + "/sites.yaml");
  ASSERT_TRUE(radars.ok()) << radars.error();
  auto plots = io::read_plots_csv(kSample + "/plots.csv", *radars);
  ASSERT_TRUE(plots.ok()) << plots.error();

  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos participant_qos;
  participant_qos.name("foreign gateway");
  auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
  udp->interfaceWhiteList.emplace_back("127.0.0.1");
  participant_qos.transport().user_transports.push_back(udp);
  participant_qos.transport().use_builtin_transports = false;
  eprosima::fastrtps::rtps::Locator_t localhost;
  eprosima::fastrtps::rtps::IPLocator::setIPv4(localhost, 127, 0, 0, 1);
  participant_qos.wire_protocol().builtin.initialPeersList.push_back(localhost);
  dds::DomainParticipant* participant = factory->create_participant(kDomain, participant_qos);
  ASSERT_NE(participant, nullptr);
  dds::TypeSupport site_type(new RadarSitePubSubType());
  dds::TypeSupport plot_type(new RadarPlotPubSubType());
  site_type.register_type(participant);
  plot_type.register_type(participant);
  dds::Topic* site_topic =
      participant->create_topic("radbias/sites", site_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Topic* plot_topic =
      participant->create_topic("radbias/plots", plot_type.get_type_name(), dds::TOPIC_QOS_DEFAULT);
  dds::Publisher* publisher = participant->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  dds::DataWriterQos site_qos = dds::DATAWRITER_QOS_DEFAULT;
  site_qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  site_qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  site_qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  site_qos.history().depth = 1;
  dds::DataWriterQos plot_qos = dds::DATAWRITER_QOS_DEFAULT;
  plot_qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  plot_qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  plot_qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  plot_qos.history().depth = 400;
  plot_qos.reliable_writer_qos().times.heartbeatPeriod =
      eprosima::fastrtps::Duration_t(0, 50'000'000);
  std::map<std::uint16_t, dds::DataWriter*> plot_writers;  // one gateway writer per radar
  dds::DataWriter* site_writer = publisher->create_datawriter(site_topic, site_qos);
  ASSERT_NE(site_writer, nullptr);
  for (const Radar& radar : *radars) {
    RadarSite site = wire::site_from_radar(radar);
    ASSERT_TRUE(site_writer->write(&site));
    plot_writers[radar.id] = publisher->create_datawriter(plot_topic, plot_qos);
    ASSERT_NE(plot_writers[radar.id], nullptr);
  }
  // A careful gateway: its sites are delivered before its first plot.
  const Clock::time_point deadline = Clock::now() + 15s;
  std::vector<dds::DataWriter*> writers = {site_writer};
  for (const auto& [id, writer] : plot_writers) writers.push_back(writer);
  for (dds::DataWriter* writer : writers) {
    while (bus::matched_readers(writer) < 1 && Clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);
    }
    ASSERT_GE(bus::matched_readers(writer), 1) << "the service never matched a gateway writer\n"
                                               << service->describe();
  }
  site_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  std::map<std::uint16_t, std::uint64_t> sequence;
  int written = 0;
  for (const Plot& plot : *plots) {
    const std::int64_t time_ns = kStartNs + *wire::file_seconds_to_ns(plot.time_s);
    RadarPlot sample = wire::plot_to_wire(plot, ++sequence[plot.radar_id], time_ns);
    ASSERT_TRUE(plot_writers[plot.radar_id]->write(&sample));
    if (++written % 150 == 0) {
      for (const auto& [id, writer] : plot_writers) {
        writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
      }
    }
  }
  for (const auto& [id, writer] : plot_writers) {
    writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  }

  ASSERT_TRUE(subscriber.wait_until(both_final, 20s))
      << subscriber.summary() << service->describe();
  const Estimate offline = offline_estimate(kSample + "/sites.yaml", kSample + "/plots.csv");
  const History seen = subscriber.snapshot();
  for (const std::uint16_t radar : {1, 2}) {
    const auto final_estimate = latest_of(seen, radar);
    expect_same_as_offline(*final_estimate, offline);
    // Times on the wire are the gateway's: the newest observation near 12:15 UTC.
    EXPECT_GT(final_estimate->time_ns(), kStartNs + 890'000'000'000);
    EXPECT_LT(final_estimate->time_ns(), kStartNs + 900'000'000'000);
  }
  ASSERT_TRUE(subscriber.wait_until(
      [](const Subscriber& s) {
        return s.status() && s.status()->plots_received() == 3583 && s.status()->feed_silent();
      },
      5s))
      << subscriber.summary();
  participant->delete_contained_entities();
  factory->delete_participant(participant);
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
  const std::string log = service->output();
  EXPECT_NE(log.find("measurement epoch 1714521600000000000 ns"), std::string::npos) << log;
  EXPECT_EQ(log.find("plot rejected"), std::string::npos) << log;
}

}  // namespace
}  // namespace radbias
