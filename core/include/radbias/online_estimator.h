// The streaming estimator behind radbias-service (architecture.md): plots in,
// one estimate per radar with its status out. With method ml (the default of
// the service) it holds the plots of a measurement-time window per segment
// (ml_window.h) and re-solves the likelihood of the raw plots; with wls it
// holds the synchroniser and the observations of the window and re-solves them
// by WLS (and the pruning pass, if configured). Solves run on a period of
// measurement time and every N new observations (plots held, with ml). It is pure: no DDS, no
// logging, no clock of its own — time is the plots' measurement time, so the same plots give the
// same estimates however fast they arrive.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/estimator.h"
#include "radbias/measurement.h"
#include "radbias/ml_estimator.h"
#include "radbias/observation.h"
#include "radbias/plausibility.h"
#include "radbias/plot_admission.h"
#include "radbias/result.h"
#include "radbias/status_rules.h"

namespace radbias {

struct OnlineEstimatorOptions {
  // method ml (the default) or wls (iterated needs every plot again at every step);
  // estimate_elevation, deg_kind, trajectory, iteration and wls are used as
  // offline; sync and prune only by wls.
  EstimatorOptions estimator;
  // ml: a target's plots form one segment per this much measurement time
  // (MlWindowOptions::segment_s), and a segment is linearised again when the
  // estimate has moved this many standard deviations from where it was and
  // that move shifts some of its plots by more than ml_relinearise_shift_m
  // (MlWindowOptions; 0: the sigma test alone).
  double ml_segment_s = 300.0;
  double ml_relinearise_sigma = 0.25;
  double ml_relinearise_shift_m = 10.0;
  // ml: threads that linearise segments (0: one per core).
  int threads = 0;
  // A radar's estimate is CONVERGING until this many observations of it
  // (with radars that also have this many) are held.
  int min_observations = 300;
  // Below this Deg (of estimator.deg_kind) an estimate with enough
  // observations is UNOBSERVABLE.
  double min_deg = 0.0;
  // VALID also needs an honest covariance. wls: the cluster-jackknife one
  // (enough clusters, WlsOptions::min_clusters_per_parameter), since A^-1
  // understates the spread several times over (method.md section 4). ml: the
  // inverse Fisher information, which is honest as it stands: each plot
  // enters the likelihood once, with its own white noise.
  bool require_cluster_covariance = true;
  // Re-solve when the measurement clock crosses a multiple of this period
  // (seconds from the caller's epoch; 0 = never on time) ...
  double solve_period_s = 10.0;
  // ... and after this many new observations (0 = never on count).
  int solve_every_observations = 0;
  // A radar whose newest plot is this much older than the newest plot of any
  // radar is STALE (measurement time).
  double stale_after_s = 30.0;
  // Plots are put in time order over this much measurement time before they
  // reach the synchroniser, so that the interleaving of several radars' feeds
  // on the way does not change the estimate. A plot older than one already
  // released to the synchroniser (whose tracks have moved past it) is
  // rejected as late.
  double reorder_window_s = 2.0;
  // Observations older than this (measurement time, relative to the newest)
  // leave the estimate; 0 keeps everything. Every solve is a fresh WLS over
  // the observations held, so an evicted one leaves A and b by construction
  // (nothing is subtracted, no rounding accumulates over a long run), and a
  // drifting bias is followed with the lag of the window's mean age, about
  // window_s / 2. Eviction runs on the solve schedule: up to one solve period
  // more may be held.
  double window_s = 0.0;
  // At most this many observations (ml: plots) are held, the oldest leave
  // first; 0 = no cap.
  int max_observations = 0;
  // A plot older than its radar's newest accepted plot by more than this is
  // rejected (time backwards); a negative value (the default) means
  // reorder_window_s: what the reorder buffer could still have put in order.
  double time_backwards_tolerance_s = -1.0;
  // Per radar, the accepted plots of the last time_backwards_tolerance_s are
  // remembered to recognise a duplicate, but at most this many (the oldest
  // are forgotten first), so that the memory stays bounded at any plot rate.
  int duplicate_memory = 4096;
  // No estimate of any status leaves these (plausibility.h): a solve whose
  // solution would is rejected, as is one whose information cannot yet
  // place every solved radar within a tenth of them; ml's steps are bounded
  // by them.
  PlausibilityLimits limits;
  // Plots of a radar whose site is not known yet are held (sites and plots
  // travel apart and the plots may come first), at most pending_site_plots
  // of them over all radars, and set_radar admits them in time order. The
  // caller, which has a wall clock, decides how long a radar may wait
  // (give_up_site). While plots are held the release of every radar's
  // plots to the estimate waits for them, so that none is late. false: such
  // plots are rejected at once as "unknown radar".
  bool hold_plots_for_sites = false;
  int pending_site_plots = 20000;
};

// The estimator of the shipped deployment, deploy/radbias-service.yaml (ml
// on an hour, solved every 10 s and 2000 plots, Deg scaled at 1e-3, plots
// held for their sites): what the in-process campaigns run
// (`radbias coldstart`). ServiceConfig.TheShippedExampleIsTheDeployedEstimator
// holds the file to it.
OnlineEstimatorOptions deployed_service_options();

// Whether two descriptions of a radar are the same measurement model (site,
// noise, scan period; the name is a label). Sites travel in degrees on the
// wire and in radians here, so a republished site can differ from the
// original by an ulp: differences below 1e-10 rad, 0.1 mm of height and a
// relative 1e-9 of a sigma or period are not a new site.
bool same_radar_model(const Radar& a, const Radar& b);

// Fails, naming the option, if an option is out of its domain.
Result<bool> check_options(const OnlineEstimatorOptions& options);

// One sensor's estimate: a radar's, or one channel's of a radar whose
// channels are separate (channels.h).
struct RadarEstimateState {
  std::uint16_t radar_id = 0;
  Channel channel = Channel::kWhole;
  BiasStatus status = BiasStatus::kConverging;
  // bias and std hold a solution (provisional while CONVERGING). Without one,
  // bias is zero and std is +inf.
  bool has_solution = false;
  RadarBias bias;
  RadarBias std;                // elevation 0 when not estimated
  int observations_used = 0;    // of this radar, in the solution
  int observations_pruned = 0;  // of this radar, dropped by the pruning pass
  int observations_held = 0;    // of this radar, in the window
  // Newest observation of this radar in the solution; NaN without one.
  double newest_observation_time_s = 0.0;
  // Newest accepted plot of this radar, or the measurement time at which the
  // radar became known if it has sent none; NaN while the clock has not started.
  double last_heard_time_s = 0.0;
};

// The estimate of every known radar, as of one update.
struct OnlineEstimate {
  int sequence = 0;      // +1 whenever a solution or a status changes
  int solves = 0;        // solutions attempted so far
  double clock_s = 0.0;  // the measurement clock (newest accepted plot) at this update
  DegKind deg_kind = DegKind::kRaw;
  double deg = 0.0;  // Deg of the solution's used observations; 0 without one
  CovarianceKind covariance_kind = CovarianceKind::kInverseNormal;
  int clusters = 0;
  int observations_used = 0;
  int observations_pruned = 0;
  bool feed_silent = false;  // flush_silent() marked every radar STALE
  std::string message;       // why there is no solution (empty when there is one)
  // What the radars' time offsets are against, with estimator.estimate_time:
  // "adsb" (absolute: ADS-B reports were in the solution's likelihood, as
  // offline) or "mean" (of the solved radars); empty when time offsets are
  // not estimated.
  std::string time_reference;
  // ml: the ADS-B reports in the solution's likelihood (add_adsb), and the
  // aircraft whose ADS-B the radars contradict, left out (24-bit addresses,
  // ascending; as of the last solve, accepted or not).
  int adsb_used = 0;
  std::vector<std::uint32_t> adsb_addresses_rejected;
  std::vector<RadarEstimateState> radars;  // one per sensor, in the order of radars()
};

struct OnlineCounters {
  std::int64_t plots_received = 0;  // every add_plot call
  std::int64_t plots_accepted = 0;
  std::array<std::int64_t, kPlotRejectionCount> rejected{};  // indexed by PlotRejection
  // The same per radar id of the plot, unknown radars included: at most one
  // entry per 16-bit id, only for ids that had a rejection.
  std::map<std::uint16_t, std::array<std::int64_t, kPlotRejectionCount>> rejected_by_radar;
  // Of the accepted plots, as the synchroniser saw them (method.md section 5).
  std::int64_t plots_paired = 0;
  std::int64_t unknown_target = 0;
  std::int64_t out_of_order = 0;
  std::int64_t no_height = 0;  // 2D plots without a usable Mode C height
  std::int64_t observations_formed = 0;
  std::int64_t observations_evicted = 0;  // left the window or the cap
  std::int64_t resets = 0;                // a known radar's site changed
  // Tracks of the synchroniser whose target fell silent, forgotten (their
  // held observations released first).
  std::int64_t tracks_forgotten = 0;
  // Solves whose solution was not taken (the last accepted estimate stood),
  // indexed by SolveRejection.
  std::array<std::int64_t, kSolveRejectionCount> solves_rejected{};
  // ADS-B reports: every add_adsb call, those held by the window, and the
  // others by reason (indexed by AdsbRejection).
  std::int64_t adsb_received = 0;
  std::int64_t adsb_accepted = 0;
  std::array<std::int64_t, kAdsbRejectionCount> adsb_rejected{};

