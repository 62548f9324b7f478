// estimate_biases with its stages marked, for a caller that times them
// (`radbias estimate --phases`, tools/yardstick/compare.sh). The core reads
// no clock: the caller's function does, when the core calls it.
#pragma once

#include <span>
#include <vector>

#include "radbias/estimator.h"

namespace radbias {

// Called with the caller's context and the name of each stage as it ends,
// in this order (the ones a method does not run are not marked):
//   "synchronise"  tracks, pairing and linearisation: one pass over the
//                  plots does all three, so they are one stage;
//   "prune"        the pruning pass (options.prune);
//   "solve"        wls and iterated: the WLS solve with its covariance;
//   "iterate"      iterated: the Gauss-Newton steps after it;
//   "ml"           ml: the likelihood's Gauss-Newton (and ADS-B's checks).
using StageMark = void (*)(void* context, const char* stage);

// estimate_biases (estimator.h), with `mark` (may be null) called at the end
// of each stage.
Result<Estimate> estimate_biases_marked(const std::vector<Radar>& radars,
                                        const std::vector<Plot>& plots,
                                        const EstimatorOptions& options,
                                        std::span<const AdsbReport> adsb, StageMark mark,
                                        void* context);

}  // namespace radbias
