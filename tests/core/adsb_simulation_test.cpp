// Tests of the simulated ADS-B (simulate_adsb in core/src/simulator.cpp), of
// the scenario keys that configure it, and of scenarios/three-radar-adsb.yaml.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "../temp_file.h"
#include "radbias/adsb.h"
#include "radbias/geodesy.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

// Two radars and two targets flying 1200 s inside the run; the first is
// equipped with ADS-B that has no fault.
Scenario test_scenario() {
  Scenario scenario;
  scenario.name = "adsb";
  scenario.duration_s = 1500.0;
  for (std::uint16_t id : {1, 2}) {
    SimulatedRadar radar;
    radar.radar.id = id;
    radar.radar.site = {deg_to_rad(45.0), deg_to_rad(id == 1 ? 16.0 : 17.6), 100.0};
    radar.radar.noise = {100.0, 0.0087, 0.0087};
    radar.radar.scan_period_s = 4.0;
    radar.scan_phase_s = id == 1 ? 0.0 : 1.3;
    radar.max_range_m = 250000.0;
    radar.bias = {500.0, 0.001, 0.004, 0.0};
    scenario.radars.push_back(radar);
  }
  SimulatedTarget a;
  a.id = 101;
  a.speed_mps = 250.0;
  a.altitude_m = 6000.0;
  a.altitude_offset_m = 40.0;
  a.start_time_s = 100.0;
  a.waypoints = {{deg_to_rad(45.5), deg_to_rad(15.5)},
                 {deg_to_rad(45.5), deg_to_rad(17.0)},
                 {deg_to_rad(44.6), deg_to_rad(17.4)}};
  a.adsb = SimulatedAdsb{};
  a.adsb->nacp = 8;
  scenario.targets.push_back(a);
  SimulatedTarget b = a;
  b.id = 102;
  b.start_time_s = -200.0;  // already flying at 0
  b.waypoints = {{deg_to_rad(44.5), deg_to_rad(16.2)}, {deg_to_rad(45.8), deg_to_rad(17.2)}};
  b.adsb.reset();
  scenario.targets.push_back(b);
  return scenario;
}

std::vector<AdsbReport> of_address(const std::vector<AdsbReport>& reports, std::uint32_t address) {
  std::vector<AdsbReport> out;
  for (const AdsbReport& r : reports) {
    if (r.address == address) out.push_back(r);
  }
  return out;
}

// The error (east, north, up, metres) of each report in the ENU frame of the
// target's true position at the report's time.
std::vector<Eigen::Vector3d> enu_errors_m(const SimulatedTarget& target,
                                          const std::vector<AdsbReport>& reports) {
  std::vector<Eigen::Vector3d> errors;
  for (const AdsbReport& r : reports) {
    Eigen::Vector3d true_ecef_m;
    EXPECT_TRUE(target_position_ecef(target, r.time_s, &true_ecef_m)) << r.time_s;
    const SiteFrame frame(ecef_to_geodetic(true_ecef_m));
    errors.push_back(frame.enu_from_ecef(geodetic_to_ecef(r.position)));
  }
  return errors;
}

struct Moments {
  Eigen::Vector3d mean_m;
  Eigen::Vector3d std_m;
};

Moments moments(const std::vector<Eigen::Vector3d>& errors) {
  Moments m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  for (const Eigen::Vector3d& e : errors) m.mean_m += e;
  m.mean_m /= static_cast<double>(errors.size());
  for (const Eigen::Vector3d& e : errors) m.std_m += (e - m.mean_m).cwiseAbs2();
  m.std_m = (m.std_m / static_cast<double>(errors.size() - 1)).cwiseSqrt();
  return m;
}

double flight_end_s(const SimulatedTarget& target, double duration_s) {
  // The arrival, to 0.01 s, by bisection on target_position_ecef.
  double lo = target.start_time_s;
  double hi = target.start_time_s + 1e5;
  while (hi - lo > 0.01) {
    const double mid = 0.5 * (lo + hi);
    (target_position_ecef(target, mid, nullptr) ? lo : hi) = mid;
  }
  return std::min(duration_s, lo);
}

