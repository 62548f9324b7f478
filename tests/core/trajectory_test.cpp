// The ml method's trajectory nuisance (core/include/radbias/trajectory.h): the
// uniform cubic B-spline of a target's ECEF position.
#include "radbias/trajectory.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace radbias {
namespace {

TEST(Trajectory, CubicBSplineIsAPartitionOfUnityAndReproducesCubics) {
  const CubicBSpline spline(10.0, 70.0, 10.0, 100);
  EXPECT_EQ(spline.basis_count(), 9);
  // Coefficients of a straight line: B-splines reproduce polynomials up to
  // degree 3, so a line is exact with control points on it.
  Eigen::VectorXd coefficients(3 * spline.basis_count());
  for (int k = 0; k < spline.basis_count(); ++k) {
    const double t_k = 10.0 + 10.0 * (k - 1);  // Greville abscissae of uniform cubics
    coefficients.segment<3>(3 * k) = Eigen::Vector3d(1.0 + 2.0 * t_k, -3.0 * t_k, 5.0);
  }
  for (double t = 10.0; t <= 70.0; t += 3.7) {
    std::array<double, 4> w{};
    spline.evaluate(t, &w);
    EXPECT_NEAR(w[0] + w[1] + w[2] + w[3], 1.0, 1e-14);
    const Eigen::Vector3d p = spline.position(t, coefficients);
    EXPECT_NEAR(p.x(), 1.0 + 2.0 * t, 1e-9);
    EXPECT_NEAR(p.y(), -3.0 * t, 1e-9);
    EXPECT_NEAR(p.z(), 5.0, 1e-12);
  }
}

// The derivatives of the basis values are those of the values: a central
// difference agrees inside every interval, and past the ends the cubic of the
// nearest interval goes on (the values are not clamped there).
TEST(Trajectory, BasisDerivativesMatchACentralDifference) {
  const CubicBSpline spline(0.0, 50.0, 10.0, 100);
  constexpr double kStepS = 1e-5;
  for (double t = -0.25; t <= 50.3; t += 1.3) {  // never on a knot
    std::array<double, 4> w{}, dw{}, w_minus{}, w_plus{}, unused{};
    const int first = spline.evaluate(t, &w, &dw);
    ASSERT_EQ(spline.evaluate(t - kStepS, &w_minus, &unused), first) << t;
    ASSERT_EQ(spline.evaluate(t + kStepS, &w_plus, &unused), first) << t;
    double derivative_sum = 0.0;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(dw[i], (w_plus[i] - w_minus[i]) / (2.0 * kStepS), 1e-7) << t << " " << i;
      derivative_sum += dw[i];
    }
    // The values sum to one everywhere, so their derivatives sum to zero.
    EXPECT_NEAR(derivative_sum, 0.0, 1e-12) << t;
  }
}

}  // namespace
}  // namespace radbias
