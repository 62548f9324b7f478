// The paper's greedy single-pass elimination (method.md section 4, steps a-d):
// drop observation m when removing its contribution raises Deg.
#pragma once

#include <span>
#include <vector>

#include "radbias/observability.h"
#include "radbias/observation.h"

namespace radbias {

struct PruneResult {
  std::vector<bool> kept;  // one per observation, in arrival order
  int dropped = 0;
  double deg_before = 0.0;  // Deg(A(n)) over all observations
  double deg_after = 0.0;   // Deg of the kept subset
  int exact_checks = 0;     // observations the Rayleigh bound could not decide
  int tie_checks = 0;       // of those, decided on a full decomposition
};

// Visits the observations once in arrival order; each is dropped iff
// Deg(A - C_m) > Deg(A) for the current A, which then becomes A - C_m. A
// singular or indefinite A - C_m has Deg 0 and is never accepted.
//
// Most observations are decided without any eigen-solve: with v_min, v_max
// the extreme eigenvectors of the current Deg matrix M, the Rayleigh
// quotients give lambda_min(M') <= v_min^T M' v_min and
// lambda_max(M') >= v_max^T M' v_max, so when their ratio is not above Deg
// (with a margin of 1e-9 for rounding) the observation is kept, exactly as
// the plain pass would. Only the others are decided on the exact extreme
// eigenvalues of M', obtained by inverse and power iteration from the
// current vectors and certified by inertia to a relative 1e-9, or on a full
// decomposition when those do not converge or the call is closer than 1e-8.
PruneResult prune_observations(std::span<const Observation> observations, const BiasLayout& layout,
                               DegKind kind);

// The plain pass: Deg(A - C_m) from a full decomposition for every m. The
// reference that the fast pass is tested and benchmarked against.
PruneResult prune_observations_plain(std::span<const Observation> observations,
                                     const BiasLayout& layout, DegKind kind);

}  // namespace radbias