TEST(AdsbSimulationTest, PositionsScatterAboutTheTruthWithTheConfiguredSigmas) {
  const Scenario scenario = test_scenario();
  for (int nacp : {8, 10}) {
    SCOPED_TRACE("nacp " + std::to_string(nacp));
    Scenario s = scenario;
    s.targets[0].adsb->nacp = nacp;
    s.targets[0].adsb->sigma_vertical_m = 20.0;
    s.targets[0].adsb->interval_s = 0.5;
    const std::vector<AdsbReport> reports = simulate_adsb(s, 7);
    ASSERT_GT(reports.size(), 1000u);
    const Moments m = moments(enu_errors_m(s.targets[0], reports));
    const double sigma_m = nacp_epu_m(nacp) / 2.448;
    const auto n = static_cast<double>(reports.size());
    for (int axis = 0; axis < 2; ++axis) {
      EXPECT_NEAR(m.std_m[axis], sigma_m, 0.1 * sigma_m) << "axis " << axis;
      EXPECT_NEAR(m.mean_m[axis], 0.0, 4.0 * sigma_m / std::sqrt(n)) << "axis " << axis;
    }
    EXPECT_NEAR(m.std_m.z(), 20.0, 2.0);
    EXPECT_NEAR(m.mean_m.z(), 0.0, 4.0 * 20.0 / std::sqrt(n));
    // 95 % of the horizontal errors inside the EPU.
    int inside = 0;
    for (const Eigen::Vector3d& e : enu_errors_m(s.targets[0], reports)) {
      if (e.head<2>().norm() <= nacp_epu_m(nacp)) ++inside;
    }
    EXPECT_NEAR(inside / n, 0.95, 0.02);
  }
}

TEST(AdsbSimulationTest, AFaultyTransponderIsOffByItsFault) {
  Scenario scenario = test_scenario();
  scenario.targets[0].adsb->nacp = 9;
  scenario.targets[0].adsb->fault_enu_m = {-300.0, 2500.0, 100.0};
  const std::vector<AdsbReport> reports = simulate_adsb(scenario, 3);
  const Moments m = moments(enu_errors_m(scenario.targets[0], reports));
  const double sigma_m = 30.0 / 2.448;
  const auto n = static_cast<double>(reports.size());
  EXPECT_NEAR(m.mean_m.x(), -300.0, 4.0 * sigma_m / std::sqrt(n));
  EXPECT_NEAR(m.mean_m.y(), 2500.0, 4.0 * sigma_m / std::sqrt(n));
  EXPECT_NEAR(m.mean_m.z(), 100.0, 4.0 * 15.0 / std::sqrt(n));
  // The fault moves the position only: the noise is as without it.
  EXPECT_NEAR(m.std_m.x(), sigma_m, 0.1 * sigma_m);
  EXPECT_NEAR(m.std_m.y(), sigma_m, 0.1 * sigma_m);
  EXPECT_NEAR(m.std_m.z(), 15.0, 1.5);
}

