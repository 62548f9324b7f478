#include "radbias/estimator.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <thread>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "radbias/channels.h"
#include "radbias/ml_estimator.h"
#include "radbias/normal_equations.h"
#include "radbias/plausibility.h"
#include "radbias/pruning.h"

namespace radbias {
namespace {

// Tells the caller that a phase ended (EstimatorOptions::phase_done), if it
// asked.
void phase_done(const EstimatorOptions& options, EstimatePhase phase) {
  if (options.phase_done) options.phase_done(phase);
}

// 2^20 observations are about 330 MB of address space.
constexpr std::size_t kMaxReservedObservations = std::size_t{1} << 20;
// The address space added to an advised buffer of observations (a huge page).
constexpr std::size_t kAdviceSlackBytes = std::size_t{2} << 20;

std::vector<RadarBias> biases_of(const Eigen::VectorXd& x, const BiasLayout& layout) {
  std::vector<RadarBias> biases;
  biases.reserve(static_cast<std::size_t>(layout.radar_count));
  for (int i = 0; i < layout.radar_count; ++i) biases.push_back(layout.bias(x, i));
  return biases;
}

// Deg of normal equations, the held time offset left out (fix_time_gauge).
double deg_of(const NormalEquations& normal, DegKind kind) {
  Eigen::MatrixXd a = normal.a();
  fix_time_gauge(normal.layout(), &a);
  return observability(a, kind);
}

double deg_of(const std::vector<Observation>& observations, const std::vector<bool>& used,
              const BiasLayout& layout, DegKind kind) {
  NormalEquations normal(layout);
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (used.empty() || used[k]) normal.add(observations[k]);
  }
  return deg_of(normal, kind);
}

// What the ml method takes from the observations: their normal equations
// (for Deg and its starting point), their count and, for the cluster count
// it reports beside the likelihood's, which plots formed one. Without
// pruning the observations are streamed into it through the synchroniser and
// never held (3.7 M of them on national-24, 330 B each).
struct ObservationSummary {
  ObservationSummary(const BiasLayout& layout, std::size_t plot_count)
      : normal(layout), plot_observed(plot_count, false) {}

  void add(const Observation& obs) {
    normal.add(obs);
    plot_observed[obs.plot_index] = true;
  }

