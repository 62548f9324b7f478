// Recorded plots, CSV (interfaces.md sections 2 and 4):
//   time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad[,altitude_m][,detection][,more...]
// An empty elevation_rad (a 2D radar's plot) or altitude_m (no Mode C) is NaN;
// detection is psr, ssr, combined (I048/020 TYP) or empty (unknown).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias::io {

// Reads a plots CSV. Every row is checked: number of fields, numbers that
// parse completely, finite values (or empty elevation and altitude), radar
// ids among known_radars (if not empty), an elevation for each 3D radar's
// plot, range >= 0, azimuth in [0, 2 pi), |elevation| <= pi/2, time not
// decreasing. The first bad row fails the whole read with "FILE:LINE: reason".
// altitude_m is read when it is the seventh column of the header, detection
// when it follows the required columns or altitude_m.
Result<std::vector<Plot>> read_plots_csv(const std::string& path,
                                         const std::vector<Radar>& known_radars);

// The same checks on CSV text already in memory; `path` stands for the file
// in messages ("PATH:LINE: reason").
Result<std::vector<Plot>> parse_plots_csv(std::string_view contents, const std::string& path,
                                          const std::vector<Radar>& known_radars);

// Writes plots with the exact header, numbers in shortest round-trip form.
Result<bool> write_plots_csv(const std::string& path, const std::vector<Plot>& plots);

}  // namespace radbias::io
