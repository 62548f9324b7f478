// A national network through the service over DDS: the 24 radars and 300
// flights of scenarios/national-24.yaml (30 minutes, about 550,000 plots)
// replayed as fast as the bus takes them into radbias-service with the
// shipped estimator settings (ml on an hour's window, a solve every 10 s of
// measurement time). The service must end honest — its errors over its own
// sigmas have an rms near 1 — and as precise as the offline estimate of the
// same plots.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iostream>
#include <string>

#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"
#include "service_test_support.h"

namespace radbias {
namespace {

using namespace service_test;
using namespace std::chrono_literals;

const std::string kScenario = kSource + "/scenarios/national-24.yaml";
constexpr int kRadars = 24;

std::string write_config(const ScratchDir& dir, int domain_id) {
  const std::string path = dir.file("service.yaml");
  std::ofstream(path) << "estimator_id: national\n"
                      << "domain_id: " << domain_id << "\n"
                      << "qos_file: " << kQos << "\n"
                      << "participant_profile: " << kLoopback << "\n"
                      << "log_level: info\n"
                      << "estimator:\n"
                      << "  method: ml\n"
                      << "  segment_s: 300\n"
                      << "  deg_kind: scaled\n"
                      << "  min_observations: 300\n"
                      << "  solve_period_s: 10\n"
                      << "  solve_every_observations: 2000\n"
                      << "  window_s: 3600\n"
                      << "feed_silence_s: 5\n"
                      << "status_period_s: 1\n";
  return path;
}

bool all_final(const Subscriber& s) {
  for (std::uint16_t radar = 1; radar <= kRadars; ++radar) {
    const auto e = s.latest(radar);
    if (!e || e->status() != STALE || e->observations_used() == 0) return false;
  }
  return true;
}

TEST(National, TwentyFourRadarsEndHonestAndAsPreciseAsOffline) {
  constexpr int kDomain = 61;
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  Process service("radbias-service", {RADBIAS_SERVICE, "--config", write_config(dir, kDomain)},
                  dir.file("service.log"));
  ASSERT_TRUE(service.started());
  Process replay("radbias-replay",
                 {RADBIAS_REPLAY, "--domain", std::to_string(kDomain), "--qos", kQos,
                  "--participant-profile", kLoopback, "--scenario", kScenario, "--rate", "max",
                  "--batch", "256", "--record", dir.file("sent"), "--wait-readers", "1",
                  "--linger-s", "0.5"},
                 dir.file("replay.log"));
  ASSERT_EQ(replay.wait_exit(150s), 0) << replay.describe() << service.describe();
  // The last solves and the feed silence; generous, for a loaded machine.
  ASSERT_TRUE(subscriber.wait_until(all_final, 240s)) << subscriber.summary() << service.describe();

  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const Estimate offline = offline_estimate(dir.file("sent/sites.yaml"), dir.file("sent/plots.csv"));
  ASSERT_EQ(offline.radars.size(), static_cast<std::size_t>(kRadars));
  const History seen = subscriber.snapshot();
  double squares = 0.0;
  double worst_ratio = 0.0;
  int parameters = 0;
  for (int i = 0; i < kRadars; ++i) {
    const SimulatedRadar& truth = scenario->radars[i];
    SCOPED_TRACE("radar " + std::to_string(truth.radar.id));
    const auto last = latest_of(seen, truth.radar.id);
    ASSERT_TRUE(last.has_value());
    ASSERT_TRUE(last_with(seen, truth.radar.id, VALID).has_value()) << "never VALID";
    const RadarEstimate& reference = offline.radars[i];
    ASSERT_EQ(reference.id, truth.radar.id);
    const double errors[3] = {last->range_offset_m() - truth.bias.range_offset_m,
                              last->range_gain() - truth.bias.range_gain,
                              last->azimuth_offset_rad() - truth.bias.azimuth_offset_rad};
    const double sigmas[3] = {last->std_range_offset_m(), last->std_range_gain(),
                              last->std_azimuth_offset_rad()};
    const double offline_sigmas[3] = {reference.std.range_offset_m, reference.std.range_gain,
                                      reference.std.azimuth_offset_rad};
    for (int k = 0; k < 3; ++k) {
      ASSERT_GT(sigmas[k], 0.0);
      squares += (errors[k] / sigmas[k]) * (errors[k] / sigmas[k]);
      ++parameters;
      worst_ratio = std::max(worst_ratio, sigmas[k] / offline_sigmas[k]);
      EXPECT_LT(sigmas[k], 1.25 * offline_sigmas[k]);
      EXPECT_GT(sigmas[k], 0.8 * offline_sigmas[k]);
    }
  }
  const double rms = std::sqrt(squares / parameters);
  std::cout << "national-24 through the service: rms of error / reported sigma " << rms
            << " over " << parameters << " biases; largest sigma / offline sigma " << worst_ratio
            << "\n";
  RecordProperty("rms_error_over_sigma_x1000", static_cast<int>(1000 * rms));
  EXPECT_GT(rms, 0.8);
  EXPECT_LT(rms, 1.25);
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

}  // namespace
}  // namespace radbias