  NormalEquations normal;
  SyncCounters sync;
  // Per plot of the input: whether an observation of its time and target
  // (its radar's side) was added.
  std::vector<bool> plot_observed;
};

void add_counters(const SyncCounters& part, SyncCounters* sum) {
  sum->plots += part.plots;
  sum->plots_paired += part.plots_paired;
  sum->unknown_target += part.unknown_target;
  sum->out_of_order += part.out_of_order;
  sum->no_height += part.no_height;
  sum->observations += part.observations;
  sum->manoeuvre_restarts += part.manoeuvre_restarts;
  sum->observations_discarded += part.observations_discarded;
  sum->tracks_forgotten += part.tracks_forgotten;
}

// Synchronisation is per target (a plot pairs only with tracks of its own
// target), so the targets split into parts that are synchronised apart: a
// target's part depends on its id alone, never on timing.
int part_of_target(std::uint32_t target_id, int parts) {
  return static_cast<int>(((std::uint64_t{target_id} * 0x9E3779B97F4A7C15ULL) >> 32) %
                          static_cast<std::uint64_t>(parts));
}

// Streams the observations of the plots whose target is in `part` of `parts`
// into *summary. radar_index[k] is plot k's radar in `radars`.
void summarise_part(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                    const std::vector<int>& radar_index, const BiasLayout& layout,
                    const SyncOptions& options, int part, int parts, ObservationSummary* summary) {
  Synchroniser synchroniser(std::vector<RadarModel>(radars.begin(), radars.end()), layout, options);
  std::vector<Observation> released;  // what one plot releases: a few, reused
  auto take = [&] {
    for (const Observation& obs : released) summary->add(obs);
    released.clear();
  };
  for (std::size_t k = 0; k < plots.size(); ++k) {
    if (part_of_target(plots[k].target_id, parts) != part) continue;
    synchroniser.add_plot(radar_index[k], plots[k], &released, static_cast<int>(k));
    take();
  }
  synchroniser.flush(&released);
  take();
  summary->sync = synchroniser.counters();
}

// The summary of all observations, the targets split in two parts streamed
// on two threads and summed in part order: the result does not depend on
// scheduling.
ObservationSummary summarise_observations(const std::vector<Radar>& radars,
                                          const std::vector<Plot>& plots,
                                          const std::vector<int>& radar_index,
                                          const BiasLayout& layout, const SyncOptions& options) {
  constexpr int kParts = 2;
  ObservationSummary first(layout, plots.size());
  ObservationSummary second(layout, plots.size());
  std::thread worker(summarise_part, std::cref(radars), std::cref(plots), std::cref(radar_index),
                     std::cref(layout), std::cref(options), 1, kParts, &second);
  summarise_part(radars, plots, radar_index, layout, options, 0, kParts, &first);
  worker.join();
  ObservationSummary sum(layout, plots.size());
  for (const ObservationSummary* part : {&first, &second}) {
    sum.normal.add(part->normal);
    add_counters(part->sync, &sum.sync);
  }
  for (std::size_t k = 0; k < plots.size(); ++k) {
    sum.plot_observed[k] = first.plot_observed[k] || second.plot_observed[k];
  }
  return sum;
}

// The clusters (one target over one bucket, WlsOptions) that solve_wls
// forms from the observations of the plots with observed[k]: their bucket
// and count. An observation has the time and target of its radar's plot.
std::pair<double, int> clusters_of(const std::vector<Plot>& plots,
                                   const std::vector<bool>& observed, int parameters,
                                   const WlsOptions& options) {
  double bucket_s = options.cluster_bucket_s;
  if (!(bucket_s > 0.0)) {
    std::map<std::uint32_t, std::pair<double, double>> span_s;  // summed in target order
    for (std::size_t k = 0; k < plots.size(); ++k) {
      if (!observed[k]) continue;
      const double t = plots[k].time_s;
      auto [it, inserted] = span_s.try_emplace(plots[k].target_id, t, t);
      it->second.first = std::min(it->second.first, t);
      it->second.second = std::max(it->second.second, t);
    }
    double total_s = 0.0;
    for (const auto& [target, span] : span_s) total_s += span.second - span.first;
    bucket_s = automatic_cluster_bucket_s(total_s, parameters);
  }
  std::vector<std::pair<std::uint32_t, long long>> keys;
  for (std::size_t k = 0; k < plots.size(); ++k) {
    if (!observed[k]) continue;
    keys.emplace_back(plots[k].target_id,
                      static_cast<long long>(std::floor(plots[k].time_s / bucket_s)));
  }
  std::sort(keys.begin(), keys.end());
  const auto distinct = std::unique(keys.begin(), keys.end()) - keys.begin();
  return {bucket_s, static_cast<int>(distinct)};
}

bool step_is_negligible(const Eigen::VectorXd& step, const Eigen::MatrixXd& covariance,
                        double tolerance_sigma) {
  const Eigen::VectorXd sd = covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  return (step.cwiseAbs().array() <= tolerance_sigma * sd.array()).all();
}

}  // namespace

BiasSolution bias_solution_of(const WlsSolution& wls) {
  BiasSolution solution;
  solution.x = wls.x;
  solution.covariance = wls.covariance;
  solution.covariance_kind = wls.covariance_kind;
  solution.chi_square = wls.chi_square;
  solution.chi_square_normalised = wls.chi_square_normalised;
  solution.clusters = wls.clusters;
  solution.cluster_bucket_s = wls.cluster_bucket_s;
  return solution;
}

