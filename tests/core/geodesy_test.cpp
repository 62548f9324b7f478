#include "radbias/geodesy.h"

#include <gtest/gtest.h>

#include <cmath>

namespace radbias {
namespace {

TEST(Geodesy, KnownPointsOnTheEllipsoid) {
  // WGS-84: a = 6378137 m, b = a (1 - f) = 6356752.314245 m.
  const Eigen::Vector3d equator = geodetic_to_ecef({0.0, 0.0, 0.0});
  EXPECT_NEAR(equator.x(), 6378137.0, 1e-6);
  EXPECT_NEAR(equator.y(), 0.0, 1e-6);
  EXPECT_NEAR(equator.z(), 0.0, 1e-6);

  const Eigen::Vector3d east = geodetic_to_ecef({0.0, deg_to_rad(90.0), 100.0});
  EXPECT_NEAR(east.x(), 0.0, 1e-6);
  EXPECT_NEAR(east.y(), 6378237.0, 1e-6);

  const Eigen::Vector3d pole = geodetic_to_ecef({deg_to_rad(90.0), 0.0, 0.0});
  EXPECT_NEAR(pole.z(), 6356752.314245, 1e-5);
  EXPECT_NEAR(std::hypot(pole.x(), pole.y()), 0.0, 1e-6);

  // 45 N 16 E at 100 m: N = a / sqrt(1 - e^2 sin^2 B), x = (N + h) cos B cos L.
  const double a = 6378137.0;
  const double f = 1.0 / 298.257223563;
  const double e2 = f * (2.0 - f);
  const double lat = deg_to_rad(45.0);
  const double lon = deg_to_rad(16.0);
  const double n = a / std::sqrt(1.0 - e2 * std::sin(lat) * std::sin(lat));
  const Eigen::Vector3d p = geodetic_to_ecef({lat, lon, 100.0});
  EXPECT_NEAR(p.x(), (n + 100.0) * std::cos(lat) * std::cos(lon), 1e-6);
  EXPECT_NEAR(p.y(), (n + 100.0) * std::cos(lat) * std::sin(lon), 1e-6);
  EXPECT_NEAR(p.z(), (n * (1.0 - e2) + 100.0) * std::sin(lat), 1e-6);
}

TEST(Geodesy, RoundTrip) {
  for (double lat_deg : {-89.0, -45.0, 0.0, 12.5, 45.0, 71.0}) {
    for (double lon_deg : {-179.0, -20.0, 0.0, 16.0, 170.0}) {
      for (double h : {-50.0, 0.0, 6000.0, 12000.0}) {
        const GeodeticPoint in{deg_to_rad(lat_deg), deg_to_rad(lon_deg), h};
        const GeodeticPoint out = ecef_to_geodetic(geodetic_to_ecef(in));
        EXPECT_NEAR(out.latitude_rad, in.latitude_rad, 1e-12);
        EXPECT_NEAR(out.longitude_rad, in.longitude_rad, 1e-12);
        EXPECT_NEAR(out.height_m, in.height_m, 1e-6);
      }
    }
  }
}

TEST(Geodesy, EnuRotationIsTheMethodsMatrix) {
  const double b = deg_to_rad(45.3);
  const double l = deg_to_rad(16.7);
  const SiteFrame frame({b, l, 250.0});
  Eigen::Matrix3d expected;
  expected << -std::sin(l), -std::sin(b) * std::cos(l), std::cos(b) * std::cos(l),  //
      std::cos(l), -std::sin(b) * std::sin(l), std::cos(b) * std::sin(l),           //
      0.0, std::cos(b), std::sin(b);
  EXPECT_LT((frame.enu_to_ecef() - expected).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((frame.enu_to_ecef().transpose() * frame.enu_to_ecef() - Eigen::Matrix3d::Identity())
                .cwiseAbs()
                .maxCoeff(),
            1e-14);
  // Up is along the ellipsoid normal: a point 1 km up is 1 km higher.
  const GeodeticPoint up = ecef_to_geodetic(frame.ecef_from_enu({0.0, 0.0, 1000.0}));
  EXPECT_NEAR(up.height_m, 1250.0, 1e-6);
  EXPECT_NEAR(up.latitude_rad, b, 1e-12);
  const Eigen::Vector3d enu{1234.0, -5678.0, 910.0};
  EXPECT_LT((frame.enu_from_ecef(frame.ecef_from_enu(enu)) - enu).norm(), 1e-8);
}

}  // namespace
}  // namespace radbias
