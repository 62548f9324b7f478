// The unit of the ml method (method.md section 7): one target's plots over a
// span without long gaps, its trajectory a cubic B-spline nuisance that is
// eliminated by a Schur complement. The offline solve (ml_estimator.cpp) and
// the online window (ml_window.cpp) both linearise segments here; each
// segment's reduced system is compact, over the radars that plot it only.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "radbias/ml_estimator.h"
#include "radbias/plausibility.h"
#include "radbias/result.h"
#include "radbias/trajectory.h"

namespace radbias::ml {

struct Segment {
  std::vector<const IndexedPlot*> plots;  // time order
  // ADS-B measurements of the target within the plots' time span, time order.
  std::vector<const AdsbMeasurement*> adsb;
  CubicBSpline spline{0.0, 1.0, 1.0, 1};
  // A segment that a 2D radar sees has one more nuisance: the offset (m) of
  // the target's reported heights from its ellipsoidal height (geoid,
  // non-standard atmosphere), common to every radar.
  bool altitude_offset = false;
  // The radar indices with plots in the segment, ascending: the blocks of its
  // compact system, in this order.
  std::vector<int> radars;
  // The nuisance: 3K spline coefficients (ECEF metres), then the altitude
  // offset if there is one.
  Eigen::VectorXd coefficients;
  int nuisance_count() const { return 3 * spline.basis_count() + (altitude_offset ? 1 : 0); }
  // Back-substitution terms of the last linearisation: dc = y - Y dx_compact.
  Eigen::MatrixXd y_matrix;  // nuisance_count() x (q radars.size())
  Eigen::VectorXd y_vector;  // nuisance_count()
};

// A segment's reduced system at one linearisation, over segment.radars.
struct SegmentSystem {
  Eigen::MatrixXd information;  // S_c
  Eigen::VectorXd score;        // r_c
  double chi_square = 0.0;      // at the segment's coefficients
  // What the Gauss-Newton step of the coefficients alone (x fixed) takes off
  // chi_square: b_c^T N_cc^-1 b_c. chi_square minus it is the profile
  // chi-square at x, to second order.
  double nuisance_reduction = 0.0;
  int plots = 0;
  int adsb = 0;  // ADS-B measurements
  // What turns a change of the biases into a shift of the segment's plots
  // (the window's staleness test, ml_window.cpp): the largest measured slant
  // range of its plots (m) and, with time offsets, the largest speed of its
  // trajectory at their times (m/s; 0 without).
  double max_range_m = 0.0;
  double max_speed_mps = 0.0;
};

// Whether make_segments checks that each 2D radar's plot can be placed at
// its height (position_ecef finite), or its caller did as it took the plot
// (the window, whose plots are segmented again at every linearisation).
enum class PlacementCheck { kCheck, kCheckedByCaller };

// The segments of the plots: per target, time order, split at gaps longer
// than options.max_gap_knots knot spacings; only those with enough plots
// for a spline that two radars see, or one radar and ADS-B (the others
// carry no bias information). Each takes the ADS-B measurements of its
// target within its time span. A 2D radar's plot that cannot be placed at
// its height is left out (unless the caller checked).
std::vector<Segment> make_segments(const std::vector<RadarModel>& radars,
                                   const std::vector<IndexedPlot>& plots, const MlOptions& options,
                                   std::span<const AdsbMeasurement> adsb = {},
                                   PlacementCheck placement = PlacementCheck::kCheck);

// What a trajectory fit takes of a segment.
enum class FitSources { kAll, kPlotsOnly, kAdsbOnly };

// Weighted least-squares fit of the segment's spline to its plots corrected
// with the biases x (full layout) and its ADS-B; false if they leave it
// undetermined. With *normal given, the fit's normal matrix (3K x 3K) is
// written there. The altitude offset starts at zero: a linearisation of
// a segment's height offset is made at zero, where the offset is known to be
// small (Mode C heights are within a few hundred metres of the truth),
// never at a value of a solve that the spline's freedom left unplaced.
bool fit_trajectory(const std::vector<RadarModel>& radars, const BiasLayout& layout,
                    const Eigen::VectorXd& x, Segment* segment,
                    FitSources sources = FitSources::kAll, Eigen::MatrixXd* normal = nullptr);

// One plot's term of its segment's likelihood at (X_i, the segment's
// coefficients). Its model is
//   predicted = apply_bias(measure_i(s(t - dt_i)), X_i)
// (m, rad, rad) in (r, e, a) order, for a 2D radar (m, m, rad) in (r, h, a)
// order with the segment's altitude offset added to h; s is the spline, t
// the plot's reported time (dt_i enters only when the layout estimates it).
struct PlotResidual {
  // The measurement minus predicted, azimuth wrapped to [-pi, pi).
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  // The four spline basis functions non-zero at the plot's true time: the
  // first one's index and their values. The plot's 3 x 3K Jacobian in the
  // spline coefficients is w[a] * d_position in columns 3 (first + a) ..
  // 3 (first + a) + 2, a = 0..3, and zero elsewhere.
  int first = 0;
  std::array<double, 4> w{};
  // d(predicted) / d(position), 3x3, per ECEF metre: J_i^-1 at s(t - dt_i)
  // with its range row scaled by 1 + drg.
  Eigen::Matrix3d d_position = Eigen::Matrix3d::Zero();
  // d(predicted) / d(X_i), 3 x layout.per_radar(), columns in the layout's
  // order (drb, drg, da, then de and dt as estimated); the held radar's dt
  // column is zero (BiasLayout::time_gauge). A 2D radar's column of the
  // altitude offset is not stored: it is e_h = (0, 1, 0), 1 m of height per
  // metre of offset. At most five columns, so held without a heap
  // allocation per plot.
  static constexpr int kMaxBiasColumns = 5;
  using BiasJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxBiasColumns>;
  BiasJacobian d_bias;
  // The trajectory's velocity at the plot's true time (ECEF m/s), with time
  // offsets only (zero otherwise).
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
};

// The plot's residual and Jacobians (above) at biases `bias` (radar
// plot.radar_index's, in the layout) and segment.coefficients.
PlotResidual plot_residual(const RadarModel& radar, const BiasLayout& layout, const RadarBias& bias,
                           const Segment& segment, const IndexedPlot& plot);

// One Gauss-Newton linearisation of the segment at (x, its coefficients):
// its reduced system, and its back-substitution terms kept in the segment.
// False if its trajectory is not determined by its plots. With
// keep_altitude_offset, a segment's altitude offset is not eliminated: its
// system is over segment.radars and then the offset (one more row and
// column, last), so that a caller can share one offset between a target's
// segments (the window, whose segments cut one trajectory into buckets);
// nuisance_reduction then covers the spline alone.
bool linearise(const std::vector<RadarModel>& radars, const BiasLayout& layout,
               const Eigen::VectorXd& x, Segment* segment, SegmentSystem* system,
               bool keep_altitude_offset = false);

// The compact entries of a full-layout vector for the segment's radars.
Eigen::VectorXd gather(const Eigen::VectorXd& x, const BiasLayout& layout,
                       const std::vector<int>& radars);
// Adds a compact system into the full one.
void scatter_add(const SegmentSystem& system, const std::vector<int>& radars,
                 const BiasLayout& layout, Eigen::MatrixXd* information, Eigen::VectorXd* score);

// The damped Gauss-Newton (Levenberg-Marquardt) of the offline solve and the
// window: the step solves (S + lambda diag(S)) dx = r, bounded by max_step
// (bound_step); lambda 0 is Gauss-Newton's step. A trial point is accepted
// when its chi-square is not above the current one (to a relative
// kCostTolerance: rounding, and the stored models' own error); each
// rejection multiplies lambda by ten, each acceptance divides it.
inline constexpr double kCostTolerance = 1e-7;
inline constexpr double kMinLambda = 1e-4;
inline constexpr double kMaxLambda = 1e8;
struct DampedStep {
  Eigen::VectorXd x;
  Eigen::VectorXd sd;              // of the undamped information at the point
  Eigen::MatrixXd inverse;         // S^-1 at the point
  bool full_gauss_newton = false;  // lambda 0 and within max_step
};
Result<DampedStep> damped_step(const Eigen::MatrixXd& information, const Eigen::VectorXd& score,
                               double lambda, const BiasLayout& layout,
                               const PlausibilityLimits& max_step);
bool lowers_cost(double trial_chi_square, double chi_square);
struct Damping {
  double lambda = 0.0;
  void accepted();
  // False once lambda is past kMaxLambda: no step lowers the cost.
  bool rejected();
};

// Runs body(k) for k in [0, count) on up to `threads` threads (fewer for
// small counts); each k is handled by exactly one call, so results written
// per k are the same however many threads ran.
void parallel_for(int count, int threads, const std::function<void(int)>& body);

// adsb_consistency's entries (one a segment) summed per address, in address
// order: the offline estimate's and the service window's test alike.
std::vector<AdsbConsistency> sum_by_address(std::span<const AdsbConsistency> entries);

}  // namespace radbias::ml
