// The Jacobians of the ml plot model (ml::plot_residual, which ml::linearise
// assembles) against central differences of the model recomputed here from
// its definition (method.md section 7):
//   predicted = apply_bias(measure_i(s(t - dt_i)), X_i), a 2D radar's height
//   plus the segment's altitude offset;
// and ml::linearise against the dense Schur complement of those terms.
#include "ml_segment.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "radbias/geodesy.h"
#include "radbias/measurement.h"
#include "radbias/observation.h"
#include "test_geometry.h"

namespace radbias {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The plot's radar is index 1 of two; radar 0 holds the time offset.
constexpr int kPlotRadar = 1;

RadarModel make_radar_model(bool is_2d) {
  Radar radar = testing::make_radar(2, 45.0, 16.0, 100.0);
  radar.noise = {60.0, 0.002, 0.0015};
  if (is_2d) {
    radar.noise.sigma_elevation_rad = kNaN;
    radar.noise.sigma_altitude_m = 25.0;
  }
  return RadarModel(radar);
}

// A climbing, turning target 50-90 km from the radar over 100 s: 13 basis
// functions of 10 s, their coefficients on a curve in the radar's ENU.
ml::Segment make_segment(const RadarModel& radar, bool altitude_offset) {
  ml::Segment segment;
  segment.spline = CubicBSpline(0.0, 100.0, 10.0, 100);
  segment.altitude_offset = altitude_offset;
  const int basis = segment.spline.basis_count();
  segment.coefficients = Eigen::VectorXd::Zero(segment.nuisance_count());
  for (int k = 0; k < basis; ++k) {
    const double t = 10.0 * (k - 1);
    const Eigen::Vector3d enu(40000.0 + 230.0 * t, 60000.0 - 90.0 * t + 0.8 * t * t,
                              8000.0 + 12.0 * t);
    segment.coefficients.segment<3>(3 * k) = radar.frame().ecef_from_enu(enu);
  }
  if (altitude_offset) segment.coefficients(3 * basis) = 40.0;
  return segment;
}

BiasLayout make_layout(bool estimate_elevation, bool estimate_time) {
  BiasLayout layout;
  layout.radar_count = 2;
  layout.estimate_elevation = estimate_elevation;
  layout.estimate_time = estimate_time;
  layout.time_gauge = 0;
  return layout;
}

// Paper-like biases for both radars, a time offset of 0.35 s where it is
// estimated.
Eigen::VectorXd make_x(const BiasLayout& layout) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.size());
  for (int i = 0; i < layout.radar_count; ++i) {
    RadarBias bias{900.0, 0.004, 0.0087, layout.estimate_elevation ? 0.003 : 0.0, 0.35};
    layout.set_bias(bias, i, &x);
  }
  return x;
}

// The model from its definition: (r, e, a) of a 3D radar, (r, h, a) of a 2D
// one, with the segment's altitude offset added to h.
Eigen::Vector3d predicted(const RadarModel& radar, const BiasLayout& layout,
                          const Eigen::VectorXd& x, const ml::Segment& segment, double time_s) {
  const RadarBias bias = layout.bias(x, kPlotRadar);
  const double true_time_s = layout.estimate_time ? time_s - bias.time_offset_s : time_s;
  const int position_count = 3 * segment.spline.basis_count();
  const Eigen::Vector3d s =
      segment.spline.position(true_time_s, segment.coefficients.head(position_count));
  const Polar m = apply_bias(radar.measure(s), bias);
  const double middle =
      radar.is_2d() ? m.altitude_m + segment.coefficients(position_count) : m.elevation_rad;
  return {m.range_m, middle, m.azimuth_rad};
}

// Central difference of the model in one parameter, set by `perturb(h)` to
// its value plus h (and restored by the caller's copy).
template <typename Perturb>
Eigen::Vector3d central_difference(const RadarModel& radar, const BiasLayout& layout,
                                   const Eigen::VectorXd& x, const ml::Segment& segment,
                                   double time_s, double step, Perturb perturb) {
  Eigen::VectorXd x_plus = x;
  Eigen::VectorXd x_minus = x;
  ml::Segment plus = segment;
  ml::Segment minus = segment;
  perturb(step, &x_plus, &plus);
  perturb(-step, &x_minus, &minus);
  const Eigen::Vector3d high = predicted(radar, layout, x_plus, plus, time_s);
  const Eigen::Vector3d low = predicted(radar, layout, x_minus, minus, time_s);
  Eigen::Vector3d difference = high - low;
  difference(2) = wrap_difference(high(2) - low(2));
  return difference / (2.0 * step);
}

