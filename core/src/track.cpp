#include "radbias/track.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>

namespace radbias {

using Matrix6d = Eigen::Matrix<double, 6, 6>;
using Vector6d = Eigen::Matrix<double, 6, 1>;

// Below this, two plots are too close in time to difference into a velocity;
// the second then updates the first-plot prior like any later plot.
constexpr double kMinDifferencingInterval_s = 1e-3;

ConstantVelocityTrack::ConstantVelocityTrack(double acceleration_psd_m2ps3,
                                             double initial_speed_sigma_mps)
    : acceleration_psd_m2ps3_(acceleration_psd_m2ps3),
      initial_speed_sigma_mps_(initial_speed_sigma_mps) {}

void ConstantVelocityTrack::propagate(double dt_s, Vector6d* state, Matrix6d* covariance) const {
  // F = [I dt I; 0 I] applied in 3x3 blocks, P = [A B; B^T C]:
  //   F P F^T = [A + dt (B + B^T) + dt^2 C, B + dt C; ., C] + noise.
  // A dense 6x6 triple product would spend most of its work on the zero
  // and identity blocks of F; the blocks are also exactly symmetric.
  state->head<3>() += dt_s * state->tail<3>();
  Matrix6d& p = *covariance;
  const Eigen::Matrix3d b = p.topRightCorner<3, 3>();
  const Eigen::Matrix3d c = p.bottomRightCorner<3, 3>();
  // Discrete white-noise-acceleration model; |dt| so that a retrodiction
  // also grows the uncertainty.
  const double t = std::abs(dt_s);
  const double q = acceleration_psd_m2ps3_;
  Eigen::Matrix3d a = p.topLeftCorner<3, 3>() + dt_s * (b + b.transpose()) + (dt_s * dt_s) * c;
  Eigen::Matrix3d b_new = b + dt_s * c;
  a.diagonal().array() += q * t * t * t / 3.0;
  b_new.diagonal().array() += q * t * t / 2.0;
  p.topLeftCorner<3, 3>() = a;
  p.topRightCorner<3, 3>() = b_new;
  p.bottomLeftCorner<3, 3>() = b_new.transpose();
  p.bottomRightCorner<3, 3>().diagonal().array() += q * t;
}

void ConstantVelocityTrack::update(double time_s, const Eigen::Vector3d& position_ecef_m,
                                   const Eigen::Matrix3d& covariance_m2,
                                   const Eigen::Vector3d& altitude_column) {
  const double dt_s = time_s - last_time_s_;
  altitude_sensitive_ = altitude_sensitive_ || !altitude_column.isZero();
  if (plot_count_ == 0) {
    state_ << position_ecef_m, Eigen::Vector3d::Zero();
    altitude_state_ << altitude_column, Eigen::Vector3d::Zero();
    covariance_.setZero();
    covariance_.topLeftCorner<3, 3>() = covariance_m2;
    covariance_.bottomRightCorner<3, 3>() =
        initial_speed_sigma_mps_ * initial_speed_sigma_mps_ * Eigen::Matrix3d::Identity();
  } else if (plot_count_ == 1 && dt_s > kMinDifferencingInterval_s) {
    // Two-point differencing: the exact estimate from two plots, with no
    // prior on the velocity to pull it towards zero.
    const Eigen::Vector3d first_position = state_.head<3>();
    const Eigen::Matrix3d first_covariance = covariance_.topLeftCorner<3, 3>();
    state_ << position_ecef_m, (position_ecef_m - first_position) / dt_s;
    const Eigen::Vector3d first_column = altitude_state_.head<3>();
    altitude_state_ << altitude_column, (altitude_column - first_column) / dt_s;
    covariance_.topLeftCorner<3, 3>() = covariance_m2;
    covariance_.topRightCorner<3, 3>() = covariance_m2 / dt_s;
    covariance_.bottomLeftCorner<3, 3>() = covariance_m2 / dt_s;
    covariance_.bottomRightCorner<3, 3>() = (covariance_m2 + first_covariance) / (dt_s * dt_s);
  } else {
    propagate(dt_s, &state_, &covariance_);
    // Position measurement: H = [I 0]; Joseph form keeps P symmetric PSD.
    // With P = [A B; B^T C], gain K = [K1; K2] = [A; B^T] S^-1 and R the
    // plot covariance, (I - K H) P (I - K H)^T + K R K^T in 3x3 blocks is
    //   [E A E^T + K1 R K1^T,  E (B - A K2^T) + K1 R K2^T;
    //    .,  C - K2 B - B^T K2^T + K2 (A + R) K2^T]  with E = I - K1.
    const Eigen::Matrix3d a = covariance_.topLeftCorner<3, 3>();
    const Eigen::Matrix3d b = covariance_.topRightCorner<3, 3>();
    const Eigen::Matrix3d c = covariance_.bottomRightCorner<3, 3>();
    const Eigen::Matrix3d innovation_covariance = a + covariance_m2;
    const Eigen::Matrix3d inverse = innovation_covariance.inverse();
    const Eigen::Matrix3d k1 = a * inverse;
    const Eigen::Matrix3d k2 = b.transpose() * inverse;
    const Eigen::Vector3d innovation = position_ecef_m - state_.head<3>();
    state_.head<3>() += k1 * innovation;
    state_.tail<3>() += k2 * innovation;
    if (altitude_sensitive_) {
      // The same linear steps on the sensitivity: predict, then the gains.
      altitude_state_.head<3>() += dt_s * altitude_state_.tail<3>();
      const Eigen::Vector3d column_innovation = altitude_column - altitude_state_.head<3>();
      altitude_state_.head<3>() += k1 * column_innovation;
      altitude_state_.tail<3>() += k2 * column_innovation;
    }
    const Eigen::Matrix3d e = Eigen::Matrix3d::Identity() - k1;
    const Eigen::Matrix3d r_k1t = covariance_m2 * k1.transpose();
    const Eigen::Matrix3d k2b = k2 * b;
    Eigen::Matrix3d new_a = e * a * e.transpose() + k1 * r_k1t;
    Eigen::Matrix3d new_c = c - k2b - k2b.transpose() + k2 * innovation_covariance * k2.transpose();
    const Eigen::Matrix3d new_b = e * (b - a * k2.transpose()) + r_k1t.transpose() * k2.transpose();
    new_a = 0.5 * (new_a + new_a.transpose()).eval();
    new_c = 0.5 * (new_c + new_c.transpose()).eval();
    covariance_.topLeftCorner<3, 3>() = new_a;
    covariance_.topRightCorner<3, 3>() = new_b;
    covariance_.bottomLeftCorner<3, 3>() = new_b.transpose();
    covariance_.bottomRightCorner<3, 3>() = new_c;
  }
  last_time_s_ = time_s;
  ++plot_count_;
}

Eigen::Vector3d ConstantVelocityTrack::whitened_innovation(
    double time_s, const Eigen::Vector3d& position_ecef_m,
    const Eigen::Matrix3d& covariance_m2) const {
  const TrackPrediction prediction = predict(time_s);
  const Eigen::LLT<Eigen::Matrix3d> llt(prediction.covariance_m2 + covariance_m2);
  return llt.matrixL().solve(position_ecef_m - prediction.position_ecef_m);
}

TrackPrediction ConstantVelocityTrack::predict(double time_s) const {
  // The position block of propagate() alone: A + dt (B + B^T) + dt^2 C + q |dt|^3 / 3 I.
  const double dt_s = time_s - last_time_s_;
  const double t = std::abs(dt_s);
  const Eigen::Matrix3d b = covariance_.topRightCorner<3, 3>();
  TrackPrediction prediction{state_.head<3>() + dt_s * state_.tail<3>(),
                             covariance_.topLeftCorner<3, 3>() + dt_s * (b + b.transpose()) +
                                 (dt_s * dt_s) * covariance_.bottomRightCorner<3, 3>()};
  prediction.covariance_m2.diagonal().array() += acceleration_psd_m2ps3_ * t * t * t / 3.0;
  prediction.velocity_ecef_mps = state_.tail<3>();
  if (altitude_sensitive_) {
    prediction.altitude_column = altitude_state_.head<3>() + dt_s * altitude_state_.tail<3>();
  }
  return prediction;
}

}  // namespace radbias
