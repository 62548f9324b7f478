// Registration against ADS-B (ml): ADS-B positions as unbiased measurements
// of their aircraft's trajectories make the biases absolute, time offsets
// included; a transponder whose ADS-B the radars contradict is left out.
// The ADS-B here is made from the simulator's true paths with the noise that
// NACp announces.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "clocks_scenario.h"
#include "radbias/adsb.h"
#include "radbias/bound.h"
#include "radbias/estimator.h"
#include "radbias/geodesy.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"
#include "sigma_bound.h"

namespace radbias {
namespace {

using testing::clocks_scenario;
using testing::expect_sigmas_near_bound;
using testing::plots_from;
using testing::plots_of;

// One report a second of every target (GNSS time: true time), NACp 9 (95 %
// within 30 m), the geometric height with 15 m noise; `fault_north_m` moves
// every report of target `faulty` north (bad GNSS, spoofing).
std::vector<AdsbReport> adsb_of(const Scenario& scenario, std::uint64_t seed,
                                std::uint32_t faulty = 0, double fault_north_m = 0.0) {
  std::mt19937_64 random(seed * 7919 + 17);
  std::normal_distribution<double> gaussian;
  const double sigma_h = nacp_epu_m(9) / 2.448;
  std::vector<AdsbReport> reports;
  for (const SimulatedTarget& target : scenario.targets) {
    for (double t = 0.5; t < scenario.duration_s; t += 1.0) {
      Eigen::Vector3d truth;
      if (!target_position_ecef(target, t, &truth)) continue;
      const SiteFrame frame(ecef_to_geodetic(truth));
      Eigen::Vector3d enu(sigma_h * gaussian(random), sigma_h * gaussian(random),
                          15.0 * gaussian(random));
      if (target.id == faulty) enu.y() += fault_north_m;
      AdsbReport report;
      report.time_s = t;
      report.address = target.id;
      report.position = ecef_to_geodetic(frame.ecef_from_enu(enu));
      report.nacp = 9;
      report.nic = 8;
      reports.push_back(report);
    }
  }
  std::sort(reports.begin(), reports.end(),
            [](const AdsbReport& a, const AdsbReport& b) { return a.time_s < b.time_s; });
  return reports;
}

EstimatorOptions ml_with_time() {
  EstimatorOptions options;
  options.method = EstimationMethod::kMl;
  options.estimate_time = true;
  return options;
}

// The Cramer-Rao bound of ml registered against the ADS-B of adsb_of: every
// target equipped (the bound takes the reports of equipped, sound targets),
// NACp 9 and the default 15 m of height noise, as adsb_of makes them.
BiasBound bound_of(Scenario scenario, const std::vector<SimulatedPlot>& plots,
                   const std::vector<AdsbReport>& adsb) {
  for (SimulatedTarget& target : scenario.targets) {
    target.adsb = SimulatedAdsb{};
    target.adsb->nacp = 9;
  }
  const auto bound = cramer_rao_bound(scenario, plots, ml_with_time(), adsb);
  if (!bound.ok()) {
    ADD_FAILURE() << bound.error();
    BiasBound none;  // a bound of 0: every sigma checked against it fails
    none.radars.resize(scenario.radars.size());
    return none;
  }
  return *bound;
}

// Within 3 sigma of the truth, and each sigma near the bound of the same
// plots and ADS-B: ml attains it (measured 1.000-1.005 times it).
void expect_within_three_sigma(const Scenario& scenario, const Estimate& estimate,
                               bool absolute_time, const BiasBound& bound) {
  for (std::size_t i = 0; i < scenario.radars.size(); ++i) {
    const RadarEstimate& r = estimate.radars[i];
    const RadarBias& truth = scenario.radars[i].bias;
    SCOPED_TRACE("radar " + std::to_string(r.id));
    EXPECT_NEAR(r.bias.range_offset_m, truth.range_offset_m, 3.0 * r.std.range_offset_m);
    EXPECT_NEAR(r.bias.range_gain, truth.range_gain, 3.0 * r.std.range_gain);
    EXPECT_NEAR(r.bias.azimuth_offset_rad, truth.azimuth_offset_rad,
                3.0 * r.std.azimuth_offset_rad);
    if (absolute_time) {
      EXPECT_NEAR(r.bias.time_offset_s, truth.time_offset_s, 3.0 * r.std.time_offset_s);
    }
    expect_sigmas_near_bound(r.std, bound.radars[i].std, 0.9, 1.1, absolute_time);
  }
}

TEST(AdsbRegistration, MakesTheTimeOffsetsAbsoluteAndEverySigmaSmaller) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 11);
  const std::vector<Plot> plots = plots_from(simulated);
  const std::vector<AdsbReport> adsb = adsb_of(scenario, 11);
  const auto relative = estimate_biases(radars, plots, ml_with_time());
  const auto absolute = estimate_biases(radars, plots, ml_with_time(), adsb);
  ASSERT_TRUE(relative.ok()) << relative.error();
  ASSERT_TRUE(absolute.ok()) << absolute.error();
  EXPECT_EQ(relative->time_reference, "mean");
  EXPECT_EQ(absolute->time_reference, "adsb");
  ASSERT_TRUE(absolute->adsb.has_value());
  EXPECT_EQ(absolute->adsb->reports_offered, static_cast<int>(adsb.size()));
  EXPECT_GT(absolute->adsb->reports_used, static_cast<int>(adsb.size()) * 8 / 10);
  EXPECT_TRUE(absolute->adsb->addresses_rejected.empty());
  expect_within_three_sigma(scenario, *absolute, /*absolute_time=*/true,
                            bound_of(scenario, simulated, adsb));
  for (std::size_t i = 0; i < radars.size(); ++i) {
    SCOPED_TRACE("radar " + std::to_string(radars[i].id));
    EXPECT_LT(absolute->radars[i].std.range_offset_m, relative->radars[i].std.range_offset_m);
    EXPECT_LT(absolute->radars[i].std.azimuth_offset_rad,
              relative->radars[i].std.azimuth_offset_rad);
    EXPECT_LT(absolute->radars[i].std.time_offset_s, relative->radars[i].std.time_offset_s);
    EXPECT_GT(absolute->radars[i].std.time_offset_s, 0.0);
  }
}

