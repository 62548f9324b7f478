// The plausibility limits (plausibility.h): the bounded step of the damped
// solves, angles in range and the check of a solution against the limits.
#include "radbias/plausibility.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace radbias {
namespace {

constexpr double kPi = std::numbers::pi;

// A step whose components overshoot their limits by different ratios is
// scaled, as a whole, by the smallest ratio: every component then within
// its limit and the largest overshoot exactly at it, the direction kept.
TEST(Plausibility, ABoundedStepMovesNoComponentBeyondItsLimit) {
  const BiasLayout layout{3, false};
  const PlausibilityLimits limits;
  Eigen::VectorXd step(9);
  // Radar 1 over by 1.26 (range) and 13 (gain); radar 3 within its
  // azimuth limit unscaled but not after the others have scaled it.
  step << -12613.8, 0.26165, -0.19048, 5000.0, 0.001, 0.01, 3000.0, 0.002, 0.01858;
  const Eigen::VectorXd before = step;
  const double factor = bound_step(layout, limits, &step);
  EXPECT_NEAR(factor, limits.range_gain / 0.26165, 1e-12);
  EXPECT_TRUE(step.isApprox(factor * before));
  for (int i = 0; i < 3; ++i) {
    const RadarBias b = layout.bias(step, i);
    EXPECT_LE(std::abs(b.range_offset_m), limits.range_offset_m);
    EXPECT_LE(std::abs(b.range_gain), limits.range_gain * (1 + 1e-12));
    EXPECT_LE(std::abs(b.azimuth_offset_rad), limits.azimuth_offset_rad);
  }
  // A step within every limit is left alone.
  Eigen::VectorXd small = 0.5 * step;
  EXPECT_EQ(bound_step(layout, limits, &small), 1.0);
  EXPECT_TRUE(small.isApprox(0.5 * step));
}

TEST(Plausibility, AnglesAreBroughtIntoMinusPiToPi) {
  const BiasLayout layout{2, true};
  Eigen::VectorXd x = Eigen::VectorXd::Zero(layout.size());
  x(2) = 0.0063 + 12.0 * kPi;
  x(3) = -0.002 - 4.0 * kPi;
  x(layout.offset(1) + 2) = kPi;  // the upper end goes to -pi
  put_angles_in_range(layout, &x);
  EXPECT_NEAR(x(2), 0.0063, 1e-9);
  EXPECT_NEAR(x(3), -0.002, 1e-9);
  EXPECT_NEAR(x(layout.offset(1) + 2), -kPi, 1e-12);
}

}  // namespace
}  // namespace radbias