Result<BiasLayout> make_layout(const std::vector<Radar>& radars, const EstimatorOptions& options) {
  BiasLayout layout{static_cast<int>(radars.size()), options.estimate_elevation,
                    options.estimate_time, 0};
  for (const Radar& radar : radars) {
    if (options.estimate_elevation && radar.is_2d()) {
      return Result<BiasLayout>::failure("radar " + std::to_string(radar.id) +
                                         " is 2D (no sigma_elevation_rad): it has no elevation "
                                         "offset to estimate");
    }
  }
  if (options.estimate_time && options.time_reference) {
    const auto it = std::find_if(radars.begin(), radars.end(), [&](const Radar& radar) {
      return radar.id == *options.time_reference;
    });
    if (it == radars.end()) {
      return Result<BiasLayout>::failure("the time reference radar " +
                                         std::to_string(*options.time_reference) +
                                         " is not among the sites");
    }
    layout.time_gauge = static_cast<int>(it - radars.begin());
  }
  return layout;
}

void refer_time_offsets_to_mean(const BiasLayout& layout, Eigen::VectorXd* x,
                                Eigen::MatrixXd* covariance, const std::vector<bool>& among) {
  if (!layout.estimate_time) return;
  std::vector<int> time_rows;
  for (int i = 0; i < layout.radar_count; ++i) {
    if (among.empty() || among[i]) time_rows.push_back(layout.offset(i) + layout.time_column());
  }
  if (time_rows.empty()) return;
  // L = I - (1/n) sum_i e_t(i) sum_j e_t(j)^T over the n time components taken.
  const int p = layout.size();
  Eigen::MatrixXd l = Eigen::MatrixXd::Identity(p, p);
  const double share = 1.0 / static_cast<double>(time_rows.size());
  for (const int a : time_rows) {
    for (const int b : time_rows) l(a, b) -= share;
  }
  *x = l * *x;
  if (covariance != nullptr && covariance->rows() == p) {
    *covariance = l * *covariance * l.transpose();
  }
}

std::string to_string(EstimationMethod method) {
  switch (method) {
    case EstimationMethod::kWls:
      return "wls";
    case EstimationMethod::kIterated:
      return "iterated";
    case EstimationMethod::kMl:
      return "ml";
  }
  return "unknown";
}

std::optional<EstimationMethod> estimation_method_from_string(const std::string& name) {
  for (EstimationMethod m :
       {EstimationMethod::kWls, EstimationMethod::kIterated, EstimationMethod::kMl}) {
    if (to_string(m) == name) return m;
  }
  return std::nullopt;
}

Result<std::vector<Observation>> form_observations(
    const std::vector<Radar>& radars, const std::vector<Plot>& plots, const BiasLayout& layout,
    const SyncOptions& options, SyncCounters* counters, const std::vector<RadarBias>& correction,
    BufferAdvice advise) {
  const SensorIndex sensors(radars);
  std::vector<RadarModel> models(radars.begin(), radars.end());
  Synchroniser synchroniser(std::move(models), layout, options);
  if (!correction.empty()) synchroniser.set_correction(correction);
  std::vector<Observation> observations;
  // A plot pairs with at most one track of each other radar. Reserving that
  // bound (up to twice the plots, and at most kMaxReservedObservations)
  // spares the copies and first touches of repeated doubling; only
  // address space is reserved, pages are touched as they fill.
  const std::size_t bound =
      plots.size() * std::min<std::size_t>(2, radars.empty() ? 0 : radars.size() - 1);
  // With advice, kAdviceSlackBytes more: a hint such as huge pages covers
  // only the whole 2 MiB pages inside the buffer, and the slack puts the
  // end of what fills inside the last of them, not in the small pages
  // after it (address space only: the slack is not touched).
  const std::size_t slack =
      advise != nullptr && bound > 0 ? kAdviceSlackBytes / sizeof(Observation) : 0;
  observations.reserve(std::min(bound + slack, kMaxReservedObservations));
  if (advise != nullptr) advise(observations.data(), observations.capacity() * sizeof(Observation));
  // Time offsets in the correction move each radar's plots apart in time:
  // they are fed in the order of their corrected times, as the synchroniser
  // needs (a plot pairs with tracks whose last plot is not later).
  std::vector<std::size_t> order(plots.size());
  for (std::size_t k = 0; k < plots.size(); ++k) order[k] = k;
  const bool retimed = std::any_of(correction.begin(), correction.end(),
                                   [](const RadarBias& b) { return b.time_offset_s != 0.0; });
  std::vector<int> sensor(plots.size());
  for (std::size_t k = 0; k < plots.size(); ++k) {
    const std::optional<int> index = sensors.of(plots[k]);
    if (!index) return Result<std::vector<Observation>>::failure(sensors.why_not(plots[k]));
    sensor[k] = *index;
  }
  if (retimed) {
    auto corrected_s = [&](std::size_t k) {
      return correct_time(plots[k].time_s, correction[sensor[k]]);
    };
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return corrected_s(a) < corrected_s(b); });
  }
  for (const std::size_t k : order) {
    synchroniser.add_plot(sensor[k], plots[k], &observations, static_cast<int>(k));
  }
  synchroniser.flush(&observations);
  if (counters != nullptr) *counters = synchroniser.counters();
  return observations;
}

