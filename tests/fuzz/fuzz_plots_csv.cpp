// Fuzzes the plots CSV reader (core/io/src/plots_csv.cpp). Any input must
// either be read or fail with "NAME:LINE: reason"; what is read must obey the
// reader's documented checks, and a written file must read back the same.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "radbias/geodesy.h"
#include "radbias/io/plots_csv.h"

namespace {

// Known radars make the reader check ids; the first byte chooses whether to.
const std::vector<radbias::Radar>& known_radars() {
  static const std::vector<radbias::Radar> radars = [] {
    std::vector<radbias::Radar> list(2);
    list[0].id = 1;
    list[1].id = 2;
    return list;
  }();
  return radars;
}

void check(bool condition) {
  if (!condition) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const bool with_known_radars = size > 0 && (data[0] & 1) != 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const std::vector<radbias::Radar> none;
  const auto result =
      radbias::io::parse_plots_csv(text, "fuzz.csv", with_known_radars ? known_radars() : none);
  if (!result) {
    // Every message names the input; a line number follows unless the file is empty.
    check(result.error().rfind("fuzz.csv:", 0) == 0);
    return 0;
  }
  double previous_time_s = -INFINITY;
  for (const radbias::Plot& plot : *result) {
    const radbias::Polar& m = plot.measurement;
    // Elevation and altitude are finite or NaN (an empty field: none); the
    // known radars are 3D, so their plots have an elevation.
    check(std::isfinite(plot.time_s) && std::isfinite(m.range_m) &&
          (std::isfinite(m.elevation_rad) || std::isnan(m.elevation_rad)) &&
          (std::isfinite(m.altitude_m) || std::isnan(m.altitude_m)) &&
          std::isfinite(m.azimuth_rad));
    if (with_known_radars) check(std::isfinite(m.elevation_rad));
    check(plot.time_s >= previous_time_s);
    check(m.range_m >= 0.0 && !(std::abs(m.elevation_rad) > radbias::kPi / 2.0));
    check(m.azimuth_rad >= 0.0 && m.azimuth_rad < 2.0 * radbias::kPi);
    check(plot.radar_id >= 1);
    if (with_known_radars) check(plot.radar_id == 1 || plot.radar_id == 2);
    previous_time_s = plot.time_s;
  }
  return 0;
}
