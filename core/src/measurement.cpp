#include "radbias/measurement.h"

#include <cmath>
#include <limits>

namespace radbias {
namespace {

// held_at_height with the ellipsoid normal at the position given.
Eigen::Matrix3d hold_height(const Eigen::Matrix3d& j_rea, const Eigen::Vector3d& up) {
  // Height moves by c = up^T J per unit of (r, e, a); holding it fixes
  // de = (dh - c_r dr - c_a da) / c_e.
  const Eigen::RowVector3d c = up.transpose() * j_rea;
  Eigen::Matrix3d t = Eigen::Matrix3d::Identity();
  t.row(1) << -c(0) / c(1), 1.0 / c(1), -c(2) / c(1);
  return j_rea * t;
}

// elevation_at_height for the radar at `site` (its frame), with the ECEF
// position it places the plot at and the ellipsoid normal there in *p and
// *up (unset when NaN is returned): the last step of the iteration has them,
// and a placement with its Jacobian needs them again.
double place_at_height(const SiteFrame& frame, const Polar& m, Eigen::Vector3d* p,
                       Eigen::Vector3d* up) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  const double r = m.range_m;
  const double h = m.altitude_m;
  if (!(r > 0.0) || !std::isfinite(h)) return kNaN;
  // Start on the sphere of the site's Gaussian radius (law of cosines), then
  // Newton on the ellipsoidal height along the elevation.
  constexpr double kA = 6378137.0;
  constexpr double kE2 = 6.69437999014e-3;
  const GeodeticPoint& site = frame.site();
  const double s2 = std::sin(site.latitude_rad) * std::sin(site.latitude_rad);
  const double radius = kA * std::sqrt(1.0 - kE2) / (1.0 - kE2 * s2);
  const double rs = radius + site.height_m;
  const double rt = radius + h;
  const double sine = (rt * rt - rs * rs - r * r) / (2.0 * r * rs);
  if (!(std::abs(sine) <= 1.0)) return kNaN;
  Polar full = m;
  full.elevation_rad = std::asin(sine);
  constexpr int kMaxSteps = 8;
  for (int step = 0; step < kMaxSteps; ++step) {
    Eigen::Matrix3d d_rho;
    *p = frame.ecef_from_enu(polar_to_enu(full, &d_rho));
    const double error_m = ellipsoid_height_m(*p, up) - h;
    if (std::abs(error_m) < 1e-6) return full.elevation_rad;
    const double slope_m = up->dot(frame.enu_to_ecef() * d_rho.col(1));
    if (!(std::abs(slope_m) > 1e-9 * r)) return kNaN;  // straight above: no elevation follows
    full.elevation_rad -= error_m / slope_m;
    if (!(std::abs(full.elevation_rad) <= kPi / 2.0)) return kNaN;
  }
  return kNaN;
}

}  // namespace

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

double wrap_difference(double angle_rad) { return wrap_azimuth(angle_rad + kPi) - kPi; }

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
  const double sigma_middle =
      radar.is_2d() ? radar.noise.sigma_altitude_m : radar.noise.sigma_elevation_rad;
  noise_covariance_.diagonal() << radar.noise.sigma_range_m * radar.noise.sigma_range_m,
      sigma_middle * sigma_middle, radar.noise.sigma_azimuth_rad * radar.noise.sigma_azimuth_rad;
}

Eigen::Matrix<double, 3, 4> RadarModel::bias_jacobian(const Polar& m,
                                                      double corrected_range_gain) const {
  Eigen::Matrix<double, 3, 4> g = radbias::bias_jacobian(m, corrected_range_gain);
  if (is_2d()) g(1, 3) = 0.0;
  return g;
}

Eigen::Matrix3d RadarModel::held_at_height(const Eigen::Matrix3d& j_rea,
                                           const Eigen::Vector3d& ecef_m) const {
  Eigen::Vector3d up;
  ellipsoid_height_m(ecef_m, &up);
  return hold_height(j_rea, up);
}

double RadarModel::elevation_at_height(const Polar& m) const {
  Eigen::Vector3d p;
  Eigen::Vector3d up;
  return place_at_height(frame_, m, &p, &up);
}

Eigen::Vector3d RadarModel::position_ecef(const Polar& m, Eigen::Matrix3d* jacobian) const {
  Polar full = m;
  // A 2D plot's normal at its placed position: its iteration's last, the
  // same position as p below to the bit.
  Eigen::Vector3d up = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
  if (is_2d()) {
    Eigen::Vector3d placed;
    full.elevation_rad = place_at_height(frame_, m, &placed, &up);
  }
  Eigen::Matrix3d d_rho;
  const Eigen::Vector3d rho = polar_to_enu(full, &d_rho);
  Eigen::Vector3d p = frame_.ecef_from_enu(rho);
  if (jacobian != nullptr) {
    *jacobian = frame_.enu_to_ecef() * d_rho;
    if (is_2d()) *jacobian = hold_height(*jacobian, up);
  }
  return p;
}

Polar RadarModel::measure(const Eigen::Vector3d& ecef_m) const {
  Polar m = enu_to_polar(frame_.enu_from_ecef(ecef_m));
  if (is_2d()) m.altitude_m = ellipsoid_height_m(ecef_m);
  return m;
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
  const Eigen::Matrix3d j_rea = frame_.enu_to_ecef() * d_rho;
  return is_2d() ? held_at_height(j_rea, ecef_m) : j_rea;
}

Eigen::Matrix3d RadarModel::position_covariance(const Polar& m) const {
  Eigen::Matrix3d jacobian;
  position_ecef(m, &jacobian);
  return jacobian * noise_covariance_ * jacobian.transpose();
}

}  // namespace radbias
