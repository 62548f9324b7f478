// The observation of a synchronised pair (method.md section 3):
//   Z_k = p_i(m_i) - p_j(m_j) = H_k X + M_k V_k,
// with H_k = [0 .. J_i G_i .. -J_j G_j .. 0] and weight Q_k = cov(M_k V_k)^-1.
#pragma once

#include <Eigen/Core>
#include <cstdint>

#include "radbias/measurement.h"

namespace radbias {

// How the bias state X is laid out: radar index i (position in the radar
// list, not its id) owns entries [i*q, i*q + q) = (drb, drg, da[, de][, dt]).
//
// Time offsets are relative: radar-to-radar differences cannot see a clock
// error common to every radar (it moves every plot of a target along its
// track alike). The solve holds the time offset of radar `time_gauge` at
// its value (its columns are zero in every observation, and the normal
// matrix gets a decoupled diagonal entry there: fix_time_gauge); the
// estimate is then expressed against the reference the user chose
// (estimator.h).
struct BiasLayout {
  int radar_count = 0;
  bool estimate_elevation = false;
  bool estimate_time = false;
  int time_gauge = 0;  // radar index whose time offset the solve holds

  int per_radar() const { return 3 + (estimate_elevation ? 1 : 0) + (estimate_time ? 1 : 0); }
  int size() const { return radar_count * per_radar(); }  // p
  int offset(int radar_index) const { return radar_index * per_radar(); }
  // Position of dt within a radar's block (valid when estimate_time).
  int time_column() const { return estimate_elevation ? 4 : 3; }
  // Index in X of the held time offset, or -1 without time offsets.
  int gauge_index() const { return estimate_time ? offset(time_gauge) + time_column() : -1; }
  // Unknowns the data can determine: p less the held time offset.
  int free_parameters() const { return size() - (estimate_time ? 1 : 0); }

  // Radar i's biases in X (the components not estimated are 0).
  RadarBias bias(const Eigen::VectorXd& x, int radar_index) const;
  // Writes radar i's estimated components of `bias` into X.
  void set_bias(const RadarBias& bias, int radar_index, Eigen::VectorXd* x) const;
};

// One observation k. Only the two non-zero 3xq blocks of H_k are stored.
struct Observation {
  int radar_a = 0;  // index i of the measured plot
  int radar_b = 0;  // index j of the predicted (synchronised) measurement
  std::uint32_t target_id = 0;
  int plot_index = -1;  // radar a's plot in the input sequence, if known
  double time_s = 0.0;  // t_k, the time of radar a's plot
  Eigen::Vector3d z_m;  // Z_k, ECEF metres
  // J_i G_i, its columns in the order of the layout: drb, drg, da, then de
  // and dt as estimated (the first per_radar() columns are read).
  Eigen::Matrix<double, 3, 5> h_a;
  Eigen::Matrix<double, 3, 5> h_b;  // J_j G_j; enters H_k with a minus sign
  Eigen::Matrix3d weight;           // Q_k (1/m^2)
  // dZ_k / d(altitude offset), metres per metre: how Z_k moves when the
  // reported heights of the target are all off by the same amount (geoid,
  // non-standard atmosphere). Zero unless a side is a 2D radar; the WLS
  // solve eliminates that offset per cluster (solver.h).
  Eigen::Vector3d altitude_column = Eigen::Vector3d::Zero();

  // H_k X for a full state vector x (size p of layout).
  Eigen::Vector3d predict(const Eigen::VectorXd& x, const BiasLayout& layout) const;
  // H_k as a dense 3 x p matrix (for tests and small problems).
  Eigen::MatrixXd dense_h(const BiasLayout& layout) const;
};

// Fills the time-offset columns of an observation for the layout: a plot
// reported dt late sits where the target was dt earlier, so both sides'
// columns are -v, v the target's velocity (ECEF, m/s) at the observation's
// time (H_k dt = -v dt_a + v dt_b: a clock error common to both cancels).
// The held radar's column stays zero. Does nothing without time offsets.
void set_time_columns(const BiasLayout& layout, const Eigen::Vector3d& velocity_mps,
                      Observation* observation);

// Radar a's side of an observation: everything that depends only on its
// measured plot. A plot is paired with the track of every other radar that
// sees the target, and its own track is updated with the same position and
// covariance, so the conversion is done once per plot and shared.
struct MeasuredSide {
  Eigen::Vector3d position_m;     // p_i(m_i), ECEF metres
  Eigen::Matrix<double, 3, 5> h;  // J_i G_i (bias_jacobian at gain; column 4 zero)
  Eigen::Matrix3d covariance_m2;  // J_i Sigma_i J_i^T
  // dp_i / dh at fixed (r, a) for a 2D radar, zero for a 3D one.
  Eigen::Vector3d altitude_column = Eigen::Vector3d::Zero();
};

// Radar a's side for measurement m (corrected with range gain `gain` when
// the iterated methods linearise at a current estimate).
MeasuredSide measured_side(const RadarModel& radar, const Polar& m, double gain = 0.0);

// Forms observation k from radar a's side (measured_side) and radar b's
// synchronised position b_ecef_m (a track prediction: m_b is
// radar_b.measure(b_ecef_m), and p_j(m_b) is b_ecef_m itself) with its
// d position / d(altitude offset) b_altitude_column (TrackPrediction); the
// rest as the overload below.
Observation make_observation(const MeasuredSide& a, int index_a, const RadarModel& radar_b,
                             int index_b, const Eigen::Vector3d& b_ecef_m,
                             const Eigen::Matrix3d& b_covariance_m2, std::uint32_t target_id,
                             double time_s, double gain_b = 0.0,
                             const Eigen::Vector3d& b_altitude_column = Eigen::Vector3d::Zero());

// Forms observation k from radar a's measurement m_a and radar b's
// synchronised measurement m_b. `b_covariance_m2` is the ECEF position
// covariance of m_b: J_j Sigma_j J_j^T for a measured plot, or the track
// prediction's covariance when m_b was predicted (method.md section 3).
// When the measurements were corrected with a current estimate (iterated
// methods), gain_a and gain_b are its range gains and H_k is the derivative at
// that estimate (bias_jacobian).
Observation make_observation(const RadarModel& radar_a, int index_a, const Polar& m_a,
                             const RadarModel& radar_b, int index_b, const Polar& m_b,
                             const Eigen::Matrix3d& b_covariance_m2, std::uint32_t target_id,
                             double time_s, double gain_a = 0.0, double gain_b = 0.0);

}  // namespace radbias
