// Track synchronisation (method.md section 5): per (radar, target) a
// constant-velocity track; each plot of radar i is paired with the prediction
// of every other radar's track of the same target to the plot's time.
#pragma once

#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/observation.h"
#include "radbias/track.h"

namespace radbias {

struct SyncOptions {
  double acceleration_psd_m2ps3 = 0.5;  // process noise of the tracks
  double initial_speed_sigma_mps = 400.0;
  int min_track_plots = 3;  // a younger track makes no observation
  // A prediction may reach at most this many scan periods of the predicted
  // radar beyond its last plot.
  double max_prediction_scans = 1.0;
  // Manoeuvre gate: a track whose newest whitened innovation, or the mean of
  // its last `gate_window` whitened innovations, has a squared norm above
  // the chi-square(3) quantile of 1 - 1e-3 (times the window) is restarted,
  // and the observations predicted from it since its previous plot are
  // discarded (counted): the plot shows those predictions were off.
  double gate_chi_square = 16.27;
  int gate_window = 4;
};

// Why a plot formed no observation, counted (nothing is dropped silently).
struct SyncCounters {
  int plots = 0;                   // plots fed
  int plots_paired = 0;            // plots that formed at least one observation
  int unknown_target = 0;          // target id 0: cannot be associated
  int out_of_order = 0;            // earlier than its track's last plot: not used
  int no_height = 0;               // a 2D radar's plot without a Mode C height it can reach
  int observations = 0;            // observations released
  int manoeuvre_restarts = 0;      // tracks restarted by the gate
  int observations_discarded = 0;  // predicted from a track the gate rejected
  int tracks_forgotten = 0;        // by forget_tracks
};

class Synchroniser {
 public:
  Synchroniser(std::vector<RadarModel> radars, const BiasLayout& layout,
               const SyncOptions& options = {});

  // Feeds one plot of radar `radar_index`, in time order. Forms one
  // observation per other radar with a fresh track of the same target; each
  // is held until that track's next plot passes the manoeuvre gate, then
  // appended to `out`. `plot_index` is copied into the observations.
  void add_plot(int radar_index, const Plot& measured, std::vector<Observation>* out,
                int plot_index = -1);

  // Appends the observations still waiting for their track's next plot (at
  // the end of the data nothing contradicts them).
  void flush(std::vector<Observation>* out);

  // Forgets every track of radar index i whose newest plot is older than
  // oldest_s[i] (one entry per radar), appending its waiting observations to
  // `out` first, as flush does: a target that stopped plotting contradicts
  // nothing. Without it, every target ever seen keeps a track. Returns the
  // number forgotten (also counted). A later plot of that target starts a
  // new track.
  int forget_tracks(const std::vector<double>& oldest_s, std::vector<Observation>* out);

  // Tracks held now, of every radar.
  int track_count() const { return track_count_; }

  // Corrects every plot fed from now on with these biases (one per radar
  // index) before tracking, and linearises the observations there: the
  // re-synchronisation of the iterated methods.
  void set_correction(std::vector<RadarBias> correction);

  const SyncCounters& counters() const { return counters_; }
  const std::vector<RadarModel>& radars() const { return radars_; }

 private:
  std::vector<RadarModel> radars_;
  BiasLayout layout_;
  SyncOptions options_;
  std::vector<RadarBias> correction_;  // empty: plots are used as measured
  struct TrackState {
    ConstantVelocityTrack filter;
    std::vector<Eigen::Vector3d> recent_innovations;  // whitened, newest last
    std::vector<Observation> pending;                 // predicted from this track
  };
  // Releases or discards a track's pending observations after its new plot.
  void settle(TrackState* track, bool manoeuvre, std::vector<Observation>* out);

  struct RadarTrack {
    int radar_index = 0;
    TrackState state;
  };
  // Per target, its tracks by radar index, ascending: a plot visits the few
  // radars that track its target, not every radar. What is released at the
  // end or on forgetting goes in (radar index, target) order.
  std::unordered_map<std::uint32_t, std::vector<RadarTrack>> tracks_;
  int track_count_ = 0;
  SyncCounters counters_;
};

}  // namespace radbias
