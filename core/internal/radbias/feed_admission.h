// The rules of a radar's own feed over time (a feed runs forward, and says
// each plot once): the online estimator's part of plot admission
// (plot_admission.h has the rules of one plot and one radar).
#pragma once

#include <compare>
#include <cstdint>
#include <optional>
#include <set>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/plot_admission.h"

namespace radbias {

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
