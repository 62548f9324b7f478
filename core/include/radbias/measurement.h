// The measurement model of one radar (method.md sections 1-2): polar
// measurement <-> ENU <-> ECEF, and the bias model r' = r + drb + drg r,
// a' = a + da, e' = e + de.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "radbias/geodesy.h"

namespace radbias {

// One radar measurement: m = (r, e, a) of a 3D radar, or m = (r, h, a) of a
// 2D radar, which measures no elevation (elevation_rad NaN as reported) and
// places the target at the height `altitude_m` of its Mode C report.
struct Polar {
  double range_m = 0.0;        // slant range r, metres
  double elevation_rad = 0.0;  // e, from the local horizontal, up positive
  double azimuth_rad = 0.0;    // a, clockwise from true north, in [0, 2 pi)
  // h: the reported (Mode C pressure) altitude, FL x 30.48 m; NaN where the
  // plot has none. The model takes it as the height above the WGS-84
  // ellipsoid up to an offset common to every radar seeing the aircraft.
  double altitude_m = std::numeric_limits<double>::quiet_NaN();
};

// The systematic errors of one radar, SI units (method.md section 2).
struct RadarBias {
  double range_offset_m = 0.0;        // drb, metres
  double range_gain = 0.0;            // drg, unitless (0.005 = 0.5 %)
  double azimuth_offset_rad = 0.0;    // da, radians
  double elevation_offset_rad = 0.0;  // de, radians (optional 4th component)
  // dt, seconds: the radar's reported time minus the true time of its plots
  // (a clock that is off). Optional; it moves a plot along its target's
  // track, so correcting a plot is time_s - dt (remove_bias leaves the
  // measurement's time alone: correct_time does it).
  double time_offset_s = 0.0;
};

// Standard deviations of a radar's white measurement noise.
struct RadarNoise {
  double sigma_range_m = 0.0;
  // NaN for a 2D radar, which measures no elevation.
  double sigma_elevation_rad = 0.0;
  double sigma_azimuth_rad = 0.0;
  // Noise of a 2D radar's plot heights (Mode C), metres.
  double sigma_altitude_m = 25.0;
};

// What detected a plot (CAT048 I048/020 TYP): the primary radar alone, the
// secondary (SSR or Mode S) alone, or both together; unknown where the
// input does not say (a plots CSV without a `detection` column).
enum class Detection : std::uint8_t { kUnknown = 0, kPsr = 1, kSsr = 2, kCombined = 3 };

// Which channel of a radar a sensor of the estimator is (docs/architecture.md,
// "PSR and SSR channels"): the whole radar (one sensor, the default), or,
// for a radar whose channels are separate, its SSR / Mode S channel (SSR,
// Mode S and combined detections) or its PSR channel (PSR-only detections).
enum class Channel : std::uint8_t { kWhole = 0, kSsr = 1, kPsr = 2 };

// "whole", "ssr", "psr"; "unknown", "psr", "ssr", "combined".
std::string to_string(Channel channel);
std::string to_string(Detection detection);

// A radar as the estimator knows it: identity, site, noise and scan period.
struct Radar {
  std::uint16_t id = 0;  // SAC << 8 | SIC
  std::string name;
  GeodeticPoint site;
  RadarNoise noise;
  double scan_period_s = 0.0;
  // The sites file's `channels: separate`: the estimator makes the radar two
  // sensors (channel_sensors, channels.h), each with its own biases.
  bool separate_channels = false;
  // The sensor's channel: kWhole for a radar as the sites file gives it;
  // kSsr or kPsr for the sensors channel_sensors makes of a separate one.
  Channel channel = Channel::kWhole;