  std::int64_t plots_rejected() const;
  std::int64_t adsb_rejected_total() const;
};

class OnlineEstimator {
 public:
  // Options must pass check_options.
  explicit OnlineEstimator(const OnlineEstimatorOptions& options);
  ~OnlineEstimator();
  OnlineEstimator(const OnlineEstimator& other);
  OnlineEstimator& operator=(const OnlineEstimator& other);
  OnlineEstimator(OnlineEstimator&& other) noexcept;
  OnlineEstimator& operator=(OnlineEstimator&& other) noexcept;

  enum class RadarChange { kUnchanged, kAdded, kReplaced };

  // Adds a radar, or replaces the site of a known one. A new radar is
  // appended; its plots are accepted from now on. A known radar whose site,
  // noise or scan period changed invalidates the observations formed with
  // the old values: those of that radar are dropped (counted in resets). A
  // new name alone changes nothing. Fails for an id of 0, a non-finite site,
  // or a non-positive sigma or scan period, and for a channel (a radar's
  // channel is never set on its own).
  //
  // A radar with separate_channels is two sensors (channel_sensors): its SSR
  // channel then its PSR channel, each with its own estimate, and each plot
  // goes to the channel of its detection (SensorIndex; a plot of unknown
  // detection is rejected as kUnknownDetection). A known radar that was one
  // sensor and now has separate channels is replaced (kReplaced, one reset):
  // its SSR channel takes its place, its PSR channel is appended, and what
  // was formed of it is dropped. The way back fails: a radar's channels
  // stay separate while the estimator runs.
  Result<RadarChange> set_radar(const Radar& radar);

