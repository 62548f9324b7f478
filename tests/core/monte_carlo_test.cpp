// The Monte-Carlo statistics (core/include/radbias/monte_carlo.h) on values
// small enough to check by hand.
#include "radbias/monte_carlo.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace radbias {
namespace {

TEST(MonteCarlo, MomentsAreTheSampleMomentsAndNaNWhereUndefined) {
  const std::vector<double> values = {1.0, 2.0, 4.0, 9.0};
  const Moments m = moments_of(values);
  EXPECT_DOUBLE_EQ(m.mean, 4.0);
  // Squares about the mean 9 + 4 + 0 + 25 = 38, over n - 1 = 3.
  EXPECT_DOUBLE_EQ(m.std, std::sqrt(38.0 / 3.0));
  EXPECT_EQ(m.min, 1.0);
  EXPECT_EQ(m.max, 9.0);
  const Moments one = moments_of(std::vector<double>{5.0});
  EXPECT_EQ(one.mean, 5.0);
  EXPECT_TRUE(std::isnan(one.std));
  EXPECT_TRUE(std::isnan(moments_of({}).mean));
}

TEST(MonteCarlo, ParameterStatsJudgeSpreadReportedStdAndBound) {
  // Truth 10; errors -2, 0, +2, +4; reported std 1.5 in every run.
  const std::vector<double> values = {8.0, 10.0, 12.0, 14.0};
  const std::vector<double> reported = {1.5, 1.5, 1.5, 1.5};
  const ParameterStats p = parameter_stats(values, reported, 10.0, 2.0);
  EXPECT_EQ(p.truth, 10.0);
  EXPECT_DOUBLE_EQ(p.estimate.mean, 11.0);
  const double spread = std::sqrt(20.0 / 3.0);  // squares about 11: 9 + 1 + 1 + 9
  EXPECT_DOUBLE_EQ(p.estimate.std, spread);
  EXPECT_DOUBLE_EQ(p.rmse, std::sqrt((4.0 + 0.0 + 4.0 + 16.0) / 4.0));
  EXPECT_DOUBLE_EQ(p.reported_std_mean, 1.5);
  EXPECT_DOUBLE_EQ(p.reported_over_spread, 1.5 / spread);
  EXPECT_EQ(p.crlb_std, 2.0);
  EXPECT_DOUBLE_EQ(p.spread_over_crlb, spread / 2.0);
  // |error| <= 3 in three runs of four.
  EXPECT_DOUBLE_EQ(p.coverage_2sigma, 0.75);
  // Without a bound its ratio is undefined.
  EXPECT_TRUE(std::isnan(parameter_stats(values, reported, 10.0, NAN).spread_over_crlb));
}

}  // namespace
}  // namespace radbias
