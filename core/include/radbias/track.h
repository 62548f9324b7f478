// A constant-velocity Kalman filter on one radar's plots of one target, in
// ECEF (method.md section 5). Its measurements are plot positions p_i(m) with
// covariance J Sigma J^T; it tracks what the radar sees, bias included.
#pragma once

#include <Eigen/Core>

namespace radbias {

struct TrackPrediction {
  Eigen::Vector3d position_ecef_m;
  Eigen::Matrix3d covariance_m2;                                // position covariance, ECEF, m^2
  Eigen::Vector3d velocity_ecef_mps = Eigen::Vector3d::Zero();  // the track's velocity there
  // d position / d(altitude offset) (m per m): how the prediction moves when
  // the heights of the plots it was built from are all off by the same
  // amount (a 2D radar's track); zero for a 3D radar.
  Eigen::Vector3d altitude_column = Eigen::Vector3d::Zero();
};

class ConstantVelocityTrack {
 public:
  // acceleration_psd_m2ps3: spectral density of the white acceleration that
  // drives the velocity (m^2/s^3). The track starts by two-point differencing;
  // initial_speed_sigma_mps is the velocity prior used only when the first two
  // plots are (nearly) simultaneous.
  ConstantVelocityTrack(double acceleration_psd_m2ps3, double initial_speed_sigma_mps);

  // Kalman update with a plot at time_s (not before the last one).
  // altitude_column is the plot's d position / d(altitude offset) (a 2D
  // radar's; zero for a 3D one): the filter is linear in its measurements,
  // so the same gains carry it into the prediction's altitude_column.
  void update(double time_s, const Eigen::Vector3d& position_ecef_m,
              const Eigen::Matrix3d& covariance_m2,
              const Eigen::Vector3d& altitude_column = Eigen::Vector3d::Zero());

  // The state propagated to time_s (before or after the last plot).
  TrackPrediction predict(double time_s) const;

  // L^-1 (z - predicted position) with L L^T the innovation covariance, for
  // a plot about to be fed to update(); chi-square(3) distributed for a
  // target that flies as the model says.
  Eigen::Vector3d whitened_innovation(double time_s, const Eigen::Vector3d& position_ecef_m,
                                      const Eigen::Matrix3d& covariance_m2) const;

  int plot_count() const { return plot_count_; }
  double last_time_s() const { return last_time_s_; }

 private:
  // State (x, v) in ECEF; covariance 6x6.
  void propagate(double dt_s, Eigen::Matrix<double, 6, 1>* state,
                 Eigen::Matrix<double, 6, 6>* covariance) const;

  double acceleration_psd_m2ps3_;
  double initial_speed_sigma_mps_;
  Eigen::Matrix<double, 6, 1> state_ = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 6> covariance_ = Eigen::Matrix<double, 6, 6>::Zero();
  // d state / d(altitude offset); kept only once a plot had a column.
  Eigen::Matrix<double, 6, 1> altitude_state_ = Eigen::Matrix<double, 6, 1>::Zero();
  bool altitude_sensitive_ = false;
  int plot_count_ = 0;
  double last_time_s_ = 0.0;
};

}  // namespace radbias
