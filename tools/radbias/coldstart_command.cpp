// `radbias coldstart --runs N`: a campaign of cold starts of the service's
// estimator in process (docs/online.md, "A solve that cannot run away";
// figures in docs/results.md). Each run starts an OnlineEstimator with the
// shipped configuration's estimator (deploy/radbias-service.yaml) and hands it
// one seed's plots of a scenario as a fusion centre's network would: each
// radar's feed late by its own latency, the radars' sites in a random order
// over the first minutes, some of them after their first plots, at a delivery
// rate between 1 and 100 times real time (which decides how much
// measurement time the caller's wall-clock patience for a site is worth).
// Every estimate the service would publish (every change of the estimate's
// sequence) is checked against the plausibility limits and the angle range;
// the final VALID estimates against the truth.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <numbers>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"

namespace radbias::tools {
namespace {

// The estimator of deploy/radbias-service.yaml, on one thread: the runs are
// spread over the threads.
OnlineEstimatorOptions shipped_options() {
  OnlineEstimatorOptions o = deployed_service_options();
  o.threads = 1;
  return o;
}

// The service's patience for a site, wall clock (estimator.pending_site_s).
constexpr double kPendingSiteWallS = 60.0;

struct ColdStartArgs {
  std::vector<std::string> scenarios{"scenarios/cold-start-north.yaml",
                                     "scenarios/three-radar-2d.yaml"};
  int runs = 1000;
  std::uint64_t seed0 = 1;
  int threads = 0;
  std::string json_path;
};

struct RunResult {
  std::string scenario;
  std::uint64_t seed = 0;
  double rate = 1.0;
  int published = 0;  // radar estimates with a solution, over every update
  int outside = 0;    // of those, outside the limits or an angle out of range
  int final_valid = 0;
  int final_within_3_sigma = 0;  // of the final VALID radars, every component
  double worst_sigma = 0.0;
  std::int64_t unknown_radar = 0;
  std::int64_t rejected_solves = 0;
  double first_estimate_s = std::numeric_limits<double>::quiet_NaN();  // measurement time
  std::string error;
};

bool in_range(double angle_rad) {
  return angle_rad >= -std::numbers::pi && angle_rad < std::numbers::pi;
}

bool plausible(const RadarBias& b, const PlausibilityLimits& limits) {
  return implausible_component(b, limits, EstimatedComponents{}).empty() &&
         in_range(b.azimuth_offset_rad) && in_range(b.elevation_offset_rad);
}

RunResult run_one(const Scenario& scenario, const std::string& name, std::uint64_t seed) {
  RunResult result;
  result.scenario = name;
  result.seed = seed;
  std::mt19937_64 random(seed * 7919 + 17);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double rates[] = {1.0, 3.0, 10.0, 30.0, 100.0};
  result.rate = rates[random() % 5];
  const std::vector<Radar> radars = scenario_radars(scenario);
  const int n = static_cast<int>(radars.size());
  // Each radar's feed arrives late by its own latency (up to 1.5 s of
  // measurement time), and its site at its own moment: at once, within the
  // first two minutes, or (one run in four) some wall-clock seconds after
  // its first plots, as from a gateway that publishes sites late.
  std::vector<double> latency_s(n);
  std::vector<double> site_s(n);
  const bool late_sites = random() % 4 == 0;
  for (int i = 0; i < n; ++i) {
    latency_s[i] = 1.5 * uniform(random);
    site_s[i] = late_sites ? (0.5 + 2.0 * uniform(random)) * result.rate : 120.0 * uniform(random);
  }
  struct Arrival {
    double at_s;
    int radar;
    Plot plot;
  };
  std::vector<Arrival> arrivals;
  double first_s = std::numeric_limits<double>::infinity();
  for (const SimulatedPlot& p : simulate(scenario, seed)) {
    int i = 0;
    while (i < n && radars[i].id != p.plot.radar_id) ++i;
    arrivals.push_back({p.plot.time_s + latency_s[i], i, p.plot});
    first_s = std::min(first_s, p.plot.time_s);
  }
  std::stable_sort(arrivals.begin(), arrivals.end(),
                   [](const Arrival& a, const Arrival& b) { return a.at_s < b.at_s; });

  const OnlineEstimatorOptions options = shipped_options();
  OnlineEstimator estimator(options);
  std::vector<bool> added(n, false);
  // Measurement time at which a radar began to wait for its site.
  std::vector<double> waiting_since(n, std::numeric_limits<double>::quiet_NaN());
  int sequence = -1;
  std::vector<RadarEstimateState> last_valid(n);
  std::vector<bool> has_valid(n, false);
  for (const Arrival& a : arrivals) {
    for (int i = 0; i < n; ++i) {
      if (!added[i] && a.at_s >= first_s + site_s[i]) {
        if (auto set = estimator.set_radar(radars[i]); !set) {
          result.error = set.error();
          return result;
        }
        added[i] = true;
      }
    }
    estimator.add_plot(a.plot);
    // The service's wall-clock patience: pending_site_s of wall clock is
    // rate times as much measurement time.
    for (const std::uint16_t id : estimator.plots_pending_site() > 0
                                      ? estimator.radars_waiting_for_site()
                                      : std::vector<std::uint16_t>{}) {
      int i = 0;
      while (i < n && radars[i].id != id) ++i;
      if (i == n) continue;
      if (std::isnan(waiting_since[i])) waiting_since[i] = a.at_s;
      if (a.at_s - waiting_since[i] > kPendingSiteWallS * result.rate) estimator.give_up_site(id);
    }
    const OnlineEstimate& estimate = estimator.estimate();
    if (estimate.sequence == sequence) continue;
    sequence = estimate.sequence;
    for (std::size_t k = 0; k < estimate.radars.size(); ++k) {
      const RadarEstimateState& state = estimate.radars[k];
      if (!state.has_solution) continue;
      if (std::isnan(result.first_estimate_s)) result.first_estimate_s = estimate.clock_s - first_s;
      ++result.published;
      if (!plausible(state.bias, options.limits)) ++result.outside;
      int i = 0;
      while (i < n && radars[i].id != state.radar_id) ++i;
      if (i < n && state.status == BiasStatus::kValid) {
        last_valid[i] = state;
        has_valid[i] = true;
      }
    }
  }
  estimator.flush_silent();
  for (int i = 0; i < n; ++i) {
    if (!has_valid[i]) continue;
    ++result.final_valid;
    const RadarBias truth = bias_at(scenario.radars[i], last_valid[i].newest_observation_time_s);
    const RadarBias& b = last_valid[i].bias;
    const RadarBias& sd = last_valid[i].std;
    const double errors[] = {
        (b.range_offset_m - truth.range_offset_m) / sd.range_offset_m,
        (b.range_gain - truth.range_gain) / sd.range_gain,
        (b.azimuth_offset_rad - truth.azimuth_offset_rad) / sd.azimuth_offset_rad};
    double worst = 0.0;
    for (const double e : errors) worst = std::max(worst, std::isfinite(e) ? std::abs(e) : 1e300);
    result.worst_sigma = std::max(result.worst_sigma, worst);
    if (worst <= 3.0) ++result.final_within_3_sigma;
  }
  const OnlineCounters& counters = estimator.counters();
  result.unknown_radar = counters.rejected[static_cast<int>(PlotRejection::kUnknownRadar)];
  for (const std::int64_t c : counters.solves_rejected) result.rejected_solves += c;
  return result;
}

int run_campaign(const ColdStartArgs& args) {
  std::vector<Scenario> scenarios;
  for (const std::string& path : args.scenarios) {
    auto scenario = io::read_scenario_yaml(path);
    if (!scenario) {
      std::cerr << "radbias coldstart: " << scenario.error() << "\n";
      return 1;
    }
    // The campaign holds each radar's estimate to its radar's truth: the
    // channels of a radar whose channels are separate (which the service's
    // estimator takes) would be held to the wrong one.
    for (const SimulatedRadar& radar : scenario->radars) {
      if (radar.radar.separate_channels) {
        std::cerr << "radbias coldstart: " << path << ": radar " << radar.radar.id
                  << " has channels: separate, which radbias coldstart does not take yet\n";
        return 1;
      }
    }
    scenarios.push_back(std::move(scenario).value());
  }
  std::vector<RunResult> results(args.runs);
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::mutex progress;
  const int threads = args.threads > 0
                          ? args.threads
                          : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto work = [&] {
    for (int r = next++; r < args.runs; r = next++) {
      const std::size_t s = static_cast<std::size_t>(r) % scenarios.size();
      results[r] = run_one(scenarios[s], scenarios[s].name, args.seed0 + r);
      const int finished = ++done;
      if (finished % 50 == 0 || finished == args.runs) {
        const std::lock_guard<std::mutex> lock(progress);
        std::fprintf(stderr, "radbias coldstart: %d of %d runs\n", finished, args.runs);
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();

  nlohmann::json per_scenario = nlohmann::json::object();
  nlohmann::json runs = nlohmann::json::array();
  bool failed = false;
  std::printf("%-18s %6s %10s %8s %12s %14s %14s %10s %12s\n", "scenario", "runs", "published",
              "outside", "final VALID", "within 3 sigma", "runs all in 3", "unknown",
              "first est s");
  for (const Scenario& scenario : scenarios) {
    int count = 0, published = 0, outside = 0, valid = 0, within = 0, runs_all = 0;
    std::int64_t unknown = 0;
    std::vector<double> first;
    for (const RunResult& r : results) {
      if (r.scenario != scenario.name) continue;
      if (!r.error.empty()) {
        std::fprintf(stderr, "radbias coldstart: %s seed %llu: %s\n", r.scenario.c_str(),
                     static_cast<unsigned long long>(r.seed), r.error.c_str());
        failed = true;
        continue;
      }
      ++count;
      published += r.published;
      outside += r.outside;
      valid += r.final_valid;
      within += r.final_within_3_sigma;
      runs_all += r.final_valid > 0 && r.final_within_3_sigma == r.final_valid ? 1 : 0;
      unknown += r.unknown_radar;
      if (std::isfinite(r.first_estimate_s)) first.push_back(r.first_estimate_s);
      runs.push_back({{"scenario", r.scenario},
                      {"seed", r.seed},
                      {"rate", r.rate},
                      {"published", r.published},
                      {"outside", r.outside},
                      {"final_valid", r.final_valid},
                      {"final_within_3_sigma", r.final_within_3_sigma},
                      {"worst_sigma", r.worst_sigma},
                      {"unknown_radar", r.unknown_radar},
                      {"rejected_solves", r.rejected_solves},
                      {"first_estimate_s", r.first_estimate_s}});
    }
    std::sort(first.begin(), first.end());
    const double median_first = first.empty() ? std::nan("") : first[first.size() / 2];
    std::printf("%-18s %6d %10d %8d %12d %13.2f%% %13.2f%% %10lld %12.0f\n", scenario.name.c_str(),
                count, published, outside, valid, valid > 0 ? 100.0 * within / valid : 0.0,
                count > 0 ? 100.0 * runs_all / count : 0.0, static_cast<long long>(unknown),
                median_first);
    per_scenario[scenario.name] = {{"runs", count},
                                   {"published", published},
                                   {"outside", outside},
                                   {"final_valid", valid},
                                   {"final_within_3_sigma", within},
                                   {"runs_all_within_3_sigma", runs_all},
                                   {"unknown_radar", unknown},
                                   {"median_first_estimate_s", median_first}};
    if (outside > 0) failed = true;
  }
  if (!args.json_path.empty()) {
    std::ofstream out(args.json_path);
    out << nlohmann::json{{"scenarios", per_scenario}, {"runs", runs}}.dump(1) << "\n";
    if (!out) {
      std::cerr << "radbias coldstart: cannot write " << args.json_path << "\n";
      return 1;
    }
  }
  // Exit 3 when an estimate outside the limits was published: the campaign's
  // one hard rule.
  return failed ? 3 : 0;
}

}  // namespace

Command add_coldstart_command(CLI::App& app) {
  auto args = std::make_shared<ColdStartArgs>();
  CLI::App* sub = app.add_subcommand(
      "coldstart",
      "cold starts of the service's estimator in process over seeds, delivery rates, radar join "
      "orders and late sites: every published estimate checked");
  sub->add_option("--scenario", args->scenarios,
                  "scenario YAML, repeatable (default: cold-start-north and three-radar-2d); runs "
                  "alternate between them")
      ->check(CLI::ExistingFile);
  sub->add_option("--runs", args->runs, "number of runs")->check(CLI::Range(1, 1000000));
  sub->add_option("--seed0", args->seed0, "seed of the first run (run r uses seed0 + r)");
  sub->add_option("--threads", args->threads, "worker threads (default: one per core)")
      ->check(CLI::Range(1, 1024));
  sub->add_option("--json", args->json_path, "also write every run's figures here");
  return [args] { return run_campaign(*args); };
}

}  // namespace radbias::tools