  // Validates one plot (time_s on the caller's epoch) and puts it in the
  // reorder buffer; plots older than the window are released to the
  // synchroniser, and a solve runs when one is due. Returns why the plot was
  // rejected, if it was. A plot later than latest_plausible_s (the caller's
  // clock plus a margin; the estimator has no clock) is rejected as future;
  // past times are never implausible, so recorded traffic replays.
  std::optional<PlotRejection> add_plot(
      const Plot& plot, double latest_plausible_s = std::numeric_limits<double>::infinity());

  // Validates one ADS-B report (time_s on the plots' epoch; check_adsb, a
  // geometric height and a NACp or a configured sigma as offline's
  // adsb_measurements) and holds it in the ml window beside the plots of
  // its aircraft (address = the plots' target_id), in any order: it enters
  // the likelihood of that aircraft's segments at the next solve, and
  // leaves with them. Returns why it was not held: a report that the
  // window would evict at once is late, one later than latest_plausible_s
  // future, one with the address and time of a held one a duplicate; wls
  // takes none. With ADS-B in the likelihood the time offsets are absolute
  // (estimate().time_reference "adsb"), and an aircraft whose ADS-B the
  // radars contradict is left out (estimator.adsb.reject_z).
  std::optional<AdsbRejection> add_adsb(
      const AdsbReport& report,
      double latest_plausible_s = std::numeric_limits<double>::infinity());

