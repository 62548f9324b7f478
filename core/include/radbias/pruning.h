// The paper's greedy single-pass elimination (method.md section 4, steps a-d):
// drop observation m when removing its contribution raises Deg.
#pragma once

#include <vector>

#include "radbias/observability.h"
#include "radbias/observation.h"

namespace radbias {

struct PruneResult {
  std::vector<bool> kept;  // one per observation, in arrival order
  int dropped = 0;
  double deg_before = 0.0;  // Deg(A(n)) over all observations
  double deg_after = 0.0;   // Deg of the kept subset
};

// Visits the observations once in arrival order; each is dropped iff
// Deg(A - C_m) > Deg(A) for the current A, which then becomes A - C_m. A
// singular or indefinite A - C_m has Deg 0 and is never accepted.
PruneResult prune_observations(const std::vector<Observation>& observations,
                               const BiasLayout& layout, DegKind kind);

}  // namespace radbias