// An analytic column against a numerical one, both in noise sigmas per unit
// of the parameter (as the likelihood weighs them), so that an error in any
// row shows beside the others. The tolerance is relative to `scale` (in
// sigmas), by default the column's own size.
void expect_column(const RadarModel& radar, const Eigen::Vector3d& analytic,
                   const Eigen::Vector3d& numeric, const std::string& what, double scale = -1.0) {
  const Eigen::Vector3d sigma = radar.noise_covariance().diagonal().cwiseSqrt();
  const Eigen::Vector3d a = analytic.cwiseQuotient(sigma);
  const Eigen::Vector3d n = numeric.cwiseQuotient(sigma);
  if (scale < 0.0) scale = std::max(a.norm(), n.norm());
  EXPECT_LE((a - n).norm(), 1e-6 * scale)
      << what << "\nanalytic " << analytic.transpose() << "\nnumeric  " << numeric.transpose();
}

struct Case {
  bool is_2d;
  bool estimate_elevation;
  bool estimate_time;
};

std::string name_of(const Case& c) {
  return std::string(c.is_2d ? "2D" : "3D") + (c.estimate_elevation ? " with de" : "") +
         (c.estimate_time ? " with dt" : "");
}

void check_plot_jacobians(const Case& c) {
  SCOPED_TRACE(name_of(c));
  const RadarModel radar = make_radar_model(c.is_2d);
  const BiasLayout layout = make_layout(c.estimate_elevation, c.estimate_time);
  const Eigen::VectorXd x = make_x(layout);
  const ml::Segment segment = make_segment(radar, c.is_2d);
  const int position_count = 3 * segment.spline.basis_count();
  // Inside an interval, soon after a knot, and near the end.
  for (const double time_s : {23.7, 51.5, 96.1}) {
    SCOPED_TRACE("t " + std::to_string(time_s));
    const Eigen::Vector3d model = predicted(radar, layout, x, segment, time_s);
    IndexedPlot plot;
    plot.radar_index = kPlotRadar;
    plot.plot.time_s = time_s;
    plot.plot.radar_id = radar.radar().id;
    plot.plot.target_id = 7;
    // The measurement: off the model by a few sigmas.
    plot.plot.measurement.range_m = model(0) + 85.0;
    if (c.is_2d) {
      plot.plot.measurement.elevation_rad = kNaN;
      plot.plot.measurement.altitude_m = model(1) - 30.0;
    } else {
      plot.plot.measurement.elevation_rad = model(1) + 0.003;
    }
    plot.plot.measurement.azimuth_rad = wrap_azimuth(model(2) - 0.002);

    const ml::PlotResidual residual =
        ml::plot_residual(radar, layout, layout.bias(x, kPlotRadar), segment, plot);
    // The residual is the measurement minus the model differentiated here.
    EXPECT_NEAR(residual.v(0), 85.0, 1e-6);
    EXPECT_NEAR(residual.v(1), c.is_2d ? -30.0 : 0.003, 1e-9);
    EXPECT_NEAR(residual.v(2), -0.002, 1e-12);
    ASSERT_EQ(residual.d_bias.rows(), 3);
    ASSERT_EQ(residual.d_bias.cols(), layout.per_radar());

    // The bias columns, in the layout's order: steps small against each
    // bias, large against rounding.
    struct BiasColumn {
      int column;
      const char* name;
      double step;
    };
    std::vector<BiasColumn> columns = {{0, "drb", 1.0}, {1, "drg", 1e-6}, {2, "da", 1e-7}};
    if (layout.estimate_elevation) columns.push_back({3, "de", 1e-7});
    if (layout.estimate_time) columns.push_back({layout.time_column(), "dt", 1e-3});
    for (const BiasColumn& column : columns) {
      const Eigen::Vector3d numeric =
          central_difference(radar, layout, x, segment, time_s, column.step,
                             [&](double h, Eigen::VectorXd* xp, ml::Segment*) {
                               (*xp)(layout.offset(kPlotRadar) + column.column) += h;
                             });
      expect_column(radar, residual.d_bias.col(column.column), numeric, column.name);
    }

    // The spline coefficients: the four basis functions that are non-zero
    // at the plot's true time, one on either side of them (zero columns),
    // every coordinate.
    for (int basis = residual.first - 1; basis <= residual.first + 4; ++basis) {
      if (basis < 0 || basis >= segment.spline.basis_count()) continue;
      for (int axis = 0; axis < 3; ++axis) {
        const int index = 3 * basis + axis;
        const Eigen::Vector3d numeric = central_difference(
            radar, layout, x, segment, time_s, 10.0,
            [&](double h, Eigen::VectorXd*, ml::Segment* s) { s->coefficients(index) += h; });
        const int a = basis - residual.first;
        if (a < 0 || a >= 4) {
          // Outside the plot's four basis functions: no column.
          EXPECT_EQ(numeric, Eigen::Vector3d::Zero()) << "coefficient " << index;
        } else {
          // Relative to the column of a weight of 1: a basis function that
          // has just begun has a weight near 1e-4 at the plot, and its
          // column is then not far above the rounding of the heights that
          // GeographicLib computes.
          const Eigen::Vector3d sigma = radar.noise_covariance().diagonal().cwiseSqrt();
          expect_column(radar, residual.w[a] * residual.d_position.col(axis), numeric,
                        "coefficient " + std::to_string(index),
                        residual.d_position.col(axis).cwiseQuotient(sigma).norm());
        }
      }
    }

    // The altitude offset: e_h (ml_segment.h), as ml::linearise assembles it.
    if (c.is_2d) {
      const Eigen::Vector3d numeric = central_difference(
          radar, layout, x, segment, time_s, 1.0, [&](double h, Eigen::VectorXd*, ml::Segment* s) {
            s->coefficients(position_count) += h;
          });
      expect_column(radar, Eigen::Vector3d::UnitY(), numeric, "altitude offset");
    }
  }
}

