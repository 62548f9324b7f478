// The traffic of radbias-throughput: a scenario of N radars on a ring, each
// seeing every target, simulated once over a base duration and played in
// loops as long as the steps need plots.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>
#include <vector>

#include "args.h"
#include "radbias/idl/wire.h"
#include "radbias/simulator.h"

namespace radbias::tools::throughput {

// N radars on a ring of 60 km around 45 N 16.8 E, every one seeing every
// target: straight tracks through the middle, flying the whole base duration.
radbias::Scenario make_scenario(const Args& args);

// The base simulation played in loops: loop k shifts the times by k base
// durations and the target ids by k * kTargetIdStride (a new track, so that
// no track jumps), and every radar's sequence number goes on by one a plot.
class PlotSource {
 public:
  static constexpr std::uint32_t kTargetIdStride = 100'000;
  PlotSource(std::vector<radbias::Plot> base, double base_duration_s)
      : base_(std::move(base)), base_duration_s_(base_duration_s) {}

  radbias::RadarPlot next() {
    radbias::Plot plot = base_[index_];
    plot.time_s += base_duration_s_ * static_cast<double>(loop_);
    plot.target_id += kTargetIdStride * static_cast<std::uint32_t>(loop_);
    const std::int64_t time_ns = std::llround(plot.time_s * 1e9);
    if (++index_ == base_.size()) {
      index_ = 0;
      ++loop_;
    }
    return radbias::wire::plot_to_wire(plot, sequence_[plot.radar_id]++, time_ns);
  }

 private:
  std::vector<radbias::Plot> base_;
  double base_duration_s_;
  std::size_t index_ = 0;
  std::uint64_t loop_ = 0;
  std::map<std::uint16_t, std::uint64_t> sequence_;
};

// The base simulation that PlotSource plays in loops; the traffic is made
// before the service starts, which should not wait for it.
std::optional<PlotSource> simulate_traffic(const Args& args, const radbias::Scenario& scenario);

}  // namespace radbias::tools::throughput
