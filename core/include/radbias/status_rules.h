// The status of one radar's estimate (online_estimator.h), from what is
// known of it at an update: whether it has gone silent, whether it has
// enough observations to be solved in full, whether it has a solution, and
// how good the solution's covariance and Deg are. Pure: the estimator
// gathers the facts, this says what they mean.
#pragma once

#include <string>

#include "radbias/solver.h"

namespace radbias {

// The order is the wire's (radbias::EstimateStatus of idl/radbias_types.idl).
enum class BiasStatus {
  kConverging,    // fewer than min_observations, or no honest covariance yet
  kValid,         // enough observations, Deg >= min_deg, cluster-jackknife covariance
  kUnobservable,  // enough observations, but Deg < min_deg or the normal matrix singular
  kStale,         // silent for stale_after_s of measurement time, or the feed is silent
};
std::string to_string(BiasStatus status);

struct StatusRules {
  double stale_after_s = 30.0;             // OnlineEstimatorOptions::stale_after_s
  double min_deg = 0.0;                    // OnlineEstimatorOptions::min_deg
  bool require_cluster_covariance = true;  // OnlineEstimatorOptions::require_cluster_covariance
};

struct RadarStatusFacts {
  // The caller said that the feed, or this radar, has gone quiet.
  bool marked_silent = false;
  // Measurement clock minus the radar's newest accepted plot (s); NaN while
  // the clock has not started or the radar has not been heard.
  double heard_age_s = 0.0;
  // In the last solve's set of radars with min_observations each.
  bool enough_observations = false;
  bool has_solution = false;
};

// STALE if silent or not heard for more than stale_after_s; else CONVERGING
// without enough observations; else UNOBSERVABLE without a solution (a
// singular system); else CONVERGING while the covariance is not honest and
// one is required (so that a status does not flap UNOBSERVABLE ->
// CONVERGING); else UNOBSERVABLE below min_deg; else VALID. wls: only the
// cluster jackknife is honest (A^-1 ignores the correlation of observations
// that share a track); ml: the inverse Fisher information of the raw plots
// is, each plot entering once with its own white noise.
BiasStatus bias_status(const RadarStatusFacts& radar, CovarianceKind covariance_kind, double deg,
                       const StatusRules& rules);

}  // namespace radbias
