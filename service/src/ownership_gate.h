// When a member of a hot-standby pair may write its corrections at its
// configured ownership strength (service/README.md, "Hot standby"). A
// service with ownership_strength writes radbias/biases and
// radbias/v2/biases at kLowStrength until the gate opens, then at the
// configured strength for the rest of its run: a primary that comes back
// cold stays under a live standby that is VALID, and exclusive readers keep
// the standby's corrections until the primary's are VALID too.
//
// The gate opens on the first update after an accepted solve of this run
// (a restored snapshot's VALID is not this run's) in which
//   * at least one radar is VALID, and
//   * every radar the service estimates — one with a solution or with
//     observations in the window — is VALID, or STALE having been VALID in
//     this run.
// A CONVERGING or UNOBSERVABLE radar with a solution or observations keeps
// it shut: its partner, with a longer window, may have it VALID. A radar
// with neither a solution nor observations (silent since the start, or out
// of every other radar's coverage) does not: it would keep the gate shut
// for good.
// The gate never closes again (service/README.md says why).
#pragma once

#include <cstdint>
#include <set>

#include "radbias/online_estimator.h"

namespace radbias::service {

class OwnershipGate {
 public:
  // Below every configured strength but the lowest (0), at which two
  // members that are both not ready are told apart by their GUIDs.
  static constexpr std::uint32_t kLowStrength = 0;

  // The estimator's accepted solves (solves attempted minus rejected)
  // when the service started, a restored snapshot's included.
  explicit OwnershipGate(std::int64_t accepted_solves_at_start)
      : accepted_solves_at_start_(accepted_solves_at_start) {}

  // The estimate after an update and the accepted solves so far. True from
  // the update that opens the gate on.
  bool update(const OnlineEstimate& estimate, std::int64_t accepted_solves) {
    if (open_ || accepted_solves <= accepted_solves_at_start_) return open_;
    bool any_valid = false;
    bool held_back = false;
    for (const RadarEstimateState& radar : estimate.radars) {
      if (radar.status == BiasStatus::kValid) {
        valid_in_run_.insert(radar.radar_id);
        any_valid = true;
        continue;
      }
      const bool estimated = radar.has_solution || radar.observations_held > 0;
      const bool stale_after_valid =
          radar.status == BiasStatus::kStale && valid_in_run_.contains(radar.radar_id);
      if (estimated && !stale_after_valid) held_back = true;
    }
    open_ = any_valid && !held_back;
    return open_;
  }

  bool open() const { return open_; }
  // The radars seen VALID since the start (the log line of the opening).
  const std::set<std::uint16_t>& valid_in_run() const { return valid_in_run_; }

 private:
  std::int64_t accepted_solves_at_start_;
  std::set<std::uint16_t> valid_in_run_;
  bool open_ = false;
};

// Solves attempted minus those whose solution was not taken.
inline std::int64_t accepted_solves(const OnlineEstimate& estimate,
                                    const OnlineCounters& counters) {
  std::int64_t rejected = 0;
  for (const std::int64_t n : counters.solves_rejected) rejected += n;
  return estimate.solves - rejected;
}

}  // namespace radbias::service
