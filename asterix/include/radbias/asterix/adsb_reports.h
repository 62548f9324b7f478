// From decoded CAT021 reports to the estimator's ADS-B reports
// (radbias::AdsbReport), and back (to write ADS-B as ASTERIX), as plots.h
// does for CAT048 and plots.
#pragma once

#include <cstdint>
#include <optional>

#include "radbias/adsb.h"
#include "radbias/asterix/records.h"

namespace radbias::asterix {

inline constexpr double kMetresPerFoot = 0.3048;
// I021/140 at its largest value: the aircraft says "greater than", no height.
inline constexpr double kGeometricHeightAboveRangeFt = 32767 * 6.25;

// What became of the CAT021 reports offered to adsb_from_report. Each
// report increments `reports` and then `adsb_reports` or one reason.
struct AdsbCounters {
  std::uint64_t reports = 0;           // reports offered
  std::uint64_t adsb_reports = 0;      // ADS-B reports made
  std::uint64_t without_position = 0;  // neither I021/130 nor I021/131
  std::uint64_t without_source = 0;    // no I021/010
  std::uint64_t without_time = 0;      // no (valid) I021/071 nor I021/073
  std::uint64_t without_address = 0;   // no I021/080
  // I021/040 ATP says the address is not a 24-bit ICAO one (duplicate,
  // surface vehicle, anonymous, reserved): it names no Mode S transponder.
  std::uint64_t not_icao_address = 0;
  std::uint64_t bad_position = 0;  // latitude beyond +-90 deg or longitude beyond +-180 deg
  // Of the ADS-B reports made:
  std::uint64_t without_geometric_height = 0;  // no I021/140 (or "greater than"): height NaN
  std::uint64_t without_nacp = 0;              // no NACp in I021/090: nacp -1
  AdsbCounters& operator+=(const AdsbCounters& other);
};

// A CAT021 report as an ADS-B report: time_s = UTC epoch seconds of the
// position's time (I021/071, else I021/073: Cat021Report::time_utc_s);
// address = I021/080; source_id = SAC << 8 | SIC; position from I021/131,
// else I021/130 (degrees to radians), its height_m the geometric height
// I021/140 x 0.3048 m (NaN without one); pressure_altitude_m = I021/145
// FL x 30.48 m; nacp = NACp of I021/090 (-1 without its first extent);
// nic = NUCp/NIC of I021/090 (-1 without the item, or when I021/210 says
// MOPS version 0, whose field is a NUCp); east/north from the ground vector
// I021/160 (speed x 1852 m/s, track angle clockwise from true north), up
// from the geometric vertical rate I021/157 (ft/min x 0.3048 / 60), NaN
// where the item is absent or its RE bit says the true value is beyond it.
// Empty (and counted) for a report that is not usable (AdsbCounters).
std::optional<AdsbReport> adsb_from_report(const Cat021Report& report, AdsbCounters& counters);

// The inverse, for writing ADS-B reports as ASTERIX: 010, 040 (ATP 24-bit
// ICAO), 071, 131, 080, 140 (height finite), 090 (nic or nacp known; NIC
// -1 goes out as 0 with a NACp), 210 (DO-260B, 1090 ES), 145 (pressure
// altitude finite), 160 (east and north finite), 157 (up finite). Values
// are rounded to the items' LSBs on encoding.
Cat021Report report_from_adsb(const AdsbReport& a);

}  // namespace radbias::asterix
