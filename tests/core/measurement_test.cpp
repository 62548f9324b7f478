#include "radbias/measurement.h"

#include <gtest/gtest.h>

#include "test_geometry.h"

namespace radbias {
namespace {

// Central-difference derivative of f: R^3 -> R^3 at (r, e, a).
template <typename F>
Eigen::Matrix3d numerical_jacobian(F f, const Polar& m, const Eigen::Vector3d& step) {
  Eigen::Matrix3d jac;
  for (int c = 0; c < 3; ++c) {
    Polar plus = m;
    Polar minus = m;
    double* fields_plus[3] = {&plus.range_m, &plus.elevation_rad, &plus.azimuth_rad};
    double* fields_minus[3] = {&minus.range_m, &minus.elevation_rad, &minus.azimuth_rad};
    *fields_plus[c] += step(c);
    *fields_minus[c] -= step(c);
    jac.col(c) = (f(plus) - f(minus)) / (2.0 * step(c));
  }
  return jac;
}

TEST(Measurement, PolarEnuRoundTripAndConvention) {
  // Azimuth clockwise from north: 90 deg points east.
  const Eigen::Vector3d east = polar_to_enu({1000.0, 0.0, kPi / 2});
  EXPECT_NEAR(east.x(), 1000.0, 1e-9);
  EXPECT_NEAR(east.y(), 0.0, 1e-9);
  const Polar m{85000.0, 0.07, 5.9};
  const Polar back = enu_to_polar(polar_to_enu(m));
  EXPECT_NEAR(back.range_m, m.range_m, 1e-8);
  EXPECT_NEAR(back.elevation_rad, m.elevation_rad, 1e-13);
  EXPECT_NEAR(back.azimuth_rad, m.azimuth_rad, 1e-13);
  EXPECT_DOUBLE_EQ(wrap_azimuth(-0.5), 2 * kPi - 0.5);
  EXPECT_DOUBLE_EQ(wrap_azimuth(2 * kPi), 0.0);
  EXPECT_GE(wrap_azimuth(-1e-18), 0.0);
  EXPECT_LT(wrap_azimuth(-1e-18), 2 * kPi);
}

TEST(Measurement, PolarJacobianMatchesNumerical) {
  for (const Polar m :
       {Polar{85000.0, 0.07, 5.9}, Polar{12000.0, 0.6, 0.3}, Polar{250000.0, -0.01, 3.1}}) {
    Eigen::Matrix3d analytic;
    polar_to_enu(m, &analytic);
    const Eigen::Matrix3d numeric =
        numerical_jacobian([](const Polar& x) { return polar_to_enu(x); }, m, {1e-3, 1e-7, 1e-7});
    EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-5 * analytic.cwiseAbs().maxCoeff());
  }
}

TEST(Measurement, EcefJacobianMatchesNumerical) {
  const RadarModel radar(testing::make_radar(1, 45.0, 16.0, 100.0));
  const Polar m{95000.0, 0.05, 1.2};
  Eigen::Matrix3d analytic;
  radar.position_ecef(m, &analytic);
  const Eigen::Matrix3d numeric = numerical_jacobian(
      [&](const Polar& x) { return radar.position_ecef(x); }, m, {1e-2, 1e-7, 1e-7});
  EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-5 * analytic.cwiseAbs().maxCoeff());
  // measure() inverts position_ecef().
  const Polar back = radar.measure(radar.position_ecef(m));
  EXPECT_NEAR(back.range_m, m.range_m, 1e-6);
  EXPECT_NEAR(back.azimuth_rad, m.azimuth_rad, 1e-12);
  EXPECT_NEAR(back.elevation_rad, m.elevation_rad, 1e-12);
}

TEST(Measurement, JacobianAtAPositionIsPositionEcefsAtItsMeasurement) {
  const RadarModel radar(testing::make_radar(1, 45.0, 16.0, 100.0));
  // Every quadrant of azimuth, above and below the horizon, and straight
  // above the site (where the azimuth is arbitrary).
  const Polar measurements[] = {{95000.0, 0.05, 1.2},   {60000.0, 0.3, 2.9},
                                {120000.0, 0.01, 4.4},  {40000.0, -0.02, 5.9},
                                {8000.0, kPi / 2, 0.0}, {250000.0, 0.002, 0.0}};
  for (const Polar& m : measurements) {
    const Eigen::Vector3d position = radar.position_ecef(m);
    Eigen::Matrix3d expected;
    radar.position_ecef(radar.measure(position), &expected);
    double range_m = 0.0;
    const Eigen::Matrix3d jacobian = radar.jacobian_at(position, &range_m);
    EXPECT_NEAR(range_m, m.range_m, 1e-6 * m.range_m);
    EXPECT_LT((jacobian - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff())
        << "at range " << m.range_m << " elevation " << m.elevation_rad << " azimuth "
        << m.azimuth_rad << "\n"
        << jacobian << "\nexpected\n"
        << expected;
  }
}

TEST(Measurement, BiasJacobianMatchesNumerical) {
  const Polar truth{95000.0, 0.05, 1.2};
  const Eigen::Matrix<double, 3, 4> g = bias_jacobian(truth);
  const double steps[4] = {1.0, 1e-6, 1e-7, 1e-7};
  for (int c = 0; c < 4; ++c) {
    RadarBias plus;
    RadarBias minus;
    double* fp[4] = {&plus.range_offset_m, &plus.range_gain, &plus.azimuth_offset_rad,
                     &plus.elevation_offset_rad};
    double* fm[4] = {&minus.range_offset_m, &minus.range_gain, &minus.azimuth_offset_rad,
                     &minus.elevation_offset_rad};
    *fp[c] = steps[c];
    *fm[c] = -steps[c];
    const Polar a = apply_bias(truth, plus);
    const Polar b = apply_bias(truth, minus);
    const Eigen::Vector3d numeric{(a.range_m - b.range_m) / (2 * steps[c]),
                                  (a.elevation_rad - b.elevation_rad) / (2 * steps[c]),
                                  (a.azimuth_rad - b.azimuth_rad) / (2 * steps[c])};
    // Relative: the drg column is r (~1e5), its difference quotient rounds at ~1e-5.
    EXPECT_LT((g.col(c) - numeric).cwiseAbs().maxCoeff(), 1e-9 * std::max(1.0, g.col(c).norm()))
        << "column " << c;
  }
}

TEST(Measurement, RemoveBiasInvertsApplyBias) {
  const RadarBias bias{1000.0, 0.005, 0.0087, -0.002};
  const Polar truth{95000.0, 0.05, 6.28};  // near north: the azimuth wraps
  const Polar measured = apply_bias(truth, bias);
  EXPECT_NEAR(measured.range_m, 95000.0 * 1.005 + 1000.0, 1e-9);
  EXPECT_LT(measured.azimuth_rad, 0.01);
  const Polar back = remove_bias(measured, bias);
  EXPECT_NEAR(back.range_m, truth.range_m, 1e-9);
  EXPECT_NEAR(back.elevation_rad, truth.elevation_rad, 1e-15);
  EXPECT_NEAR(back.azimuth_rad, truth.azimuth_rad, 1e-12);
}

}  // namespace
}  // namespace radbias
