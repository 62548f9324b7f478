#include "radbias/status_rules.h"

#include <cmath>

namespace radbias {

std::string to_string(BiasStatus status) {
  switch (status) {
    case BiasStatus::kConverging:
      return "CONVERGING";
    case BiasStatus::kValid:
      return "VALID";
    case BiasStatus::kUnobservable:
      return "UNOBSERVABLE";
    case BiasStatus::kStale:
      return "STALE";
  }
  return "unknown";
}

BiasStatus bias_status(const RadarStatusFacts& radar, CovarianceKind covariance_kind, double deg,
                       const StatusRules& rules) {
  const bool honest = covariance_kind == CovarianceKind::kClusterJackknife ||
                      covariance_kind == CovarianceKind::kInverseFisher;
  const bool stale = radar.marked_silent ||
                     (!std::isnan(radar.heard_age_s) && radar.heard_age_s > rules.stale_after_s);
  if (stale) return BiasStatus::kStale;
  if (!radar.enough_observations) return BiasStatus::kConverging;
  if (!radar.has_solution) return BiasStatus::kUnobservable;
  if (rules.require_cluster_covariance && !honest) return BiasStatus::kConverging;
  if (deg < rules.min_deg) return BiasStatus::kUnobservable;
  return BiasStatus::kValid;
}

}  // namespace radbias
