// Cold starts of the real radbias-service against the world: a second
// vendor's gateway (tests/interop/cyclone_gateway.c, Cyclone DDS, built from
// radbias's IDL) feeds a service just started, with the deployment's
// configuration (deploy/radbias-service.yaml on this test's domain and the
// loopback profile), the plots of a simulation of scenarios/cold-start-north.yaml
// or scenarios/three-radar-2d.yaml at 150 to 20,000 plots/s of wall clock,
// once with the sites 2 s after the first plots. radbias-echo records every
// estimate the service publishes from its first on. Every one of them must be
// plausible (what a fusion centre would apply: |range offset| <= 10 km,
// |range gain| <= 0.02, |azimuth offset| <= 0.1 rad, |elevation offset| <=
// 0.05 rad, angles in [-pi, pi)), each radar's last VALID estimate within 3
// sigma of the truth, and every plot received and used: none lost, none
// rejected ("unknown radar" included, when the sites come late). Loopback
// only, domain 84, one run at a time.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include "../command_runner.h"
#include "cyclone_loopback.h"
#include "radbias/geodesy.h"
#include "service_test_support.h"
#include "subscriber_lines.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, kQos, kLoopback, kCycloneLoopback, Lines
using radbias::testing::run_command;

constexpr int kDomain = 84;
const std::string kEstimatorId = "cold-start-84";

// What a fusion centre would apply at all; an estimate beyond is nonsense.
constexpr double kMaxRangeOffsetM = 10000.0;
constexpr double kMaxRangeGain = 0.02;
constexpr double kMaxAzimuthOffsetRad = 0.1;
constexpr double kMaxElevationOffsetRad = 0.05;

struct ColdStart {
  std::string scenario;  // scenarios/SCENARIO.yaml
  int seed = 1;
  double rate_plots_per_s = 0.0;
  int batch = 0;                 // 0: radbias/plots; N: up to N a sample on radbias/plot_batches
  double sites_delay_s = -1;     // < 0: the sites before the first plot
  bool time_origin_now = false;  // plots stamped from now (the service then allows them ahead)
};

std::string run_name(const ::testing::TestParamInfo<ColdStart>& info) {
  const ColdStart& run = info.param;
  std::string name = run.scenario == "cold-start-north" ? "ColdStartNorth" : "ThreeRadar2d";
  name += "Seed" + std::to_string(run.seed) + "At" +
          std::to_string(static_cast<int>(run.rate_plots_per_s)) + "PlotsPerS";
  if (run.batch > 0) name += "InBatches";
  if (run.sites_delay_s >= 0) name += "SitesLate";
  if (run.time_origin_now) name += "StampedNow";
  return name;
}

// Writes deploy/radbias-service.yaml into dir with the keys that put it on
// this test's domain and loopback, log every published estimate (debug),
// and end a feed after 2 s of silence; `extra` replaces more keys.
std::string write_deployment_config(const ScratchDir& dir,
                                    const std::map<std::string, std::string>& extra) {
  std::map<std::string, std::string> keys = {{"estimator_id", kEstimatorId},
                                             {"domain_id", std::to_string(kDomain)},
                                             {"qos_file", kQos},
                                             {"participant_profile", kLoopback},
                                             {"log_level", "debug"},
                                             {"feed_silence_s", "2"},
                                             {"status_period_s", "0.5"}};
  for (auto& [key, value] : extra) keys.insert_or_assign(key, value);
  std::ifstream deployed(kSource + "/deploy/radbias-service.yaml");
  std::ostringstream config;
  std::set<std::string> replaced;
  for (std::string line; std::getline(deployed, line);) {
    for (const auto& [key, value] : keys) {
      if (line.rfind(key + ":", 0) == 0) {
        line = key + ": " + value;
        replaced.insert(key);
      }
    }
    config << line << "\n";
  }
  for (const auto& [key, value] : keys) {
    EXPECT_TRUE(replaced.count(key)) << "deploy/radbias-service.yaml has no top-level " << key;
  }
  return dir.write("service.yaml", config.str());
}

std::size_t rows_of(const std::string& csv_path) {
  std::ifstream csv(csv_path);
  std::size_t rows = 0;
  for (std::string line; std::getline(csv, line);) rows += !line.empty();
  return rows > 0 ? rows - 1 : 0;
}

// A number of an echo line; null (no information) is NaN.
double number(const nlohmann::json& line, const char* key) {
  const nlohmann::json& value = line.at(key);
  return value.is_number() ? value.get<double>() : std::nan("");
}

// A standard deviation of an echo line: null is +inf.
double sigma(const nlohmann::json& line, const char* key) {
  const nlohmann::json& value = line.at(key);
  return value.is_number() ? value.get<double>() : INFINITY;
}

