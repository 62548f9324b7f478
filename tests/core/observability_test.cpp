#include "radbias/observability.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <cstdio>
#include <random>
#include <tuple>

#include "radbias/estimator.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/normal_equations.h"
#include "radbias/pruning.h"
#include "radbias/pruning_oracle.h"
#include "radbias/simulator.h"
#include "test_geometry.h"

namespace radbias {
namespace {

double singular_value_ratio(const Eigen::MatrixXd& m) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(m);
  const Eigen::VectorXd& s = svd.singularValues();  // descending
  return s(s.size() - 1) / s(0);
}

Eigen::MatrixXd random_spd(int p, std::mt19937_64& rng, double spread) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::MatrixXd x(p, p);
  for (int i = 0; i < p; ++i)
    for (int j = 0; j < p; ++j) x(i, j) = u(rng);
  Eigen::VectorXd scale(p);
  for (int i = 0; i < p; ++i) scale(i) = std::pow(spread, static_cast<double>(i) / (p - 1));
  const Eigen::MatrixXd a = x * x.transpose() + 0.1 * Eigen::MatrixXd::Identity(p, p);
  return scale.asDiagonal() * a * scale.asDiagonal();
}

TEST(Observability, DegIsTheEigenvalueRatio) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::MatrixXd a = random_spd(6 + trial % 7, rng, 1e3);
    EXPECT_NEAR(observability(a, DegKind::kRaw), singular_value_ratio(a),
                1e-9 * singular_value_ratio(a));
    const Eigen::VectorXd s = a.diagonal().array().rsqrt();
    const Eigen::MatrixXd scaled = s.asDiagonal() * a * s.asDiagonal();
    EXPECT_NEAR(observability(a, DegKind::kScaled), singular_value_ratio(scaled),
                1e-9 * singular_value_ratio(scaled));
  }
  EXPECT_DOUBLE_EQ(observability(Eigen::Matrix3d::Identity() * 4.0, DegKind::kRaw), 1.0);
}

