#include "radbias/track.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <random>

#include "radbias/synchroniser.h"
#include "test_geometry.h"

namespace radbias {
namespace {

// A straight ECEF line at constant velocity (an exact CV target).
struct Line {
  Eigen::Vector3d start;
  Eigen::Vector3d velocity_mps;
  Eigen::Vector3d at(double t) const { return start + velocity_mps * t; }
};

TEST(Track, PredictionBetweenPlotsLandsOnTruthWithinItsCovariance) {
  const RadarModel radar(testing::make_radar(1, 45.0, 16.0, 100.0));
  const SiteFrame& frame = radar.frame();
  const Line line{frame.ecef_from_enu({-40000.0, 60000.0, 6000.0}),
                  frame.enu_to_ecef() * Eigen::Vector3d(220.0, -90.0, 0.0)};
  std::mt19937_64 rng(42);
  std::normal_distribution<double> n01;
  double nees_sum = 0.0;
  int nees_count = 0;
  int inside_3sigma_box = 0;
  for (int run = 0; run < 100; ++run) {
    ConstantVelocityTrack track(0.5, 400.0);
    for (int scan = 0; scan < 40; ++scan) {
      const double t = 2.0 * scan;
      Polar m = radar.measure(line.at(t));
      m.range_m += 100.0 * n01(rng);
      m.elevation_rad += 0.0087 * n01(rng);
      m.azimuth_rad += 0.0087 * n01(rng);
      if (scan >= 5) {
        // Predict into the gap before this plot (0.3 .. 1.9 s ahead).
        const double t_predict = t - 2.0 + 0.3 + 1.6 * (run % 5) / 4.0;
        const TrackPrediction p = track.predict(t_predict);
        const Eigen::Vector3d error = p.position_ecef_m - line.at(t_predict);
        nees_sum += error.dot(p.covariance_m2.ldlt().solve(error));
        ++nees_count;
        const Eigen::Vector3d sd = p.covariance_m2.diagonal().cwiseSqrt();
        inside_3sigma_box += (error.cwiseAbs().array() <= 3.0 * sd.array()).all() ? 1 : 0;
      }
      track.update(t, radar.position_ecef(m), radar.position_covariance(m));
    }
  }
  // Normalised estimation error squared: chi-square with 3 dof, mean 3. The
  // mean of 3500 draws has a standard error of about 0.04 (correlated draws:
  // allow 0.4).
  const double nees = nees_sum / nees_count;
  EXPECT_GT(nees, 2.6);
  EXPECT_LT(nees, 3.4);
  EXPECT_GT(static_cast<double>(inside_3sigma_box) / nees_count, 0.97);
}

TEST(Synchroniser, PairsByIdentityWithinOneScanAfterThreePlots) {
  const std::vector<Radar> radars = {testing::make_radar(1, 45.0, 16.0, 100.0),
                                     testing::make_radar(2, 45.3, 17.4, 300.0)};
  std::vector<RadarModel> models(radars.begin(), radars.end());
  const BiasLayout layout{2, false};
  Synchroniser sync(models, layout);
  const Eigen::Vector3d start = models[0].frame().ecef_from_enu({50000.0, 40000.0, 6000.0});
  const Eigen::Vector3d velocity = models[0].frame().enu_to_ecef() * Eigen::Vector3d(200, 0, 0);
  std::vector<Observation> out;
  auto plot_of = [&](int r, double t, std::uint32_t id) {
    Plot plot;
    plot.time_s = t;
    plot.radar_id = radars[r].id;
    plot.target_id = id;
    plot.measurement = models[r].measure(start + velocity * t);
    return plot;
  };
  // Radar 0 plots at 0, 2, 4; radar 1 at 1, 3, 5, 7.
  sync.add_plot(0, plot_of(0, 0.0, 9), &out);
  sync.add_plot(1, plot_of(1, 1.0, 9), &out);
  sync.add_plot(0, plot_of(0, 2.0, 9), &out);
  sync.add_plot(1, plot_of(1, 3.0, 9), &out);
  EXPECT_TRUE(out.empty()) << "tracks with fewer than three plots make no observation";
  sync.add_plot(0, plot_of(0, 4.0, 9), &out);
  EXPECT_TRUE(out.empty());
  // Radar 0's track has 3 plots, last 1 s ago: an observation is formed but
  // held until radar 0's next plot shows the prediction was sound.
  sync.add_plot(1, plot_of(1, 5.0, 9), &out);
  EXPECT_TRUE(out.empty());
  sync.add_plot(0, plot_of(0, 6.0, 9), &out);  // releases it; forms one against radar 1
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].radar_a, 1);
  EXPECT_EQ(out[0].radar_b, 0);
  EXPECT_DOUBLE_EQ(out[0].time_s, 5.0);
  // Noise-free straight line, no bias: Z is only the filter's error (tiny).
  EXPECT_LT(out[0].z_m.norm(), 1.0);
  // Another target id is never associated with these tracks.
  sync.add_plot(1, plot_of(1, 7.0, 10), &out);
  EXPECT_EQ(out.size(), 1u);
  // A prediction beyond one scan period of radar 1 (last plot 5 s, now 9 s).
  sync.add_plot(0, plot_of(0, 9.0, 9), &out);
  EXPECT_EQ(out.size(), 1u);
  sync.add_plot(1, plot_of(1, 9.5, 0), &out);  // unknown target: counted
  // At the end, what still waits for its track's next plot is released.
  sync.flush(&out);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out[1].radar_a, 0);
  EXPECT_EQ(out[1].radar_b, 1);
  EXPECT_EQ(sync.counters().unknown_target, 1);
  EXPECT_EQ(sync.counters().plots, 10);
  EXPECT_EQ(sync.counters().observations, 2);
  EXPECT_EQ(sync.counters().manoeuvre_restarts, 0);
}