  // The caller's wall clock says that no plot has arrived for a while: a
  // stopped feed stops the measurement clock too, so only the caller can
  // tell. Releases every buffered plot and the observations the
  // synchroniser holds for their track's next plot, solves on everything
  // held, and marks every radar STALE until the next plot arrives.
  void flush_silent();

  // The caller's wall clock says that this radar has gone quiet (its gateway
  // left the bus, or it sent nothing for a while) although others still send:
  // it is STALE until its next accepted plot (both channels of a radar whose
  // channels are separate, each until its own). False for an unknown radar id.
  bool mark_radar_silent(std::uint16_t radar_id);

  const OnlineEstimate& estimate() const;
  const OnlineCounters& counters() const;
  // The known sensors, in the order of estimate().radars: a radar, or a
  // channel of one (Radar::channel, channel_sensors).
  std::vector<Radar> radars() const;
  // Observations held (wls) or plots held (ml).
  int observations_held() const;
  // ADS-B reports held (ml).
  int adsb_held() const;
  // Plots held for a site that has not come (hold_plots_for_sites), and
  // the radars they are of.
  int plots_pending_site() const;
  std::vector<std::uint16_t> radars_waiting_for_site() const;
  // The radar's site is not coming (the caller waited long enough): its
  // held plots are rejected as "unknown radar", and so are its later plots
  // until set_radar gives it a site. Returns the plots rejected.
  int give_up_site(std::uint16_t radar_id);
  // Tracks the synchroniser holds now, and plots remembered for the
  // duplicate check (every radar): both bounded (forget_tracks, duplicate_memory).
  int live_tracks() const;
  int duplicate_memory_size() const;
  const OnlineEstimatorOptions& options() const;

  // What a restarted estimator needs to continue where this one stopped
  // (service/README.md, "Restart without loss"). The tracks of the
  // synchroniser are not in it as filter states: they are formed again from
  // the released plots of the last few scans, as after a change of site, and
  // the plots still in the reorder buffer go back into it. Its field list,
  // which the snapshot file writes and reads, is in online_state.h: a field
  // added here is added there, once.
  struct State {
    std::vector<Radar> radars;                 // the sensors, as radars() gives them
    std::vector<Observation> observations;     // wls: the window, in release order
    std::vector<Plot> window_plots;            // ml: the plots of the window
    std::vector<AdsbMeasurement> window_adsb;  // ml: its ADS-B, as measurements
    std::vector<std::uint32_t> adsb_rejected;  // ml: addresses the window rejects
    std::vector<Plot> recent_plots;            // released, of the last few scans, in release order
    std::vector<Plot> buffered_plots;          // in the reorder buffer, in release order
    OnlineEstimate estimate;
    OnlineCounters counters;  // as counters() reads them
    bool clock_started = false;
    double clock_s = 0.0;
    bool released_any = false;
    double released_s = 0.0;
    double next_solve_s = 0.0;
    int observations_since_solve = 0;
    bool observations_changed = false;
    bool silent = false;
    std::vector<double> last_heard_s;  // per radar, in the order of radars
    std::vector<bool> full_set;        // per radar

    // Fails, naming the inconsistency, if the state does not hold together:
    // a radar invalid or twice (one radar id twice only as the SSR and the
    // PSR channel of a radar with separate channels), per-radar lists of
    // another length, an
    // observation or a held plot of no radar, a clock not finite, an ADS-B
    // measurement not finite or of no address.
    Result<bool> check() const;
  };
  State export_state() const;
  // Takes over `state` (which must pass State::check) in an estimator that
  // has seen nothing yet (no radar, no plot); the options are this
  // estimator's own (a changed window applies at the next scheduled
  // update). Fails, naming the inconsistency, otherwise; the estimator is
  // then unchanged.
  Result<bool> restore(const State& state);

 private:
  // The parts and their coordination, in core/src/online_estimator.cpp: a
  // library user sees this interface only (docs/architecture.md).
  class Coordinator;
  std::unique_ptr<Coordinator> coordinator_;
};

}  // namespace radbias