TEST(AdsbRegistration, SeesAClockErrorCommonToEveryRadar) {
  // Every radar 0.25 s late on top of its own offset: invisible between
  // radars, absolute against ADS-B.
  Scenario scenario = clocks_scenario();
  for (SimulatedRadar& r : scenario.radars) r.bias.time_offset_s += 0.25;
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 12);
  const std::vector<AdsbReport> adsb = adsb_of(scenario, 12);
  const auto absolute = estimate_biases(radars, plots_from(simulated), ml_with_time(), adsb);
  ASSERT_TRUE(absolute.ok()) << absolute.error();
  expect_within_three_sigma(scenario, *absolute, /*absolute_time=*/true,
                            bound_of(scenario, simulated, adsb));
  double mean = 0.0;
  for (const RadarEstimate& r : absolute->radars) mean += r.bias.time_offset_s / 3.0;
  EXPECT_NEAR(mean, 0.25 + 0.1 / 3.0, 0.03);
}

TEST(AdsbRegistration, AFaultyTransponderIsLeftOutAndChangesNothing) {
  const Scenario scenario = clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<Plot> plots = plots_of(scenario, 13);
  const std::uint32_t faulty = scenario.targets.back().id;
  const std::vector<AdsbReport> with_fault = adsb_of(scenario, 13, faulty, 2000.0);
  std::vector<AdsbReport> without = with_fault;
  std::erase_if(without, [&](const AdsbReport& r) { return r.address == faulty; });
  const auto refused = estimate_biases(radars, plots, ml_with_time(), with_fault);
  const auto clean = estimate_biases(radars, plots, ml_with_time(), without);
  ASSERT_TRUE(refused.ok()) << refused.error();
  ASSERT_TRUE(clean.ok()) << clean.error();
  ASSERT_EQ(refused->adsb->addresses_rejected.size(), 1u);
  EXPECT_EQ(refused->adsb->addresses_rejected[0], faulty);
  EXPECT_EQ(refused->adsb->reports_used, clean->adsb->reports_used);
  for (std::size_t i = 0; i < radars.size(); ++i) {
    const RadarEstimate& a = refused->radars[i];
    const RadarEstimate& b = clean->radars[i];
    EXPECT_NEAR(a.bias.range_offset_m, b.bias.range_offset_m, 1e-3 * b.std.range_offset_m);
    EXPECT_NEAR(a.bias.time_offset_s, b.bias.time_offset_s, 1e-3 * b.std.time_offset_s);
  }
  // Kept in, the same fault would have moved the estimate.
  EstimatorOptions trusting = ml_with_time();
  trusting.adsb.reject_z = 1e9;
  const auto fooled = estimate_biases(radars, plots, trusting, with_fault);
  ASSERT_TRUE(fooled.ok()) << fooled.error();
  EXPECT_TRUE(fooled->adsb->addresses_rejected.empty());
  double moved_sigmas = 0.0;
  for (std::size_t i = 0; i < radars.size(); ++i) {
    moved_sigmas = std::max(moved_sigmas, std::abs(fooled->radars[i].bias.azimuth_offset_rad -
                                                   clean->radars[i].bias.azimuth_offset_rad) /
                                              clean->radars[i].std.azimuth_offset_rad);
  }
  EXPECT_GT(moved_sigmas, 3.0);
}

