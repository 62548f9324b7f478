// What a radar engineer accepts as a bias at all (docs/online.md, "A solve
// that cannot run away"): the box every estimate the online estimator
// publishes lies in, whatever its status, and the rules by which a solve is
// accepted. A solve whose biases leave the box, that fails, that does not
// converge, or that starts from information too weak to place every solved
// radar well inside the box is rejected: the last accepted estimate stays.
// Angles are also kept in range: the likelihood is 2 pi-periodic in an
// azimuth offset, so an offset is reported in [-pi, pi).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <string_view>

#include "radbias/measurement.h"
#include "radbias/observation.h"
#include "radbias/result.h"

namespace radbias {

// Largest magnitudes of each bias component.
struct PlausibilityLimits {
  double range_offset_m = 10000.0;
  double range_gain = 0.02;
  double azimuth_offset_rad = 0.1;
  double elevation_offset_rad = 0.05;
  double time_offset_s = 10.0;
};

// Fails, naming the limit, unless every limit is finite and > 0.
Result<bool> check_limits(const PlausibilityLimits& limits);

// Which components of a bias are estimated (the others are not checked).
struct EstimatedComponents {
  bool elevation = false;
  bool time = false;
};

// Empty when every estimated component of `bias` is finite and within
// `limits` scaled by `scale`; otherwise the first one that is not, as
// "range offset 15234.2 m beyond 10000 m".
std::string implausible_component(const RadarBias& bias, const PlausibilityLimits& limits,
                                  EstimatedComponents estimated, double scale = 1.0);

// The angle offsets of a bias in [-pi, pi): the same measurement model.
RadarBias with_angles_in_range(const RadarBias& bias);

// The angle offsets of every radar in x (layout's) in [-pi, pi).
void put_angles_in_range(const BiasLayout& layout, Eigen::VectorXd* x);

// Scales a step of x (layout's) down, as a whole, so that no component moves
// by more than its limit: the bounded step of a damped Gauss-Newton. Returns
// the factor (1 when the step was within bounds).
double bound_step(const BiasLayout& layout, const PlausibilityLimits& limits,
                  Eigen::VectorXd* step);

// Why a solve of the online estimator was rejected (its last accepted
// estimate stays). Counted per reason (OnlineCounters::solves_rejected).
enum class SolveRejection {
  // The information about some solved radar is too weak: its standard
  // deviation at the start point exceeds a tenth of its limit
  // (kWellConditionedFraction), so a step from there could go anywhere.
  kIllConditioned,
  kFailed,        // the normal matrix is singular, or no trajectory could be fitted
  kNotConverged,  // no convergence within the iteration limit
  kImplausible,   // the solution leaves the plausibility limits
};
inline constexpr int kSolveRejectionCount = 4;
// "ill conditioned", "failed", "not converged", "implausible": the label of
// radbias_solves_rejected_total and of the status's counts.
std::string to_string(SolveRejection rejection);

// The reason of a rejected solve in the rejection counts of radbias/status,
// which also count plots: "solve " and its to_string ("solve implausible").
inline constexpr std::string_view kSolveRejectionPrefix = "solve ";
std::string solve_rejection_label(SolveRejection rejection);
bool is_solve_rejection(std::string_view label);

// A solved radar's standard deviation at the start of a solve must be at most
// this fraction of its limit: three such sigmas are well inside the box.
inline constexpr double kWellConditionedFraction = 0.1;

}  // namespace radbias