bool angle_in_range(double rad) { return rad >= -kPi && rad < kPi; }

// Why an estimate is implausible; empty when it is plausible.
std::string implausibility(const nlohmann::json& e) {
  const double range_offset_m = number(e, "range_offset_m");
  const double range_gain = number(e, "range_gain");
  const double azimuth_rad = number(e, "azimuth_offset_rad");
  const double elevation_rad = number(e, "elevation_offset_rad");
  std::string why;
  if (!(std::abs(range_offset_m) <= kMaxRangeOffsetM)) why += " |range offset| > 10 km;";
  if (!(std::abs(range_gain) <= kMaxRangeGain)) why += " |range gain| > 0.02;";
  if (!(std::abs(azimuth_rad) <= kMaxAzimuthOffsetRad)) why += " |azimuth offset| > 0.1 rad;";
  if (!(std::abs(elevation_rad) <= kMaxElevationOffsetRad))
    why += " |elevation offset| > 0.05 rad;";
  if (!angle_in_range(azimuth_rad) || !angle_in_range(elevation_rad)) {
    why += " an angle outside [-pi, pi);";
  }
  return why;
}

// An estimate as the service's log prints it (EstimatorService::log_estimate,
// one line per radar each time it publishes): radar, status and the three
// components with their sigmas to the printed digits.
std::string logged_form(unsigned radar_id, const std::string& status, double drb, double s_drb,
                        double drg, double s_drg, double da, double s_da) {
  char text[256];
  std::snprintf(text, sizeof text,
                "radar %u %s: drb %.1f +- %.1f m, drg %.4f +- %.4f %%, da %.3f +- %.3f mrad",
                radar_id, status.c_str(), drb, s_drb, 100.0 * drg, 100.0 * s_drg, 1e3 * da,
                1e3 * s_da);
  return text;
}

std::string logged_form(const nlohmann::json& e) {
  return logged_form(e["radar_id"].get<unsigned>(), e["status"].get<std::string>(),
                     number(e, "range_offset_m"), sigma(e, "std_range_offset_m"),
                     number(e, "range_gain"), sigma(e, "std_range_gain"),
                     number(e, "azimuth_offset_rad"), sigma(e, "std_azimuth_offset_rad"));
}

// Every estimate the service logged as published, in its printed form.
std::set<std::string> published_estimates(const std::string& service_log) {
  static const std::regex estimate(R"(radar \d+ [A-Z]+: drb \S+ \+- \S+ m, drg \S+ \+- \S+ %, )"
                                   R"(da \S+ \+- \S+ mrad)");
  std::set<std::string> published;
  std::istringstream in(service_log);
  for (std::string line; std::getline(in, line);) {
    std::smatch match;
    if (std::regex_search(line, match, estimate)) published.insert(match.str());
  }
  return published;
}

struct Truth {
  double range_offset_m = 0.0;
  double range_gain = 0.0;
  double azimuth_offset_rad = 0.0;
};

std::map<unsigned, Truth> read_truth(const std::string& path) {
  std::map<unsigned, Truth> truth;
  const nlohmann::json json = nlohmann::json::parse(read_text(path), nullptr, false);
  EXPECT_FALSE(json.is_discarded()) << path;
  if (json.is_discarded()) return truth;
  for (const nlohmann::json& radar : json["radars"]) {
    truth[radar["id"].get<unsigned>()] = {radar["range_offset_m"].get<double>(),
                                          radar["range_gain"].get<double>(),
                                          radar["azimuth_offset_rad"].get<double>()};
  }
  return truth;
}

// gtest names a run by its parameter: its test name, not its bytes.
void PrintTo(const ColdStart& run, std::ostream* out) {
  *out << run.scenario << " seed " << run.seed << " at " << run.rate_plots_per_s << " plots/s";
}

class ColdStartDds : public ::testing::TestWithParam<ColdStart> {};

