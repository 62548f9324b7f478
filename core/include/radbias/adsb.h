// ADS-B reports as the estimator uses them (interfaces.md section 4): the
// GNSS position an aircraft broadcasts, with the quality figures that give
// its noise. Decoded from ASTERIX CAT021 (asterix/), read from the ADS-B CSV
// (io/adsb_csv.h) or simulated.
#pragma once

#include <cstdint>
#include <limits>

#include "radbias/geodesy.h"

namespace radbias {

struct AdsbReport {
  // Time of applicability of the position (GNSS time), seconds on the same
  // clock as the plots' time_s (UTC seconds since the Unix epoch for
  // decoded data).
  double time_s = 0.0;
  std::uint32_t address = 0;    // 24-bit ICAO (Mode S) address of the aircraft
  std::uint16_t source_id = 0;  // ground station: SAC << 8 | SIC
  // WGS-84 latitude and longitude; height_m is the geometric height above
  // the ellipsoid (I021/140), NaN where the report has none.
  GeodeticPoint position;
  // Pressure altitude, flight level x 30.48 m (I021/145); NaN where none.
  double pressure_altitude_m = std::numeric_limits<double>::quiet_NaN();
  int nacp = -1;  // navigation accuracy category for position, 0-11; -1 unknown
  int nic = -1;   // navigation integrity category, 0-11; -1 unknown
  // Geometric velocity over ground, east and north (m/s), and the vertical
  // rate (m/s, up positive); NaN where the report has none.
  double east_mps = std::numeric_limits<double>::quiet_NaN();
  double north_mps = std::numeric_limits<double>::quiet_NaN();
  double up_mps = std::numeric_limits<double>::quiet_NaN();
};

// The 95 % horizontal position bound (EPU, metres) of a NACp category, as
// DO-260B tabulates it; NaN for a category without a bound (0, or unknown).
double nacp_epu_m(int nacp);

}  // namespace radbias