namespace {

// The per-radar estimates and standard deviations from the solution, the
// time offsets against the reference asked for.
void finish(const std::vector<Radar>& radars, const BiasLayout& layout,
            const EstimatorOptions& options, Estimate* estimate) {
  if (layout.estimate_time && estimate->time_reference != "adsb") {
    if (options.time_reference) {
      estimate->time_reference = std::to_string(*options.time_reference);
    } else {
      estimate->time_reference = "mean";
      refer_time_offsets_to_mean(layout, &estimate->solution.x, &estimate->solution.covariance);
    }
  }

  const Eigen::VectorXd& x = estimate->solution.x;
  const Eigen::VectorXd sd = estimate->solution.covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  const std::vector<RadarBias> biases = biases_of(x, layout);
  const std::vector<RadarBias> stds = biases_of(sd, layout);
  for (int i = 0; i < layout.radar_count; ++i) {
    estimate->radars.push_back({radars[i].id, biases[i], stds[i], radars[i].channel});
  }
}

// The ml method: Gauss-Newton on the plots (solve_ml) from the WLS point
// estimate of the observations, A^-1 b, without their covariance (the
// likelihood gives its own) and, for 2D radars, without the altitude offsets
// (only the starting point lacks them).
Result<Estimate> estimate_ml(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                             const BiasLayout& layout, const EstimatorOptions& options,
                             Estimate estimate, const std::vector<AdsbMeasurement>& adsb) {
  const bool referenced = !adsb.empty();
  const int p = layout.size();
  const SensorIndex sensors(radars);
  std::vector<int> radar_index(plots.size());
  for (std::size_t k = 0; k < plots.size(); ++k) {
    const std::optional<int> index = sensors.of(plots[k]);
    if (!index) return Result<Estimate>::failure(sensors.why_not(plots[k]));
    radar_index[k] = *index;
  }
  ObservationSummary summary(layout, plots.size());
  std::vector<bool> plot_used;  // the plots in the likelihood; empty: all
  if (!options.prune) {
    summary = summarise_observations(radars, plots, radar_index, layout, options.sync);
    estimate.sync = summary.sync;
    estimate.observations_total = summary.normal.count();
    if (summary.normal.count() > 0) {
      estimate.deg_all = deg_of(summary.normal, options.deg_kind);
      estimate.deg = estimate.deg_all;
    }
    phase_done(options, EstimatePhase::kSynchronise);
  } else {
    auto observations = form_observations(radars, plots, layout, options.sync, &estimate.sync, {},
                                          options.advise_buffer);
    if (!observations) return Result<Estimate>::failure(observations.error());
    estimate.observations_total = static_cast<int>(observations->size());
    phase_done(options, EstimatePhase::kSynchronise);
    if (!observations->empty()) {
      const PruneResult pruned = prune_observations(*observations, layout, options.deg_kind);
      estimate.deg_all = pruned.deg_before;
      estimate.deg = pruned.deg_after;
      for (std::size_t k = 0; k < observations->size(); ++k) {
        if (pruned.kept[k]) summary.add((*observations)[k]);
      }
      // The likelihood takes the plots of the kept observations.
      plot_used = summary.plot_observed;
    }
    phase_done(options, EstimatePhase::kPrune);
  }
  if (estimate.observations_total == 0 && !referenced) {
    return Result<Estimate>::failure(
        "no observations: no two radars saw the same target within a scan period");
  }
  BiasSolution& s = estimate.solution;
  estimate.observations_used = summary.normal.count();
  std::tie(s.cluster_bucket_s, s.clusters) =
      clusters_of(plots, summary.plot_observed, p, options.wls);
  Eigen::MatrixXd a0 = summary.normal.a();
  fix_time_gauge(layout, &a0);
  auto x0 = solve_normal_equations(a0, summary.normal.b());
  if (!x0 && referenced) {
    // A radar that no other radar sees has no pair observations; against
    // ADS-B the likelihood starts from no bias.
    x0 = Eigen::MatrixXd(Eigen::MatrixXd::Zero(p, 1));
  }
  if (!x0) {
    return Result<Estimate>::failure(
        "the normal matrix of " + std::to_string(estimate.observations_used) +
        " observations is not positive definite: the biases are not observable");
  }
  // ADS-B is absolute: no time offset is held.
  BiasLayout ml_layout = layout;
  if (referenced) ml_layout.time_gauge = -1;

  std::vector<RadarModel> models(radars.begin(), radars.end());
  std::vector<IndexedPlot> indexed;
  indexed.reserve(plot_used.empty() ? plots.size() : 0);
  for (std::size_t k = 0; k < plots.size(); ++k) {
    if (plot_used.empty() || plot_used[k]) {
      indexed.push_back({radar_index[k], plots[k]});
    }
  }
  // Each target's plots side by side in memory, in their order: a
  // segment's linearisation then reads them in sequence instead of one
  // cache miss a plot. The segments (per target, time order, stable) are
  // the same.
  std::stable_sort(indexed.begin(), indexed.end(), [](const IndexedPlot& a, const IndexedPlot& b) {
    return a.plot.target_id < b.plot.target_id;
  });
  MlOptions ml;
  ml.knot_spacing_s = options.trajectory.knot_spacing_s;
  ml.max_iterations = options.iteration.max_iterations;
  ml.step_tolerance_sigma = options.iteration.step_tolerance_sigma;
  ml.phase_done = options.phase_done;
  phase_done(options, EstimatePhase::kMlStart);
  // An aircraft whose ADS-B the radars contradict is left out, the worst
  // first, until every one left agrees (a few rounds at most in practice).
  std::vector<AdsbMeasurement> used = adsb;
  auto result = solve_ml(models, indexed, ml_layout, x0->col(0), ml, used);
  while (result && referenced) {
    const std::vector<AdsbConsistency> consistency =
        adsb_consistency(models, indexed, ml_layout, result->x, ml, used);
    phase_done(options, EstimatePhase::kAdsbCheck);
    const auto worst = std::max_element(
        consistency.begin(), consistency.end(),
        [](const AdsbConsistency& a, const AdsbConsistency& b) { return a.z() < b.z(); });
    if (worst == consistency.end() || !(worst->z() > options.adsb.reject_z)) break;
    const std::uint32_t address = worst->address;
    estimate.adsb->addresses_rejected.push_back(address);
    std::erase_if(used, [&](const AdsbMeasurement& m) { return m.target_id == address; });
    result = solve_ml(models, indexed, used.empty() ? layout : ml_layout, x0->col(0), ml, used);
    if (used.empty()) break;
  }
  if (!result) return Result<Estimate>::failure(result.error());
  if (referenced) {
    std::sort(estimate.adsb->addresses_rejected.begin(), estimate.adsb->addresses_rejected.end());
    estimate.adsb->reports_used = result->adsb_used;
    if (result->adsb_used > 0) estimate.time_reference = "adsb";
  }
  estimate.iterations = result->iterations;
  estimate.converged = result->converged;
  estimate.plots_used = result->plots_used;
  estimate.segments_undetermined = result->segments_undetermined;
  s.x = result->x;
  s.covariance = result->covariance;
  s.covariance_kind = CovarianceKind::kInverseFisher;
  s.chi_square = result->chi_square;
  s.chi_square_normalised = result->chi_square_normalised;
  return estimate;
}

}  // namespace