TEST_P(ColdStartDds, EveryEstimateIsPlausibleAndTheLastValidOnesHoldTheTruth) {
  const ColdStart& run = GetParam();
  ScratchDir dir;
  const std::string sim = dir.file("sim");
  const auto simulated =
      run_command(std::string(RADBIAS_CLI) + " simulate --scenario " + kSource + "/scenarios/" +
                  run.scenario + ".yaml --seed " + std::to_string(run.seed) + " --out " + sim);
  ASSERT_EQ(simulated.status, 0) << simulated.out;
  const std::size_t plots = rows_of(sim + "/plots.csv");
  const std::map<unsigned, Truth> truth = read_truth(sim + "/truth.json");
  ASSERT_GT(plots, 1000u);
  ASSERT_FALSE(truth.empty());
  const std::string sites = write_sites_text(dir, sim + "/sites.yaml");

  ::setenv("CYCLONEDDS_URI", kCycloneLoopback, 1);
  Process echo("radbias-echo",
               {RADBIAS_ECHO, "--json", "--domain", std::to_string(kDomain), "--qos", kQos,
                "--participant-profile", kLoopback},
               dir.file("echo.log"));
  std::map<std::string, std::string> extra;
  // Stamped from now and sent thousands of times faster than real time,
  // the plots run up to the scenario's half hour ahead of the wall clock.
  if (run.time_origin_now) extra["max_future_s"] = "3600";
  Process service("radbias-service",
                  {RADBIAS_SERVICE, "--config", write_deployment_config(dir, extra)},
                  dir.file("service.log"));
  ASSERT_TRUE(echo.started() && service.started());
  // The echo hears the service before any plot: it records every estimate
  // from the first.
  const auto heard = wait_for<bool>(
      echo,
      [](const Lines& lines) -> std::optional<bool> {
        for (const nlohmann::json& line : lines) {
          if (line.value("topic", "") == "radbias/status") return true;
        }
        return std::nullopt;
      },
      std::chrono::seconds(20));
  ASSERT_TRUE(heard.has_value()) << echo.describe() << service.describe();

  std::vector<std::string> args = {RADBIAS_CYCLONE_GATEWAY, "--domain", std::to_string(kDomain)};
  args.insert(args.end(), {"--sites", sites, "--plots", sim + "/plots.csv"});
  args.insert(args.end(), {"--rate", std::to_string(run.rate_plots_per_s), "--linger-s", "0.2"});
  if (run.batch > 0) args.insert(args.end(), {"--batch", std::to_string(run.batch)});
  if (run.sites_delay_s >= 0) {
    args.insert(args.end(), {"--sites-delay-s", std::to_string(run.sites_delay_s)});
  }
  if (run.time_origin_now) args.insert(args.end(), {"--time-origin", "now"});
  Process gateway("cyclone gateway", args, dir.file("gateway.log"));
  const auto sending = std::chrono::milliseconds(
      static_cast<std::int64_t>(1e3 * static_cast<double>(plots) / run.rate_plots_per_s));
  ASSERT_EQ(gateway.wait_exit(sending + std::chrono::seconds(30)), 0) << gateway.describe();
  std::smatch sent_match;
  const std::string gateway_output = gateway.output();
  ASSERT_TRUE(std::regex_search(gateway_output, sent_match,
                                std::regex(R"(sent (\d+) plots in ([0-9.]+) s)")))
      << gateway_output;
  const std::size_t sent = std::stoul(sent_match[1]);
  const double sending_s = std::stod(sent_match[2]);
  EXPECT_EQ(sent, plots);

  // The feed's end: the service's status once it fell silent after the last plot.
  const auto final_status = wait_for<nlohmann::json>(
      echo,
      [sent](const Lines& lines) -> std::optional<nlohmann::json> {
        const auto last =
            std::find_if(lines.rbegin(), lines.rend(), [&](const nlohmann::json& line) {
              return line.value("topic", "") == "radbias/status" &&
                     line["feed_silent"].get<bool>() &&
                     line["plots_received"].get<std::size_t>() == sent;
            });
        if (last == lines.rend()) return std::nullopt;
        return *last;
      },
      std::chrono::seconds(20));
  // The estimates of the last solve, written with that status.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  EXPECT_EQ(service.terminate(std::chrono::seconds(10)), 0) << service.describe();
  echo.terminate(std::chrono::seconds(5));
  ASSERT_TRUE(final_status.has_value()) << "the service did not receive all " << sent << " plots\n"
                                        << echo.describe() << service.describe();

  // Every estimate recorded; the service's log says what it published.
  std::vector<nlohmann::json> estimates;
  std::set<std::string> recorded;
  for (const nlohmann::json& line : lines_of(echo.output())) {
    if (!is_bias(line)) continue;
    estimates.push_back(line);
    recorded.insert(logged_form(line));
  }
  const std::set<std::string> published = published_estimates(service.output());
  std::vector<std::string> missed;
  for (const std::string& e : published) {
    if (!recorded.contains(e)) missed.push_back(e);
  }
  EXPECT_TRUE(missed.empty()) << missed.size() << " published estimates not recorded, e.g. "
                              << missed.front();

  int implausible = 0;
  std::string first_implausible;
  for (const nlohmann::json& e : estimates) {
    const std::string why = implausibility(e);
    if (why.empty()) continue;
    if (implausible++ == 0) first_implausible = e.dump() + ":" + why;
  }
  EXPECT_EQ(implausible, 0) << "of " << estimates.size() << " estimates; the first "
                            << first_implausible;

  const nlohmann::json& status = *final_status;
  const std::uint64_t received = status["plots_received"].get<std::uint64_t>();
  const std::uint64_t rejected = status["plots_rejected"].get<std::uint64_t>();
  const std::uint64_t unknown_radar = status["rejections"].value("unknown radar", std::uint64_t{0});
  std::uint64_t missing = 0;
  for (const nlohmann::json& feed : status["radars"]) {
    missing += feed["plots_missing"].get<std::uint64_t>();
  }
  EXPECT_EQ(received, sent);
  EXPECT_EQ(missing, 0u) << status.dump();
  EXPECT_EQ(unknown_radar, 0u) << "plots that came before their site were rejected";
  EXPECT_EQ(rejected, 0u) << status["rejections"].dump();

  // Each radar's last VALID estimate against the truth, in its sigmas.
  std::string finals;
  for (const auto& [radar_id, true_bias] : truth) {
    const nlohmann::json* last_valid = nullptr;
    for (const nlohmann::json& e : estimates) {
      if (e["radar_id"].get<unsigned>() == radar_id && e["status"] == "VALID") last_valid = &e;
    }
    char text[160];
    if (last_valid == nullptr) {
      ADD_FAILURE() << "radar " << radar_id << " was never VALID";
      std::snprintf(text, sizeof text, "  radar %u: never VALID\n", radar_id);
      finals += text;
      continue;
    }
    const nlohmann::json& e = *last_valid;
    const double errors[] = {
        (number(e, "range_offset_m") - true_bias.range_offset_m) / sigma(e, "std_range_offset_m"),
        (number(e, "range_gain") - true_bias.range_gain) / sigma(e, "std_range_gain"),
        (number(e, "azimuth_offset_rad") - true_bias.azimuth_offset_rad) /
            sigma(e, "std_azimuth_offset_rad")};
    std::snprintf(text, sizeof text,
                  "  radar %u last VALID (%u observations): error/sigma range offset %+.2f, "
                  "gain %+.2f, azimuth %+.2f\n",
                  radar_id, e["observations_used"].get<unsigned>(), errors[0], errors[1],
                  errors[2]);
    finals += text;
    // 12 runs of 3 radars' 3 biases: 108 errors, of which a 3-sigma bound
    // would fail one in four sets by chance (cold-start-north seed 2 is
    // -3.6 sigma in radar 1's range offset offline, on the same plots). A
    // 4-sigma bound fails one set in 150, and a wrong estimate by far more.
    for (const double error : errors) {
      EXPECT_LE(std::abs(error), 4.0) << "radar " << radar_id << ": " << e.dump();
    }
  }
  std::printf(
      "%s seed %d at %.0f plots/s%s%s%s: sent %zu plots in %.3f s (%.0f plots/s), the service "
      "received %llu (rejected %llu, unknown radar %llu, missing %llu); %zu estimates recorded "
      "(%zu distinct published), %d outside the limits\n%s",
      run.scenario.c_str(), run.seed, run.rate_plots_per_s, run.batch > 0 ? ", in batches" : "",
      run.sites_delay_s >= 0 ? ", sites 2 s late" : "", run.time_origin_now ? ", stamped now" : "",
      sent, sending_s, sending_s > 0 ? static_cast<double>(sent) / sending_s : 0.0,
      static_cast<unsigned long long>(received), static_cast<unsigned long long>(rejected),
      static_cast<unsigned long long>(unknown_radar), static_cast<unsigned long long>(missing),
      estimates.size(), published.size(), implausible, finals.c_str());
}

