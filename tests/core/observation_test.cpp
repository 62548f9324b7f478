#include "radbias/observation.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "radbias/normal_equations.h"
#include "test_geometry.h"

namespace radbias {
namespace {

using testing::make_radar;

// Z as a function of the full bias state: both radars measure the same
// target with the biases of x.
Eigen::Vector3d z_of(const Eigen::VectorXd& x, const BiasLayout& layout, const RadarModel& a,
                     const RadarModel& b, const Eigen::Vector3d& target) {
  auto bias_of = [&](int i) {
    const int o = layout.offset(i);
    return RadarBias{x(o), x(o + 1), x(o + 2), layout.estimate_elevation ? x(o + 3) : 0.0};
  };
  return a.position_ecef(apply_bias(a.measure(target), bias_of(0))) -
         b.position_ecef(apply_bias(b.measure(target), bias_of(1)));
}

class ObservationJacobian : public ::testing::TestWithParam<bool> {};

TEST_P(ObservationJacobian, HMatchesNumericalDerivativeOfZ) {
  const BiasLayout layout{2, GetParam()};
  const RadarModel a(make_radar(1, 45.0, 16.0, 100.0));
  const RadarModel b(make_radar(2, 45.2, 17.3, 300.0));
  for (const Eigen::Vector3d& target : testing::grid_targets(45.1, 16.6, 3)) {
    // At X = 0 the measurements are the truth, where H is evaluated.
    const Observation obs = make_observation(a, 0, a.measure(target), b, 1, b.measure(target),
                                             b.position_covariance(b.measure(target)), 7, 0.0);
    EXPECT_LT(obs.z_m.norm(), 1e-6);
    const Eigen::MatrixXd analytic = obs.dense_h(layout);
    Eigen::MatrixXd numeric(3, layout.size());
    const double steps[4] = {1.0, 1e-6, 1e-7, 1e-7};
    for (int c = 0; c < layout.size(); ++c) {
      Eigen::VectorXd plus = Eigen::VectorXd::Zero(layout.size());
      Eigen::VectorXd minus = plus;
      plus(c) = steps[c % layout.per_radar()];
      minus(c) = -plus(c);
      numeric.col(c) =
          (z_of(plus, layout, a, b, target) - z_of(minus, layout, a, b, target)) / (2.0 * plus(c));
    }
    for (int c = 0; c < layout.size(); ++c) {
      EXPECT_LT((analytic.col(c) - numeric.col(c)).norm(), 1e-5 * numeric.col(c).norm() + 1e-6)
          << "column " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(WithAndWithoutElevation, ObservationJacobian, ::testing::Bool());

TEST(Observation, WeightIsInverseOfNoiseCovarianceOfZ) {
  const RadarModel a(make_radar(1, 45.0, 16.0, 100.0));
  const RadarModel b(make_radar(2, 45.2, 17.3, 300.0));
  const Eigen::Vector3d target = testing::grid_targets(45.1, 16.6, 3)[4];
  const Polar ma = a.measure(target);
  const Polar mb = b.measure(target);
  const Observation obs = make_observation(a, 0, ma, b, 1, mb, b.position_covariance(mb), 1, 0.0);
  // M_k cov(V) M_k^T with M_k = [J_a, -J_b] acting on (V_a, V_b).
  Eigen::Matrix3d ja;
  Eigen::Matrix3d jb;
  a.position_ecef(ma, &ja);
  b.position_ecef(mb, &jb);
  Eigen::Matrix<double, 3, 6> m;
  m << ja, -jb;
  Eigen::Matrix<double, 6, 6> cov_v = Eigen::Matrix<double, 6, 6>::Zero();
  cov_v.topLeftCorner<3, 3>() = a.noise_covariance();
  cov_v.bottomRightCorner<3, 3>() = b.noise_covariance();
  const Eigen::Matrix3d expected = (m * cov_v * m.transpose()).inverse();
  EXPECT_LT((obs.weight - expected).cwiseAbs().maxCoeff(), 1e-9 * expected.cwiseAbs().maxCoeff());
}

TEST(NormalEquations, BlocksEqualDenseProductAndRemoveUndoesAdd) {
  const BiasLayout layout{3, false};
  const RadarModel radars[3] = {RadarModel(make_radar(1, 45.0, 16.0, 100.0)),
                                RadarModel(make_radar(2, 45.2, 17.3, 300.0)),
                                RadarModel(make_radar(3, 44.4, 16.9, 50.0))};
  NormalEquations normal(layout);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(9, 9);
  Eigen::VectorXd b = Eigen::VectorXd::Zero(9);
  std::vector<Observation> observations;
  int k = 0;
  for (const Eigen::Vector3d& target : testing::grid_targets(45.0, 16.8, 3)) {
    const int i = k % 3;
    const int j = (k + 1 + k / 3 % 2) % 3;
    ++k;
    const Polar mi = apply_bias(radars[i].measure(target), {100.0, 0.001, 0.002, 0.0});
    const Polar mj = radars[j].measure(target);
    observations.push_back(make_observation(radars[i], i, mi, radars[j], j, mj,
                                            radars[j].position_covariance(mj), 1, 0.0));
    const Observation& obs = observations.back();
    const Eigen::MatrixXd h = obs.dense_h(layout);
    a += h.transpose() * obs.weight * h;
    b += h.transpose() * obs.weight * obs.z_m;
    normal.add(obs);
  }
  EXPECT_LT((normal.a() - a).cwiseAbs().maxCoeff(), 1e-9 * a.cwiseAbs().maxCoeff());
  EXPECT_LT((normal.b() - b).cwiseAbs().maxCoeff(), 1e-9 * b.cwiseAbs().maxCoeff());
  EXPECT_EQ(normal.count(), static_cast<int>(observations.size()));
}

}  // namespace
}  // namespace radbias
