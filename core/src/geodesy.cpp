#include "radbias/geodesy.h"

#include <GeographicLib/Geocentric.hpp>
#include <vector>

namespace radbias {

Eigen::Vector3d geodetic_to_ecef(const GeodeticPoint& point) {
  Eigen::Vector3d ecef;
  GeographicLib::Geocentric::WGS84().Forward(rad_to_deg(point.latitude_rad),
                                             rad_to_deg(point.longitude_rad), point.height_m,
                                             ecef.x(), ecef.y(), ecef.z());
  return ecef;
}

GeodeticPoint ecef_to_geodetic(const Eigen::Vector3d& ecef_m) {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  GeodeticPoint point;
  GeographicLib::Geocentric::WGS84().Reverse(ecef_m.x(), ecef_m.y(), ecef_m.z(), lat_deg, lon_deg,
                                             point.height_m);
  point.latitude_rad = deg_to_rad(lat_deg);
  point.longitude_rad = deg_to_rad(lon_deg);
  return point;
}

double ellipsoid_height_m(const Eigen::Vector3d& ecef_m, Eigen::Vector3d* up) {
  double lat_deg = 0.0;
  double lon_deg = 0.0;
  double height_m = 0.0;
  if (up == nullptr) {
    GeographicLib::Geocentric::WGS84().Reverse(ecef_m.x(), ecef_m.y(), ecef_m.z(), lat_deg, lon_deg,
                                               height_m);
    return height_m;
  }
  // Row-major ENU -> ECEF rotation at the point: its third column is up.
  // One buffer per thread: the 2D placement asks for it at every step.
  thread_local std::vector<double> rotation(9);
  GeographicLib::Geocentric::WGS84().Reverse(ecef_m.x(), ecef_m.y(), ecef_m.z(), lat_deg, lon_deg,
                                             height_m, rotation);
  *up << rotation[2], rotation[5], rotation[8];
  return height_m;
}

SiteFrame::SiteFrame(const GeodeticPoint& site) : site_(site) {
  // GeographicLib returns the ENU -> ECEF rotation as a row-major 3x3 array.
  std::vector<double> rotation(9);
  GeographicLib::Geocentric::WGS84().Forward(
      rad_to_deg(site.latitude_rad), rad_to_deg(site.longitude_rad), site.height_m,
      origin_ecef_m_.x(), origin_ecef_m_.y(), origin_ecef_m_.z(), rotation);
  for (int row = 0; row < 3; ++row) {
    for (int col = 0; col < 3; ++col) enu_to_ecef_(row, col) = rotation[3 * row + col];
  }
}

Eigen::Vector3d SiteFrame::ecef_from_enu(const Eigen::Vector3d& enu_m) const {
  return origin_ecef_m_ + enu_to_ecef_ * enu_m;
}

Eigen::Vector3d SiteFrame::enu_from_ecef(const Eigen::Vector3d& ecef_m) const {
  return enu_to_ecef_.transpose() * (ecef_m - origin_ecef_m_);
}

}  // namespace radbias
