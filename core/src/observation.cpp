#include "radbias/observation.h"

#include <Eigen/LU>

namespace radbias {

Eigen::Vector3d Observation::predict(const Eigen::VectorXd& x, const BiasLayout& layout) const {
  const int q = layout.per_radar();
  return h_a.leftCols(q) * x.segment(layout.offset(radar_a), q) -
         h_b.leftCols(q) * x.segment(layout.offset(radar_b), q);
}

Eigen::MatrixXd Observation::dense_h(const BiasLayout& layout) const {
  const int q = layout.per_radar();
  Eigen::MatrixXd h = Eigen::MatrixXd::Zero(3, layout.size());
  h.block(0, layout.offset(radar_a), 3, q) += h_a.leftCols(q);
  h.block(0, layout.offset(radar_b), 3, q) -= h_b.leftCols(q);
  return h;
}

RadarBias BiasLayout::bias(const Eigen::VectorXd& x, int radar_index) const {
  const int o = offset(radar_index);
  RadarBias b{x(o), x(o + 1), x(o + 2)};
  if (estimate_elevation) b.elevation_offset_rad = x(o + 3);
  if (estimate_time) b.time_offset_s = x(o + time_column());
  return b;
}

void BiasLayout::set_bias(const RadarBias& b, int radar_index, Eigen::VectorXd* x) const {
  const int o = offset(radar_index);
  x->segment<3>(o) << b.range_offset_m, b.range_gain, b.azimuth_offset_rad;
  if (estimate_elevation) (*x)(o + 3) = b.elevation_offset_rad;
  if (estimate_time) (*x)(o + time_column()) = b.time_offset_s;
}

void set_time_columns(const BiasLayout& layout, const Eigen::Vector3d& velocity_mps,
                      Observation* obs) {
  if (!layout.estimate_time) return;
  const int t = layout.time_column();
  const Eigen::Vector3d column = -velocity_mps;
  obs->h_a.col(t) = obs->radar_a == layout.time_gauge ? Eigen::Vector3d::Zero() : column;
  obs->h_b.col(t) = obs->radar_b == layout.time_gauge ? Eigen::Vector3d::Zero() : column;
}

MeasuredSide measured_side(const RadarModel& radar, const Polar& m, double gain) {
  MeasuredSide side;
  Eigen::Matrix3d j;
  side.position_m = radar.position_ecef(m, &j);
  side.h.leftCols<4>() = j * radar.bias_jacobian(m, gain);
  side.h.col(4).setZero();
  side.covariance_m2 = j * radar.noise_covariance() * j.transpose();
  if (radar.is_2d()) side.altitude_column = j.col(1);
  return side;
}

namespace {

// The observation from radar a's side and radar b's position p_j(m_b) with
// its Jacobian J_j and range r_j; the weight as documented in the header.
Observation combine(const MeasuredSide& a, int index_a, const RadarModel& radar_b, int index_b,
                    const Eigen::Vector3d& b_ecef_m, const Eigen::Matrix3d& j_b, double range_b_m,
                    const Eigen::Matrix3d& b_covariance_m2, std::uint32_t target_id, double time_s,
                    double gain_b, const Eigen::Vector3d& b_altitude_column) {
  Observation obs;
  obs.radar_a = index_a;
  obs.radar_b = index_b;
  obs.target_id = target_id;
  obs.time_s = time_s;
  obs.z_m = a.position_m - b_ecef_m;
  obs.h_a = a.h;
  obs.h_b.leftCols<4>() = j_b * radar_b.bias_jacobian(Polar{range_b_m, 0.0, 0.0}, gain_b);
  obs.h_b.col(4).setZero();
  obs.altitude_column = a.altitude_column - b_altitude_column;
  // Q_k = (J_a Sigma_a J_a^T + cov_b)^-1: a 3x3 SPD weight, not the estimate.
  const Eigen::Matrix3d covariance = a.covariance_m2 + b_covariance_m2;
  obs.weight = covariance.inverse();
  obs.weight = 0.5 * (obs.weight + obs.weight.transpose());
  return obs;
}

}  // namespace

Observation make_observation(const MeasuredSide& a, int index_a, const RadarModel& radar_b,
                             int index_b, const Eigen::Vector3d& b_ecef_m,
                             const Eigen::Matrix3d& b_covariance_m2, std::uint32_t target_id,
                             double time_s, double gain_b,
                             const Eigen::Vector3d& b_altitude_column) {
  double range_b_m = 0.0;
  const Eigen::Matrix3d j_b = radar_b.jacobian_at(b_ecef_m, &range_b_m);
  return combine(a, index_a, radar_b, index_b, b_ecef_m, j_b, range_b_m, b_covariance_m2, target_id,
                 time_s, gain_b, b_altitude_column);
}

Observation make_observation(const RadarModel& radar_a, int index_a, const Polar& m_a,
                             const RadarModel& radar_b, int index_b, const Polar& m_b,
                             const Eigen::Matrix3d& b_covariance_m2, std::uint32_t target_id,
                             double time_s, double gain_a, double gain_b) {
  Eigen::Matrix3d j_b;
  const Eigen::Vector3d b_ecef_m = radar_b.position_ecef(m_b, &j_b);
  // A measured plot of a 2D radar moves with the altitude offset by J's
  // height column.
  const Eigen::Vector3d b_altitude_column =
      radar_b.is_2d() ? Eigen::Vector3d(j_b.col(1)) : Eigen::Vector3d::Zero();
  return combine(measured_side(radar_a, m_a, gain_a), index_a, radar_b, index_b, b_ecef_m, j_b,
                 m_b.range_m, b_covariance_m2, target_id, time_s, gain_b, b_altitude_column);
}

}  // namespace radbias