TEST(Synchroniser, ManoeuvreGateDiscardsPredictionsThatTheNextPlotContradicts) {
  const std::vector<Radar> radars = {testing::make_radar(1, 45.0, 16.0, 100.0),
                                     testing::make_radar(2, 45.3, 17.4, 300.0)};
  std::vector<RadarModel> models(radars.begin(), radars.end());
  const SiteFrame& frame = models[0].frame();
  // East at 200 m/s, then from t = 20 s north at 200 m/s (an instant turn).
  auto position = [&](double t) {
    const Eigen::Vector3d enu =
        t < 20.0 ? Eigen::Vector3d(50000.0 + 200.0 * t, 40000.0, 6000.0)
                 : Eigen::Vector3d(54000.0, 40000.0 + 200.0 * (t - 20.0), 6000.0);
    return frame.ecef_from_enu(enu);
  };
  // sum Z^T Q Z over the released observations: noise-free and unbiased, the
  // only error is the tracks' in and after the turn.
  auto turn_chi_square = [&](const SyncOptions& options, SyncCounters* counters) {
    Synchroniser sync(models, {2, false}, options);
    std::vector<Observation> out;
    for (int scan = 0; scan < 20; ++scan) {
      for (int r = 0; r < 2; ++r) {
        const double t = 2.0 * scan + r;
        Plot plot;
        plot.time_s = t;
        plot.radar_id = radars[r].id;
        plot.target_id = 5;
        plot.measurement = models[r].measure(position(t));
        sync.add_plot(r, plot, &out);
      }
    }
    sync.flush(&out);
    *counters = sync.counters();
    double chi_square = 0.0;
    for (const Observation& obs : out) chi_square += obs.z_m.dot(obs.weight * obs.z_m);
    return chi_square;
  };
  SyncOptions ungated;
  ungated.gate_chi_square = 1e12;
  SyncCounters counters;
  const double without_gate = turn_chi_square(ungated, &counters);
  EXPECT_EQ(counters.manoeuvre_restarts, 0);
  const double with_gate = turn_chi_square({}, &counters);
  std::printf("chi-square of the turn: without gate %.1f, with gate %.1f\n", without_gate,
              with_gate);
  EXPECT_GE(counters.manoeuvre_restarts, 1);
  EXPECT_GE(counters.observations_discarded, 1);
  EXPECT_GT(without_gate, 50.0);
  EXPECT_LT(with_gate, 0.25 * without_gate);
}

}  // namespace
}  // namespace radbias
