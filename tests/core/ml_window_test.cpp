// The service's ml estimator: the window of plots with its stored segment
// systems (ml_window.h) against the offline ml solve, and the online
// estimator running it.
#include "radbias/ml_window.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "clocks_scenario.h"
#include "paper_sample.h"
#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/ml_estimator.h"
#include "radbias/normal_equations.h"
#include "radbias/observability.h"
#include "radbias/online_estimator.h"
#include "radbias/simulator.h"

namespace radbias {
namespace {

using test::paper_sample;

std::vector<RadarModel> models_of(const std::vector<Radar>& radars) {
  return {radars.begin(), radars.end()};
}

int index_of(const std::vector<Radar>& radars, std::uint16_t id) {
  for (std::size_t i = 0; i < radars.size(); ++i) {
    if (radars[i].id == id) return static_cast<int>(i);
  }
  return -1;
}

MlWindow window_of(const std::vector<Plot>& plots, double segment_s, double until_s,
                   double relinearise_sigma = MlWindowOptions{}.relinearise_sigma) {
  const auto& sample = paper_sample();
  const std::vector<RadarModel> models = models_of(sample.radars);
  MlWindowOptions options;
  options.segment_s = segment_s;
  options.relinearise_sigma = relinearise_sigma;
  MlWindow window(options);
  for (const Plot& plot : plots) {
    if (plot.time_s >= until_s) break;
    const int i = index_of(sample.radars, plot.radar_id);
    window.add(models[i], i, plot);
  }
  return window;
}

// Largest |a - b| / sd over the biases.
double largest_z(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::MatrixXd& cov) {
  return ((a - b).cwiseAbs().array() / cov.diagonal().cwiseSqrt().array()).maxCoeff();
}

TEST(MlWindow, OneSegmentPerTrackIsTheOfflineMlSolve) {
  const auto& sample = paper_sample();
  const std::vector<RadarModel> models = models_of(sample.radars);
  const BiasLayout layout{2, false};
  std::vector<IndexedPlot> indexed;
  for (const Plot& plot : sample.plots) {
    indexed.push_back({index_of(sample.radars, plot.radar_id), plot});
  }
  const auto offline = solve_ml(models, indexed, layout, Eigen::VectorXd::Zero(6), MlOptions{});
  ASSERT_TRUE(offline.ok()) << offline.error();

  // Buckets longer than the recording: every track is one segment, as offline.
  MlWindow window = window_of(sample.plots, 1e6, 1e9);
  const auto online = window.solve(models, {true, true}, false, false, Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(online.ok()) << online.error();
  EXPECT_TRUE(online->converged);
  EXPECT_LT(largest_z(online->x, offline->x, offline->covariance), 1e-3);
  EXPECT_NEAR(online->covariance(0, 0), offline->covariance(0, 0),
              1e-3 * offline->covariance(0, 0));
  EXPECT_EQ(online->plots_used, offline->plots_used);
  EXPECT_NEAR(online->chi_square, offline->chi_square, 1e-3 * offline->chi_square);
}

TEST(MlWindow, SegmentsOfFiveMinutesCostAFewHundredthsOfASigma) {
  const auto& sample = paper_sample();
  const std::vector<RadarModel> models = models_of(sample.radars);
  MlWindow whole = window_of(sample.plots, 1e6, 1e9);
  MlWindow cut = window_of(sample.plots, 300.0, 1e9);
  const auto a = whole.solve(models, {true, true}, false, false, Eigen::VectorXd::Zero(6));
  const auto b = cut.solve(models, {true, true}, false, false, Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_GT(cut.segment_count(), whole.segment_count());
  EXPECT_LT(largest_z(a->x, b->x, a->covariance), 0.1);
  // Cutting the trajectories loses a little information, never gains any.
  for (int k = 0; k < 6; ++k) {
    EXPECT_GE(b->covariance(k, k), a->covariance(k, k) * (1.0 - 1e-9));
    EXPECT_LT(b->covariance(k, k), a->covariance(k, k) * 1.1);
  }
}

TEST(MlWindow, AWarmSolveLinearisesOnlyWhatChangedAndMatchesAColdOne) {
  const auto& sample = paper_sample();
  const std::vector<RadarModel> models = models_of(sample.radars);
  const double t0 = sample.plots.front().time_s;
  // A threshold of a sigma: ten seconds more do not move the estimate that
  // far, so only the segments that gained plots are linearised again.
  MlWindow window = window_of(sample.plots, 300.0, t0 + 600.0, 1.0);
  const auto first = window.solve(models, {true, true}, false, false, Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(first.ok()) << first.error();
  EXPECT_GE(first->iterations, 2);  // from zero, the estimate leaves every linearisation
  const int segments_before = window.segment_count();
  // Ten more seconds of plots: only the open segments change.
  for (const Plot& plot : sample.plots) {
    if (plot.time_s < t0 + 600.0 || plot.time_s >= t0 + 610.0) continue;
    const int i = index_of(sample.radars, plot.radar_id);
    window.add(models[i], i, plot);
  }
  const auto warm = window.solve(models, {true, true}, false, false, first->x);
  ASSERT_TRUE(warm.ok()) << warm.error();
  EXPECT_LT(warm->linearised, segments_before);
  EXPECT_TRUE(warm->converged);
  MlWindow cold_window = window_of(sample.plots, 300.0, t0 + 610.0);
  const auto cold = cold_window.solve(models, {true, true}, false, false, Eigen::VectorXd::Zero(6));
  ASSERT_TRUE(cold.ok()) << cold.error();
  EXPECT_LT(largest_z(warm->x, cold->x, cold->covariance), 0.01);
}

// A window that fills, solved every solve_period_s of plots from its last
// estimate as the service solves it, every radar in. Over the solves after
// check_from_s: the segments they linearised (a segment linearised twice in
// one solve counts twice) and those that had gained plots since the solve
// before. Then the estimate against the one the same plots give with every
// segment linearised at it.
struct FillingRun {
  int solves_checked = 0;
  int linearised = 0;
  int gained = 0;
  int solves_beyond_gained = 0;         // linearised more than the segments that gained plots
  double z_against_relinearised = 0.0;  // largest |x - x_all| / sd
};

FillingRun fill_window(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                       double relinearise_shift_m, double solve_period_s, double check_from_s,
                       bool estimate_time = false) {
  const std::vector<RadarModel> models = models_of(radars);
  const OnlineEstimatorOptions shipped = deployed_service_options();
  MlWindowOptions options;
  options.segment_s = shipped.ml_segment_s;
  options.relinearise_sigma = shipped.ml_relinearise_sigma;
  options.relinearise_shift_m = relinearise_shift_m;
  MlWindow window(options);
  const std::vector<bool> in(radars.size(), true);
  Eigen::VectorXd x =
      Eigen::VectorXd::Zero((estimate_time ? 4 : 3) * static_cast<int>(radars.size()));
  std::set<std::pair<std::int64_t, std::uint32_t>> gained;  // (bucket, target)
  FillingRun run;
  double next_solve_s = plots.front().time_s + 2.0 * solve_period_s;
  for (std::size_t k = 0; k <= plots.size(); ++k) {
    if (k == plots.size() || plots[k].time_s >= next_solve_s) {
      const auto solution = window.solve(models, in, false, estimate_time, x);
      if (solution.ok() && solution->converged) {
        if (next_solve_s > check_from_s) {
          ++run.solves_checked;
          run.linearised += solution->linearised;
          run.gained += static_cast<int>(gained.size());
          if (solution->linearised > static_cast<int>(gained.size())) ++run.solves_beyond_gained;
        }
        x = solution->x;
        gained.clear();
      }
      next_solve_s += solve_period_s;
      if (k == plots.size()) {
        EXPECT_TRUE(solution.ok() && solution->converged);
        if (!solution.ok()) return run;
        window.reset_linearisations();
        const auto all = window.solve(models, in, false, estimate_time, x);
        EXPECT_TRUE(all.ok() && all->converged);
        if (all.ok()) run.z_against_relinearised = largest_z(x, all->x, all->covariance);
        break;
      }
    }
    const int i = index_of(radars, plots[k].radar_id);
    if (window.add(models[i], i, plots[k]) == MlWindowAdd::kHeld) {
      gained.insert({static_cast<std::int64_t>(std::floor(plots[k].time_s / options.segment_s)),
                     plots[k].target_id});
    }
  }
  return run;
}

// While a window fills, its sigmas shrink with every solve, and a quarter of
// a sigma is a shrinking distance: with the sigma test alone most segments
// fall stale at most solves, and a re-solve costs a linearisation of the
// whole window (docs/online.md, "A solve"). With the shipped shift
// (ml_relinearise_shift_m: a move must also shift some plot of the segment
// by 10 m), once the estimate has settled a re-solve linearises exactly the
// segments that gained plots, and its estimate is within 0.01 sigma of the
// one every segment linearised at it gives. (Now and then a segment is
// linearised again when the estimate has drifted by the shift since it
// was: at most a tenth more than the gained ones over the run here.) The
// three 2D radars have a tenth of their noise here, so that within 15 min
// their sigmas come down to the few metres (of plot shift) that 60 radars
// reach over an hour.
TEST(MlWindow, AFillingWindowsResolvesLineariseOnlyTheSegmentsThatGainedPlots) {
  auto scenario = io::read_scenario_yaml("scenarios/three-radar-2d.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  for (SimulatedRadar& radar : scenario->radars) {
    radar.radar.noise.sigma_range_m *= 0.1;
    radar.radar.noise.sigma_azimuth_rad *= 0.1;
  }
  const std::vector<Radar> radars = scenario_radars(*scenario);
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(*scenario, 1)) plots.push_back(p.plot);
  std::stable_sort(plots.begin(), plots.end(),
                   [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
  const double check_from_s =
      plots.front().time_s + 0.5 * (plots.back().time_s - plots.front().time_s);
  const double shift_m = OnlineEstimatorOptions{}.ml_relinearise_shift_m;
  ASSERT_GT(shift_m, 0.0);
  const FillingRun shipped = fill_window(radars, plots, shift_m, 10.0, check_from_s);
  EXPECT_GT(shipped.solves_checked, 20);
  EXPECT_GT(shipped.gained, 0);
  EXPECT_LE(shipped.linearised, shipped.gained + shipped.gained / 10);
  EXPECT_LT(shipped.z_against_relinearised, 0.01);
  // The sigma test alone, on the same plots: far more.
  const FillingRun sigma_alone = fill_window(radars, plots, 0.0, 10.0, check_from_s);
  EXPECT_GT(sigma_alone.linearised, 2 * sigma_alone.gained);
  std::printf(
      "over %d re-solves: %d linearisations for %d segments that gained plots (%d solves "
      "beyond them; shift %g m), %.4f sigma from every segment linearised; with the sigma "
      "test alone %d for %d (%d solves beyond), %.4f sigma\n",
      shipped.solves_checked, shipped.linearised, shipped.gained, shipped.solves_beyond_gained,
      shift_m, shipped.z_against_relinearised, sigma_alone.linearised, sigma_alone.gained,
      sigma_alone.solves_beyond_gained, sigma_alone.z_against_relinearised);
  // The time offsets are the most sensitive: on three-radar-clocks a
  // sigma of dt moves the plots by about 4 m along their tracks.
  const Scenario clocks = testing::clocks_scenario();
  std::vector<Plot> clock_plots;
  for (const SimulatedPlot& p : simulate(clocks, 6)) clock_plots.push_back(p.plot);
  std::stable_sort(clock_plots.begin(), clock_plots.end(),
                   [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
  const FillingRun timed =
      fill_window(scenario_radars(clocks), clock_plots, shift_m, 10.0, 0.0, true);
  EXPECT_LT(timed.z_against_relinearised, 0.01);
  std::printf(
      "with time offsets (three-radar-clocks): %d linearisations for %d that gained plots, "
      "%.4f sigma from every segment linearised\n",
      timed.linearised, timed.gained, timed.z_against_relinearised);
}

TEST(MlWindow, WholeSegmentsLeaveTheWindow) {
  const auto& sample = paper_sample();
  MlWindow window = window_of(sample.plots, 300.0, 1e9);
  const std::int64_t held = window.plots_held();
  const int segments = window.segment_count();
  const double t0 = sample.plots.front().time_s;
  const double first_end = (std::floor(t0 / 300.0) + 1.0) * 300.0;
  EXPECT_EQ(window.evict_before(first_end - 1.0), 0);  // the first bucket has not ended
  const std::int64_t evicted = window.evict_before(first_end);
  EXPECT_GT(evicted, 0);
  EXPECT_EQ(window.plots_held(), held - evicted);
  EXPECT_LT(window.segment_count(), segments);
  for (const IndexedPlot& p : window.plots()) EXPECT_GE(p.plot.time_s, first_end);
  const std::int64_t before = window.plots_held();
  const std::int64_t capped = window.evict_to(100);
  EXPECT_GT(capped, 0);
  EXPECT_EQ(window.plots_held(), before - capped);
  EXPECT_LE(window.plots_held(), 100);
}

// ADS-B measurements sit in the segment of their aircraft and bucket, leave
// with it, and a refused address is forgotten once none of its reports is
// held (docs/online.md, "ADS-B").
TEST(MlWindow, AdsbLeavesWithItsSegmentAndARefusedAddressWithItsLastReport) {
  MlWindowOptions options;
  options.segment_s = 300.0;
  MlWindow window(options);
  AdsbMeasurement m;
  m.target_id = 0x3C660C;
  m.position_ecef_m = Eigen::Vector3d(4.5e6, 1.3e6, 4.5e6);
  m.weight = Eigen::Matrix3d::Identity();
  for (const double t : {10.0, 299.0, 310.0}) {
    m.time_s = t;
    EXPECT_EQ(window.add_adsb(m), MlWindowAdsbAdd::kHeld);
  }
  m.time_s = 299.0;
  EXPECT_EQ(window.add_adsb(m), MlWindowAdsbAdd::kDuplicate);
  EXPECT_EQ(window.adsb_held(), 3);
  EXPECT_EQ(window.plots_held(), 0);
  EXPECT_EQ(window.adsb().size(), 3u);
  // A report of the first bucket would leave at once once it has ended.
  EXPECT_FALSE(window.is_evicted(299.0, 299.9));
  EXPECT_TRUE(window.is_evicted(299.0, 300.0));
  window.set_adsb_rejected({0x3C660C, 0x400001});  // the second holds no report
  EXPECT_EQ(window.adsb_rejected(), std::vector<std::uint32_t>{0x3C660C});
  EXPECT_EQ(window.evict_before(300.0), 0);  // no plot left, two reports did
  EXPECT_EQ(window.adsb_held(), 1);
  EXPECT_EQ(window.adsb_rejected(), std::vector<std::uint32_t>{0x3C660C});
  window.evict_before(600.0);
  EXPECT_EQ(window.adsb_held(), 0);
  EXPECT_TRUE(window.adsb_rejected().empty());
}

MlWindow clocks_window(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                       int max_iterations = MlOptions{}.max_iterations) {
  const std::vector<RadarModel> models = models_of(radars);
  MlWindowOptions options;
  options.ml.threads = 1;  // the same sums in the same order, run after run
  options.ml.max_iterations = max_iterations;
  MlWindow window(options);
  for (const Plot& plot : plots) {
    const int i = index_of(radars, plot.radar_id);
    window.add(models[i], i, plot);
  }
  return window;
}

// What the online estimator takes from a solve: the solved radars' rows,
// Deg with the held time offset left out, and the time offsets against the
// mean of the solved radars (refer_time_offsets_to_mean, as offline).
TEST(MlWindow, SolveWindowGivesTheClocksAgainstTheMeanOfTheSolvedRadars) {
  const Scenario scenario = testing::clocks_scenario();
  const std::vector<Radar> radars = scenario_radars(scenario);
  const std::vector<Plot> plots = testing::plots_of(scenario, 6);
  const std::vector<RadarModel> models = models_of(radars);
  ASSERT_EQ(radars.size(), 3u);
  EstimatorOptions estimator;
  estimator.estimate_time = true;
  estimator.deg_kind = DegKind::kScaled;
  const BiasLayout layout{3, false, true, 0};
  const Eigen::VectorXd x0 = Eigen::VectorXd::Zero(layout.size());
  const std::vector<bool> in{true, true, true};

  MlWindow plain = clocks_window(radars, plots);
  auto solution = plain.solve(models, in, false, true, x0);
  ASSERT_TRUE(solution.ok()) << solution.error();
  ASSERT_TRUE(solution->converged);
  MlWindow window = clocks_window(radars, plots);
  const WindowSolve solved = window.solve_window(models, in, estimator, x0);
  ASSERT_FALSE(solved.rejection) << solved.rejection_detail;
  EXPECT_TRUE(solved.message.empty()) << solved.message;

  // The held offset is the first radar's: 0 in the solution, not in the report.
  EXPECT_EQ(solution->x(layout.offset(0) + layout.time_column()), 0.0);
  Eigen::VectorXd x = solution->x;
  Eigen::MatrixXd covariance = solution->covariance;
  refer_time_offsets_to_mean(layout, &x, &covariance, in);
  double sum_s = 0.0;
  for (int i = 0; i < 3; ++i) {
    SCOPED_TRACE("radar " + std::to_string(radars[i].id));
    const WindowRadarSolve& radar = solved.radars[i];
    ASSERT_TRUE(radar.has_solution);
    const RadarBias expected = layout.bias(x, i);
    EXPECT_DOUBLE_EQ(radar.bias.time_offset_s, expected.time_offset_s);
    EXPECT_DOUBLE_EQ(radar.bias.range_offset_m, expected.range_offset_m);
    EXPECT_DOUBLE_EQ(radar.std.time_offset_s,
                     std::sqrt(covariance(layout.offset(i) + layout.time_column(),
                                          layout.offset(i) + layout.time_column())));
    EXPECT_GT(radar.std.time_offset_s, 0.0);  // the held radar's too, against the mean
    EXPECT_EQ(radar.observations_used, solution->observations_used_by_radar[i]);
    sum_s += radar.bias.time_offset_s;
  }
  EXPECT_NEAR(sum_s, 0.0, 1e-12);
  EXPECT_EQ(solved.covariance_kind, CovarianceKind::kInverseFisher);
  EXPECT_EQ(solved.clusters, solution->segments);
  EXPECT_EQ(solved.observations_used, solution->observations_used);
  // Deg of the information with the held offset fixed: a well-placed
  // solution, not the 0 that the free common time offset would give.
  Eigen::MatrixXd information = solution->information;
  fix_time_gauge(layout, &information);
  EXPECT_DOUBLE_EQ(solved.deg, observability(information, DegKind::kScaled));
  EXPECT_GT(solved.deg, 0.0);

  // One radar solves nothing and says why; a solve that stops short of
  // convergence is a rejection, not an estimate.
  const WindowSolve alone = window.solve_window(models, {true, false, false}, estimator, x0);
  EXPECT_FALSE(alone.rejection);
  EXPECT_FALSE(alone.message.empty());
  for (const WindowRadarSolve& radar : alone.radars) EXPECT_FALSE(radar.has_solution);
  MlWindow short_of_steps = clocks_window(radars, plots, 1);
  const WindowSolve stopped = short_of_steps.solve_window(models, in, estimator, x0);
  ASSERT_TRUE(stopped.rejection);
  EXPECT_EQ(*stopped.rejection, SolveRejection::kNotConverged);
  EXPECT_NE(stopped.rejection_detail.find("no convergence"), std::string::npos);
}

OnlineEstimatorOptions ml_options() {
  OnlineEstimatorOptions options = test::service_like_options();
  options.estimator.method = EstimationMethod::kMl;
  return options;
}

TEST(OnlineEstimatorMl, EndsOnTheOfflineMlEstimateAndValid) {
  const auto& sample = paper_sample();
  OnlineEstimator online(ml_options());
  for (const Radar& radar : sample.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  for (const Plot& plot : sample.plots) online.add_plot(plot);
  for (const RadarEstimateState& state : online.estimate().radars) {
    EXPECT_EQ(state.status, BiasStatus::kValid) << state.radar_id;
  }
  online.flush_silent();
  EstimatorOptions offline_options;
  offline_options.method = EstimationMethod::kMl;
  const auto offline = estimate_biases(sample.radars, sample.plots, offline_options);
  ASSERT_TRUE(offline.ok()) << offline.error();
  const OnlineEstimate& estimate = online.estimate();
  EXPECT_EQ(estimate.covariance_kind, CovarianceKind::kInverseFisher);
  EXPECT_GT(estimate.deg, 0.0);
  for (std::size_t i = 0; i < sample.radars.size(); ++i) {
    const RadarEstimateState& state = estimate.radars[i];
    const RadarEstimate& reference = offline->radars[i];
    EXPECT_NEAR(state.bias.range_offset_m, reference.bias.range_offset_m,
                0.1 * reference.std.range_offset_m);
    EXPECT_NEAR(state.bias.range_gain, reference.bias.range_gain, 0.1 * reference.std.range_gain);
    EXPECT_NEAR(state.bias.azimuth_offset_rad, reference.bias.azimuth_offset_rad,
                0.1 * reference.std.azimuth_offset_rad);
    EXPECT_NEAR(state.std.range_offset_m, reference.std.range_offset_m,
                0.05 * reference.std.range_offset_m);
    // Two radars: every plot of a segment is an observation of both.
    EXPECT_NEAR(state.observations_used, offline->plots_used, 0.02 * offline->plots_used);
  }
  EXPECT_EQ(online.observations_held(), static_cast<int>(online.counters().observations_formed));
}

// 2D radars (heights from Mode C): the service's estimator, with the
// shipped settings (five-minute segments), ends on the offline ml estimate
// with its sigmas. Each target has one altitude offset over all its
// segments, as offline; with one per segment, the offsets took most of the
// information on the range biases (drb1 of three-radar-2d: 20.5 m against
// 11.3 m offline).
TEST(OnlineEstimatorMl, On2dRadarsEndsOnTheOfflineEstimateWithItsSigmas) {
  for (const char* file : {"scenarios/three-radar-2d.yaml", "scenarios/cold-start-north-2d.yaml"}) {
    SCOPED_TRACE(file);
    const auto scenario = io::read_scenario_yaml(file);
    ASSERT_TRUE(scenario.ok()) << scenario.error();
    const std::vector<Radar> radars = scenario_radars(*scenario);
    ASSERT_TRUE(radars[0].is_2d());
    std::vector<Plot> plots;
    for (const SimulatedPlot& p : simulate(*scenario, 2)) plots.push_back(p.plot);
    OnlineEstimator online(deployed_service_options());
    for (const Radar& radar : radars) ASSERT_TRUE(online.set_radar(radar).ok());
    for (const Plot& plot : plots) online.add_plot(plot);
    online.flush_silent();
    EstimatorOptions offline_options;
    offline_options.method = EstimationMethod::kMl;
    const auto offline = estimate_biases(radars, plots, offline_options);
    ASSERT_TRUE(offline.ok()) << offline.error();
    for (std::size_t i = 0; i < radars.size(); ++i) {
      SCOPED_TRACE("radar " + std::to_string(radars[i].id));
      const RadarEstimateState& state = online.estimate().radars[i];
      const RadarEstimate& reference = offline->radars[i];
      EXPECT_NEAR(state.bias.range_offset_m, reference.bias.range_offset_m,
                  0.2 * reference.std.range_offset_m);
      EXPECT_NEAR(state.bias.range_gain, reference.bias.range_gain, 0.2 * reference.std.range_gain);
      EXPECT_NEAR(state.bias.azimuth_offset_rad, reference.bias.azimuth_offset_rad,
                  0.2 * reference.std.azimuth_offset_rad);
      EXPECT_NEAR(state.std.range_offset_m, reference.std.range_offset_m,
                  0.05 * reference.std.range_offset_m);
      EXPECT_NEAR(state.std.range_gain, reference.std.range_gain, 0.05 * reference.std.range_gain);
      EXPECT_NEAR(state.std.azimuth_offset_rad, reference.std.azimuth_offset_rad,
                  0.05 * reference.std.azimuth_offset_rad);
    }
  }
}

TEST(OnlineEstimatorMl, ARestoredStateSolvesToTheSameEstimate) {
  const auto& sample = paper_sample();
  OnlineEstimator first(ml_options());
  for (const Radar& radar : sample.radars) ASSERT_TRUE(first.set_radar(radar).ok());
  const std::size_t half = sample.plots.size() / 2;
  for (std::size_t k = 0; k < half; ++k) first.add_plot(sample.plots[k]);
  const OnlineEstimator::State state = first.export_state();
  EXPECT_EQ(static_cast<int>(state.window_plots.size()), first.observations_held());
  OnlineEstimator second(ml_options());
  ASSERT_TRUE(second.restore(state).ok());
  EXPECT_EQ(second.observations_held(), first.observations_held());
  for (std::size_t k = half; k < sample.plots.size(); ++k) {
    first.add_plot(sample.plots[k]);
    second.add_plot(sample.plots[k]);
  }
  first.flush_silent();
  second.flush_silent();
  for (std::size_t i = 0; i < sample.radars.size(); ++i) {
    const RadarEstimateState& a = first.estimate().radars[i];
    const RadarEstimateState& b = second.estimate().radars[i];
    // The restored window is linearised afresh: equal to well within the
    // re-linearisation threshold.
    EXPECT_NEAR(a.bias.range_offset_m, b.bias.range_offset_m, 0.05 * a.std.range_offset_m);
    EXPECT_NEAR(a.bias.azimuth_offset_rad, b.bias.azimuth_offset_rad,
                0.05 * a.std.azimuth_offset_rad);
    EXPECT_EQ(a.observations_used, b.observations_used);
  }
}

TEST(OnlineEstimatorMl, ASiteChangeDropsThatRadarsPlots) {
  const auto& sample = paper_sample();
  OnlineEstimator online(ml_options());
  for (const Radar& radar : sample.radars) ASSERT_TRUE(online.set_radar(radar).ok());
  for (const Plot& plot : sample.plots) online.add_plot(plot);
  const int held = online.observations_held();
  Radar moved = sample.radars[1];
  moved.site.height_m += 50.0;
  ASSERT_EQ(*online.set_radar(moved), OnlineEstimator::RadarChange::kReplaced);
  EXPECT_LT(online.observations_held(), held);
  EXPECT_GT(online.observations_held(), 0);
  EXPECT_EQ(online.counters().resets, 1);
}

}  // namespace
}  // namespace radbias