TEST(Observability, SingularOrIndefiniteHasDegZero) {
  Eigen::Matrix3d singular = Eigen::Matrix3d::Zero();
  singular.diagonal() << 2.0, 1.0, 0.0;
  EXPECT_EQ(observability(singular, DegKind::kRaw), 0.0);
  EXPECT_EQ(observability(singular, DegKind::kScaled), 0.0);
  Eigen::Matrix3d indefinite = Eigen::Matrix3d::Zero();
  indefinite.diagonal() << 2.0, 1.0, -0.5;
  EXPECT_EQ(observability(indefinite, DegKind::kRaw), 0.0);
  Eigen::Matrix3d nan = Eigen::Matrix3d::Identity();
  nan(1, 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(observability(nan, DegKind::kRaw), 0.0);
}

TEST(Observability, ScaledDegDoesNotDependOnUnits) {
  std::mt19937_64 rng(5);
  const Eigen::MatrixXd a = random_spd(6, rng, 10.0);
  Eigen::VectorXd units(6);
  units << 1.0, 1e5, 1e3, 1.0, 1e5, 1e3;  // e.g. m, %, mrad
  const Eigen::MatrixXd in_other_units = units.asDiagonal() * a * units.asDiagonal();
  EXPECT_NEAR(observability(in_other_units, DegKind::kScaled), observability(a, DegKind::kScaled),
              1e-9);
  EXPECT_GT(
      std::abs(observability(in_other_units, DegKind::kRaw) - observability(a, DegKind::kRaw)),
      1e-6);
}

// An observation that informs exactly one parameter c of a two-radar layout
// with weight w: C = w e_c e_c^T.
Observation unit_observation(int c, double w) {
  Observation obs;
  obs.radar_a = c / 3;
  obs.radar_b = 1 - c / 3;
  obs.z_m = Eigen::Vector3d::Zero();
  obs.h_a.setZero();
  obs.h_b.setZero();
  obs.h_a(0, c % 3) = 1.0;
  obs.weight = Eigen::Matrix3d::Identity() * w;
  return obs;
}

TEST(Pruning, HandBuiltSetDropsExactlyWhatStepsAtoDSay) {
  const BiasLayout layout{2, false};
  // Six unit observations make A = I; a seventh of weight 10 on parameter 0
  // makes A = diag(11, 1, 1, 1, 1, 1), Deg = 1/11.
  std::vector<Observation> observations;
  observations.reserve(7);
  for (int c = 0; c < 6; ++c) observations.push_back(unit_observation(c, 1.0));
  observations.push_back(unit_observation(0, 10.0));
  // m = 1: A - C_1 = diag(10, 1, ...) has Deg 1/10 > 1/11: dropped.
  // m = 2..6: removing the only information on a parameter makes A singular.
  // m = 7: A - C_7 = diag(0, 1, ...) is singular: kept.
  PruneResult result = prune_observations(observations, layout, DegKind::kRaw);
  EXPECT_EQ(result.kept, std::vector<bool>({false, true, true, true, true, true, true}));
  EXPECT_EQ(result.dropped, 1);
  EXPECT_NEAR(result.deg_before, 1.0 / 11.0, 1e-12);
  EXPECT_NEAR(result.deg_after, 1.0 / 10.0, 1e-12);

  // The pass is greedy in arrival order: with the heavy observation first,
  // it is the one dropped (Deg 1/11 -> 1).
  std::rotate(observations.rbegin(), observations.rbegin() + 1, observations.rend());
  result = prune_observations(observations, layout, DegKind::kRaw);
  EXPECT_EQ(result.kept, std::vector<bool>({false, true, true, true, true, true, true}));
  EXPECT_NEAR(result.deg_after, 1.0, 1e-12);

  // Equal Deg is not "greater": a duplicate of a balanced set stays.
  std::vector<Observation> balanced;
  balanced.reserve(12);
  for (int c = 0; c < 6; ++c) balanced.push_back(unit_observation(c, 1.0));
  for (int c = 0; c < 6; ++c) balanced.push_back(unit_observation(c, 1.0));
  result = prune_observations(balanced, layout, DegKind::kRaw);
  // m = 1: diag(1,2,2,2,2,2) Deg 1/2 < 1: kept; every later removal lowers Deg too.
  EXPECT_EQ(result.dropped, 0);
}

// The plain reference: steps a-d with a dense H_k, an SVD for cond2.
std::vector<bool> reference_prune(const std::vector<Observation>& observations,
                                  const BiasLayout& layout, DegKind kind) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(layout.size(), layout.size());
  for (const Observation& obs : observations) {
    const Eigen::MatrixXd h = obs.dense_h(layout);
    a += h.transpose() * obs.weight * h;
  }
  auto deg = [&](const Eigen::MatrixXd& m) {
    Eigen::MatrixXd x = m;
    if (kind == DegKind::kScaled) {
      const Eigen::VectorXd s = m.diagonal().array().rsqrt();
      x = s.asDiagonal() * m * s.asDiagonal();
    }
    return singular_value_ratio(x);
  };
  std::vector<bool> kept(observations.size(), true);
  for (std::size_t m = 0; m < observations.size(); ++m) {
    const Eigen::MatrixXd h = observations[m].dense_h(layout);
    const Eigen::MatrixXd without = a - h.transpose() * observations[m].weight * h;
    if (deg(without) > deg(a)) {
      kept[m] = false;
      a = without;
    }
  }
  return kept;
}

TEST(Pruning, MatchesPlainStepsOnRadarDataAndNeverLowersDeg) {
  const RadarModel radars[3] = {RadarModel(testing::make_radar(1, 45.0, 16.0, 100.0)),
                                RadarModel(testing::make_radar(2, 45.3, 17.4, 300.0)),
                                RadarModel(testing::make_radar(3, 44.4, 16.9, 50.0))};
  const BiasLayout layout{3, false};
  std::mt19937_64 rng(11);
  std::uniform_int_distribution<int> pick(0, 2);
  std::vector<Observation> observations;
  for (const Eigen::Vector3d& target : testing::grid_targets(45.0, 16.7, 6)) {
    const int i = pick(rng);
    const int j = (i + 1 + pick(rng) % 2) % 3;
    const Polar mi = radars[i].measure(target);
    const Polar mj = radars[j].measure(target);
    observations.push_back(make_observation(radars[i], i, mi, radars[j], j, mj,
                                            radars[j].position_covariance(mj), 1, 0.0));
  }
  for (DegKind kind : {DegKind::kRaw, DegKind::kScaled}) {
    const PruneResult result = prune_observations(observations, layout, kind);
    EXPECT_EQ(result.kept, reference_prune(observations, layout, kind));
    EXPECT_GE(result.deg_after, result.deg_before);
    EXPECT_GT(result.dropped, 0) << "the test set should exercise dropping";
    // Deg of the kept subset, recomputed from scratch, is what the pass says.
    NormalEquations kept(layout);
    for (std::size_t k = 0; k < observations.size(); ++k) {
      if (result.kept[k]) kept.add(observations[k]);
    }
    EXPECT_NEAR(observability(kept.a(), kind), result.deg_after, 1e-6 * result.deg_after);
  }
}

}  // namespace
}  // namespace radbias