TEST(MlSegment, PlotJacobiansOfA3dRadarMatchNumericalDerivatives) {
  check_plot_jacobians({false, false, false});
  check_plot_jacobians({false, true, false});
}

TEST(MlSegment, PlotJacobiansOfA3dRadarWithTimeOffsetsMatchNumericalDerivatives) {
  check_plot_jacobians({false, false, true});
  check_plot_jacobians({false, true, true});
}

TEST(MlSegment, PlotJacobiansOfA2dRadarMatchNumericalDerivatives) {
  check_plot_jacobians({true, false, false});
}

TEST(MlSegment, PlotJacobiansOfA2dRadarWithTimeOffsetsMatchNumericalDerivatives) {
  check_plot_jacobians({true, false, true});
}

TEST(MlSegment, TheHeldRadarsTimeColumnIsZero) {
  for (const bool is_2d : {false, true}) {
    const RadarModel radar = make_radar_model(is_2d);
    const BiasLayout layout = make_layout(false, true);
    const Eigen::VectorXd x = make_x(layout);
    const ml::Segment segment = make_segment(radar, is_2d);
    IndexedPlot plot;
    plot.radar_index = layout.time_gauge;
    plot.plot.time_s = 42.0;
    const int position_count = 3 * segment.spline.basis_count();
    plot.plot.measurement =
        radar.measure(segment.spline.position(42.0, segment.coefficients.head(position_count)));
    const ml::PlotResidual residual =
        ml::plot_residual(radar, layout, layout.bias(x, layout.time_gauge), segment, plot);
    EXPECT_EQ(residual.d_bias.col(layout.time_column()), Eigen::Vector3d::Zero());
    // The other columns are those of a free radar.
    plot.radar_index = kPlotRadar;
    const ml::PlotResidual free =
        ml::plot_residual(radar, layout, layout.bias(x, kPlotRadar), segment, plot);
    EXPECT_GT(free.d_bias.col(layout.time_column()).norm(), 0.0);
    EXPECT_EQ(residual.d_bias.leftCols(3), free.d_bias.leftCols(3));
  }
}

