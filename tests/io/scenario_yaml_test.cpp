// The scenario reader (core/io/include/radbias/io/scenario_yaml.h): every
// field read, and every kind of bad scenario refused with "FILE:LINE: reason".
#include "radbias/io/scenario_yaml.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "../temp_file.h"
#include "radbias/geodesy.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {
using radbias::testing::write_temp;

// A valid scenario; line numbers matter to the tests below (1-based).
const char* const kValidScenario =
    "name: small\n"                                                                   // 1
    "duration_s: 100\n"                                                               // 2
    "seed: 3\n"                                                                       // 3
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
    "    start_time_s: 5\n"                                                           // 21
    "    waypoints: [[45.5, 15.5], [44.5, 17.5]]\n";                                  // 22

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ScenarioReaderTest, ReadsEveryField) {
  const Result<Scenario> scenario =
      io::read_scenario_yaml(write_temp("valid.yaml", kValidScenario));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  EXPECT_EQ(scenario->name, "small");
  EXPECT_EQ(scenario->duration_s, 100.0);
  EXPECT_EQ(scenario->seed, 3u);
  ASSERT_EQ(scenario->radars.size(), 1u);
  const SimulatedRadar& radar = scenario->radars[0];
  EXPECT_EQ(radar.radar.id, 1);
  EXPECT_EQ(radar.scan_phase_s, 0.5);
  EXPECT_EQ(radar.max_range_m, 250000.0);
  EXPECT_DOUBLE_EQ(radar.min_elevation_rad, deg_to_rad(1.0));
  EXPECT_EQ(radar.bias.range_offset_m, 10.0);
  EXPECT_EQ(radar.bias.range_gain, 0.001);
  EXPECT_EQ(radar.bias.azimuth_offset_rad, 0.002);
  EXPECT_EQ(radar.bias.elevation_offset_rad, 0.0);
  ASSERT_EQ(scenario->targets.size(), 1u);
  const SimulatedTarget& target = scenario->targets[0];
  EXPECT_EQ(target.id, 101u);
  EXPECT_EQ(target.speed_mps, 250.0);
  EXPECT_EQ(target.altitude_m, 6000.0);
  EXPECT_EQ(target.start_time_s, 5.0);
  EXPECT_DOUBLE_EQ(target.bank_rad, deg_to_rad(25.0));  // the default
  ASSERT_EQ(target.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(target.waypoints[1].latitude_rad, deg_to_rad(44.5));
  EXPECT_DOUBLE_EQ(target.waypoints[1].longitude_rad, deg_to_rad(17.5));
}

// The exact messages of the YAML layer (core/io/include/radbias/io/yaml_reader.h).
TEST(ScenarioReaderTest, RefusesAKeyGivenTwiceANonFiniteNumberAndAnIntegerOutOfRange) {
  struct Case {
    std::string name;
    std::string text;
    std::string message;  // after "PATH:"
  };
  const std::vector<Case> cases = {
      {"duplicate_top", replace(kValidScenario, "seed: 3\n", "seed: 3\nduration_s: 5\n"),
       "4: key 'duration_s' given twice (first on line 2)"},
      {"duplicate_bias",
       replace(kValidScenario, "range_gain: 0.001,", "range_gain: 0.001, range_offset_m: 3,"),
       "16: key 'range_offset_m' given twice (first on line 16)"},
      {"nan_speed", replace(kValidScenario, "speed_mps: 250", "speed_mps: .nan"),
       "19: target 101: speed_mps must be a finite number (got '.nan')"},
      {"inf_waypoint", replace(kValidScenario, "[44.5, 17.5]", "[44.5, -.inf]"),
       "22: target 101: waypoint lon_deg must be a finite number (got '-.inf')"},
      {"huge_seed", replace(kValidScenario, "seed: 3", "seed: 18446744073709551616"),
       "3: seed must be an integer in 0..2^64-1 (got '18446744073709551616')"},
      {"radar_id_70000", replace(kValidScenario, "  - id: 1\n", "  - id: 70000\n"),
       "5: radar: id must be an integer in 1..65535 (decimal, or hexadecimal after 0x) (got "
       "'70000')"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_temp(c.name + ".yaml", c.text);
    const Result<Scenario> scenario = io::read_scenario_yaml(path);
    ASSERT_FALSE(scenario.ok());
    EXPECT_EQ(scenario.error(), path + ":" + c.message);
  }
}

TEST(ScenarioReaderTest, BadScenariosFailNamingFileAndLine) {
  struct Case {
    std::string name;
    std::string text;
    int line;
    std::string says;
  };
  const std::vector<Case> cases = {
      {"missing_speed", replace(kValidScenario, "    speed_mps: 250\n", ""), 18, "speed_mps"},
      {"zero_speed", replace(kValidScenario, "speed_mps: 250", "speed_mps: 0"), 19, "speed_mps"},
      {"text_speed", replace(kValidScenario, "speed_mps: 250", "speed_mps: fast"), 19, "speed_mps"},
      {"one_waypoint", replace(kValidScenario, "[[45.5, 15.5], [44.5, 17.5]]", "[[45.5, 15.5]]"),
       22, "waypoints"},
      {"bad_latitude", replace(kValidScenario, "[44.5, 17.5]", "[94.5, 17.5]"), 22, "lat_deg"},
      {"negative_duration", replace(kValidScenario, "duration_s: 100", "duration_s: -1"), 2,
       "duration_s"},
      {"negative_seed", replace(kValidScenario, "seed: 3", "seed: -3"), 3, "seed"},
      {"zero_target_id", replace(kValidScenario, "id: 101", "id: 0"), 18, "id"},
      {"huge_target_id", replace(kValidScenario, "id: 101", "id: 4294967296"), 18, "id"},
      {"unknown_target_key", replace(kValidScenario, "start_time_s: 5", "start_tme_s: 5"), 21,
       "start_tme_s"},
      {"missing_max_range", replace(kValidScenario, "    max_range_m: 250000\n", ""), 5,
       "max_range_m"},
      {"unknown_radar_key", replace(kValidScenario, "sigma_range_m: 100.0", "sigma_rnge_m: 100.0"),
       9, "unknown key 'sigma_rnge_m'"},
      {"zero_max_range", replace(kValidScenario, "max_range_m: 250000", "max_range_m: 0"), 14,
       "max_range_m"},
      {"infinite_bias", replace(kValidScenario, "range_offset_m: 10", "range_offset_m: .inf"), 16,
       "range_offset_m"},
      {"missing_bias",
       replace(kValidScenario,
               "    bias: {range_offset_m: 10, range_gain: 0.001, "
               "azimuth_offset_rad: 0.002}\n",
               ""),
       5, "bias"},
      {"bad_sigma", replace(kValidScenario, "sigma_range_m: 100.0", "sigma_range_m: -5"), 9,
       "sigma_range_m"},
      {"duplicate_target",
       std::string(kValidScenario) +
           "  - {id: 101, speed_mps: 200, altitude_m: 5000, waypoints: [[45, 15], [45, 16]]}\n",
       23, "duplicate"},
      {"bad_yaml", replace(kValidScenario, "altitude_m: 6000", "altitude_m: [6000"), 21, ""},
      {"zero_bank",
       replace(kValidScenario, "start_time_s: 5\n", "start_time_s: 5\n    bank_deg: 0\n"), 22,
       "bank_deg"},
      {"steep_bank",
       replace(kValidScenario, "start_time_s: 5\n", "start_time_s: 5\n    bank_deg: 61\n"), 22,
       "bank_deg"},
      {"text_bank",
       replace(kValidScenario, "start_time_s: 5\n", "start_time_s: 5\n    bank_deg: steep\n"), 22,
       "bank_deg"},
      // 7.9 km east, then south: the 90 deg turn at 250 m/s and 25 deg bank
      // has a radius of 13.7 km and takes 13.7 km of each leg.
      {"turn_too_wide",
       replace(kValidScenario, "[[45.5, 15.5], [44.5, 17.5]]",
               "[[45.5, 15.5], [45.5, 15.6], [44.5, 15.6]]"),
       22, "take 13.7 km"},
      {"reversal",
       replace(kValidScenario, "[[45.5, 15.5], [44.5, 17.5]]",
               "[[45.5, 15.5], [45.5, 16.5], [45.5, 15.0]]"),
       22, "reverses"},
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

TEST(ScenarioReaderTest, ReadsTheBankAngleOfTurns) {
  const std::string text =
      replace(replace(kValidScenario, "start_time_s: 5\n", "start_time_s: 5\n    bank_deg: 30\n"),
              "[[45.5, 15.5], [44.5, 17.5]]", "[[45.5, 15.5], [45.5, 16.5], [44.5, 16.5]]");
  const Result<Scenario> scenario = io::read_scenario_yaml(write_temp("bank.yaml", text));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  EXPECT_DOUBLE_EQ(scenario->targets[0].bank_rad, deg_to_rad(30.0));
  // A steeper bank makes a tighter turn: the 7.9 km leg of turn_too_wide
  // takes a 90 deg turn at 250 m/s from a bank of 45 deg (radius 6.4 km).
  const std::string tight =
      replace(replace(kValidScenario, "start_time_s: 5\n", "start_time_s: 5\n    bank_deg: 45\n"),
              "[[45.5, 15.5], [44.5, 17.5]]", "[[45.5, 15.5], [45.5, 15.6], [44.5, 15.6]]");
  EXPECT_TRUE(io::read_scenario_yaml(write_temp("tight.yaml", tight)).ok());
}

TEST(ScenarioReaderTest, ReadsABiasDriftAndRefusesATypoInIt) {
  const std::string drift =
      "    bias: {range_offset_m: 10, range_gain: 0.001, azimuth_offset_rad: 0.002}\n"
      "    drift_per_hour: {range_offset_m: 2.5, azimuth_offset_rad: 0.0001}\n";
  const std::string text = replace(
      kValidScenario,
      "    bias: {range_offset_m: 10, range_gain: 0.001, azimuth_offset_rad: 0.002}\n", drift);
  const Result<Scenario> scenario = io::read_scenario_yaml(write_temp("drift.yaml", text));
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const RadarBias& d = scenario->radars[0].drift_per_hour;
  EXPECT_EQ(d.range_offset_m, 2.5);
  EXPECT_EQ(d.range_gain, 0.0);
  EXPECT_EQ(d.azimuth_offset_rad, 0.0001);
  // Without the key there is no drift.
  const Result<Scenario> plain = io::read_scenario_yaml(write_temp("plain.yaml", kValidScenario));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(plain->radars[0].drift_per_hour.range_offset_m, 0.0);
  const Result<Scenario> typo = io::read_scenario_yaml(write_temp(
      "typo.yaml",
      replace(text, "drift_per_hour: {range_offset_m", "drift_per_hour: {range_ofset_m")));
  ASSERT_FALSE(typo.ok());
  EXPECT_NE(typo.error().find(":17:"), std::string::npos) << typo.error();
  EXPECT_NE(typo.error().find("range_ofset_m"), std::string::npos) << typo.error();
}

TEST(ScenarioReaderTest, MissingFileFailsNamingIt) {
  const Result<Scenario> scenario = io::read_scenario_yaml("/nonexistent/scenario.yaml");
  ASSERT_FALSE(scenario.ok());
  EXPECT_NE(scenario.error().find("/nonexistent/scenario.yaml"), std::string::npos);
}

}  // namespace
}  // namespace radbias