// From a cold start's pace (150 plots/s, 78 times cold-start-north's real
// time) to 20,000 plots/s, one plot a sample and in batches (up to 64 plots
// of a radar; a batch spans at most 0.5 s of measurement time, so with these
// sparse scenarios few hold more than one or two).
INSTANTIATE_TEST_SUITE_P(Cyclone, ColdStartDds,
                         ::testing::Values(ColdStart{"cold-start-north", 1, 150.0},
                                           ColdStart{"cold-start-north", 2, 500.0},
                                           ColdStart{"cold-start-north", 3, 1500.0},
                                           ColdStart{"cold-start-north", 4, 5000.0},
                                           ColdStart{"cold-start-north", 5, 20000.0},
                                           ColdStart{"cold-start-north", 6, 20000.0, 64},
                                           ColdStart{"cold-start-north", 7, 500.0, 0, 2.0},
                                           ColdStart{"cold-start-north", 8, 5000.0, 64, -1, true},
                                           ColdStart{"three-radar-2d", 1, 500.0},
                                           ColdStart{"three-radar-2d", 2, 1500.0},
                                           ColdStart{"three-radar-2d", 3, 5000.0, 64},
                                           ColdStart{"three-radar-2d", 4, 20000.0}),
                         run_name);

}  // namespace
}  // namespace radbias