TEST(AdsbSimulationTest, ReportsComeEveryIntervalWhileFlyingInsideTheRun) {
  Scenario scenario = test_scenario();
  scenario.targets[1].adsb = SimulatedAdsb{};
  scenario.targets[1].adsb->interval_s = 2.5;
  scenario.targets[1].adsb->address = 0xABCDEF;
  const std::vector<AdsbReport> reports = simulate_adsb(scenario, 1);
  ASSERT_TRUE(
      std::is_sorted(reports.begin(), reports.end(), [](const AdsbReport& a, const AdsbReport& b) {
        return a.time_s < b.time_s || (a.time_s == b.time_s && a.address < b.address);
      }));
  // The unset address is the target id; the set one is its own.
  for (const auto& [target_index, address] :
       {std::pair<int, std::uint32_t>{0, 101}, std::pair<int, std::uint32_t>{1, 0xABCDEF}}) {
    const SimulatedTarget& target = scenario.targets[target_index];
    SCOPED_TRACE("target " + std::to_string(target.id));
    const std::vector<AdsbReport> own = of_address(reports, address);
    ASSERT_GT(own.size(), 100u);
    const double interval_s = target.adsb->interval_s;
    const double begin_s = std::max(0.0, target.start_time_s);
    const double end_s = flight_end_s(target, scenario.duration_s);
    EXPECT_GE(own.front().time_s, begin_s);
    EXPECT_LT(own.front().time_s, begin_s + interval_s);
    EXPECT_LT(own.back().time_s, end_s);
    EXPECT_GT(own.back().time_s, end_s - interval_s - 0.01);
    for (std::size_t i = 1; i < own.size(); ++i) {
      ASSERT_NEAR(own[i].time_s - own[i - 1].time_s, interval_s, 1e-9) << i;
    }
    EXPECT_NEAR(static_cast<double>(own.size()), std::floor((end_s - begin_s) / interval_s), 1.0);
    for (const AdsbReport& r : own) {
      ASSERT_EQ(r.source_id, kDefaultAdsbSourceId);
      ASSERT_EQ(r.nacp, 8);
      ASSERT_EQ(r.nic, 8);
    }
  }
  // Without ADS-B a target has no reports.
  EXPECT_EQ(of_address(simulate_adsb(test_scenario(), 1), 102).size(), 0u);
  EXPECT_EQ(simulate_adsb(test_scenario(), 1).size(), of_address(reports, 101).size());
}

TEST(AdsbSimulationTest, VelocityAndPressureAltitudeAreTheTargetsOwn) {
  Scenario scenario = test_scenario();
  scenario.adsb_source_id = 0x1502;
  const std::vector<AdsbReport> reports = simulate_adsb(scenario, 1);
  ASSERT_FALSE(reports.empty());
  double max_turn_mps = 0.0;
  for (const AdsbReport& r : reports) {
    ASSERT_EQ(r.source_id, 0x1502);
    ASSERT_EQ(r.pressure_altitude_m, 6040.0);
    // Ground speed along the ellipsoid; at 6 km the ECEF speed is 0.1 % more.
    ASSERT_NEAR(std::hypot(r.east_mps, r.north_mps), 250.0, 0.5) << r.time_s;
    ASSERT_NEAR(r.up_mps, 0.0, 1e-3) << r.time_s;
    // The track, from the truth's own displacement over a second.
    Eigen::Vector3d before_m;
    Eigen::Vector3d after_m;
    if (!target_position_ecef(scenario.targets[0], r.time_s - 0.5, &before_m) ||
        !target_position_ecef(scenario.targets[0], r.time_s + 0.5, &after_m)) {
      continue;
    }
    const SiteFrame frame(ecef_to_geodetic(before_m));
    const Eigen::Vector3d step_m = frame.enu_from_ecef(after_m);
    max_turn_mps =
        std::max(max_turn_mps, std::hypot(step_m.x() - r.east_mps, step_m.y() - r.north_mps));
  }
  EXPECT_LT(max_turn_mps, 1.0);
}

TEST(AdsbSimulationTest, SameSeedSameReportsOtherSeedOtherNoise) {
  const Scenario scenario = test_scenario();
  const std::vector<AdsbReport> a = simulate_adsb(scenario, 11);
  const std::vector<AdsbReport> b = simulate_adsb(scenario, 11);
  const std::vector<AdsbReport> c = simulate_adsb(scenario, 12);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].time_s, b[i].time_s);
    ASSERT_EQ(a[i].position.latitude_rad, b[i].position.latitude_rad);
    ASSERT_EQ(a[i].position.longitude_rad, b[i].position.longitude_rad);
    ASSERT_EQ(a[i].position.height_m, b[i].position.height_m);
  }
  ASSERT_FALSE(c.empty());
  EXPECT_NE(a.front().time_s, c.front().time_s);  // another phase
  EXPECT_NE(a.front().position.latitude_rad, c.front().position.latitude_rad);
}

