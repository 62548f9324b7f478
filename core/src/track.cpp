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
  Matrix6d f = Matrix6d::Identity();
  f.topRightCorner<3, 3>() = dt_s * Eigen::Matrix3d::Identity();
  // Discrete white-noise-acceleration model; |dt| so that a retrodiction
  // also grows the uncertainty.
  const double t = std::abs(dt_s);
  const double q = acceleration_psd_m2ps3_;
  Matrix6d noise = Matrix6d::Zero();
  noise.topLeftCorner<3, 3>() = q * t * t * t / 3.0 * Eigen::Matrix3d::Identity();
  noise.topRightCorner<3, 3>() = q * t * t / 2.0 * Eigen::Matrix3d::Identity();
  noise.bottomLeftCorner<3, 3>() = q * t * t / 2.0 * Eigen::Matrix3d::Identity();
  noise.bottomRightCorner<3, 3>() = q * t * Eigen::Matrix3d::Identity();
  *state = f * *state;
  *covariance = f * *covariance * f.transpose() + noise;
}

void ConstantVelocityTrack::update(double time_s, const Eigen::Vector3d& position_ecef_m,
                                   const Eigen::Matrix3d& covariance_m2) {
  const double dt_s = time_s - last_time_s_;
  if (plot_count_ == 0) {
    state_ << position_ecef_m, Eigen::Vector3d::Zero();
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
    covariance_.topLeftCorner<3, 3>() = covariance_m2;
    covariance_.topRightCorner<3, 3>() = covariance_m2 / dt_s;
    covariance_.bottomLeftCorner<3, 3>() = covariance_m2 / dt_s;
    covariance_.bottomRightCorner<3, 3>() = (covariance_m2 + first_covariance) / (dt_s * dt_s);
  } else {
    propagate(dt_s, &state_, &covariance_);
    // Position measurement: H = [I 0]; Joseph form keeps P symmetric PSD.
    const Eigen::Matrix3d innovation_covariance = covariance_.topLeftCorner<3, 3>() + covariance_m2;
    const Eigen::Matrix<double, 6, 3> gain =
        covariance_.leftCols<3>() * innovation_covariance.inverse();
    state_ += gain * (position_ecef_m - state_.head<3>());
    Matrix6d i_kh = Matrix6d::Identity();
    i_kh.leftCols<3>() -= gain;
    covariance_ = i_kh * covariance_ * i_kh.transpose() + gain * covariance_m2 * gain.transpose();
    covariance_ = 0.5 * (covariance_ + covariance_.transpose()).eval();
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
  Vector6d state = state_;
  Matrix6d covariance = covariance_;
  propagate(time_s - last_time_s_, &state, &covariance);
  return {state.head<3>(), covariance.topLeftCorner<3, 3>()};
}

}  // namespace radbias