std::vector<AdsbMeasurement> adsb_measurements(std::span<const AdsbReport> reports,
                                               const AdsbOptions& options, AdsbUse* use) {
  std::vector<AdsbMeasurement> measurements;
  measurements.reserve(reports.size());
  for (const AdsbReport& report : reports) {
    ++use->reports_offered;
    const double sigma_h = options.sigma_horizontal_m > 0.0 ? options.sigma_horizontal_m
                                                            : nacp_epu_m(report.nacp) / 2.448;
    if (!std::isfinite(sigma_h) || !std::isfinite(report.position.height_m) ||
        !std::isfinite(report.position.latitude_rad) ||
        !std::isfinite(report.position.longitude_rad) || report.address == 0) {
      ++use->reports_unusable;
      continue;
    }
    const SiteFrame frame(report.position);
    const Eigen::Vector3d variance(sigma_h * sigma_h, sigma_h * sigma_h,
                                   options.sigma_vertical_m * options.sigma_vertical_m);
    const Eigen::Matrix3d& r = frame.enu_to_ecef();
    AdsbMeasurement m;
    m.time_s = report.time_s;
    m.target_id = report.address;
    m.position_ecef_m = frame.origin_ecef_m();
    m.weight = r * variance.cwiseInverse().asDiagonal() * r.transpose();
    measurements.push_back(m);
  }
  return measurements;
}

