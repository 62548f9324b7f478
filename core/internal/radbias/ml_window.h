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
#include <set>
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
  // component ...
  double relinearise_sigma = 0.05;
  // ... and that move shifts some of its plots by more than this (m): per
  // radar, |d range offset| + R (|d range gain| + |d azimuth offset| +
  // |d elevation offset|) + V |d time offset|, R the largest range of the
  // segment's plots and V its trajectory's largest speed. A stored model is
  // off by a relative change of about shift / range (docs/online.md, "A
  // solve"), far below what the estimate can show at this size however small
  // its sigma has become, so a filling window whose sigmas shrink does not
  // linearise every segment again at every solve. 0: the sigma test alone.
  double relinearise_shift_m = 0.0;
  // A solve takes no step unless the information at its start places every
  // solved component within kWellConditionedFraction of ml.max_step
  // (plausibility.h): MlWindowSolution::well_conditioned is then false.
  bool require_well_conditioned_start = false;
};

// Why add() did not hold a plot.
enum class MlWindowAdd { kHeld, kUnknownTarget, kNoHeight };
// What add_adsb() did with an ADS-B measurement.
enum class MlWindowAdsbAdd { kHeld, kDuplicate };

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
  // ADS-B measurements in the likelihood. With any, no time offset is held
  // (absolute = true): the offsets of x are against ADS-B's true time.
  int adsb_used = 0;
  bool absolute = false;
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
  explicit MlWindow(MlWindowOptions options);

  // Holds a plot (released in time order; radar_index into the radar list).
  MlWindowAdd add(const RadarModel& radar, int radar_index, const Plot& plot);
  // Holds an ADS-B measurement (adsb_measurements, estimator.h) in the
  // segment of its aircraft (target_id, the plots' target id) and time, in
  // any order: it enters that segment's likelihood beside the plots, as
  // offline (ml_estimator.h), and leaves with it. The same address and time
  // as one held is a duplicate, not held.
  MlWindowAdsbAdd add_adsb(const AdsbMeasurement& measurement);
  // True when a measurement of time_s would leave at once: its bucket ended
  // at or before oldest_s (evict_before's rule).
  bool is_evicted(double time_s, double oldest_s) const;
  // Segments whose bucket ended at or before oldest_s leave, with their
  // ADS-B; returns the plots that left.
  std::int64_t evict_before(double oldest_s);
  // The oldest segments leave until at most max_plots are held.
  std::int64_t evict_to(std::int64_t max_plots);
  // The plots of a radar leave (its site changed), and the stored systems
  // of every segment it was in are dropped.
  std::int64_t drop_radar(int radar_index);

  // Per radar pair (i, j): the plots of i in the segments that j also plots.
  std::vector<std::vector<int>> pair_counts(int radar_count) const;
  std::int64_t plots_held() const { return plots_held_; }
  std::int64_t adsb_held() const { return adsb_held_; }
  // The ADS-B measurements held, per segment in key order.
  std::vector<AdsbMeasurement> adsb() const;
  // Aircraft whose ADS-B the radars contradict (solve_window), ascending:
  // their measurements are held but not used. An address leaves the list
  // when none of its measurements is held any more.
  std::vector<std::uint32_t> adsb_rejected() const;
  // Restores the list (a snapshot's); addresses without measurements held
  // are left out.
  void set_adsb_rejected(const std::vector<std::uint32_t>& addresses);
  std::vector<int> plots_held_by_radar(int radar_count) const;
  int segment_count() const { return static_cast<int>(segments_.size()); }
  // The plots held, per segment in key order and time order within one.
  std::vector<IndexedPlot> plots() const;

  // Solves for the biases of the radars with in[i] (at least two), starting
  // from x_start (full layout of radars.size() radars). A change of the set
  // or of the radar models (reset()) re-linearises every segment. With time
  // offsets, the first radar in the set holds its offset (BiasLayout): the
  // offsets of the solution are relative to it; unless the window holds
  // ADS-B (not rejected) that enters a segment of the solved radars
  // (references_adsb): then no offset is held and they are absolute, as
  // offline.
  Result<MlWindowSolution> solve(const std::vector<RadarModel>& radars, const std::vector<bool>& in,
                                 bool estimate_elevation, bool estimate_time,
                                 const Eigen::VectorXd& x_start);
  // The radar models changed: every stored system is dropped.
  void reset_linearisations();

  // Per aircraft whose ADS-B the last solve used: the offline test of its
  // ADS-B against what the radars see of it (adsb_consistency,
  // ml_estimator.h), summed over its segments, each at the point where it
  // was last linearised (within relinearise_sigma of the solution: what the
  // test sees of a quarter sigma is nothing beside its threshold).
  std::vector<AdsbConsistency> adsb_consistency() const;

  // solve() as the online estimator takes it (window_solve.h), with the
  // options' estimate_elevation, estimate_time, deg_kind and adsb.reject_z:
  // with fewer than two radars in `in` nothing is solved (a message); a
  // solve that fails, starts ill conditioned or does not converge is a
  // rejection. A converged solve with ADS-B is tested as offline: the
  // aircraft whose ADS-B is furthest above adsb.reject_z (AdsbConsistency::z)
  // is rejected (adsb_rejected) and the window solved again, until every one
  // used agrees. Then Deg is that of the solved radars' rows of the
  // information, with the first one's time offset held (fix_time_gauge)
  // unless ADS-B made them absolute; the covariance is the inverse Fisher
  // information, the clusters are the segments, and each solved radar's
  // time offset is against ADS-B's time (absolute) or else against the mean
  // of the solved radars' offsets (refer_time_offsets_to_mean), not the
  // held one.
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
    int adsb = 0;              // ADS-B measurements in it
    int nuisance = 0;          // the spline's coefficients
    double max_range_m = 0.0;  // ml::SegmentSystem's, for the shift of a move
    double max_speed_mps = 0.0;
    // The system's last row and column are its target's altitude offset,
    // linearised at zero. A target that a 2D radar sees has one offset for
    // all its segments, as offline, where one segment spans its trajectory:
    // cut into buckets with an offset each, the offsets would take the
    // information on the range biases that 2D plots carry in their heights.
    bool altitude = false;
  };
  struct Segment {
    std::vector<IndexedPlot> plots;     // time order
    std::vector<AdsbMeasurement> adsb;  // of its target, arrival order
    bool linearised = false;            // systems below are valid for the current set
    std::vector<Linearised> systems;
    int undetermined = 0;
    // Its aircraft's ADS-B test at the systems' linearisation point (empty
    // without ADS-B used): made with them, so that a solve tests only the
    // segments it linearised.
    std::vector<AdsbConsistency> consistency;
  };
  using Key = std::pair<std::int64_t, std::uint32_t>;  // (bucket, target)

  void linearise(const std::vector<RadarModel>& radars, const std::vector<bool>& in,
                 const BiasLayout& layout, const Eigen::VectorXd& x, Segment* segment) const;
  // The segment's plots of the radars in `in`, and its ADS-B unless rejected.
  std::vector<IndexedPlot> plots_of(const Segment& segment, const std::vector<bool>& in) const;
  std::vector<AdsbMeasurement> adsb_of(const Segment& segment) const;
  // Whether some segment's ADS-B enters its likelihood with the plots of
  // `in` (make_segments' rule: enough measurements within its plots' span).
  bool references_adsb(const std::vector<RadarModel>& radars, const std::vector<bool>& in) const;
  void adsb_left();  // forgets rejected addresses without measurements held

  MlWindowOptions options_;
  std::map<Key, Segment> segments_;
  std::int64_t plots_held_ = 0;
  std::int64_t adsb_held_ = 0;
  std::set<std::uint32_t> adsb_rejected_;
  std::vector<bool> linearised_for_;  // the solved set the stored systems are for
  bool linearised_absolute_ = false;  // ... and whether no time offset was held
};

}  // namespace radbias
