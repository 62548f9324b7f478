// Shared fixtures of the core tests: a few radars and exact (noise-free)
// measurements of targets placed around them.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "radbias/geodesy.h"
#include "radbias/measurement.h"

namespace radbias::testing {

inline Radar make_radar(std::uint16_t id, double lat_deg, double lon_deg, double height_m) {
  Radar radar;
  radar.id = id;
  radar.name = std::to_string(id);
  radar.site = {deg_to_rad(lat_deg), deg_to_rad(lon_deg), height_m};
  radar.noise = {100.0, 0.0087, 0.0087};
  radar.scan_period_s = 2.0;
  return radar;
}

// Paper-like biases: 1000 m, 0.5 %, 8.7 mrad and 1000 m, 0.4 %, 14 mrad.
inline std::vector<RadarBias> paper_biases() {
  return {{1000.0, 0.005, 0.0087, 0.0}, {1000.0, 0.004, 0.014, 0.0}, {-600.0, -0.003, -0.010, 0.0}};
}

// Target positions (ECEF) on a grid over the region of the radars, at
// altitudes between 2 and 11 km.
inline std::vector<Eigen::Vector3d> grid_targets(double lat0_deg, double lon0_deg, int n) {
  std::vector<Eigen::Vector3d> targets;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double lat = lat0_deg - 0.6 + 1.2 * i / (n - 1);
      const double lon = lon0_deg - 0.9 + 1.8 * j / (n - 1);
      const double h = 2000.0 + 9000.0 * ((i * n + j) % 7) / 6.0;
      targets.push_back(geodetic_to_ecef({deg_to_rad(lat), deg_to_rad(lon), h}));
    }
  }
  return targets;
}

}  // namespace radbias::testing
