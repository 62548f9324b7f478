// The offline estimation chain: plots -> synchronise -> observe -> accumulate
// -> solve (+ Deg, + prune). `radbias estimate` is a thin shell over this.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/estimate_phase.h"
#include "radbias/measurement.h"
#include "radbias/ml_estimator.h"
#include "radbias/observability.h"
#include "radbias/plausibility.h"
#include "radbias/result.h"
#include "radbias/solver.h"
#include "radbias/synchroniser.h"

namespace radbias {

// wls: single-pass WLS on synchronised pairs (method.md sections 3-4).
// iterated: Gauss-Newton; re-linearise at the estimate and re-synchronise the
//   bias-corrected plots until the step is negligible (method.md section 7).
// ml: maximum likelihood on the raw plots, each target's trajectory a cubic
//   B-spline nuisance eliminated per target by a Schur complement (section 7).
enum class EstimationMethod { kWls, kIterated, kMl };
std::string to_string(EstimationMethod method);
std::optional<EstimationMethod> estimation_method_from_string(const std::string& name);

// Options of the iterated methods (iterated and ml).
struct IterationOptions {
  int max_iterations = 30;
  // Converged when every component of the step is below this fraction of its
  // reported standard deviation.
  double step_tolerance_sigma = 1e-4;
  // iterated: no step moves any component by more than this (bound_step);
  // the default is the plausibility limits, which no right step leaves.
  PlausibilityLimits max_step;
};

// The trajectory nuisance of the ml method: per target a cubic B-spline in
// ECEF with uniform knots; shorter spacing follows turns more closely at the
// price of more nuisance parameters.
struct TrajectoryOptions {
  double knot_spacing_s = 10.0;
};

// How ml uses ADS-B reports as an absolute reference.
struct AdsbOptions {
  // Horizontal noise per axis, metres; 0: from each report's NACp (its 95 %
  // bound / 2.448, the radius holding 95 % of a circular 2D Gaussian).
  double sigma_horizontal_m = 0.0;
  double sigma_vertical_m = 15.0;  // noise of the geometric height, metres
  // An aircraft whose ADS-B disagrees with what the radars see of it by
  // more than this (AdsbConsistency::z) is left out, the worst first, and
  // the estimate made again without it.
  double reject_z = 5.0;
};

using BufferAdvice = void (*)(void* data, std::size_t bytes);

struct EstimatorOptions {
  // The method of `radbias estimate` and of the service unless told
  // otherwise: ml, the best estimate (method.md section 7).
  EstimationMethod method = EstimationMethod::kMl;
  bool estimate_elevation = false;
  // Time offsets (RadarBias::time_offset_s) as unknowns. Radar-to-radar
  // differences see only their differences: they are reported against
  // time_reference, a radar id whose offset is 0 by definition, or (empty)
  // the mean of all radars' offsets, which is then 0.
  bool estimate_time = false;
  std::optional<std::uint16_t> time_reference;
  bool prune = false;
  DegKind deg_kind = DegKind::kRaw;
  SyncOptions sync;
  WlsOptions wls;
  IterationOptions iteration;
  TrajectoryOptions trajectory;
  AdsbOptions adsb;
  // A platform's hint for the buffer of observations (address, capacity in
  // bytes), called once before it fills; null: none. The core makes no
  // system calls of its own: its callers pass io::advise_huge_pages
  // (core/io/include/radbias/io/memory_advice.h).
  BufferAdvice advise_buffer = nullptr;
  // Called as each phase of the estimate ends (EstimatePhase,
  // estimate_phase.h), for a caller that times them; empty: not called.
  PhaseDone phase_done;
};

// What became of the ADS-B reports given to the estimate.
struct AdsbUse {
  int reports_offered = 0;
  int reports_used = 0;      // in the likelihood (inside a segment of their aircraft)
  int reports_unusable = 0;  // no geometric height, or no NACp and no configured sigma
  std::vector<std::uint32_t> addresses_rejected;  // their ADS-B disagreed with the radars
};

// What a method solved, whatever the method: the biases, their covariance
// and the fit. WLS's normal matrix and ml's information stay with their
// solvers (WlsSolution, MlSolution).
struct BiasSolution {
  Eigen::VectorXd x;           // bias state, SI, layout of BiasLayout
  Eigen::MatrixXd covariance;  // reported covariance of x (p x p)
  CovarianceKind covariance_kind = CovarianceKind::kClusterJackknife;
  // The method's own fit: wls and iterated sum r_k^T Q_k r_k over the pair
  // observations and / (3 n - p); ml over the plots and / (3 plots - p -
  // nuisance parameters).
  double chi_square = 0.0;
  double chi_square_normalised = 0.0;
  // The clusters of the jackknife (targets in buckets of cluster_bucket_s)
  // that the data fall into; the covariance's when covariance_kind is
  // kClusterJackknife.
  int clusters = 0;
  double cluster_bucket_s = 0.0;
};

// The solution of one WLS solve, without its normal matrix.
BiasSolution bias_solution_of(const WlsSolution& wls);

struct RadarEstimate {
  std::uint16_t id = 0;
  RadarBias bias;  // estimate, SI
  RadarBias std;   // reported standard deviations, SI (elevation 0 if not estimated)
  // The radar's channel this is (channels.h): kWhole, or for a radar with
  // separate channels one entry kSsr and one kPsr.
  Channel channel = Channel::kWhole;
};

struct Estimate {
  EstimationMethod method = EstimationMethod::kWls;
  DegKind deg_kind = DegKind::kRaw;
  bool estimate_elevation = false;
  bool estimate_time = false;
  std::string time_reference;  // with time offsets: "mean" or the reference radar's id
  bool pruned = false;         // the pruning pass ran
  SyncCounters sync;
  int observations_total = 0;
  int observations_used = 0;
  double deg = 0.0;               // Deg of the used set, of deg_kind
  double deg_all = 0.0;           // Deg of all observations, of deg_kind
  int plots_used = 0;             // ml: plots in the likelihood
  int segments_undetermined = 0;  // ml: trajectory segments left out (too few plots)
  int iterations = 1;             // Gauss-Newton iterations (1 for wls)
  std::optional<AdsbUse> adsb;    // when ADS-B reports were given
  bool converged = true;          // the iterated methods met the step tolerance
  BiasSolution solution;
  // In the order of the radar list, a radar with separate channels as its
  // SSR then its PSR channel (channel_sensors).
  std::vector<RadarEstimate> radars;
};

// The layout of the bias state for these radars and options: the held time
// offset is the reference radar's, or the first radar's for the mean. Fails
// for an elevation offset of a 2D radar or a reference radar not in the list.
Result<BiasLayout> make_layout(const std::vector<Radar>& radars, const EstimatorOptions& options);

// Expresses the time offsets of a solution (x, and its covariance if not
// null) of `layout` against the mean of the radars' offsets instead of the
// held one: dt_i - mean(dt), covariance L P L^T. The mean is over the radars
// with among[i] (one entry per radar of the layout; empty: all), and only
// their offsets change, so that a solution that leaves radars out (zero
// there, the online estimator's) keeps them out. Exact, since a common
// offset is unobservable. The one re-referencing of the project: offline
// (estimate_biases) and online (MlWindow::solve_window) alike.
void refer_time_offsets_to_mean(const BiasLayout& layout, Eigen::VectorXd* x,
                                Eigen::MatrixXd* covariance, const std::vector<bool>& among = {});

// Forms every observation of the plots (sorted by time; radar ids must be in
// `radars`), each plot first corrected with `correction` (one bias per radar,
// in the order of `radars`) if it is not empty. `advise`, if not null, is
// given the buffer of observations before it fills (EstimatorOptions::advise_buffer).
Result<std::vector<Observation>> form_observations(
    const std::vector<Radar>& radars, const std::vector<Plot>& plots, const BiasLayout& layout,
    const SyncOptions& options, SyncCounters* counters,
    const std::vector<RadarBias>& correction = {}, BufferAdvice advise = nullptr);

// The ADS-B reports as measurements of their aircraft's trajectories with
// the noise of the options (AdsbOptions); those without a geometric height,
// or without a NACp when no horizontal noise is configured, are left out and
// counted in *use.
std::vector<AdsbMeasurement> adsb_measurements(std::span<const AdsbReport> reports,
                                               const AdsbOptions& options, AdsbUse* use);

// A radar with separate_channels is estimated as two sensors (channels.h),
// its plots assigned by their detection; one of unknown detection is refused.
// With ADS-B reports (ml only), their aircraft's positions enter the
// likelihood as unbiased measurements: the biases, time offsets included,
// are then absolute (time_reference "adsb"), and a radar that no other
// radar sees is estimated against ADS-B alone.
Result<Estimate> estimate_biases(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                 const EstimatorOptions& options,
                                 std::span<const AdsbReport> adsb = {});

}  // namespace radbias
