// Benchmarks of each stage of the core for 1e3 to 1e6 observations and 2 to
// 16 radars, with the complexity fitted, and of the whole offline estimate on
// the national networks of 24, 48 and 60 radars, by phase too, and of the
// service's window re-solves on the 2D networks of 24 and 60 radars
// (docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>
#include <tuple>

#include "radbias/estimator.h"
#include "radbias/io/memory_advice.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/snapshot.h"
#include "radbias/normal_equations.h"
#include "radbias/online_estimator.h"
#include "radbias/pruning.h"
#include "radbias/pruning_oracle.h"
#include "radbias/simulator.h"
#include "radbias/solver.h"
#include "radbias/synchroniser.h"

namespace radbias {
namespace {

// One synchronised pair before linearisation.
struct Pair {
  int index_a;
  Polar m_a;
  int index_b;
  Polar m_b;
  Eigen::Matrix3d covariance_b;
  std::uint32_t target_id;
  double time_s;
};

struct Workload {
  std::vector<RadarModel> radars;
  BiasLayout layout;
  std::vector<std::pair<int, Plot>> plots;  // radar index, plot; time order
  std::vector<Pair> pairs;
  std::vector<Observation> observations;
};

// Radars on a circle of 60 km around 45 N 16 E, targets on straight lines
// across it, enough of them for about `observations` pairs in 1200 s.
Scenario make_scenario(int radar_count, int observations) {
  Scenario scenario;
  scenario.duration_s = 1200.0;
  for (int i = 0; i < radar_count; ++i) {
    const double angle = 2.0 * kPi * i / radar_count;
    SimulatedRadar r;
    r.radar.id = static_cast<std::uint16_t>(i + 1);
    r.radar.site = {deg_to_rad(45.0 + 0.54 * std::cos(angle)),
                    deg_to_rad(16.0 + 0.76 * std::sin(angle)), 100.0};
    r.radar.noise = {100.0, 0.0087, 0.0087};
    r.radar.scan_period_s = 2.0;
    r.scan_phase_s = 2.0 * i / radar_count;
    r.max_range_m = 400000.0;
    r.min_elevation_rad = -0.1;
    r.bias = {1000.0 - 150.0 * i, 0.001 * (i % 5), 0.002 * (i % 7) - 0.006, 0.0};
    scenario.radars.push_back(r);
  }
  const double per_target = (radar_count - 1.0) * radar_count * scenario.duration_s / 2.0;
  const int targets = std::max(1, static_cast<int>(std::ceil(observations / per_target)));
  for (int t = 0; t < targets; ++t) {
    const double heading = 2.0 * kPi * (t * 0.618034 - std::floor(t * 0.618034));
    const double offset = 0.3 * std::sin(1.7 * t);
    SimulatedTarget target;
    target.id = static_cast<std::uint32_t>(t + 1);
    target.speed_mps = 250.0;
    target.altitude_m = 3000.0 + 1000.0 * (t % 8);
    target.waypoints = {{deg_to_rad(45.0 + offset - 1.4 * std::cos(heading)),
                         deg_to_rad(16.0 - offset - 2.0 * std::sin(heading))},
                        {deg_to_rad(45.0 + offset + 1.4 * std::cos(heading)),
                         deg_to_rad(16.0 - offset + 2.0 * std::sin(heading))}};
    scenario.targets.push_back(target);
  }
  return scenario;
}

const Workload& workload(int radar_count, int observations) {
  static std::map<std::pair<int, int>, std::unique_ptr<Workload>> cache;
  auto& slot = cache[{radar_count, observations}];
  if (slot) return *slot;
  slot = std::make_unique<Workload>();
  Workload& w = *slot;
  const Scenario scenario = make_scenario(radar_count, observations);
  for (const Radar& r : scenario_radars(scenario)) w.radars.emplace_back(r);
  w.layout = {radar_count, false};
  const std::vector<SimulatedPlot> simulated = simulate(scenario, 1);
  for (const SimulatedPlot& p : simulated) w.plots.emplace_back(p.plot.radar_id - 1, p.plot);
  Synchroniser sync(w.radars, w.layout);
  for (const auto& [index, plot] : w.plots) sync.add_plot(index, plot, &w.observations);
  sync.flush(&w.observations);
  w.observations.resize(std::min<std::size_t>(w.observations.size(), observations));
  // Pairs for the linearisation benchmark: each plot against every other
  // radar's noise-free view of the target at the same time.
  for (const SimulatedPlot& p : simulated) {
    const int a = p.plot.radar_id - 1;
    Eigen::Vector3d position;
    if (!target_position_ecef(scenario.targets[p.plot.target_id - 1], p.plot.time_s, &position)) {
      continue;
    }
    for (int b = 0; b < radar_count && static_cast<int>(w.pairs.size()) < observations; ++b) {
      if (b == a) continue;
      const Polar m_b = w.radars[b].measure(position);
      w.pairs.push_back({a, p.plot.measurement, b, m_b, w.radars[b].position_covariance(m_b),
                         p.plot.target_id, p.plot.time_s});
    }
  }
  return w;
}

void sizes(benchmark::internal::Benchmark* b, int max_observations) {
  for (int radars : {2, 4, 8, 16}) {
    for (int n = 1000; n <= max_observations; n *= 10) b->Args({radars, n});
  }
}

void BM_IngestSynchronise(benchmark::State& state) {
  const Workload& w = workload(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  std::vector<Observation> out;
  out.reserve(w.observations.size() + 1000);
  for (auto _ : state) {
    out.clear();
    Synchroniser sync(w.radars, w.layout);
    for (const auto& [index, plot] : w.plots) sync.add_plot(index, plot, &out);
    sync.flush(&out);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(w.plots.size()));
  state.SetComplexityN(static_cast<std::int64_t>(w.plots.size()));
  state.counters["plots"] = static_cast<double>(w.plots.size());
}

void BM_LineariseAccumulate(benchmark::State& state) {
  const Workload& w = workload(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    NormalEquations normal(w.layout);
    for (const Pair& p : w.pairs) {
      normal.add(make_observation(w.radars[p.index_a], p.index_a, p.m_a, w.radars[p.index_b],
                                  p.index_b, p.m_b, p.covariance_b, p.target_id, p.time_s));
    }
    benchmark::DoNotOptimize(normal.a().data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(w.pairs.size()));
  state.SetComplexityN(static_cast<std::int64_t>(w.pairs.size()));
}

void BM_SolveWithJackknife(benchmark::State& state) {
  const Workload& w = workload(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    auto solution = solve_wls(w.observations, {}, w.layout);
    benchmark::DoNotOptimize(solution.ok());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(w.observations.size()));
  state.SetComplexityN(static_cast<std::int64_t>(w.observations.size()));
}

template <PruneResult (*Prune)(std::span<const Observation>, const BiasLayout&, DegKind)>
void BM_Prune(benchmark::State& state) {
  const Workload& w = workload(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  PruneResult result;
  for (auto _ : state) {
    result = Prune(w.observations, w.layout, DegKind::kRaw);
    benchmark::DoNotOptimize(result.dropped);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(w.observations.size()));
  state.SetComplexityN(static_cast<std::int64_t>(w.observations.size()));
  state.counters["dropped"] = result.dropped;
  state.counters["exact_checks"] = result.exact_checks;
}

// The plots of scenarios/national-<radars>.yaml (seed 24), simulated once.
struct NationalNetwork {
  std::vector<Radar> radars;
  std::vector<Plot> plots;
};

const NationalNetwork* national(int radar_count) {
  static std::map<int, std::unique_ptr<NationalNetwork>> cache;
  auto& slot = cache[radar_count];
  if (slot) return slot.get();
  const std::string path = std::string(RADBIAS_SOURCE_DIR) + "/scenarios/national-" +
                           std::to_string(radar_count) + ".yaml";
  const auto scenario = io::read_scenario_yaml(path);
  if (!scenario) return nullptr;
  slot = std::make_unique<NationalNetwork>();
  slot->radars = scenario_radars(*scenario);
  for (const SimulatedPlot& p : simulate(*scenario, scenario->seed)) slot->plots.push_back(p.plot);
  return slot.get();
}

// The whole offline estimate (estimate_biases: synchronise, observe, Deg,
// solve) of a national network by one method, as `radbias estimate` runs it
// after reading the files.
void BM_National(benchmark::State& state, EstimationMethod method, bool prune) {
  const NationalNetwork* network = national(static_cast<int>(state.range(0)));
  if (network == nullptr) {
    state.SkipWithError("scenarios/national-N.yaml not readable");
    return;
  }
  EstimatorOptions options;
  options.method = method;
  options.prune = prune;
  options.advise_buffer = io::advise_huge_pages;  // as radbias estimate
  Estimate estimate;
  for (auto _ : state) {
    auto result = estimate_biases(network->radars, network->plots, options);
    if (!result) {
      state.SkipWithError(result.error().c_str());
      return;
    }
    estimate = std::move(*result);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(network->plots.size()));
  state.counters["plots"] = static_cast<double>(network->plots.size());
  state.counters["observations"] = estimate.observations_used;
  state.counters["gauss_newton"] = estimate.iterations;
}

// The pruning pass alone (prune_observations, raw Deg) over all the
// observations of a national network, without or with the time-offset
// columns (one per radar, the first radar's held: the gauge carried through
// the pass). Beyond kMaxExactPruningParameters unknowns (24 radars: 72, or
// 96 with time offsets) it is the first-order pass.
void BM_NationalPrune(benchmark::State& state, bool estimate_time) {
  const NationalNetwork* network = national(static_cast<int>(state.range(0)));
  if (network == nullptr) {
    state.SkipWithError("scenarios/national-N.yaml not readable");
    return;
  }
  const BiasLayout layout{static_cast<int>(network->radars.size()), false, estimate_time};
  const auto observations = form_observations(network->radars, network->plots, layout, {}, nullptr);
  if (!observations) {
    state.SkipWithError(observations.error().c_str());
    return;
  }
  PruneResult result;
  for (auto _ : state) {
    result = prune_observations(*observations, layout, DegKind::kRaw);
    benchmark::DoNotOptimize(result.dropped);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(observations->size()));
  state.counters["observations"] = static_cast<double>(observations->size());
  state.counters["dropped"] = result.dropped;
  state.counters["refreshes"] = result.refreshes;
  state.counters["deg_before"] = result.deg_before;
  state.counters["deg_after"] = result.deg_after;
}

// The process's CPU time, seconds (both threads of the estimate).
double cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// `radbias estimate` (ml, the default) on a national network by phase: the
// plots CSV read (written once beside the benchmark, /tmp), the pair
// observations (synchronisation, Deg, the start), the segments (formed and
// fitted), the damped Gauss-Newton and the covariance. Counters: per phase
// its wall time and the process's CPU time in microseconds per plot
// (<phase>_us, <phase>_cpu_us); the benchmark's own time is the whole.
void BM_NationalPhases(benchmark::State& state) {
  const NationalNetwork* network = national(static_cast<int>(state.range(0)));
  if (network == nullptr) {
    state.SkipWithError("scenarios/national-N.yaml not readable");
    return;
  }
  const std::string csv =
      "/tmp/radbias-benchmark-national-" + std::to_string(state.range(0)) + ".csv";
  if (!io::write_plots_csv(csv, network->plots)) {
    state.SkipWithError("cannot write the plots CSV to /tmp");
    return;
  }
  // The read, then ml's phases: "observations" the pair observations
  // (synchronisation, Deg and the starting point), "solve" the likelihood's
  // damped Gauss-Newton.
  constexpr int kPhases = 5;
  const char* names[kPhases] = {"read", "observations", "segments", "solve", "covariance"};
  auto column = [](EstimatePhase phase) {
    switch (phase) {
      case EstimatePhase::kSegments:
        return 2;
      case EstimatePhase::kLikelihood:
        return 3;
      case EstimatePhase::kCovariance:
        return 4;
      default:
        return 1;
    }
  };
  double wall[kPhases] = {};
  double cpu[kPhases] = {};
  using Clock = std::chrono::steady_clock;
  Clock::time_point last_wall;
  double last_cpu = 0.0;
  auto lap = [&](int phase) {
    const Clock::time_point now = Clock::now();
    const double now_cpu = cpu_s();
    wall[phase] += std::chrono::duration<double>(now - last_wall).count();
    cpu[phase] += now_cpu - last_cpu;
    last_wall = now;
    last_cpu = now_cpu;
  };
  EstimatorOptions options;
  options.advise_buffer = io::advise_huge_pages;  // as radbias estimate
  options.phase_done = [&](EstimatePhase phase) { lap(column(phase)); };
  for (auto _ : state) {
    last_wall = Clock::now();
    last_cpu = cpu_s();
    auto plots = io::read_plots_csv(csv, network->radars);
    if (!plots) {
      state.SkipWithError(plots.error().c_str());
      break;
    }
    lap(0);
    auto result = estimate_biases(network->radars, *plots, options);
    if (!result) {
      state.SkipWithError(result.error().c_str());
      break;
    }
  }
  std::remove(csv.c_str());
  const double per_plot =
      1e6 / (static_cast<double>(state.iterations()) * static_cast<double>(network->plots.size()));
  for (int k = 0; k < kPhases; ++k) {
    state.counters[std::string(names[k]) + "_us"] = wall[k] * per_plot;
    state.counters[std::string(names[k]) + "_cpu_us"] = cpu[k] * per_plot;
  }
  state.counters["plots"] = static_cast<double>(network->plots.size());
}

// The 2D networks that tools/bench/service-at-scale.sh feeds the service
// (tools/bench/national-24-2d.yaml, tools/bench/national-60-1h-2d.yaml),
// their first `seconds` simulated once, plots in time order. The scenario's
// duration is cut in its text: the reader refuses the hour of 60 radars
// (its plot bound, tools/bench/scenario_parts.py), not its first 20 min.
const NationalNetwork* network_2d(int radar_count, int seconds) {
  static std::map<std::pair<int, int>, std::unique_ptr<NationalNetwork>> cache;
  auto& slot = cache[{radar_count, seconds}];
  if (slot) return slot.get();
  const std::string name = radar_count == 60 ? "national-60-1h-2d" : "national-24-2d";
  std::ifstream in(std::string(RADBIAS_SOURCE_DIR) + "/tools/bench/" + name + ".yaml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string cut = std::regex_replace(text.str(), std::regex("\nduration_s: [0-9.]+"),
                                             "\nduration_s: " + std::to_string(seconds));
  const std::string path = "/tmp/radbias-benchmark-" + name + ".yaml";
  std::ofstream(path) << cut;
  const auto scenario = io::read_scenario_yaml(path);
  std::remove(path.c_str());
  if (!scenario || static_cast<int>(scenario->radars.size()) != radar_count) return nullptr;
  slot = std::make_unique<NationalNetwork>();
  slot->radars = scenario_radars(*scenario);
  for (const SimulatedPlot& p : simulate(*scenario, scenario->seed)) slot->plots.push_back(p.plot);
  std::stable_sort(slot->plots.begin(), slot->plots.end(),
                   [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
  return slot.get();
}

// The service's estimator (deployed_service_options: ml on an hour, solved
// every 10 s and 2000 plots) fed a 2D network's plots in time order, as
// radbias-service takes them from the gateway, with
// ml_relinearise_shift_m = range(2) decimetres (0: the sigma test alone).
// The benchmark's time is the whole feed; the counters give each third of
// it: the process's CPU per solve (both linearising threads; s_per_solve_*)
// and the plots held at its end (held_*), and the solves.
void BM_WindowResolve(benchmark::State& state) {
  const NationalNetwork* network =
      network_2d(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (network == nullptr) {
    state.SkipWithError("tools/bench/national-*-2d.yaml not readable");
    return;
  }
  OnlineEstimatorOptions options = deployed_service_options();
  options.ml_relinearise_shift_m = 0.1 * static_cast<double>(state.range(2));
  constexpr int kThirds = 3;
  double solve_cpu[kThirds] = {};
  int solves[kThirds] = {};
  int held[kThirds] = {};
  for (auto _ : state) {
    OnlineEstimator estimator(options);
    for (const Radar& radar : network->radars) (void)estimator.set_radar(radar);
    const std::size_t count = network->plots.size();
    double last_cpu = cpu_s();
    for (std::size_t k = 0; k < count; ++k) {
      const int before = estimator.estimate().solves;
      estimator.add_plot(network->plots[k]);
      const double now = cpu_s();
      const int third = static_cast<int>(kThirds * k / count);
      if (estimator.estimate().solves != before) {
        solve_cpu[third] += now - last_cpu;
        solves[third] += estimator.estimate().solves - before;
      }
      last_cpu = now;
      held[third] = estimator.observations_held();
    }
  }
  const char* names[kThirds] = {"first", "middle", "last"};
  int total = 0;
  for (int t = 0; t < kThirds; ++t) {
    state.counters[std::string("s_per_solve_") + names[t]] =
        solves[t] > 0 ? solve_cpu[t] / solves[t] : 0.0;
    state.counters[std::string("held_") + names[t]] = held[t];
    total += solves[t];
  }
  state.counters["solves"] = static_cast<double>(total) / static_cast<double>(state.iterations());
  state.counters["plots"] = static_cast<double>(network->plots.size());
}

// The service's snapshot (core/io/snapshot.h) of an OnlineEstimator holding
// about `observations` observations of two radars (never solved: only the
// state's size matters here).
const io::ServiceSnapshot& snapshot_of(int observations) {
  static std::map<int, std::unique_ptr<io::ServiceSnapshot>> cache;
  auto& slot = cache[observations];
  if (slot) return *slot;
  const Scenario scenario = make_scenario(2, observations);
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kWls;  // observations_held counts observations
  options.solve_period_s = 0.0;
  options.solve_every_observations = 1 << 30;
  OnlineEstimator estimator(options);
  for (const Radar& radar : scenario_radars(scenario)) (void)estimator.set_radar(radar);
  for (const SimulatedPlot& p : simulate(scenario, 1)) {
    if (estimator.observations_held() >= observations) break;
    estimator.add_plot(p.plot);
  }
  slot = std::make_unique<io::ServiceSnapshot>();
  slot->estimator = estimator.export_state();
  return *slot;
}

void snapshot_counters(benchmark::State& state, const io::ServiceSnapshot& snapshot,
                       std::size_t bytes) {
  state.SetComplexityN(static_cast<std::int64_t>(snapshot.estimator.observations.size()));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes));
  state.counters["observations"] = static_cast<double>(snapshot.estimator.observations.size());
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
}

void BM_SnapshotEncode(benchmark::State& state) {
  const io::ServiceSnapshot& snapshot = snapshot_of(static_cast<int>(state.range(0)));
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string encoded = io::encode_snapshot(snapshot);
    bytes = encoded.size();
    benchmark::DoNotOptimize(encoded.data());
  }
  snapshot_counters(state, snapshot, bytes);
}

void BM_SnapshotDecode(benchmark::State& state) {
  const io::ServiceSnapshot& snapshot = snapshot_of(static_cast<int>(state.range(0)));
  const std::string encoded = io::encode_snapshot(snapshot);
  for (auto _ : state) {
    auto decoded = io::decode_snapshot(encoded);
    if (!decoded) state.SkipWithError(decoded.error().c_str());
    benchmark::DoNotOptimize(decoded.ok());
  }
  snapshot_counters(state, snapshot, encoded.size());
}

// Write to a temporary file, fsync, rename, fsync of the directory: what the
// service's snapshot thread does every persistence.period_s.
void BM_SnapshotWriteFile(benchmark::State& state) {
  const io::ServiceSnapshot& snapshot = snapshot_of(static_cast<int>(state.range(0)));
  const std::string encoded = io::encode_snapshot(snapshot);
  const std::string path = "/tmp/radbias-benchmark-snapshot.bin";
  for (auto _ : state) {
    auto written = io::write_snapshot_file(path, encoded);
    if (!written) state.SkipWithError(written.error().c_str());
  }
  std::remove(path.c_str());
  snapshot_counters(state, snapshot, encoded.size());
}

BENCHMARK(BM_IngestSynchronise)->Apply([](auto* b) {
                                 sizes(b, 1000000);
                               }) -> Unit(benchmark::kMillisecond) -> Complexity(benchmark::oN);
BENCHMARK(BM_LineariseAccumulate)->Apply([](auto* b) {
                                   sizes(b, 1000000);
                                 }) -> Unit(benchmark::kMillisecond) -> Complexity(benchmark::oN);
BENCHMARK(BM_SolveWithJackknife)->Apply([](auto* b) {
                                  sizes(b, 1000000);
                                }) -> Unit(benchmark::kMillisecond) -> Complexity(benchmark::oN);
BENCHMARK(BM_Prune<prune_observations>)
    ->Name("BM_PruneFast")
    ->Apply([](auto* b) { sizes(b, 1000000); }) -> Unit(benchmark::kMillisecond)
        -> Complexity(benchmark::oN);
BENCHMARK(BM_SnapshotEncode)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(200000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_SnapshotDecode)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(200000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_SnapshotWriteFile)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(200000)
    ->Unit(benchmark::kMillisecond)
    ->Complexity(benchmark::oN);
BENCHMARK(BM_Prune<prune_observations_plain>)
    ->Name("BM_PrunePlain")
    ->Apply([](auto* b) { sizes(b, 100000); }) -> Unit(benchmark::kMillisecond)
        -> Complexity(benchmark::oN);

BENCHMARK_CAPTURE(BM_National, wls, EstimationMethod::kWls, false)
    ->Arg(24)
    ->Arg(48)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_National, ml, EstimationMethod::kMl, false)
    ->Arg(24)
    ->Arg(48)
    ->Arg(60)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK(BM_NationalPhases)
    ->Arg(24)
    ->Arg(60)
    ->Iterations(3)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_National, wls_pruned, EstimationMethod::kWls, true)
    ->Arg(24)
    ->Arg(48)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
// 24 radars over their 30 min, with the shipped shift and the sigma test
// alone; 60 radars over the first 20 min of their hour (the sigma test alone
// there takes tens of minutes: docs/performance.md measures it in the
// service instead).
BENCHMARK(BM_WindowResolve)
    ->Args({24, 1800, static_cast<long>(10.0 * OnlineEstimatorOptions{}.ml_relinearise_shift_m)})
    ->Args({24, 1800, 0})
    ->Args({60, 1200, static_cast<long>(10.0 * OnlineEstimatorOptions{}.ml_relinearise_shift_m)})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_NationalPrune, without_time, false)
    ->Arg(24)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_NationalPrune, time, true)
    ->Arg(24)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace radbias

BENCHMARK_MAIN();
