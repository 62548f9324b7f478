// Geodesy: WGS-84 geodetic <-> ECEF and the local East-North-Up frame of a site
// (method.md section 1). Every ellipsoid formula comes from GeographicLib.
#pragma once

#include <Eigen/Core>

namespace radbias {

// A point on or above the WGS-84 ellipsoid.
struct GeodeticPoint {
  double latitude_rad = 0.0;   // geodetic latitude B, radians, north positive
  double longitude_rad = 0.0;  // longitude L, radians, east positive
  double height_m = 0.0;       // height above the ellipsoid, metres
};

// ECEF position (metres) of a geodetic point.
Eigen::Vector3d geodetic_to_ecef(const GeodeticPoint& point);

// Geodetic coordinates of an ECEF position (metres).
GeodeticPoint ecef_to_geodetic(const Eigen::Vector3d& ecef_m);

// The height (metres) above the ellipsoid of an ECEF position; if up is
// given it receives the ellipsoid normal there (the local up unit vector, ECEF).
double ellipsoid_height_m(const Eigen::Vector3d& ecef_m, Eigen::Vector3d* up = nullptr);

// The local frame of a radar site: its ECEF origin s_i and the rotation R_i
// that takes ENU vectors to ECEF vectors (method.md section 1).
class SiteFrame {
 public:
  SiteFrame() = default;
  explicit SiteFrame(const GeodeticPoint& site);

  const GeodeticPoint& site() const { return site_; }
  // s_i, metres.
  const Eigen::Vector3d& origin_ecef_m() const { return origin_ecef_m_; }
  // R_i (3x3): columns are the east, north and up unit vectors in ECEF.
  const Eigen::Matrix3d& enu_to_ecef() const { return enu_to_ecef_; }

  // s_i + R_i * enu_m.
  Eigen::Vector3d ecef_from_enu(const Eigen::Vector3d& enu_m) const;
  // R_i^T (ecef_m - s_i).
  Eigen::Vector3d enu_from_ecef(const Eigen::Vector3d& ecef_m) const;

 private:
  GeodeticPoint site_;
  Eigen::Vector3d origin_ecef_m_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d enu_to_ecef_ = Eigen::Matrix3d::Identity();
};

// Degrees <-> radians for file and command-line boundaries.
constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double deg) { return deg * kPi / 180.0; }
constexpr double rad_to_deg(double rad) { return rad * 180.0 / kPi; }

}  // namespace radbias
