#include "radbias/wls_window.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/normal_equations.h"
#include "radbias/observability.h"
#include "radbias/pruning.h"
#include "radbias/simulator.h"
#include "radbias/solver.h"

namespace radbias {
namespace {

// The observations of three radars (scenarios/three-radar.yaml, seed 21).
struct Window {
  std::vector<Radar> radars;
  std::vector<Plot> plots;
  std::vector<Observation> observations;
};

const Window& three_radar_window() {
  static const Window window = [] {
    Window w;
    const auto scenario = io::read_scenario_yaml("scenarios/three-radar.yaml");
    EXPECT_TRUE(scenario.ok()) << scenario.error();
    std::vector<Plot> plots;
    for (const SimulatedPlot& p : simulate(*scenario, 21)) plots.push_back(p.plot);
    w.radars = scenario_radars(*scenario);
    w.plots = plots;
    const BiasLayout layout{static_cast<int>(w.radars.size()), false};
    auto observations = form_observations(w.radars, plots, layout, {}, nullptr);
    EXPECT_TRUE(observations.ok()) << observations.error();
    w.observations = std::move(observations.value());
    return w;
  }();
  return window;
}

EstimatorOptions scaled_wls() {
  EstimatorOptions options;
  options.method = EstimationMethod::kWls;
  options.deg_kind = DegKind::kScaled;
  return options;
}

// All radars: the window's solve is solve_wls on the window, radar by radar,
// and Deg is that of its normal matrix.
TEST(WlsWindow, AllRadarsSolveAsTheWholeWindow) {
  const Window& w = three_radar_window();
  ASSERT_EQ(w.radars.size(), 3u);
  const EstimatorOptions options = scaled_wls();
  const WindowSolve solve = solve_wls_window(w.observations, {true, true, true}, options);
  ASSERT_TRUE(solve.message.empty()) << solve.message;
  const BiasLayout layout{3, false};
  const auto direct = solve_wls(w.observations, {}, layout, options.wls);
  ASSERT_TRUE(direct.ok()) << direct.error();
  EXPECT_EQ(solve.observations_used, static_cast<int>(w.observations.size()));
  EXPECT_EQ(solve.observations_pruned, 0);
  EXPECT_EQ(solve.clusters, direct->clusters);
  EXPECT_EQ(solve.covariance_kind, direct->covariance_kind);
  EXPECT_DOUBLE_EQ(solve.deg, observability(direct->normal, DegKind::kScaled));
  int used_twice = 0;
  for (int i = 0; i < 3; ++i) {
    const WindowRadarSolve& radar = solve.radars[i];
    ASSERT_TRUE(radar.has_solution) << "radar " << i;
    EXPECT_DOUBLE_EQ(radar.bias.range_offset_m, direct->x(layout.offset(i)));
    EXPECT_DOUBLE_EQ(radar.bias.azimuth_offset_rad, direct->x(layout.offset(i) + 2));
    EXPECT_DOUBLE_EQ(radar.std.range_gain,
                     std::sqrt(direct->covariance(layout.offset(i) + 1, layout.offset(i) + 1)));
    used_twice += radar.observations_used;
    EXPECT_FALSE(std::isnan(radar.newest_observation_time_s));
  }
  // Each observation is two radars'.
  EXPECT_EQ(used_twice, 2 * solve.observations_used);
}

// A radar left out goes with its observations: the others solve as if it
// had never been there, in a layout of their own.
TEST(WlsWindow, ARadarLeftOutTakesItsObservationsWithIt) {
  const Window& w = three_radar_window();
  const EstimatorOptions options = scaled_wls();
  const WindowSolve solve = solve_wls_window(w.observations, {true, false, true}, options);
  ASSERT_TRUE(solve.message.empty()) << solve.message;
  std::vector<Observation> between_0_and_2;
  for (Observation o : w.observations) {
    if (o.radar_a == 1 || o.radar_b == 1) continue;
    o.radar_a = o.radar_a == 2 ? 1 : 0;
    o.radar_b = o.radar_b == 2 ? 1 : 0;
    between_0_and_2.push_back(o);
  }
  ASSERT_GT(between_0_and_2.size(), 100u);
  const auto direct = solve_wls(between_0_and_2, {}, BiasLayout{2, false}, options.wls);
  ASSERT_TRUE(direct.ok()) << direct.error();
  EXPECT_EQ(solve.observations_used, static_cast<int>(between_0_and_2.size()));
  EXPECT_FALSE(solve.radars[1].has_solution);
  EXPECT_EQ(solve.radars[1].observations_used, 0);
  EXPECT_TRUE(std::isnan(solve.radars[1].newest_observation_time_s));
  EXPECT_DOUBLE_EQ(solve.radars[0].bias.range_offset_m, direct->x(0));
  EXPECT_DOUBLE_EQ(solve.radars[2].bias.range_offset_m, direct->x(BiasLayout{2, false}.offset(1)));
}

TEST(WlsWindow, FewerThanTwoRadarsSolveNothingAndSayWhy) {
  const Window& w = three_radar_window();
  const WindowSolve solve = solve_wls_window(w.observations, {false, true, false}, scaled_wls());
  EXPECT_EQ(solve.message, "no two radars have common observations yet");
  EXPECT_EQ(solve.deg, 0.0);
  for (const WindowRadarSolve& radar : solve.radars) EXPECT_FALSE(radar.has_solution);
}

// With pruning: the pass's Deg and drops, and the pruned observations
// counted per radar apart from the used.
TEST(WlsWindow, PrunedObservationsAreCountedApartAndDegIsThePrunedSets) {
  const Window& w = three_radar_window();
  EstimatorOptions options = scaled_wls();
  options.prune = true;
  const WindowSolve solve = solve_wls_window(w.observations, {true, true, true}, options);
  ASSERT_TRUE(solve.message.empty()) << solve.message;
  const PruneResult pruned =
      prune_observations(w.observations, BiasLayout{3, false}, DegKind::kScaled);
  ASSERT_GT(pruned.dropped, 0);
  EXPECT_EQ(solve.observations_pruned, pruned.dropped);
  EXPECT_DOUBLE_EQ(solve.deg, pruned.deg_after);
  EXPECT_EQ(solve.observations_used + solve.observations_pruned,
            static_cast<int>(w.observations.size()));
  int used = 0, dropped = 0;
  for (const WindowRadarSolve& radar : solve.radars) {
    used += radar.observations_used;
    dropped += radar.observations_pruned;
  }
  EXPECT_EQ(used, 2 * solve.observations_used);
  EXPECT_EQ(dropped, 2 * solve.observations_pruned);
}

// The window as the online estimator drives it: the released plots through
// its own synchroniser give the observations that form_observations gives
// for the same plots, and eviction takes the oldest first.
TEST(WlsWindow, HoldsWhatItsSynchroniserFormsAndEvictsTheOldestFirst) {
  const Window& w = three_radar_window();
  WlsWindow window(scaled_wls());
  window.set_radars(std::vector<RadarModel>(w.radars.begin(), w.radars.end()), {});
  std::deque<BufferedPlot> released;
  int formed = 0;
  SyncCounters counted;
  for (const Plot& plot : w.plots) {
    int index = 0;
    while (w.radars[index].id != plot.radar_id) ++index;
    released.push_back(BufferedPlot{plot, index, 0});
    formed += window.add(released.back(), &counted);
  }
  formed += window.flush();
  ASSERT_EQ(window.observations().size(), w.observations.size());
  EXPECT_EQ(formed, static_cast<int>(w.observations.size()));
  EXPECT_EQ(counted.plots, static_cast<int>(w.plots.size()));
  for (std::size_t k = 0; k < w.observations.size(); ++k) {
    ASSERT_EQ(window.observations()[k].time_s, w.observations[k].time_s) << k;
  }
  const auto pairs = window.pair_counts(3);
  EXPECT_EQ(pairs[0][1] + pairs[0][2] + pairs[1][2], static_cast<int>(w.observations.size()));
  EXPECT_EQ(pairs[1][0], pairs[0][1]);
  const WindowSolve held = window.solve({true, true, true});
  const WindowSolve direct = solve_wls_window(w.observations, {true, true, true}, scaled_wls());
  EXPECT_EQ(held.radars[1].bias.range_offset_m, direct.radars[1].bias.range_offset_m);

  // A new synchroniser re-formed from released plots: tracks, no observations.
  const std::size_t before = window.observations().size();
  window.set_radars(std::vector<RadarModel>(w.radars.begin(), w.radars.end()), released);
  EXPECT_EQ(window.observations().size(), before);
  EXPECT_GT(window.tracks(), 0);

  const double middle_s = w.observations[before / 2].time_s;
  std::size_t older = 0;
  while (w.observations[older].time_s < middle_s) ++older;
  EXPECT_EQ(window.evict_before(middle_s), static_cast<std::int64_t>(older));
  // Release order is time order to within a scan: the leading run leaves.
  EXPECT_EQ(window.observations().front().time_s, w.observations[older].time_s);
  EXPECT_GE(window.observations().front().time_s, middle_s);
  EXPECT_EQ(window.evict_to(100), static_cast<std::int64_t>(before - older - 100));
  ASSERT_EQ(window.observations().size(), 100u);
  EXPECT_EQ(window.observations().back().time_s, w.observations.back().time_s);
  std::int64_t of_radar_1 = 0;
  for (const Observation& o : window.observations()) {
    if (o.radar_a == 1 || o.radar_b == 1) ++of_radar_1;
  }
  EXPECT_EQ(window.drop_radar(1), of_radar_1);
  for (const Observation& o : window.observations()) {
    EXPECT_TRUE(o.radar_a != 1 && o.radar_b != 1);
  }
}

}  // namespace
}  // namespace radbias