namespace radbias {
namespace {

class FastPruning : public ::testing::TestWithParam<std::tuple<const char*, DegKind>> {};

TEST_P(FastPruning, TakesExactlyThePlainPassDecisions) {
  const auto [path, kind] = GetParam();
  const auto scenario = io::read_scenario_yaml(path);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(*scenario, 21)) plots.push_back(p.plot);
  const std::vector<Radar> radars = scenario_radars(*scenario);
  const BiasLayout layout{static_cast<int>(radars.size()), false};
  const auto observations = form_observations(radars, plots, layout, {}, nullptr);
  ASSERT_TRUE(observations.ok()) << observations.error();
  const PruneResult fast = prune_observations(*observations, layout, kind);
  const PruneResult plain = prune_observations_plain(*observations, layout, kind);
  std::printf("%s %s: %zu observations, %d dropped, %d exact checks\n", path,
              to_string(kind).c_str(), observations->size(), fast.dropped, fast.exact_checks);
  EXPECT_EQ(fast.kept, plain.kept);
  EXPECT_EQ(fast.dropped, plain.dropped);
  // The fast pass's Deg is certified to a relative 1e-9 per eigenvalue.
  EXPECT_NEAR(fast.deg_after, plain.deg_after, 3e-9 * plain.deg_after);
  EXPECT_GT(fast.dropped, 0);
  // The bound decides nearly every kept observation without an eigen-solve:
  // what it leaves open is (almost) only what is dropped.
  EXPECT_LT(fast.exact_checks - fast.dropped, static_cast<int>(observations->size()) / 10);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, FastPruning,
                         ::testing::Combine(::testing::Values("scenarios/paper-two-radar.yaml",
                                                              "scenarios/three-radar.yaml"),
                                            ::testing::Values(DegKind::kRaw, DegKind::kScaled)));

// Random observations of `radars` radars, columns of very different size as
// in SI units (drb, drg, da, de).
std::vector<Observation> random_observations(const BiasLayout& layout, int count,
                                             std::mt19937_64& rng) {
  std::normal_distribution<double> n01;
  std::vector<Observation> observations;
  for (int k = 0; k < count; ++k) {
    Observation obs;
    obs.radar_a = k % layout.radar_count;
    obs.radar_b =
        (obs.radar_a + 1 + k / layout.radar_count % (layout.radar_count - 1)) % layout.radar_count;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 4; ++c) {
        const double unit = c == 1 ? 1e5 : (c == 0 ? 1.0 : 1e4);
        obs.h_a(r, c) = unit * n01(rng);
        obs.h_b(r, c) = unit * n01(rng);
      }
    }
    obs.z_m.setZero();
    const Eigen::Matrix3d l = Eigen::Matrix3d::Random();
    obs.weight = 1e-4 * (l * l.transpose() + 0.1 * Eigen::Matrix3d::Identity());
    observations.push_back(obs);
  }
  return observations;
}

TEST(FastPruning, HandBuiltAndRandomSetsMatchThePlainPass) {
  std::mt19937_64 rng(17);
  for (int trial = 0; trial < 20; ++trial) {
    const BiasLayout layout{2 + trial % 3, trial % 2 == 1};
    const std::vector<Observation> observations = random_observations(layout, 300, rng);
    for (DegKind kind : {DegKind::kRaw, DegKind::kScaled}) {
      const PruneResult fast = prune_observations(observations, layout, kind);
      const PruneResult plain = prune_observations_plain(observations, layout, kind);
      EXPECT_EQ(fast.kept, plain.kept) << "trial " << trial << " " << to_string(kind);
    }
  }
  // And the hand-built set of steps a-d.
  const BiasLayout layout{2, false};
  std::vector<Observation> observations;
  observations.reserve(7);
  for (int c = 0; c < 6; ++c) observations.push_back(unit_observation(c, 1.0));
  observations.push_back(unit_observation(0, 10.0));
  EXPECT_EQ(prune_observations(observations, layout, DegKind::kRaw).kept,
            prune_observations_plain(observations, layout, DegKind::kRaw).kept);
}