  // A 2D radar measures slant range and azimuth only; its plots' heights come
  // from Mode C (Polar::altitude_m).
  bool is_2d() const { return std::isnan(noise.sigma_elevation_rad); }
};

// One plot: a measurement of a target by a radar at a time.
struct Plot {
  double time_s = 0.0;  // measurement time, seconds (any epoch)
  std::uint16_t radar_id = 0;
  std::uint32_t target_id = 0;  // Mode S address or simulator id; 0 = unknown
  Polar measurement;
  // Read only for a radar with separate channels, whose plots it assigns to
  // a channel (channels.h).
  Detection detection = Detection::kUnknown;
};

// Wraps an angle to [0, 2 pi).
double wrap_azimuth(double azimuth_rad);

// An angle difference wrapped to [-pi, pi).
double wrap_difference(double angle_rad);

// rho(m) = r [cos e sin a, cos e cos a, sin e] (ENU, metres). If d_rho_d_rea
// is given it receives d rho / d(r, e, a) (3x3, columns r, e, a).
Eigen::Vector3d polar_to_enu(const Polar& m, Eigen::Matrix3d* d_rho_d_rea = nullptr);

// Inverse of polar_to_enu; azimuth in [0, 2 pi).
Polar enu_to_polar(const Eigen::Vector3d& enu_m);

// The measured value of a true measurement under a bias (no noise).
Polar apply_bias(const Polar& truth, const RadarBias& bias);

// Correcting a plot (interfaces.md): r = (r' - drb) / (1 + drg), a = a' - da,
// e = e' - de. Exact inverse of apply_bias.
Polar remove_bias(const Polar& measured, const RadarBias& bias);

// The true time of a plot reported at time_s by a radar of this bias.
inline double correct_time(double time_s, const RadarBias& bias) {
  return time_s - bias.time_offset_s;
}

// G = d(r, e, a) / d(drb, drg, da, de) at range r (3x4). The first three
// columns are the paper's G_i; the fourth is the elevation offset.
// For a plot already corrected with a current estimate whose range gain is
// `corrected_range_gain`, m is the corrected measurement and G is the
// derivative of remove_bias(apply_bias(truth, X), current) at X = current:
// its range row is divided by (1 + corrected_range_gain).
Eigen::Matrix<double, 3, 4> bias_jacobian(const Polar& m, double corrected_range_gain = 0.0);

// A radar's measurement model placed on the earth: p(m) = s + R rho(m).
class RadarModel {
 public:
  RadarModel() = default;
  explicit RadarModel(const Radar& radar);

  const Radar& radar() const { return radar_; }
  const SiteFrame& frame() const { return frame_; }
  bool is_2d() const { return radar_.is_2d(); }
  // Sigma_i = diag(sigma_r^2, sigma_e^2, sigma_a^2) in (r, e, a) order; for a
  // 2D radar diag(sigma_r^2, sigma_h^2, sigma_a^2) in (r, h, a) order.
  const Eigen::Matrix3d& noise_covariance() const { return noise_covariance_; }

  // p_i(m) in ECEF, metres. If jacobian is given it receives
  // J_i = R_i d rho / d(r, e, a) (3x3, ECEF metres per (m, rad, rad)).
  // A 2D radar places the target where its range sphere and azimuth half
  // plane meet the surface of ellipsoidal height m.altitude_m (m.elevation_rad
  // is not read), and J_i = dp / d(r, h, a) (ECEF metres per (m, m, rad)),
  // each column with the other two measured values held. All NaN if the
  // plot has no altitude or its range cannot reach that height.
  Eigen::Vector3d position_ecef(const Polar& m, Eigen::Matrix3d* jacobian = nullptr) const;

  // The measurement this radar would make (without bias or noise) of an ECEF
  // position; a 2D radar's also has the position's ellipsoidal height as
  // altitude_m.
  Polar measure(const Eigen::Vector3d& ecef_m) const;

  // G_i of this radar: the free bias_jacobian, with no elevation offset for a
  // 2D radar (its plots' heights come from the transponder, not from it).
  Eigen::Matrix<double, 3, 4> bias_jacobian(const Polar& m,
                                            double corrected_range_gain = 0.0) const;

  // J_i at measure(ecef_m), the Jacobian position_ecef would give there, and
  // that measurement's range (m) in *range_m; from the ENU components
  // alone (the sines and cosines of the angles are ratios of them), so a
  // predicted position needs no angles to become an observation.
  Eigen::Matrix3d jacobian_at(const Eigen::Vector3d& ecef_m, double* range_m) const;

  // J Sigma J^T at m: the ECEF covariance (m^2) of p_i(m) from white noise.
  Eigen::Matrix3d position_covariance(const Polar& m) const;

 private:
  // A 2D radar's J = dp/d(r, h, a) from the 3D J = dp/d(r, e, a) at the
  // position p: the elevation follows r, h and a so that p stays at height h.
  Eigen::Matrix3d held_at_height(const Eigen::Matrix3d& j_rea, const Eigen::Vector3d& ecef_m) const;
  // The elevation (rad) at which range r and azimuth a reach height h above
  // the ellipsoid; NaN if none does.
  double elevation_at_height(const Polar& m) const;

  Radar radar_;
  SiteFrame frame_;
  Eigen::Matrix3d noise_covariance_ = Eigen::Matrix3d::Zero();
};

}  // namespace radbias