// ml::linearise (the band factor of the spline, banded_cholesky.h) against
// the dense Schur complement of the same likelihood, assembled here from
// ml::plot_residual: N the nuisance's normal matrix (spline, then the
// altitude offset), C its cross terms with the biases, S = G - C^T N^-1 C,
// r = g - C^T N^-1 b, the back-substitution terms N^-1 C and N^-1 b.
void check_linearise_against_dense(bool second_is_2d, bool keep_altitude_offset) {
  SCOPED_TRACE(std::string(second_is_2d ? "3D and 2D" : "two 3D") +
               (keep_altitude_offset ? ", offset kept" : ""));
  std::vector<RadarModel> radars = {make_radar_model(false), make_radar_model(second_is_2d)};
  Radar moved = testing::make_radar(3, 45.3, 16.5, 300.0);
  moved.noise = radars[1].radar().noise;
  radars[1] = RadarModel(moved);
  const BiasLayout layout = make_layout(false, true);
  const Eigen::VectorXd x = make_x(layout);
  ml::Segment segment = make_segment(radars[0], second_is_2d);
  segment.radars = {0, 1};
  std::vector<IndexedPlot> plots;
  for (int k = 0; k < 80; ++k) {
    const int i = k % 2;
    IndexedPlot plot;
    plot.radar_index = i;
    plot.plot.time_s = 0.5 + 1.23 * k;
    plot.plot.radar_id = radars[i].radar().id;
    plot.plot.target_id = 7;
    const int position_count = 3 * segment.spline.basis_count();
    const Eigen::Vector3d s =
        segment.spline.position(plot.plot.time_s, segment.coefficients.head(position_count));
    Polar m = apply_bias(radars[i].measure(s), layout.bias(x, i));
    m.range_m += 40.0 * std::sin(k);
    m.azimuth_rad = wrap_azimuth(m.azimuth_rad + 0.001 * std::cos(k));
    if (radars[i].is_2d()) {
      m.elevation_rad = kNaN;
      m.altitude_m += 30.0;
    } else {
      m.elevation_rad += 0.001 * std::sin(3.0 * k);
    }
    plot.plot.measurement = m;
    plots.push_back(plot);
  }
  for (const IndexedPlot& p : plots) segment.plots.push_back(&p);

  const int q = layout.per_radar();
  const int p = 2 * q;
  const int ns = 3 * segment.spline.basis_count();
  const int n = segment.nuisance_count();
  Eigen::MatrixXd nn = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(n, p);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(p, p);
  Eigen::VectorXd gv = Eigen::VectorXd::Zero(p);
  for (const IndexedPlot& plot : plots) {
    const RadarModel& radar = radars[plot.radar_index];
    const ml::PlotResidual r =
        ml::plot_residual(radar, layout, layout.bias(x, plot.radar_index), segment, plot);
    Eigen::MatrixXd jn = Eigen::MatrixXd::Zero(3, n);  // d(predicted) / d(nuisance)
    for (int a = 0; a < 4; ++a) jn.middleCols(3 * (r.first + a), 3) = r.w[a] * r.d_position;
    if (radar.is_2d()) jn(1, ns) = 1.0;
    Eigen::MatrixXd jx = Eigen::MatrixXd::Zero(3, p);
    jx.middleCols(q * plot.radar_index, q) = r.d_bias;
    const Eigen::Matrix3d w = radar.noise_covariance().diagonal().cwiseInverse().asDiagonal();
    nn += jn.transpose() * w * jn;
    c += jn.transpose() * w * jx;
    b += jn.transpose() * w * r.v;
    g += jx.transpose() * w * jx;
    gv += jx.transpose() * w * r.v;
  }
  ml::SegmentSystem system;
  ASSERT_TRUE(ml::linearise(radars, layout, x, &segment, &system, keep_altitude_offset));
  Eigen::MatrixXd information;
  Eigen::VectorXd score;
  Eigen::MatrixXd y_matrix;
  Eigen::VectorXd y_vector;
  double reduction = 0.0;
  if (keep_altitude_offset && second_is_2d) {
    // Only the spline is eliminated; the offset is the last unknown.
    Eigen::MatrixXd kept_g(p + 1, p + 1);
    kept_g << g, c.row(ns).transpose(), c.row(ns), nn(ns, ns);
    Eigen::VectorXd kept_gv(p + 1);
    kept_gv << gv, b(ns);
    Eigen::MatrixXd cross(ns, p + 1);
    cross << c.topRows(ns), nn.col(ns).head(ns);
    const Eigen::LDLT<Eigen::MatrixXd> spline(nn.topLeftCorner(ns, ns));
    y_matrix = spline.solve(cross);
    y_vector = spline.solve(b.head(ns));
    reduction = b.head(ns).dot(y_vector);
    information = kept_g - cross.transpose() * y_matrix;
    score = kept_gv - cross.transpose() * y_vector;
  } else {
    const Eigen::LDLT<Eigen::MatrixXd> all(nn);
    y_matrix = all.solve(c);
    y_vector = all.solve(b);
    reduction = b.dot(y_vector);
    information = g - c.transpose() * y_matrix;
    score = gv - c.transpose() * y_vector;
  }
  auto expect_close = [](const Eigen::MatrixXd& got, const Eigen::MatrixXd& want,
                         const char* what) {
    ASSERT_EQ(got.rows(), want.rows()) << what;
    ASSERT_EQ(got.cols(), want.cols()) << what;
    EXPECT_LE((got - want).norm(), 1e-8 * want.norm()) << what;
  };
  expect_close(system.information, information, "information");
  expect_close(system.score, score, "score");
  expect_close(segment.y_matrix, y_matrix, "y_matrix");
  expect_close(segment.y_vector, y_vector, "y_vector");
  EXPECT_NEAR(system.nuisance_reduction, reduction, 1e-9 * reduction);
  EXPECT_EQ(system.plots, static_cast<int>(plots.size()));
}

TEST(MlSegment, LineariseIsTheDenseSchurComplement) {
  check_linearise_against_dense(false, false);
  check_linearise_against_dense(true, false);
  check_linearise_against_dense(true, true);
}

}  // namespace
}  // namespace radbias
