#include "radbias/plausibility.h"

#include <cmath>
#include <cstdio>
#include <numbers>

namespace radbias {
namespace {

double angle_in_range(double angle_rad) {
  if (!std::isfinite(angle_rad)) return angle_rad;
  return wrap_difference(angle_rad);
}

}  // namespace

Result<bool> check_limits(const PlausibilityLimits& limits) {
  const std::pair<const char*, double> all[] = {
      {"range_offset_m", limits.range_offset_m},
      {"range_gain", limits.range_gain},
      {"azimuth_offset_rad", limits.azimuth_offset_rad},
      {"elevation_offset_rad", limits.elevation_offset_rad},
      {"time_offset_s", limits.time_offset_s},
  };
  for (const auto& [name, value] : all) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      return Result<bool>::failure(std::string("plausibility: ") + name +
                                   " must be finite and > 0");
    }
  }
  if (limits.azimuth_offset_rad > std::numbers::pi ||
      limits.elevation_offset_rad > std::numbers::pi) {
    return Result<bool>::failure("plausibility: an angle limit must be at most pi");
  }
  return true;
}

std::string implausible_component(const RadarBias& bias, const PlausibilityLimits& limits,
                                  EstimatedComponents estimated, double scale) {
  struct Component {
    const char* name;
    double value;
    double limit;
    const char* unit;
    bool checked;
  };
  const Component all[] = {
      {"range offset", bias.range_offset_m, limits.range_offset_m, "m", true},
      {"range gain", bias.range_gain, limits.range_gain, "", true},
      {"azimuth offset", bias.azimuth_offset_rad, limits.azimuth_offset_rad, "rad", true},
      {"elevation offset", bias.elevation_offset_rad, limits.elevation_offset_rad, "rad",
       estimated.elevation},
      {"time offset", bias.time_offset_s, limits.time_offset_s, "s", estimated.time},
  };
  for (const Component& c : all) {
    if (!c.checked) continue;
    const double limit = scale * c.limit;
    if (std::isfinite(c.value) && std::abs(c.value) <= limit) continue;
    char text[160];
    std::snprintf(text, sizeof text, "%s %.6g%s%s beyond %.6g%s%s", c.name, c.value,
                  *c.unit ? " " : "", c.unit, limit, *c.unit ? " " : "", c.unit);
    return text;
  }
  return {};
}

RadarBias with_angles_in_range(const RadarBias& bias) {
  RadarBias wrapped = bias;
  wrapped.azimuth_offset_rad = angle_in_range(bias.azimuth_offset_rad);
  wrapped.elevation_offset_rad = angle_in_range(bias.elevation_offset_rad);
  return wrapped;
}

void put_angles_in_range(const BiasLayout& layout, Eigen::VectorXd* x) {
  for (int i = 0; i < layout.radar_count; ++i) {
    const int o = layout.offset(i);
    (*x)(o + 2) = angle_in_range((*x)(o + 2));
    if (layout.estimate_elevation) (*x)(o + 3) = angle_in_range((*x)(o + 3));
  }
}

double bound_step(const BiasLayout& layout, const PlausibilityLimits& limits,
                  Eigen::VectorXd* step) {
  double factor = 1.0;
  for (int i = 0; i < layout.radar_count; ++i) {
    const int o = layout.offset(i);
    double bound[5] = {limits.range_offset_m, limits.range_gain, limits.azimuth_offset_rad, 0, 0};
    int c = 3;
    if (layout.estimate_elevation) bound[c++] = limits.elevation_offset_rad;
    if (layout.estimate_time) bound[c++] = limits.time_offset_s;
    for (int k = 0; k < c; ++k) {
      // The move once scaled by the factor so far: a component that the
      // scaled step leaves within its bound does not change the factor.
      const double move = std::abs((*step)(o + k));
      if (factor * move > bound[k]) factor = bound[k] / move;
    }
  }
  if (factor < 1.0) *step *= factor;
  return factor;
}

std::string to_string(SolveRejection rejection) {
  switch (rejection) {
    case SolveRejection::kIllConditioned:
      return "ill conditioned";
    case SolveRejection::kFailed:
      return "failed";
    case SolveRejection::kNotConverged:
      return "not converged";
    case SolveRejection::kImplausible:
      return "implausible";
  }
  return "unknown";
}

std::string solve_rejection_label(SolveRejection rejection) {
  return std::string(kSolveRejectionPrefix) + to_string(rejection);
}

bool is_solve_rejection(std::string_view label) { return label.starts_with(kSolveRejectionPrefix); }

}  // namespace radbias
