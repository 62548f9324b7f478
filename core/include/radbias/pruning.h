// The paper's greedy single-pass elimination (method.md section 4, steps a-d):
// drop observation m when removing its contribution raises Deg.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "radbias/observability.h"
#include "radbias/observation.h"

namespace radbias {

struct PruneResult {
  std::vector<bool> kept;  // one per observation, in arrival order
  int dropped = 0;
  double deg_before = 0.0;   // Deg(A(n)) over all observations
  double deg_after = 0.0;    // Deg of the kept subset
  int exact_checks = 0;      // observations the Rayleigh bound could not decide
  int tie_checks = 0;        // of those, decided on a full decomposition
  bool first_order = false;  // decided by prune_observations_first_order
  int refreshes = 0;         // its full decompositions after the first
};

// Beyond this many unknowns (21 radars, or 16 with the elevation offset)
// prune_observations takes the first-order pass: the exact one decides every
// drop on factorisations of the p x p matrix, about 0.3 ms each at p = 72,
// and drops most observations of a large network (national-24: 2.8 M of
// 3.7 M), which would take hours (docs/performance.md, "A national network").
constexpr int kMaxExactPruningParameters = 64;
// The first-order pass recomputes the extreme eigenpairs exactly after
// n / kFirstOrderRefreshFraction drops of n observations, at most
// kFirstOrderRefreshDrops: a refresh costs about 0.5 ms at p = 72, and
// between refreshes the first-order estimates drift with the share of A
// removed.
constexpr std::size_t kFirstOrderRefreshFraction = 1000;
constexpr int kFirstOrderRefreshDrops = 1000;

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
// With more than kMaxExactPruningParameters unknowns it is
// prune_observations_first_order.
//
// With time offsets in the layout every normal matrix is singular (the
// held radar's dt has a zero row and column); each pass here and the plain
// one compare Deg of the gauge-fixed matrix instead (fix_time_gauge, its
// entry taken again from each A - C_m), which is Deg of the determinable
// unknowns alone.
PruneResult prune_observations(std::span<const Observation> observations, const BiasLayout& layout,
                               DegKind kind);

// The greedy pass with first-order decisions, for large networks. Kept
// observations are decided by the same Rayleigh bound as above; an
// observation that the bound leaves open is dropped when the bound itself,
// the ratio of the Rayleigh quotients of the Deg matrix of A - C_m at the
// vectors of the last refresh (first order in C_m), is above the current
// estimate of Deg, and those quotients become the current estimates. After
// `refresh_drops` drops (0: the automatic interval above) the extreme
// eigenpairs are recomputed from a full decomposition; a batch of drops that did not raise Deg is
// undone and replayed at half the interval (down to single drops, each then kept if it lowered
// Deg), so that Deg rises at every refresh and deg_after is exact. O(n p) plus O(p^3) per refresh.
// Refreshed after every drop it takes the exact pass's decisions; at the automatic interval it does
// not. On the first 100,000 observations of national-24 (where the exact pass takes 22 s, this one
// 0.7 s), raw Deg: 96.7 % of the decisions agree, Deg of the kept set 0.25 % higher; scaled: 75 %
// agree, Deg 11 % higher, 28 % more dropped; the WLS estimates on the two kept sets differ by up to
// 0.7 and 1.1 standard deviations, as much as pruning itself moves them (docs/performance.md, "A
// national network").
PruneResult prune_observations_first_order(std::span<const Observation> observations,
                                           const BiasLayout& layout, DegKind kind,
                                           int refresh_drops = 0);

}  // namespace radbias