// Time offsets: the held radar's dt has a zero row and column in every
// normal matrix, which is singular (Deg 0, nothing could ever be dropped);
// each pass carries the gauge (fix_time_gauge) and compares Deg of the
// gauge-fixed matrix, equal to Deg of the determinable unknowns alone. On
// the clocks scenario, held radar first or last, the fast pass and the
// first-order one refreshed after every drop take the plain pass's decisions.
class TimePruning : public ::testing::TestWithParam<std::tuple<int, DegKind>> {};

TEST_P(TimePruning, CarriesTheGaugeAndTakesThePlainPassDecisions) {
  const auto [gauge, kind] = GetParam();
  const auto scenario = io::read_scenario_yaml("scenarios/three-radar-clocks.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(*scenario, 21)) plots.push_back(p.plot);
  const std::vector<Radar> radars = scenario_radars(*scenario);
  BiasLayout layout{static_cast<int>(radars.size()), false, true};
  layout.time_gauge = gauge;
  const auto observations = form_observations(radars, plots, layout, {}, nullptr);
  ASSERT_TRUE(observations.ok()) << observations.error();
  const PruneResult fast = prune_observations(*observations, layout, kind);
  const PruneResult plain = prune_observations_plain(*observations, layout, kind);
  const PruneResult first = prune_observations_first_order(*observations, layout, kind, 1);
  std::printf(
      "clocks gauge %d %s: %zu observations, %d dropped, %d exact checks, Deg %.6g -> %.6g\n",
      gauge, to_string(kind).c_str(), observations->size(), fast.dropped, fast.exact_checks,
      fast.deg_before, fast.deg_after);
  EXPECT_GT(plain.deg_before, 0.0);
  EXPECT_GT(fast.dropped, 0);
  EXPECT_EQ(fast.kept, plain.kept);
  EXPECT_EQ(first.kept, plain.kept);
  EXPECT_NEAR(fast.deg_after, plain.deg_after, 3e-9 * plain.deg_after);
  EXPECT_LT(fast.exact_checks - fast.dropped, static_cast<int>(observations->size()) / 10);
  // Deg of the kept set is that of the determinable unknowns: the normal
  // matrix without the held offset's row and column.
  NormalEquations kept(layout);
  for (std::size_t k = 0; k < observations->size(); ++k) {
    if (fast.kept[k]) kept.add((*observations)[k]);
  }
  const int g = layout.gauge_index();
  ASSERT_GE(g, 0);
  EXPECT_TRUE(kept.a().row(g).isZero(0.0));
  const int p = layout.size();
  std::vector<int> free;
  for (int k = 0; k < p; ++k) {
    if (k != g) free.push_back(k);
  }
  const Eigen::MatrixXd reduced = kept.a()(free, free);
  EXPECT_NEAR(observability(reduced, kind), fast.deg_after, 1e-6 * fast.deg_after);
}

INSTANTIATE_TEST_SUITE_P(Gauges, TimePruning,
                         ::testing::Combine(::testing::Values(0, 2),
                                            ::testing::Values(DegKind::kRaw, DegKind::kScaled)));

// Random observations with time columns, the held radar's zero: every size
// of the fast pass (the fixed 8 and 12, the stack matrix beyond).
TEST(TimePruning, RandomSetsMatchThePlainPass) {
  std::mt19937_64 rng(29);
  for (int trial = 0; trial < 12; ++trial) {
    BiasLayout layout{2 + trial % 4, trial % 3 == 2, true};
    layout.time_gauge = trial % layout.radar_count;
    std::vector<Observation> observations = random_observations(layout, 300, rng);
    std::normal_distribution<double> n01;
    for (Observation& obs : observations) {
      const Eigen::Vector3d velocity_mps = 200.0 * Eigen::Vector3d(n01(rng), n01(rng), n01(rng));
      set_time_columns(layout, velocity_mps, &obs);
    }
    for (DegKind kind : {DegKind::kRaw, DegKind::kScaled}) {
      const PruneResult fast = prune_observations(observations, layout, kind);
      const PruneResult plain = prune_observations_plain(observations, layout, kind);
      EXPECT_GT(plain.deg_before, 0.0) << "trial " << trial;
      EXPECT_EQ(fast.kept, plain.kept) << "trial " << trial << " " << to_string(kind);
    }
  }
}

class FirstOrderPruning : public ::testing::TestWithParam<DegKind> {};

// On the three-radar scenario, where the exact pass runs in a blink: the
// first-order pass keeps what the bound keeps, raises Deg, reports the Deg of
// what it kept, and lands close to the exact pass in what it drops and the
// Deg it reaches at its automatic refresh interval (here every 10 drops);
// refreshed after every drop it takes the exact pass's decisions.
TEST_P(FirstOrderPruning, LandsCloseToTheExactPass) {
  const DegKind kind = GetParam();
  const auto scenario = io::read_scenario_yaml("scenarios/three-radar.yaml");
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  std::vector<Plot> plots;
  for (const SimulatedPlot& p : simulate(*scenario, 21)) plots.push_back(p.plot);
  const std::vector<Radar> radars = scenario_radars(*scenario);
  const BiasLayout layout{static_cast<int>(radars.size()), false};
  const auto observations = form_observations(radars, plots, layout, {}, nullptr);
  ASSERT_TRUE(observations.ok()) << observations.error();
  const PruneResult exact = prune_observations(*observations, layout, kind);
  EXPECT_FALSE(exact.first_order);
  for (int refresh : {1, 0}) {
    const PruneResult first = prune_observations_first_order(*observations, layout, kind, refresh);
    std::printf("%s refresh %d: dropped %d (exact %d), Deg %.6g (exact %.6g), %d refreshes\n",
                to_string(kind).c_str(), refresh, first.dropped, exact.dropped, first.deg_after,
                exact.deg_after, first.refreshes);
    EXPECT_TRUE(first.first_order);
    EXPECT_DOUBLE_EQ(first.deg_before, exact.deg_before);
    EXPECT_GT(first.deg_after, first.deg_before);
    if (refresh == 1) {
      EXPECT_EQ(first.kept, exact.kept);
    }
    EXPECT_NEAR(first.dropped, exact.dropped, 0.1 * exact.dropped) << "refresh " << refresh;
    EXPECT_GT(first.deg_after, 0.95 * exact.deg_after) << "refresh " << refresh;
    NormalEquations kept(layout);
    for (std::size_t k = 0; k < observations->size(); ++k) {
      if (first.kept[k]) kept.add((*observations)[k]);
    }
    EXPECT_NEAR(observability(kept.a(), kind), first.deg_after, 1e-9 * first.deg_after);
  }
}

INSTANTIATE_TEST_SUITE_P(Kinds, FirstOrderPruning,
                         ::testing::Values(DegKind::kRaw, DegKind::kScaled));

TEST(FirstOrderPruning, TakesOverBeyondTheExactPassLimit) {
  std::mt19937_64 rng(23);
  const BiasLayout small{kMaxExactPruningParameters / 3, false};
  const BiasLayout large{kMaxExactPruningParameters / 3 + 1, false};
  ASSERT_LE(small.size(), kMaxExactPruningParameters);
  ASSERT_GT(large.size(), kMaxExactPruningParameters);
  EXPECT_FALSE(
      prune_observations(random_observations(small, 400, rng), small, DegKind::kRaw).first_order);
  const std::vector<Observation> observations = random_observations(large, 400, rng);
  for (DegKind kind : {DegKind::kRaw, DegKind::kScaled}) {
    const PruneResult pass = prune_observations(observations, large, kind);
    const PruneResult first = prune_observations_first_order(observations, large, kind);
    EXPECT_TRUE(pass.first_order);
    EXPECT_EQ(pass.kept, first.kept);
    EXPECT_GE(pass.deg_after, pass.deg_before);
  }
}

}  // namespace
}  // namespace radbias
