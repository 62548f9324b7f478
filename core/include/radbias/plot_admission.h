// Whether a plot may enter the online estimate: the rules of one plot and
// one radar (check_plot, check_radar); those of a radar's own feed over time
// are the estimator's (feed_admission.h, not installed). The online
// estimator's first part (online_estimator.h); the reasons are the service's
// rejection counters (service/README.md).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "radbias/adsb.h"
#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias {

// Why a plot was not used. Every plot handed to add_plot is either accepted
// or counted under exactly one of these.
enum class PlotRejection {
  kUnknownRadar,  // no site known for its radar id
  // Time, range, azimuth or elevation infinite, or NaN but elevation; or a
  // time beyond kMaxAbsTimeS of its epoch.
  kNotFinite,
  kNoElevation,          // elevation NaN from a 3D radar (its site has sigma_elevation_rad)
  kNegativeRange,        // range_m < 0
  kAzimuthOutOfRange,    // azimuth outside [0, 2 pi)
  kElevationOutOfRange,  // |elevation| > pi / 2
  kLate,                 // older than a plot already released from the reorder window
  // Older than its radar's newest accepted plot by more than
  // time_backwards_tolerance_s: a radar's own feed runs forward in time.
  kTimeBackwards,
  kFuture,      // later than the caller's latest plausible time (add_plot)
  kDuplicate,   // identical to an accepted plot of its radar (time, target, r, a, e or h)
  kNoAltitude,  // a 2D radar's plot without a finite Mode C altitude: nothing places it
  // A plot of a radar whose channels are separate (channels.h) that says
  // no detection type (I048/020 TYP 0 or absent): its channel is unknown.
  kUnknownDetection,
};
inline constexpr int kPlotRejectionCount = 12;
// Short lowercase names ("unknown radar", "late", ...) for counters and logs.
std::string to_string(PlotRejection rejection);

// No clock reads further than this from its epoch (about 31,700 years): a
// plot or ADS-B report beyond it is refused (check_plot, check_adsb), and
// the CSV readers refuse such a time_s, so that every time placed in a
// segment or cluster bucket has an integer bucket.
inline constexpr double kMaxAbsTimeS = 1e12;

// A radar the estimator can take: an id other than 0, a finite site on the
// globe, positive finite sigmas (of the elevation for a 3D radar, of the
// altitude for a 2D one) and scan period. Fails naming the radar and why.
Result<bool> check_radar(const Radar& radar);

// The rules of one plot on its own: a 3D radar's plot needs its elevation,
// a 2D radar's its Mode C altitude (its elevation, NaN as reported, is not
// read); everything finite, |time| <= kMaxAbsTimeS, range >= 0, azimuth in
// [0, 2 pi), |elevation| <= pi / 2.
std::optional<PlotRejection> check_plot(const Plot& plot, bool radar_is_2d);

// Why an ADS-B report was not held (OnlineEstimator::add_adsb). Every
// report handed to add_adsb is either held or counted under exactly one of
// these.
enum class AdsbRejection {
  kNotFinite,  // time, latitude or longitude not finite
  // Latitude beyond +-90 deg, longitude beyond +-180 deg, height out of
  // range, or time beyond kMaxAbsTimeS.
  kOutOfRange,
  kNoAddress,  // address 0, or wider than 24 bits
  kUnusable,   // no geometric height, or no NACp and no configured sigma (as offline)
  kLate,       // older than the window (ml_window.h): it would leave at once
  kFuture,     // later than the caller's latest plausible time
  kDuplicate,  // the same address and time as a report held
  kMethodWls,  // the estimator runs wls, which takes no ADS-B
};
inline constexpr int kAdsbRejectionCount = 8;
// Short lowercase names ("not finite", "unusable", ...) for counters and logs.
std::string to_string(AdsbRejection rejection);

// A geometric height outside [-1 km, 30 km] is no aircraft's.
inline constexpr double kAdsbMinHeightM = -1000.0;
inline constexpr double kAdsbMaxHeightM = 30000.0;

// The rules of one ADS-B report on its own: a finite time, position on the
// globe, a 24-bit address other than 0, a geometric height (NaN: none,
// which add_adsb counts as unusable) within [kAdsbMinHeightM,
// kAdsbMaxHeightM].
std::optional<AdsbRejection> check_adsb(const AdsbReport& report);

}  // namespace radbias
