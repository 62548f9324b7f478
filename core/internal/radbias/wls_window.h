// The wls method on a sliding window of observations (docs/online.md), the
// online estimator's alternative to ml (ml_window.h): the synchroniser that
// forms observations from the released plots (synchroniser.h), the
// observations of the window in release order, their eviction by age and
// count, and the solve of the radars chosen by choose_solved_radars
// (solved_radars.h) in a layout of their own, on their observations with
// each other only, pruned first if the options say so.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/measurement.h"
#include "radbias/observation.h"
#include "radbias/reorder_buffer.h"
#include "radbias/synchroniser.h"
#include "radbias/window_solve.h"

namespace radbias {

// Solves the radars with solved[i] true (solved has one entry per radar of
// the window's observations, radar_a and radar_b indexing it) with the
// options' estimate_elevation, prune, deg_kind and wls settings. A radar left
// out is left out with all its observations: without common observations
// it would make every other radar's system singular. Never a rejection: a
// solve that cannot run says why in `message`.
WindowSolve solve_wls_window(std::span<const Observation> window, const std::vector<bool>& solved,
                             const EstimatorOptions& options);

class WlsWindow {
 public:
  // The options' sync, estimate_elevation, prune, deg_kind and wls settings
  // are used (time offsets are ml's only: check_options).
  explicit WlsWindow(EstimatorOptions options);

  // A new synchroniser over these radars (a radar came, or a site changed);
  // its tracks are formed again from `recent` (released plots, in release
  // order), whose observations exist already and are discarded.
  void set_radars(std::vector<RadarModel> radars, const std::deque<BufferedPlot>& recent);

  // Feeds one released plot (in time order) to the synchroniser; returns the
  // observations that entered the window, and adds what the synchroniser
  // counted of this plot to *counted.
  int add(const BufferedPlot& released, SyncCounters* counted);
  // The observations waiting for their track's next plot enter the window
  // (nothing will contradict them now); returns how many.
  int flush();
  struct Forgotten {
    int tracks = 0;
    int observations = 0;  // released into the window first
  };
  // Synchroniser::forget_tracks, its released observations into the window.
  Forgotten forget_tracks(const std::vector<double>& oldest_s);

  // Observations older than oldest_s leave; returns how many.
  std::int64_t evict_before(double oldest_s);
  // The oldest observations leave until at most max_observations are held.
  std::int64_t evict_to(std::int64_t max_observations);
  // The observations of a radar leave (its site changed); returns how many.
  std::int64_t drop_radar(int radar_index);

  // Per radar pair (i, j): the observations between i and j.
  std::vector<std::vector<int>> pair_counts(int radar_count) const;
  // solve_wls_window on the observations held.
  WindowSolve solve(const std::vector<bool>& solved) const;

  // The observations held, in release order.
  std::span<const Observation> observations() const {
    return std::span<const Observation>(observations_).subspan(evicted_);
  }
  int tracks() const { return synchroniser_ ? synchroniser_->track_count() : 0; }
  // Puts back what observations() read (a fresh window's only).
  void restore(std::vector<Observation> observations);

 private:
  void erase_evicted();

  EstimatorOptions options_;
  std::optional<Synchroniser> synchroniser_;
  // In release order: time order to within a scan (the synchroniser holds an
  // observation until its track's next plot). The first `evicted_` have left
  // the window; they are erased once they are half as many as those held, so
  // that moving the window costs about two copies per observation, not a copy
  // of the whole window per solve, for at most half a window more memory.
  std::vector<Observation> observations_;
  std::size_t evicted_ = 0;
};

}  // namespace radbias
