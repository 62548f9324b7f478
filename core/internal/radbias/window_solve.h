// What a window's solve gives the online estimator (online_estimator.h): the
// wls window (wls_window.h) and the ml window (ml_window.h) answer in this
// one shape, so that the estimator takes either the same way.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/measurement.h"
#include "radbias/plausibility.h"

namespace radbias {

// One radar of the window after the solve.
struct WindowRadarSolve {
  bool has_solution = false;  // solved: bias and std are the estimate
  // SI; the time offset absolute (WindowSolve::time_absolute), else against
  // the mean of the solved radars'
  RadarBias bias;
  RadarBias std;  // reported standard deviations, SI
  int observations_used = 0;
  int observations_pruned = 0;
  // Newest observation used (ml: plot); NaN when none.
  double newest_observation_time_s = std::numeric_limits<double>::quiet_NaN();
};

struct WindowSolve {
  std::vector<WindowRadarSolve> radars;  // one per radar of the window, in its order
  // Deg (of the options' kind) of the solved radars: wls, of the pruned set's
  // observations with pruning, else of the solve's own normal matrix; ml, of
  // the information with the first solved radar's time offset held
  // (fix_time_gauge). 0 when fewer than two radars are solved.
  double deg = 0.0;
  CovarianceKind covariance_kind = CovarianceKind::kInverseNormal;
  int clusters = 0;  // wls: the jackknife's clusters; ml: the segments
  int observations_used = 0;
  int observations_pruned = 0;
  // ml: the ADS-B measurements in the solution's likelihood; whether they
  // made the time offsets absolute (no offset held: against ADS-B's time,
  // not the mean); the aircraft whose ADS-B the window rejected, ascending.
  int adsb_used = 0;
  bool time_absolute = false;
  std::vector<std::uint32_t> adsb_rejected;
  std::string message;  // why nothing was solved; empty when it was
  // Set when the solve ran but its solution is not to be taken (the last
  // accepted estimate stands): why, and what was found.
  std::optional<SolveRejection> rejection;
  std::string rejection_detail;
};

}  // namespace radbias