TEST(AdsbSimulationTest, EquippingATargetChangesNoPlotAndNoOtherTargetsReports) {
  const Scenario plain = [] {
    Scenario s = test_scenario();
    for (SimulatedTarget& t : s.targets) t.adsb.reset();
    return s;
  }();
  Scenario equipped = test_scenario();
  equipped.targets[1].adsb = SimulatedAdsb{};
  equipped.targets[1].adsb->fault_enu_m = {0.0, 2000.0, 0.0};
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    const std::vector<SimulatedPlot> p = simulate(plain, seed);
    const std::vector<SimulatedPlot> q = simulate(equipped, seed);
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p[i].plot.time_s, q[i].plot.time_s);
      ASSERT_EQ(p[i].plot.target_id, q[i].plot.target_id);
      ASSERT_EQ(p[i].plot.measurement.range_m, q[i].plot.measurement.range_m);
      ASSERT_EQ(p[i].plot.measurement.elevation_rad, q[i].plot.measurement.elevation_rad);
      ASSERT_EQ(p[i].plot.measurement.azimuth_rad, q[i].plot.measurement.azimuth_rad);
    }
    // Target 101's reports are the same with or without 102 equipped.
    const std::vector<AdsbReport> one = simulate_adsb(test_scenario(), seed);
    const std::vector<AdsbReport> both = of_address(simulate_adsb(equipped, seed), 101);
    ASSERT_EQ(one.size(), both.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
      ASSERT_EQ(one[i].time_s, both[i].time_s);
      ASSERT_EQ(one[i].position.latitude_rad, both[i].position.latitude_rad);
    }
  }
  EXPECT_TRUE(simulate_adsb(plain, 1).empty());
}

Scenario shipped(const std::string& file) {
  const Result<Scenario> scenario =
      io::read_scenario_yaml(std::string(RADBIAS_SOURCE_DIR) + "/scenarios/" + file);
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return scenario.ok() ? *scenario : Scenario{};
}

TEST(AdsbShippedScenarioTest, ThreeRadarAdsbHasTheClocksScenariosPlotsAndItsOwnAdsb) {
  const Scenario adsb = shipped("three-radar-adsb.yaml");
  const Scenario clocks = shipped("three-radar-clocks.yaml");
  ASSERT_EQ(adsb.targets.size(), 6u);
  EXPECT_EQ(adsb.adsb_source_id, 250);
  EXPECT_EQ(clocks.adsb_source_id, kDefaultAdsbSourceId);
  for (std::uint64_t seed : {adsb.seed, std::uint64_t{5}}) {
    const std::vector<SimulatedPlot> p = simulate(adsb, seed);
    const std::vector<SimulatedPlot> q = simulate(clocks, seed);
    ASSERT_EQ(p.size(), q.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      ASSERT_EQ(p[i].plot.time_s, q[i].plot.time_s);
      ASSERT_EQ(p[i].plot.radar_id, q[i].plot.radar_id);
      ASSERT_EQ(p[i].plot.target_id, q[i].plot.target_id);
      ASSERT_EQ(p[i].plot.measurement.range_m, q[i].plot.measurement.range_m);
      ASSERT_EQ(p[i].plot.measurement.elevation_rad, q[i].plot.measurement.elevation_rad);
      ASSERT_EQ(p[i].plot.measurement.azimuth_rad, q[i].plot.measurement.azimuth_rad);
    }
  }
  const std::vector<AdsbReport> reports = simulate_adsb(adsb, adsb.seed);
  std::map<std::uint32_t, std::vector<AdsbReport>> by_address;
  for (const AdsbReport& r : reports) by_address[r.address].push_back(r);
  EXPECT_EQ(reports.size(), 4744u);  // scenarios/README.md, seed 1
  ASSERT_EQ(by_address.size(), 5u);
  EXPECT_EQ(by_address.count(305), 0u);  // not equipped
  for (const SimulatedTarget& target : adsb.targets) {
    if (!target.adsb) continue;
    SCOPED_TRACE("target " + std::to_string(target.id));
    const Moments m = moments(enu_errors_m(target, by_address[target.id]));
    const double north_m = target.id == 306 ? 2500.0 : 0.0;
    EXPECT_NEAR(m.mean_m.y(), north_m, 5.0);
    EXPECT_NEAR(m.mean_m.x(), 0.0, 5.0);
    EXPECT_NEAR(m.std_m.x(), nacp_epu_m(target.adsb->nacp) / 2.448,
                0.1 * nacp_epu_m(target.adsb->nacp) / 2.448);
  }
}