TEST(AdsbRegistration, ALoneRadarIsRegisteredAgainstAdsbAlone) {
  Scenario scenario = clocks_scenario();
  scenario.radars.resize(1);  // radar 1 only: no radar-to-radar difference at all
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 14);
  const std::vector<Plot> plots = plots_from(simulated);
  const std::vector<AdsbReport> adsb = adsb_of(scenario, 14);
  EXPECT_FALSE(estimate_biases(radars, plots, ml_with_time()).ok());
  const auto alone = estimate_biases(radars, plots, ml_with_time(), adsb);
  ASSERT_TRUE(alone.ok()) << alone.error();
  EXPECT_EQ(alone->time_reference, "adsb");
  expect_within_three_sigma(scenario, *alone, /*absolute_time=*/true,
                            bound_of(scenario, simulated, adsb));
}

TEST(AdsbRegistration, OnlyMlTakesAdsb) {
  const Scenario scenario = clocks_scenario();
  EstimatorOptions options;
  options.method = EstimationMethod::kWls;
  const auto refused = estimate_biases(scenario_radars(scenario), plots_of(scenario, 1), options,
                                       adsb_of(scenario, 1));
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("--no-adsb"), std::string::npos) << refused.error();
}

TEST(AdsbRegistration, ReportsWithoutAHeightOrAQualityAreCountedNotUsed) {
  const Scenario scenario = clocks_scenario();
  std::vector<AdsbReport> adsb = adsb_of(scenario, 15);
  adsb[0].nacp = 0;
  adsb[1].position.height_m = std::numeric_limits<double>::quiet_NaN();
  const auto estimate =
      estimate_biases(scenario_radars(scenario), plots_of(scenario, 15), ml_with_time(), adsb);
  ASSERT_TRUE(estimate.ok()) << estimate.error();
  EXPECT_EQ(estimate->adsb->reports_unusable, 2);
  EXPECT_EQ(estimate->adsb->reports_offered, static_cast<int>(adsb.size()));
}

}  // namespace
}  // namespace radbias
