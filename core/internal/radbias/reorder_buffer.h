// The online estimator's time order (online_estimator.h): plots of several
// radars' feeds, interleaved on their way, are held for a window of
// measurement time and released in time order, so that the interleaving does
// not change the estimate. A plot older than one already released (whose
// tracks have moved past it) is late.
#pragma once

#include <cstdint>
#include <queue>
#include <vector>

#include "radbias/measurement.h"

namespace radbias {

struct BufferedPlot {
  Plot plot;
  int radar_index = 0;
  std::int64_t arrival = 0;  // breaks ties: equal keys keep arrival order
};

class ReorderBuffer {
 public:
  // Holds a plot that is not late (is_late false).
  void push(const Plot& plot, int radar_index);

  // Whether a plot of this time (s, the caller's epoch) is older than one
  // released already.
  bool is_late(double time_s) const { return released_any_ && time_s < released_s_; }

  // Releases, to take(const BufferedPlot&), every held plot not newer than
  // until_s, in the order (time, radar id, target id, arrival).
  template <class Take>
  void release(double until_s, Take&& take) {
    while (!heap_.empty() && heap_.top().plot.time_s <= until_s) {
      const BufferedPlot buffered = heap_.top();
      heap_.pop();
      released_s_ = buffered.plot.time_s;
      released_any_ = true;
      take(buffered);
    }
  }

  bool released_any() const { return released_any_; }
  // The newest released plot's time (s); 0 before the first release.
  double released_s() const { return released_s_; }
  // The plots held, in release order.
  std::vector<Plot> plots() const;

  // Puts back what plots() and released_s() read (an empty buffer's only);
  // radar_index gives each plot's radar index.
  template <class RadarIndex>
  void restore(bool released_any, double released_s, const std::vector<Plot>& plots,
               RadarIndex&& radar_index) {
    heap_ = {};
    arrivals_ = 0;
    released_any_ = released_any;
    released_s_ = released_s;
    for (const Plot& plot : plots) push(plot, radar_index(plot));
  }

 private:
  struct LaterFirst {
    bool operator()(const BufferedPlot& a, const BufferedPlot& b) const;
  };
  std::priority_queue<BufferedPlot, std::vector<BufferedPlot>, LaterFirst> heap_;
  std::int64_t arrivals_ = 0;
  bool released_any_ = false;
  double released_s_ = 0.0;
};

}  // namespace radbias
