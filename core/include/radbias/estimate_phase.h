// The phases of an estimate, each reported as it ends to a caller that times
// them (`radbias estimate --phases`, tools/yardstick/compare.sh,
// tests/bench/core_benchmark.cpp): the core reads no clock, the caller's
// function does when the core calls it (EstimatorOptions::phase_done).
#pragma once

#include <functional>

namespace radbias {

// In the order they end; a method reports only the phases it runs.
enum class EstimatePhase {
  // Tracks, pairing and linearisation: one pass over the plots does all
  // three, so they are one phase (every method).
  kSynchronise,
  kPrune,    // the pruning pass (options.prune)
  kSolve,    // wls and iterated: the WLS solve with its cluster covariance
  kIterate,  // iterated: the Gauss-Newton steps after it
  // ml: its starting point (the WLS solution of the pair observations) and
  // the plots of its likelihood gathered by target.
  kMlStart,
  // ml, for each solve of the likelihood (one, and one more for each
  // aircraft whose ADS-B the radars contradict): the segments formed and
  // their trajectories fitted, the damped Gauss-Newton, the covariance at
  // its end.
  kSegments,
  kLikelihood,
  kCovariance,
  kAdsbCheck,  // ml with ADS-B: the consistency test of every aircraft after a solve
};

// The phase's name in `radbias estimate --phases`: "synchronise", "prune",
// "solve", "iterate", "ml_start", "segments", "likelihood", "covariance",
// "adsb_check".
const char* phase_name(EstimatePhase phase);

using PhaseDone = std::function<void(EstimatePhase)>;

}  // namespace radbias