using radbias::testing::write_temp;

// A valid scenario with ADS-B; line numbers matter to the tests below.
const char* const kAdsbScenario =
    "name: small\n"                                                                   // 1
    "duration_s: 100\n"                                                               // 2
    "adsb_station: {sac: 21, sic: 2}\n"                                               // 3
    "radars:\n"                                                                       // 4
    "  - id: 1\n"                                                                     // 5
    "    lat_deg: 45.0\n"                                                             // 6
    "    lon_deg: 16.0\n"                                                             // 7
    "    height_m: 100.0\n"                                                           // 8
    "    sigma_range_m: 100.0\n"                                                      // 9
    "    sigma_elevation_rad: 0.0087\n"                                               // 10
    "    sigma_azimuth_rad: 0.0087\n"                                                 // 11
    "    scan_period_s: 2.0\n"                                                        // 12
    "    scan_phase_s: 0.5\n"                                                         // 13
    "    max_range_m: 250000\n"                                                       // 14
    "    min_elevation_deg: 1.0\n"                                                    // 15
    "    bias: {range_offset_m: 10, range_gain: 0.001, azimuth_offset_rad: 0.002}\n"  // 16
    "targets:\n"                                                                      // 17
    "  - id: 101\n"                                                                   // 18
    "    speed_mps: 250\n"                                                            // 19
    "    altitude_m: 6000\n"                                                          // 20
    "    waypoints: [[45.5, 15.5], [44.5, 17.5]]\n"                                   // 21
    "    adsb:\n"                                                                     // 22
    "      nacp: 9\n"                                                                 // 23
    "      interval_s: 0.5\n"                                                         // 24
    "      sigma_vertical_m: 10\n"                                                    // 25
    "      address: 0x3C660C\n"                                                       // 26
    "      fault: {east_m: 10, north_m: 2500, up_m: -30}\n"                           // 27
    "  - id: 102\n"                                                                   // 28
    "    speed_mps: 250\n"                                                            // 29
    "    altitude_m: 6000\n"                                                          // 30
    "    waypoints: [[45.5, 15.6], [44.5, 17.6]]\n"                                   // 31
    "    adsb: {nacp: 8}\n";                                                          // 32

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(AdsbScenarioReaderTest, ReadsEveryKeyAndTheDefaults) {
  const Result<Scenario> scenario = io::read_scenario_yaml(write_temp("adsb.yaml", kAdsbScenario));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  EXPECT_EQ(scenario->adsb_source_id, 21 << 8 | 2);
  ASSERT_EQ(scenario->targets.size(), 2u);
  ASSERT_TRUE(scenario->targets[0].adsb.has_value());
  const SimulatedAdsb& a = *scenario->targets[0].adsb;
  EXPECT_EQ(a.nacp, 9);
  EXPECT_EQ(a.interval_s, 0.5);
  EXPECT_EQ(a.sigma_vertical_m, 10.0);
  EXPECT_EQ(a.address, 0x3C660Cu);
  EXPECT_EQ(a.fault_enu_m, Eigen::Vector3d(10.0, 2500.0, -30.0));
  ASSERT_TRUE(scenario->targets[1].adsb.has_value());
  const SimulatedAdsb& b = *scenario->targets[1].adsb;
  EXPECT_EQ(b.nacp, 8);
  EXPECT_EQ(b.interval_s, 1.0);
  EXPECT_EQ(b.sigma_vertical_m, 15.0);
  EXPECT_EQ(b.address, 102u);  // the target id
  EXPECT_EQ(b.fault_enu_m, Eigen::Vector3d::Zero());
  // Without adsb_station, SAC 0 SIC 250; without adsb, not equipped.
  const Result<Scenario> plain = io::read_scenario_yaml(write_temp(
      "plain.yaml", replace(replace(kAdsbScenario, "adsb_station: {sac: 21, sic: 2}\n", ""),
                            "    adsb: {nacp: 8}\n", "")));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(plain->adsb_source_id, 250);
  EXPECT_FALSE(plain->targets[1].adsb.has_value());
}

