// Fuzzes the sites YAML reader (core/io/src/sites_yaml.cpp). Any input must
// either be read or fail with a message naming the input, never throw or
// crash (yaml-cpp throws on malformed trees; the reader must catch it). What
// is read must obey the documented checks and survive a write and re-read.
#include <unistd.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <set>
#include <string>

#include "radbias/geodesy.h"
#include "radbias/io/sites_yaml.h"

namespace {

void check(bool condition) {
  if (!condition) __builtin_trap();
}

bool positive_finite(double value) { return std::isfinite(value) && value > 0.0; }

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto result = radbias::io::parse_sites_yaml(text, "fuzz.yaml");
  if (!result) {
    check(result.error().rfind("fuzz.yaml", 0) == 0);
    return 0;
  }
  check(!result->empty());
  std::set<std::uint16_t> ids;
  for (const radbias::Radar& radar : *result) {
    check(radar.id >= 1 && ids.insert(radar.id).second);
    check(std::abs(radar.site.latitude_rad) <= radbias::kPi / 2.0);
    check(std::isfinite(radar.site.longitude_rad) && std::isfinite(radar.site.height_m));
    check(positive_finite(radar.noise.sigma_range_m));
    // A 2D radar has no elevation noise (NaN) and a height noise instead.
    check(positive_finite(radar.noise.sigma_elevation_rad) ||
          (radar.is_2d() && positive_finite(radar.noise.sigma_altitude_m)));
    check(positive_finite(radar.noise.sigma_azimuth_rad));
    check(positive_finite(radar.scan_period_s));
    check(radar.name.size() <= 64);
  }

  // What was read is written and read back unchanged (a per-process file:
  // libFuzzer may run several jobs in one directory).
  static const std::string path = "/tmp/radbias_fuzz_sites_" + std::to_string(::getpid()) + ".yaml";
  check(radbias::io::write_sites_yaml(path, *result).ok());
  const auto again = radbias::io::read_sites_yaml(path);
  ::unlink(path.c_str());
  check(again.ok() && again->size() == result->size());
  for (std::size_t i = 0; i < result->size(); ++i) {
    const radbias::Radar& a = (*result)[i];
    const radbias::Radar& b = (*again)[i];
    check(a.id == b.id && a.name == b.name);
    check(a.site.latitude_rad == b.site.latitude_rad);
    check(a.site.longitude_rad == b.site.longitude_rad && a.site.height_m == b.site.height_m);
    check(a.noise.sigma_range_m == b.noise.sigma_range_m);
    check(a.is_2d() == b.is_2d());
    check(a.is_2d() ? a.noise.sigma_altitude_m == b.noise.sigma_altitude_m
                    : a.noise.sigma_elevation_rad == b.noise.sigma_elevation_rad);
    check(a.noise.sigma_azimuth_rad == b.noise.sigma_azimuth_rad);
    check(a.scan_period_s == b.scan_period_s);
  }
  return 0;
}
