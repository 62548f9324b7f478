// Whether a plot may enter the online estimate: the rules of one plot and
// one radar (check_plot, check_radar), and those of a radar's own feed over
// time (FeedAdmission: a feed runs forward, and says each plot once). The
// online estimator's first part (online_estimator.h); the reasons are the
// service's rejection counters (service/README.md).
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias {

// Why a plot was not used. Every plot handed to add_plot is either accepted
// or counted under exactly one of these.
enum class PlotRejection {
  kUnknownRadar,         // no site known for its radar id
  kNotFinite,            // time, range, azimuth or elevation infinite, or NaN but elevation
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
};
inline constexpr int kPlotRejectionCount = 11;
// Short lowercase names ("unknown radar", "late", ...) for counters and logs.
std::string to_string(PlotRejection rejection);

// A radar the estimator can take: an id other than 0, a finite site on the
// globe, positive finite sigmas (of the elevation for a 3D radar, of the
// altitude for a 2D one) and scan period. Fails naming the radar and why.
Result<bool> check_radar(const Radar& radar);

// The rules of one plot on its own: a 3D radar's plot needs its elevation,
// a 2D radar's its Mode C altitude (its elevation, NaN as reported, is not
// read); everything finite, range >= 0, azimuth in [0, 2 pi), |elevation|
// <= pi / 2.
std::optional<PlotRejection> check_plot(const Plot& plot, bool radar_is_2d);

// Per radar index (grown on demand): its newest accepted plot, and its
// accepted plots of the last tolerance_s, so that a plot older than the
// newest by more than the tolerance is "time backwards" and one identical to
// an accepted one (time, target, range, azimuth, and elevation or, for a 2D
// radar, altitude) is a "duplicate". At most `memory` plots are remembered
// per radar, the oldest forgotten first, so the memory stays bounded at any
// plot rate.
class FeedAdmission {
 public:
  FeedAdmission(double tolerance_s, int memory) : tolerance_s_(tolerance_s), memory_(memory) {}

  // Time backwards or duplicate, or nothing; remembers nothing.
  std::optional<PlotRejection> check(int radar_index, const Plot& plot, bool radar_is_2d) const;
  // Remembers an accepted plot.
  void accept(int radar_index, const Plot& plot, bool radar_is_2d);
  // Plots remembered, every radar.
  int size() const;

 private:
  struct Key {
    double time_s;
    std::uint32_t target_id;
    double range_m;
    double azimuth_rad;
    double elevation_rad;  // or a 2D radar's altitude: NaN orders nothing
    auto operator<=>(const Key&) const = default;
  };
  static Key key_of(const Plot& plot, bool radar_is_2d);
  struct Feed {
    bool any = false;
    double newest_s = 0.0;
    std::set<Key> accepted;  // time first: the oldest leave first
  };
  double tolerance_s_;
  int memory_;
  std::vector<Feed> feeds_;
};

}  // namespace radbias
