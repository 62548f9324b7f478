#include "radbias/measurement.h"

#include <cmath>

namespace radbias {

double wrap_azimuth(double azimuth_rad) {
  constexpr double kTwoPi = 2.0 * kPi;
  // Within one turn (every value of atan2, most corrected angles) fmod
  // returns its argument exactly; skip its cost there.
  double wrapped =
      azimuth_rad > -kTwoPi && azimuth_rad < kTwoPi ? azimuth_rad : std::fmod(azimuth_rad, kTwoPi);
  if (wrapped < 0.0) wrapped += kTwoPi;
  // fmod of a tiny negative number can round up to exactly 2 pi.
  if (wrapped >= kTwoPi) wrapped = 0.0;
  return wrapped;
}

Eigen::Vector3d polar_to_enu(const Polar& m, Eigen::Matrix3d* d_rho_d_rea) {
  const double ce = std::cos(m.elevation_rad);
  const double se = std::sin(m.elevation_rad);
  const double ca = std::cos(m.azimuth_rad);
  const double sa = std::sin(m.azimuth_rad);
  const double r = m.range_m;
  if (d_rho_d_rea != nullptr) {
    *d_rho_d_rea << ce * sa, -r * se * sa, r * ce * ca,  //
        ce * ca, -r * se * ca, -r * ce * sa,             //
        se, r * ce, 0.0;
  }
  return {r * ce * sa, r * ce * ca, r * se};
}

Polar enu_to_polar(const Eigen::Vector3d& enu_m) {
  Polar m;
  m.range_m = enu_m.norm();
  const double horizontal_m = std::hypot(enu_m.x(), enu_m.y());
  m.elevation_rad = std::atan2(enu_m.z(), horizontal_m);
  m.azimuth_rad = wrap_azimuth(std::atan2(enu_m.x(), enu_m.y()));
  return m;
}

Polar apply_bias(const Polar& truth, const RadarBias& bias) {
  return {truth.range_m * (1.0 + bias.range_gain) + bias.range_offset_m,
          truth.elevation_rad + bias.elevation_offset_rad,
          wrap_azimuth(truth.azimuth_rad + bias.azimuth_offset_rad), truth.altitude_m};
}

Polar remove_bias(const Polar& measured, const RadarBias& bias) {
  return {(measured.range_m - bias.range_offset_m) / (1.0 + bias.range_gain),
          measured.elevation_rad - bias.elevation_offset_rad,
          wrap_azimuth(measured.azimuth_rad - bias.azimuth_offset_rad), measured.altitude_m};
}

Eigen::Matrix<double, 3, 4> bias_jacobian(const Polar& m, double corrected_range_gain) {
  Eigen::Matrix<double, 3, 4> g;
  const double range_scale = 1.0 / (1.0 + corrected_range_gain);
  // rows (r, e, a); columns (drb, drg, da, de)
  g << range_scale, range_scale * m.range_m, 0.0, 0.0,  //
      0.0, 0.0, 0.0, 1.0,                               //
      0.0, 0.0, 1.0, 0.0;
  return g;
}

RadarModel::RadarModel(const Radar& radar) : radar_(radar), frame_(radar.site) {
  noise_covariance_.diagonal() << radar.noise.sigma_range_m * radar.noise.sigma_range_m,
      radar.noise.sigma_elevation_rad * radar.noise.sigma_elevation_rad,
      radar.noise.sigma_azimuth_rad * radar.noise.sigma_azimuth_rad;
}

Eigen::Vector3d RadarModel::position_ecef(const Polar& m, Eigen::Matrix3d* jacobian) const {
  Eigen::Matrix3d d_rho;
  const Eigen::Vector3d rho = polar_to_enu(m, &d_rho);
  if (jacobian != nullptr) *jacobian = frame_.enu_to_ecef() * d_rho;
  return frame_.ecef_from_enu(rho);
}

Polar RadarModel::measure(const Eigen::Vector3d& ecef_m) const {
  return enu_to_polar(frame_.enu_from_ecef(ecef_m));
}

Eigen::Matrix3d RadarModel::jacobian_at(const Eigen::Vector3d& ecef_m, double* range_m) const {
  const Eigen::Vector3d enu = frame_.enu_from_ecef(ecef_m);
  // Ranges of radars: no overflow for hypot to guard against.
  const double horizontal = std::sqrt(enu.x() * enu.x() + enu.y() * enu.y());
  const double r = enu.norm();
  Eigen::Matrix3d jacobian;
  if (!(horizontal > 0.0)) {
    // Straight above or below the site (or at it): the azimuth is
    // arbitrary, take measure()'s.
    *range_m = r;
    position_ecef(measure(ecef_m), &jacobian);
    return jacobian;
  }
  // polar_to_enu's derivative with r ce sa = e, r ce ca = n, r se = u and
  // r ce = the horizontal distance h.
  const double e = enu.x();
  const double n = enu.y();
  const double u = enu.z();
  const double u_over_h = u / horizontal;
  Eigen::Matrix3d d_rho;
  d_rho << e / r, -u_over_h * e, n,  //
      n / r, -u_over_h * n, -e,      //
      u / r, horizontal, 0.0;
  *range_m = r;
  return frame_.enu_to_ecef() * d_rho;
}

Eigen::Matrix3d RadarModel::position_covariance(const Polar& m) const {
  Eigen::Matrix3d jacobian;
  position_ecef(m, &jacobian);
  return jacobian * noise_covariance_ * jacobian.transpose();
}

}  // namespace radbias
