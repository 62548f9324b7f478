// Bad input through real DDS to radbias-service (service/README.md,
// "Validation"): a gateway in this process writes good and bad plots and a bad
// site; the service counts each rejection per reason and per radar in
// radbias/status, keeps its epoch from the first plausible plot, follows a
// restarted sequence count, logs with a rate limit, and keeps running.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <thread>
#include <vector>

#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber
const std::string kSample = kSource + "/samples/paper-two-radar";

std::uint64_t count_of(const RadarFeed& feed, const std::string& reason) {
  for (const RejectionCount& r : feed.rejections()) {
    if (r.reason() == reason) return r.count();
  }
  return 0;
}

std::uint64_t count_of(const EstimatorStatus& status, const std::string& reason) {
  for (const RejectionCount& r : status.rejections()) {
    if (r.reason() == reason) return r.count();
  }
  return 0;
}

const RadarFeed* feed_of(const EstimatorStatus& status, std::uint16_t radar_id) {
  for (const RadarFeed& feed : status.radars()) {
    if (feed.radar_id() == radar_id) return &feed;
  }
  return nullptr;
}

int count_lines(const std::string& text, const std::string& needle) {
  int count = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos;
       at = text.find(needle, at + 1)) {
    ++count;
  }
  return count;
}

TEST(ServiceValidation, BadPlotsAndSitesAreCountedPerReasonAndRadarAndTheServiceGoesOn) {
  constexpr int kDomain = 45;
  // 2024-05-01T12:00:00Z: recorded traffic, long past the service's clock.
  constexpr std::int64_t kStartNs = 1'714'564'800'000'000'000;
  constexpr std::int64_t kEpochNs = 1'714'521'600'000'000'000;  // its midnight UTC
  constexpr int kUnknown = 50;
  ScratchDir dir;
  const std::string config = dir.file("service.yaml");
  std::ofstream(config) << "estimator_id: validation-" << kDomain << "\n"
                        << "domain_id: " << kDomain << "\n"
                        << "qos_file: " << kQos << "\n"
                        << "participant_profile: " << kLoopback << "\n"
                        << "log_level: info\n"
                        << "log_interval_s: 600\n"
                        << "sites:\n  file: " << kSample
                        << "/sites.yaml\n"
                        // Radar 77's plots are rejected at once, not held
                        // for a site (service/README.md, "Sites").
                        << "estimator:\n  solve_period_s: 30\n  pending_site_s: 0\n"
                        << "feed_silence_s: 30\n"
                        << "status_period_s: 0.2\n";
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  Process service("radbias-service", {RADBIAS_SERVICE, "--config", config},
                  dir.file("service.log"));
  ASSERT_TRUE(service.started());

  auto radars = io::read_sites_yaml(kSample + "/sites.yaml");
  ASSERT_TRUE(radars.ok()) << radars.error();
  auto plots = io::read_plots_csv(kSample + "/plots.csv", *radars);
  ASSERT_TRUE(plots.ok()) << plots.error();

  bus::BusOptions options = loopback_options(kDomain, "bad gateway");
  auto joined = bus::Bus::join(options);
  ASSERT_TRUE(joined.ok()) << joined.error();
  std::unique_ptr<bus::Bus> gateway = std::move(joined.value());
  auto site_writer = gateway->create_writer(bus::Topic::kSites);
  auto plot_writer = gateway->create_writer(bus::Topic::kPlots);
  ASSERT_TRUE(site_writer.ok() && plot_writer.ok());
  const Clock::time_point deadline = Clock::now() + 15s;
  for (auto* writer : {*site_writer, *plot_writer}) {
    while (bus::matched_readers(writer) < 1 && Clock::now() < deadline) {
      std::this_thread::sleep_for(20ms);
    }
    ASSERT_GE(bus::matched_readers(writer), 1) << "the service never matched\n"
                                               << service.describe();
  }

  // A site the estimator refuses (sigma 0): counted, logged, nothing else.
  Radar broken = radars->front();
  broken.id = 9;
  broken.noise.sigma_range_m = 0.0;
  RadarSite bad_site = wire::site_from_radar(broken);
  ASSERT_TRUE((*site_writer)->write(&bad_site));

  int written = 0;
  auto write = [&](const RadarPlot& sample) {
    ASSERT_TRUE((*plot_writer)->write(const_cast<RadarPlot*>(&sample)));
    if (++written % 100 == 0) {
      (*plot_writer)->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    }
  };
  // The very first plot is stamped in 2255 (a gateway clock gone wrong): it
  // is "future", and must not become the epoch.
  RadarPlot future = wire::plot_to_wire(plots->front(), 1, 9'000'000'000'000'000'000);
  future.radar_id(1);
  write(future);

  std::map<std::uint16_t, std::uint64_t> sequence;
  RadarPlot last_of_radar_1;
  bool restarted = false;
  bool injected = false;
  for (const Plot& plot : *plots) {
    if (plot.time_s > 300.0) break;
    // Radar 1's gateway restarts at 150 s: its count starts again at 1.
    if (plot.radar_id == 1 && plot.time_s > 150.0 && !restarted) {
      sequence[1] = 0;
      restarted = true;
    }
    const std::int64_t time_ns = kStartNs + *wire::file_seconds_to_ns(plot.time_s);
    const RadarPlot sample = wire::plot_to_wire(plot, ++sequence[plot.radar_id], time_ns);
    write(sample);
    if (plot.radar_id == 1) last_of_radar_1 = sample;
    if (plot.time_s > 100.0 && !injected && plot.radar_id == 1) {
      injected = true;
      RadarPlot duplicate = last_of_radar_1;  // the same plot sent twice
      duplicate.sequence_number(++sequence[1]);
      write(duplicate);
      RadarPlot backwards = last_of_radar_1;  // 10 s older than radar 1's newest
      backwards.sequence_number(++sequence[1]);
      backwards.time_ns(backwards.time_ns() - 10'000'000'000);
      backwards.target_address(4242);
      write(backwards);
      RadarPlot negative = last_of_radar_1;
      negative.radar_id(2);
      negative.sequence_number(++sequence[2]);
      negative.range_m(-5.0);
      write(negative);
      for (int k = 0; k < kUnknown; ++k) {
        RadarPlot unknown = last_of_radar_1;
        unknown.radar_id(77);
        unknown.sequence_number(static_cast<std::uint64_t>(k) + 1);
        write(unknown);
      }
    }
  }
  (*plot_writer)->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  ASSERT_TRUE(restarted && injected);

  const int expected_rejected = 1 + 1 + 1 + 1 + kUnknown;
  ASSERT_TRUE(subscriber.wait_until(
      [&](const Subscriber& s) {
        return s.status() && s.status()->plots_received() == static_cast<std::uint64_t>(written) &&
               s.status()->sites_rejected() == 1;
      },
      20s))
      << "expected " << written << " plots and a refused site\n"
      << subscriber.summary() << service.describe();
  // A status of everything written (samples come every 0.2 s).
  std::this_thread::sleep_for(600ms);
  EstimatorStatus status;
  ASSERT_TRUE(subscriber.wait_until(
      [&](const Subscriber& s) {
        status = *s.status();  // under the subscriber's lock
        return true;
      },
      1s));
  EXPECT_EQ(status.epoch_ns(), kEpochNs) << "the 2255 plot must not set the epoch";
  EXPECT_EQ(status.plots_rejected(), static_cast<std::uint64_t>(expected_rejected));
  EXPECT_EQ(count_of(status, "future"), 1u);
  EXPECT_EQ(count_of(status, "duplicate"), 1u);
  EXPECT_EQ(count_of(status, "time backwards"), 1u);
  EXPECT_EQ(count_of(status, "negative range"), 1u);
  EXPECT_EQ(count_of(status, "unknown radar"), static_cast<std::uint64_t>(kUnknown));
  EXPECT_EQ(count_of(status, "late"), 0u);

  const RadarFeed* one = feed_of(status, 1);
  const RadarFeed* two = feed_of(status, 2);
  const RadarFeed* unknown = feed_of(status, 77);
  ASSERT_TRUE(one && two && unknown);
  EXPECT_EQ(count_of(*one, "future"), 1u);
  EXPECT_EQ(count_of(*one, "duplicate"), 1u);
  EXPECT_EQ(count_of(*one, "time backwards"), 1u);
  EXPECT_EQ(one->rejections().size(), 3u);  // non-zero reasons only
  EXPECT_EQ(count_of(*two, "negative range"), 1u);
  EXPECT_EQ(two->rejections().size(), 1u);
  EXPECT_EQ(count_of(*unknown, "unknown radar"), static_cast<std::uint64_t>(kUnknown));
  // The restart is a repeat, counted; the plots after it were accepted (the
  // rejections above are all there are). The newest plot time is a real one.
  EXPECT_GE(one->sequence_repeats(), 1u);
  EXPECT_LT(one->last_plot_time_ns(), kStartNs + 301'000'000'000);
  EXPECT_GT(one->last_plot_time_ns(), kStartNs + 296'000'000'000);

  // One warning line for the 50 unknown-radar plots (log_interval_s 600),
  // one for the refused site; and the service is still up.
  const std::string log = service.output();
  EXPECT_EQ(count_lines(log, "radar 77: plot rejected (unknown radar"), 1) << log;
  EXPECT_EQ(count_lines(log, "site refused"), 1) << log;
  EXPECT_TRUE(service.running());
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

}  // namespace
}  // namespace radbias
