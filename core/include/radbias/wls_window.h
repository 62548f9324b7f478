// The wls solve of the online estimator's window (online_estimator.h): the
// radars chosen by choose_solved_radars (solved_radars.h), in a layout of
// their own, on their observations with each other only, pruned first if
// the options say so. ml's counterpart is MlWindow (ml_window.h).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/measurement.h"
#include "radbias/observation.h"

namespace radbias {

// One radar of the window after the solve.
struct WlsWindowRadar {
  bool has_solution = false;  // solved: bias and std are the estimate
  RadarBias bias;             // SI
  RadarBias std;              // reported standard deviations, SI
  int observations_used = 0;
  int observations_pruned = 0;
  double newest_observation_time_s = 0.0;  // of those used; NaN when none
};

struct WlsWindowSolve {
  std::vector<WlsWindowRadar> radars;  // one per radar of the window, in its order
  // Of the solved radars' observations: the pruned set's with pruning,
  // else the solve's own normal matrix (no second pass over the window);
  // 0 when fewer than two radars are solved.
  double deg = 0.0;
  CovarianceKind covariance_kind = CovarianceKind::kInverseNormal;
  int clusters = 0;
  int observations_used = 0;
  int observations_pruned = 0;
  std::string message;  // why nothing was solved; empty when it was
};

// Solves the radars with solved[i] true (solved has one entry per radar of
// the window's observations, radar_a and radar_b indexing it) with the
// options' estimate_elevation, prune, deg_kind and wls settings. A radar left
// out is left out with all its observations: without common observations
// it would make every other radar's system singular.
WlsWindowSolve solve_wls_window(std::span<const Observation> window,
                                const std::vector<bool>& solved, const EstimatorOptions& options);

}  // namespace radbias
