// Recorded ADS-B reports, CSV (interfaces.md section 4), one row per report:
//   time_s,address,source_id,lat_deg,lon_deg,height_m,pressure_altitude_m,nacp,nic,east_mps,north_mps,up_mps
// An empty height_m, pressure_altitude_m, east_mps, north_mps or up_mps is
// NaN (none), an empty nacp or nic is -1 (unknown). More columns may follow
// and are not read.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/result.h"

namespace radbias::io {

// Reads an ADS-B CSV. Every row is checked: number of fields, numbers that
// parse completely, finite values (or empty where allowed), address an
// integer below 2^24, source_id in 0..65535, lat_deg in [-90, 90], lon_deg
// in [-180, 180], nacp and nic in 0..11, time not decreasing. The first bad
// row fails the whole read with "FILE:LINE: reason".
Result<std::vector<AdsbReport>> read_adsb_csv(const std::string& path);

// The same checks on CSV text already in memory; `path` stands for the file
// in messages ("PATH:LINE: reason").
Result<std::vector<AdsbReport>> parse_adsb_csv(std::string_view contents, const std::string& path);

// Writes ADS-B reports with the exact header, numbers in shortest
// round-trip form (latitude and longitude in degrees).
Result<bool> write_adsb_csv(const std::string& path, const std::vector<AdsbReport>& reports);

}  // namespace radbias::io