namespace {

// estimate_biases of the sensors (channel_sensors) of its radars.
Result<Estimate> estimate_sensors(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                  const EstimatorOptions& options,
                                  std::span<const AdsbReport> adsb) {
  const auto made = make_layout(radars, options);
  if (!made) return Result<Estimate>::failure(made.error());
  const BiasLayout layout = *made;
  Estimate estimate;
  estimate.method = options.method;
  estimate.deg_kind = options.deg_kind;
  estimate.estimate_elevation = options.estimate_elevation;
  estimate.estimate_time = options.estimate_time;
  estimate.pruned = options.prune;
  std::vector<AdsbMeasurement> measurements;
  if (!adsb.empty()) {
    if (options.method != EstimationMethod::kMl) {
      return Result<Estimate>::failure(
          "ADS-B reports are used by ml only: estimate with --method ml, or leave ADS-B out "
          "(--no-adsb)");
    }
    estimate.adsb.emplace();
    measurements = adsb_measurements(adsb, options.adsb, &*estimate.adsb);
  }
  if (options.method == EstimationMethod::kMl) {
    auto ml = estimate_ml(radars, plots, layout, options, std::move(estimate), measurements);
    if (ml) finish(radars, layout, options, &*ml);
    return ml;
  }

  auto observations = form_observations(radars, plots, layout, options.sync, &estimate.sync, {},
                                        options.advise_buffer);
  if (!observations) return Result<Estimate>::failure(observations.error());
  estimate.observations_total = static_cast<int>(observations->size());
  phase_done(options, EstimatePhase::kSynchronise);
  if (observations->empty()) {
    return Result<Estimate>::failure(
        "no observations: no two radars saw the same target within a scan period");
  }

  // Pruning decides once, on the first linearisation; the pairing of plots
  // depends only on their times, so the same observation indices hold at
  // every later linearisation of the iterated methods.
  std::vector<bool> used;
  if (options.prune) {
    const PruneResult pruned = prune_observations(*observations, layout, options.deg_kind);
    used = pruned.kept;
    estimate.deg_all = pruned.deg_before;
    estimate.deg = pruned.deg_after;
    phase_done(options, EstimatePhase::kPrune);
  } else {
    estimate.deg_all = deg_of(*observations, used, layout, options.deg_kind);
    estimate.deg = estimate.deg_all;
  }

  auto solution = solve_wls(*observations, used, layout, options.wls);
  if (!solution) return Result<Estimate>::failure(solution.error());
  estimate.solution = bias_solution_of(*solution);
  estimate.observations_used = solution->observations;
  phase_done(options, EstimatePhase::kSolve);

  if (options.method == EstimationMethod::kIterated) {
    // Gauss-Newton: correct the plots with the estimate, re-synchronise,
    // linearise there and solve for the step.
    // The manoeuvre gate sees corrected plots, so the set of observations may
    // change a little between linearisations: pruning's choice is carried by
    // identity (the plot and the predicted radar), not by position.
    std::set<std::pair<int, int>> kept;
    for (std::size_t k = 0; k < used.size(); ++k) {
      if (used[k]) kept.insert({(*observations)[k].plot_index, (*observations)[k].radar_b});
    }
    // The step is bounded (options.iteration.max_step) and accepted only when the
    // linearisation it leads to fits no worse than the last one: the
    // normalised chi-square of the solve there may not grow by more than
    // kIteratedCostTolerance (the re-synchronisation moves the set of
    // observations a little, so the costs of two linearisations agree only
    // to about that). A rejected step is halved, from the last accepted
    // point, up to kIteratedHalvings times; then the iteration stops there,
    // not converged. The start is the WLS estimate (its step from zero bounded
    // too), never a rejected point.
    constexpr double kIteratedCostTolerance = 1e-2;
    constexpr int kIteratedHalvings = 8;
    // The WLS solve is the first step, from zero, and the first point.
    Eigen::VectorXd x = estimate.solution.x;
    bound_step(layout, options.iteration.max_step, &x);
    Eigen::VectorXd accepted_x = x;
    Eigen::VectorXd last_step = Eigen::VectorXd::Zero(x.size());
    double accepted_cost = std::numeric_limits<double>::infinity();
    int halvings = 0;
    estimate.converged = false;
    while (estimate.iterations < options.iteration.max_iterations && !estimate.converged) {
      ++estimate.iterations;
      auto relinearised = form_observations(radars, plots, layout, options.sync, &estimate.sync,
                                            biases_of(x, layout), options.advise_buffer);
      if (!relinearised) return Result<Estimate>::failure(relinearised.error());
      std::vector<bool> used_now;
      for (const Observation& obs : *relinearised) {
        if (options.prune) used_now.push_back(kept.contains({obs.plot_index, obs.radar_b}));
      }
      auto step = solve_wls(*relinearised, used_now, layout, options.wls);
      if (!step) return Result<Estimate>::failure(step.error());
      if (step->chi_square_normalised >
          accepted_cost + kIteratedCostTolerance * std::max(1.0, accepted_cost)) {
        if (++halvings > kIteratedHalvings) {
          x = accepted_x;  // the last accepted point and its solve stand
          break;
        }
        last_step *= 0.5;
        x = accepted_x + last_step;
        continue;
      }
      halvings = 0;
      accepted_x = x;
      accepted_cost = step->chi_square_normalised;
      estimate.observations_total = static_cast<int>(relinearised->size());
      estimate.converged =
          step_is_negligible(step->x, step->covariance, options.iteration.step_tolerance_sigma);
      estimate.solution = bias_solution_of(*step);
      estimate.observations_used = step->observations;
      estimate.deg = deg_of(*relinearised, used_now, layout, options.deg_kind);
      last_step = step->x;
      bound_step(layout, options.iteration.max_step, &last_step);
      x += last_step;
    }
    put_angles_in_range(layout, &x);
    estimate.solution.x = x;
    phase_done(options, EstimatePhase::kIterate);
  }
  finish(radars, layout, options, &estimate);
  return estimate;
}

}  // namespace

Result<Estimate> estimate_biases(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                 const EstimatorOptions& options,
                                 std::span<const AdsbReport> adsb) {
  // The sensors: a radar with separate channels is two (channels.h).
  return estimate_sensors(channel_sensors(radars), plots, options, adsb);
}

const char* phase_name(EstimatePhase phase) {
  switch (phase) {
    case EstimatePhase::kSynchronise:
      return "synchronise";
    case EstimatePhase::kPrune:
      return "prune";
    case EstimatePhase::kSolve:
      return "solve";
    case EstimatePhase::kIterate:
      return "iterate";
    case EstimatePhase::kMlStart:
      return "ml_start";
    case EstimatePhase::kSegments:
      return "segments";
    case EstimatePhase::kLikelihood:
      return "likelihood";
    case EstimatePhase::kCovariance:
      return "covariance";
    case EstimatePhase::kAdsbCheck:
      return "adsb_check";
  }
  return "?";
}

}  // namespace radbias