TEST(AdsbScenarioReaderTest, BadAdsbKeysFailNamingFileAndLine) {
  struct Case {
    std::string name;
    std::string text;
    int line;
    std::string says;
  };
  const std::string s = kAdsbScenario;
  const std::vector<Case> cases = {
      {"nacp_zero", replace(s, "nacp: 9", "nacp: 0"), 23, "nacp must be an integer in 1..11"},
      {"nacp_twelve", replace(s, "nacp: 9", "nacp: 12"), 23, "nacp must be an integer in 1..11"},
      {"nacp_fraction", replace(s, "nacp: 9", "nacp: 9.5"), 23, "nacp"},
      {"nacp_missing", replace(s, "      nacp: 9\n", ""), 23, "missing key 'nacp'"},
      {"unknown_key", replace(s, "interval_s: 0.5", "intervall_s: 0.5"), 24,
       "unknown key 'intervall_s'"},
      {"duplicate_key",
       replace(s, "      interval_s: 0.5\n", "      interval_s: 0.5\n      nacp: 7\n"), 25,
       "given twice"},
      {"zero_interval", replace(s, "interval_s: 0.5", "interval_s: 0"), 24,
       "interval_s must be > 0"},
      {"tiny_interval", replace(s, "interval_s: 0.5", "interval_s: 1e-9"), 1, "ADS-B reports"},
      {"negative_sigma", replace(s, "sigma_vertical_m: 10", "sigma_vertical_m: -1"), 25,
       "sigma_vertical_m must be >= 0"},
      {"zero_address", replace(s, "address: 0x3C660C", "address: 0"), 26, "address"},
      {"wide_address", replace(s, "address: 0x3C660C", "address: 16777216"), 26,
       "address must be an integer in 1..16777215"},
      {"text_address", replace(s, "address: 0x3C660C", "address: 3C660C"), 26, "address"},
      {"shared_address", replace(s, "address: 0x3C660C", "address: 102"), 32,
       "address 102 is another target's too"},
      {"id_not_an_address", replace(s, "  - id: 102\n", "  - id: 16777216\n"), 32,
       "no 24-bit ICAO address"},
      {"unknown_fault_key", replace(s, "east_m: 10", "west_m: 10"), 27, "unknown key 'west_m'"},
      {"huge_fault", replace(s, "north_m: 2500", "north_m: 2500000"), 27, "north_m must be within"},
      {"fault_not_a_map", replace(s, "fault: {east_m: 10, north_m: 2500, up_m: -30}", "fault: 3"),
       27, "fault: expected a mapping"},
      {"adsb_not_a_map", replace(s, "adsb: {nacp: 8}", "adsb: 8"), 32, "adsb: expected a mapping"},
      {"bad_sic", replace(s, "sic: 2", "sic: 256"), 3, "sic must be an integer in 0..255"},
      {"unknown_station_key", replace(s, "sic: 2", "sid: 2"), 3, "unknown key 'sid'"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_temp(c.name + ".yaml", c.text);
    const Result<Scenario> scenario = io::read_scenario_yaml(path);
    ASSERT_FALSE(scenario.ok());
    const std::string prefix = path + ":" + std::to_string(c.line) + ":";
    EXPECT_EQ(scenario.error().rfind(prefix, 0), 0u) << scenario.error();
    EXPECT_NE(scenario.error().find(c.says), std::string::npos) << scenario.error();
  }
}

}  // namespace
}  // namespace radbias
