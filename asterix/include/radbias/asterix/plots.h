// From decoded CAT048 reports to the estimator's plots, and back (to write a
// simulation as ASTERIX).
#pragma once

#include <cstdint>
#include <optional>

#include "radbias/asterix/records.h"
#include "radbias/measurement.h"

namespace radbias::asterix {

inline constexpr double kMetresPerNauticalMile = 1852.0;
inline constexpr double kMetresPerFlightLevel = 30.48;  // 100 ft
// Target ids at and above this are radar-local (no Mode S address); below
// it a target id is a 24-bit Mode S address.
inline constexpr std::uint32_t kLocalTargetIdBase = 1u << 24;

// What became of the CAT048 reports offered to plot_from_report.
struct PlotCounters {
  std::uint64_t reports = 0;           // reports offered
  std::uint64_t plots = 0;             // plots made
  std::uint64_t without_position = 0;  // no I048/040: not a plot
  std::uint64_t without_source = 0;    // no I048/010: not a plot
  std::uint64_t without_time = 0;      // no (valid) I048/140: not a plot
  // Of the plots made:
  std::uint64_t without_mode_s = 0;  // no I048/220: radar-local target id (or 0)
  std::uint64_t without_mode_c = 0;  // no I048/090, or V or G set: altitude NaN
  PlotCounters& operator+=(const PlotCounters& other);
};

// The radar-local id of a target without Mode S address: 2^24 + (radar_id << 12)
// + track number (I048/161), unique per radar and track; 0 (unknown) without
// a track number.
std::uint32_t local_target_id(std::uint16_t radar_id, std::optional<std::uint16_t> track_number);

// I048/020 TYP as the estimator's detection: 1 (single PSR) PSR; 2 (single
// SSR), 4 and 5 (single Mode S all-call, roll-call) SSR; 3 (SSR + PSR), 6
// and 7 (Mode S all-call, roll-call + PSR) combined; 0 (no detection) unknown.
Detection detection_of_typ(std::uint8_t typ);
// The inverse used by report_from_plot: PSR 1, combined 7 (mode_s) or 3,
// SSR and unknown 5 (mode_s) or 2.
std::uint8_t typ_of_detection(Detection detection, bool mode_s);

// A report as a plot: radar_id = SAC << 8 | SIC, time_s = UTC epoch seconds,
// detection from I048/020 TYP (detection_of_typ; unknown without 020),
// target_id = Mode S address or local_target_id, range = RHO x 1852 m,
// azimuth = THETA in [0, 2 pi), elevation NaN (ASTERIX carries none),
// altitude = FL x 30.48 m when I048/090 is present, validated and not
// garbled, else NaN. Empty (and counted) for a report that is not a plot.
std::optional<Plot> plot_from_report(const Cat048Report& report, PlotCounters& counters);

// The inverse, for writing plots as ASTERIX: items 010, 140, 020 (TYP of
// the plot's detection, typ_of_detection: for an unknown one Mode S
// roll-call when target_id is an address, else SSR), 040, 090 (when altitude
// is finite), 220 (target_id below 2^24 and not 0), 161 (the low 12 bits of
// a local id). Values are rounded to the items' LSBs on encoding.
Cat048Report report_from_plot(const Plot& plot);

}  // namespace radbias::asterix
