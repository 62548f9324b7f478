// The test oracle of the pruning pass (pruning.h): the plain pass, which
// the fast one is tested (tests/core/observability_test.cpp) and benchmarked
// (tests/bench/core_benchmark.cpp) against. Not installed: a library user
// prunes with prune_observations.
#pragma once

#include <span>

#include "radbias/observability.h"
#include "radbias/observation.h"
#include "radbias/pruning.h"

namespace radbias {

// The plain pass: Deg(A - C_m) from a full decomposition for every m.
PruneResult prune_observations_plain(std::span<const Observation> observations,
                                     const BiasLayout& layout, DegKind kind);

}  // namespace radbias
