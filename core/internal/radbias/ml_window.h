// The ml method on a sliding window of plots, solved again and again
// (docs/online.md): the service's default estimator. Plots are held per
// segment — one target over one fixed bucket of measurement time — and each
// segment keeps its reduced bias system (its trajectory eliminated by a Schur
// complement, ml_estimator.h) from the last time it was linearised. A solve
// linearises only the segments that gained plots or whose linearisation point
// the estimate has left by more than a fraction of a standard deviation;
// every other segment enters through its stored quadratic model. Memory is
// per plot held plus one small system per segment, not per radar pair.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/measurement.h"
#include "radbias/ml_estimator.h"
#include "radbias/observation.h"
#include "radbias/result.h"
#include "radbias/window_solve.h"

namespace radbias {

struct MlWindowOptions {
  MlOptions ml;  // knot spacing, gaps, iterations, tolerance, threads
  // A target's plots are cut into segments at multiples of this much
  // measurement time: the unit that leaves the window, that is re-linearised
  // when it gains plots, and that the cluster counts count. Longer segments
  // lose less to the cut trajectories; shorter ones cost less per solve.
  double segment_s = 300.0;
  // A segment is linearised again when the estimate has moved from its
  // linearisation point by more than this many standard deviations in any
  // component.
  double relinearise_sigma = 0.05;
  // A solve takes no step unless the information at its start places every
  // solved component within kWellConditionedFraction of ml.max_step
  // (plausibility.h): MlWindowSolution::well_conditioned is then false.
  bool require_well_conditioned_start = false;
};

// Why add() did not hold a plot.
enum class MlWindowAdd { kHeld, kUnknownTarget, kNoHeight };

struct MlWindowSolution {
  Eigen::VectorXd x;            // full layout; zero for radars not solved
  Eigen::MatrixXd covariance;   // full layout; S^-1 scaled by max(1, chi-square), zero outside
  Eigen::MatrixXd information;  // S, full layout
  std::vector<bool> solved;     // per radar index
  double chi_square = 0.0;
  double chi_square_normalised = 0.0;
  int segments = 0;               // segments in the solution (clusters)
  int segments_undetermined = 0;  // left out: their plots do not fix the spline
  int plots_used = 0;
  std::vector<int> plots_used_by_radar;  // per radar index
  // The synchroniser's count, for comparison with wls: a plot and another
  // radar that plots the same segment are one observation. In all, and per
  // radar index of the observations it takes part in.
  int observations_used = 0;
  std::vector<int> observations_used_by_radar;
  std::vector<double> newest_used_time_s;  // per radar index, NaN without
  int iterations = 0;                      // Gauss-Newton steps of this solve
  int linearised = 0;                      // segments linearised by this solve
  bool converged = false;
  // False when require_well_conditioned_start stopped the solve before its
  // first step (x is then the start).
  bool well_conditioned = true;
};

class MlWindow {
 public:
  explicit MlWindow(const MlWindowOptions& options);

  // Holds a plot (released in time order; radar_index into the radar list).
  MlWindowAdd add(const RadarModel& radar, int radar_index, const Plot& plot);
  // Segments whose bucket ended at or before oldest_s leave; returns the
  // plots that left.
  std::int64_t evict_before(double oldest_s);
  // The oldest segments leave until at most max_plots are held.
  std::int64_t evict_to(std::int64_t max_plots);
  // The plots of a radar leave (its site changed), and the stored systems
  // of every segment it was in are dropped.
  std::int64_t drop_radar(int radar_index);

  // Per radar pair (i, j): the plots of i in the segments that j also plots.
  std::vector<std::vector<int>> pair_counts(int radar_count) const;
  std::int64_t plots_held() const { return plots_held_; }
  std::vector<int> plots_held_by_radar(int radar_count) const;
  int segment_count() const { return static_cast<int>(segments_.size()); }
  // The plots held, per segment in key order and time order within one.
  std::vector<IndexedPlot> plots() const;

  // Solves for the biases of the radars with in[i] (at least two), starting
  // from x_start (full layout of radars.size() radars). A change of the set
  // or of the radar models (reset()) re-linearises every segment. With time
  // offsets, the first radar in the set holds its offset (BiasLayout): the
  // offsets of the solution are relative to it.
  Result<MlWindowSolution> solve(const std::vector<RadarModel>& radars, const std::vector<bool>& in,
                                 bool estimate_elevation, bool estimate_time,
                                 const Eigen::VectorXd& x_start);
  // The radar models changed: every stored system is dropped.
  void reset_linearisations();

  // solve() as the online estimator takes it (window_solve.h), with the
  // options' estimate_elevation, estimate_time and deg_kind: with fewer than
  // two radars in `in` nothing is solved (a message); a solve that fails,
  // starts ill conditioned or does not converge is a rejection. Else Deg is
  // that of the solved radars' rows of the information with the first one's
  // time offset held (fix_time_gauge), the covariance is the inverse Fisher
  // information, the clusters are the segments, and each solved radar's
  // time offset is against the mean of the solved radars' offsets
  // (refer_time_offsets_to_mean), not the held one.
  WindowSolve solve_window(const std::vector<RadarModel>& radars, const std::vector<bool>& in,
                           const EstimatorOptions& options, const Eigen::VectorXd& x_start);

 private:
  struct Linearised {
    std::vector<int> radars;
    Eigen::MatrixXd information;
    Eigen::VectorXd score;
    Eigen::VectorXd x_lin;  // compact, over radars
    double chi_square = 0.0;
    int plots = 0;
    int nuisance = 0;  // the spline's coefficients
    // The system's last row and column are its target's altitude offset,
    // linearised at zero. A target that a 2D radar sees has one offset for
    // all its segments, as offline, where one segment spans its trajectory:
    // cut into buckets with an offset each, the offsets would take the
    // information on the range biases that 2D plots carry in their heights.
    bool altitude = false;
  };
  struct Segment {
    std::vector<IndexedPlot> plots;  // time order
    bool linearised = false;         // systems below are valid for the current set
    std::vector<Linearised> systems;
    int undetermined = 0;
  };
  using Key = std::pair<std::int64_t, std::uint32_t>;  // (bucket, target)

  void linearise(const std::vector<RadarModel>& radars, const std::vector<bool>& in,
                 const BiasLayout& layout, const Eigen::VectorXd& x, Segment* segment) const;

  MlWindowOptions options_;
  std::map<Key, Segment> segments_;
  std::int64_t plots_held_ = 0;
  std::vector<bool> linearised_for_;  // the solved set the stored systems are for
};

}  // namespace radbias
