#include "radbias/ml_window.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "ml_segment.h"
#include "radbias/normal_equations.h"
#include "radbias/observability.h"
#include "radbias/plausibility.h"
#include "radbias/solver.h"

namespace radbias {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The largest shift (m) that the move d (compact, over a stored system's
// radars) makes of a plot at range_m on a trajectory of speed_mps: per
// radar, the range offset's, the range gain's, azimuth's and elevation's
// at that range, and the time offset's along the track, summed.
double plot_shift_m(const Eigen::VectorXd& d, const BiasLayout& layout, double range_m,
                    double speed_mps) {
  const int q = layout.per_radar();
  double largest = 0.0;
  for (int a = 0; a + q <= d.size(); a += q) {
    const Eigen::VectorXd move = d.segment(a, q).cwiseAbs();
    double shift = move(0) + range_m * (move(1) + move(2));
    if (layout.estimate_elevation) shift += range_m * move(3);
    if (layout.estimate_time) shift += speed_mps * move(layout.time_column());
    largest = std::max(largest, shift);
  }
  return largest;
}

}  // namespace

MlWindow::MlWindow(MlWindowOptions options) : options_(std::move(options)) {}

MlWindowAdd MlWindow::add(const RadarModel& radar, int radar_index, const Plot& plot) {
  if (plot.target_id == 0) return MlWindowAdd::kUnknownTarget;
  // A 2D radar's plot is placed by its Mode C height; one that its range
  // cannot reach has nothing to say about the trajectory.
  if (radar.is_2d() && !radar.position_ecef(plot.measurement).allFinite()) {
    return MlWindowAdd::kNoHeight;
  }
  const auto bucket = static_cast<std::int64_t>(std::floor(plot.time_s / options_.segment_s));
  Segment& segment = segments_[Key{bucket, plot.target_id}];
  segment.plots.push_back({radar_index, plot});
  segment.linearised = false;
  ++plots_held_;
  return MlWindowAdd::kHeld;
}

MlWindowAdsbAdd MlWindow::add_adsb(const AdsbMeasurement& measurement) {
  const auto bucket =
      static_cast<std::int64_t>(std::floor(measurement.time_s / options_.segment_s));
  Segment& segment = segments_[Key{bucket, measurement.target_id}];
  for (const AdsbMeasurement& held : segment.adsb) {
    if (held.time_s == measurement.time_s) return MlWindowAdsbAdd::kDuplicate;
  }
  segment.adsb.push_back(measurement);
  segment.linearised = false;
  ++adsb_held_;
  return MlWindowAdsbAdd::kHeld;
}

bool MlWindow::is_evicted(double time_s, double oldest_s) const {
  const double bucket = std::floor(time_s / options_.segment_s);
  return (bucket + 1.0) * options_.segment_s <= oldest_s;
}

std::int64_t MlWindow::evict_before(double oldest_s) {
  std::int64_t evicted = 0;
  for (auto it = segments_.begin(); it != segments_.end();) {
    const double end_s = static_cast<double>(it->first.first + 1) * options_.segment_s;
    if (end_s > oldest_s) break;  // keys are in bucket order
    evicted += static_cast<std::int64_t>(it->second.plots.size());
    adsb_held_ -= static_cast<std::int64_t>(it->second.adsb.size());
    it = segments_.erase(it);
  }
  plots_held_ -= evicted;
  adsb_left();
  return evicted;
}

std::int64_t MlWindow::evict_to(std::int64_t max_plots) {
  std::int64_t evicted = 0;
  while (!segments_.empty() && plots_held_ - evicted > max_plots) {
    evicted += static_cast<std::int64_t>(segments_.begin()->second.plots.size());
    adsb_held_ -= static_cast<std::int64_t>(segments_.begin()->second.adsb.size());
    segments_.erase(segments_.begin());
  }
  plots_held_ -= evicted;
  adsb_left();
  return evicted;
}

void MlWindow::adsb_left() {
  if (adsb_rejected_.empty()) return;
  std::set<std::uint32_t> held;
  for (const auto& [key, segment] : segments_) {
    if (!segment.adsb.empty() && adsb_rejected_.contains(key.second)) held.insert(key.second);
  }
  adsb_rejected_ = std::move(held);
}

std::vector<AdsbMeasurement> MlWindow::adsb() const {
  std::vector<AdsbMeasurement> all;
  all.reserve(static_cast<std::size_t>(adsb_held_));
  for (const auto& [key, segment] : segments_) {
    all.insert(all.end(), segment.adsb.begin(), segment.adsb.end());
  }
  return all;
}

std::vector<std::uint32_t> MlWindow::adsb_rejected() const {
  return {adsb_rejected_.begin(), adsb_rejected_.end()};
}

void MlWindow::set_adsb_rejected(const std::vector<std::uint32_t>& addresses) {
  adsb_rejected_ = std::set<std::uint32_t>(addresses.begin(), addresses.end());
  adsb_left();
  reset_linearisations();
}

std::int64_t MlWindow::drop_radar(int radar_index) {
  std::int64_t dropped = 0;
  for (auto it = segments_.begin(); it != segments_.end();) {
    std::vector<IndexedPlot>& plots = it->second.plots;
    const std::size_t before = plots.size();
    std::erase_if(plots,
                  [radar_index](const IndexedPlot& p) { return p.radar_index == radar_index; });
    if (plots.size() != before) {
      dropped += static_cast<std::int64_t>(before - plots.size());
      it->second.linearised = false;
    }
    it = plots.empty() && it->second.adsb.empty() ? segments_.erase(it) : std::next(it);
  }
  plots_held_ -= dropped;
  return dropped;
}

void MlWindow::reset_linearisations() {
  for (auto& [key, segment] : segments_) segment.linearised = false;
}

std::vector<std::vector<int>> MlWindow::pair_counts(int radar_count) const {
  std::vector<std::vector<int>> count(radar_count, std::vector<int>(radar_count, 0));
  std::vector<int> per_radar(radar_count, 0);
  std::vector<int> present;  // the radars of one segment: a few of many
  for (const auto& [key, segment] : segments_) {
    present.clear();
    for (const IndexedPlot& p : segment.plots) {
      if (p.radar_index >= radar_count) continue;
      if (per_radar[p.radar_index]++ == 0) present.push_back(p.radar_index);
    }
    for (const int i : present) {
      for (const int j : present) {
        if (j != i) count[i][j] += per_radar[i];
      }
    }
    for (const int i : present) per_radar[i] = 0;
  }
  return count;
}

std::vector<int> MlWindow::plots_held_by_radar(int radar_count) const {
  std::vector<int> count(radar_count, 0);
  for (const auto& [key, segment] : segments_) {
    for (const IndexedPlot& p : segment.plots) {
      if (p.radar_index < radar_count) ++count[p.radar_index];
    }
  }
  return count;
}

std::vector<IndexedPlot> MlWindow::plots() const {
  std::vector<IndexedPlot> all;
  all.reserve(static_cast<std::size_t>(plots_held_));
  for (const auto& [key, segment] : segments_) {
    all.insert(all.end(), segment.plots.begin(), segment.plots.end());
  }
  return all;
}

std::vector<IndexedPlot> MlWindow::plots_of(const Segment& segment,
                                            const std::vector<bool>& in) const {
  std::vector<IndexedPlot> plots;
  plots.reserve(segment.plots.size());
  for (const IndexedPlot& p : segment.plots) {
    if (p.radar_index < static_cast<int>(in.size()) && in[p.radar_index]) plots.push_back(p);
  }
  return plots;
}

std::vector<AdsbMeasurement> MlWindow::adsb_of(const Segment& segment) const {
  if (segment.adsb.empty() || adsb_rejected_.contains(segment.adsb.front().target_id)) return {};
  return segment.adsb;
}

bool MlWindow::references_adsb(const std::vector<RadarModel>& radars,
                               const std::vector<bool>& in) const {
  for (const auto& [key, segment] : segments_) {
    const std::vector<AdsbMeasurement> adsb = adsb_of(segment);
    if (adsb.empty() || segment.plots.empty()) continue;
    const std::vector<IndexedPlot> plots = plots_of(segment, in);
    for (const ml::Segment& part : ml::make_segments(radars, plots, options_.ml, adsb,
                                                     ml::PlacementCheck::kCheckedByCaller)) {
      if (!part.adsb.empty()) return true;
    }
  }
  return false;
}

void MlWindow::linearise(const std::vector<RadarModel>& radars, const std::vector<bool>& in,
                         const BiasLayout& layout, const Eigen::VectorXd& x,
                         Segment* segment) const {
  const std::vector<IndexedPlot> plots = plots_of(*segment, in);
  const std::vector<AdsbMeasurement> adsb = adsb_of(*segment);
  segment->systems.clear();
  segment->undetermined = 0;
  // add() held only plots that can be placed.
  for (ml::Segment& part :
       ml::make_segments(radars, plots, options_.ml, adsb, ml::PlacementCheck::kCheckedByCaller)) {
    ml::SegmentSystem system;
    if (!ml::fit_trajectory(radars, layout, x, &part) ||
        !ml::linearise(radars, layout, x, &part, &system, true)) {
      ++segment->undetermined;
      continue;
    }
    Linearised stored;
    stored.radars = part.radars;
    stored.information = std::move(system.information);
    stored.score = std::move(system.score);
    stored.x_lin = ml::gather(x, layout, part.radars);
    stored.chi_square = system.chi_square - system.nuisance_reduction;
    stored.plots = system.plots;
    stored.adsb = system.adsb;
    stored.altitude = part.altitude_offset;
    stored.nuisance = part.nuisance_count() - (part.altitude_offset ? 1 : 0);
    stored.max_range_m = system.max_range_m;
    stored.max_speed_mps = system.max_speed_mps;
    segment->systems.push_back(std::move(stored));
  }
  segment->consistency.clear();
  if (!adsb.empty()) {
    segment->consistency = radbias::adsb_consistency(radars, plots, layout, x, options_.ml, adsb);
  }
  segment->linearised = true;
}

Result<MlWindowSolution> MlWindow::solve(const std::vector<RadarModel>& radars,
                                         const std::vector<bool>& in, bool estimate_elevation,
                                         bool estimate_time, const Eigen::VectorXd& x_start) {
  using R = Result<MlWindowSolution>;
  const int n = static_cast<int>(radars.size());
  const int first_in = static_cast<int>(std::find(in.begin(), in.end(), true) - in.begin());
  if (static_cast<int>(in.size()) != n)
    return R::failure("the solved set does not match the radars");
  // ADS-B is absolute: no time offset is held (as offline).
  const bool absolute = estimate_time && references_adsb(radars, in);
  const BiasLayout layout{n, estimate_elevation, estimate_time,
                          absolute ? -1 : std::min(first_in, n - 1)};
  const int q = layout.per_radar();
  const int p = layout.size();
  if (in != linearised_for_ || absolute != linearised_absolute_) {
    reset_linearisations();
    linearised_for_ = in;
    linearised_absolute_ = absolute;
  }
  std::vector<int> rows;  // full-layout rows of the solved radars
  for (int i = 0; i < n; ++i) {
    for (int c = 0; in[i] && c < q; ++c) rows.push_back(layout.offset(i) + c);
  }
  if (rows.size() < 2 * static_cast<std::size_t>(q))
    return R::failure("fewer than two radars to solve");
  const int m = static_cast<int>(rows.size());

  Eigen::VectorXd x = Eigen::VectorXd::Zero(p);
  for (const int row : rows) {
    if (row < x_start.size() && std::isfinite(x_start(row))) x(row) = x_start(row);
  }
  put_angles_in_range(layout, &x);
  Eigen::VectorXd sd = Eigen::VectorXd::Constant(p, std::numeric_limits<double>::infinity());
  MlWindowSolution solution;
  Eigen::MatrixXd information;
  Eigen::VectorXd score;
  Eigen::MatrixXd inverse;
  double chi_square = 0.0;
  int plots = 0;
  int adsb = 0;
  int nuisance = 0;
  int segments = 0;
  int undetermined = 0;
  // The segments whose stored linearisation the estimate at `at` has left
  // (or that changed since they were linearised).
  auto stale_at = [&](const Eigen::VectorXd& at) {
    std::vector<Segment*> due;
    for (auto& [key, segment] : segments_) {
      bool stale = !segment.linearised;
      for (std::size_t s = 0; !stale && s < segment.systems.size(); ++s) {
        const Linearised& stored = segment.systems[s];
        const Eigen::VectorXd d = ml::gather(at, layout, stored.radars) - stored.x_lin;
        const Eigen::VectorXd band = ml::gather(sd, layout, stored.radars);
        stale = (d.cwiseAbs().array() > options_.relinearise_sigma * band.array()).any() &&
                plot_shift_m(d, layout, stored.max_range_m, stored.max_speed_mps) >
                    options_.relinearise_shift_m;
      }
      if (stale) due.push_back(&segment);
    }
    return due;
  };
  auto linearise_at = [&](const std::vector<Segment*>& due, const Eigen::VectorXd& at) {
    ml::parallel_for(static_cast<int>(due.size()), options_.ml.threads,
                     [&](int k) { linearise(radars, in, layout, at, due[k]); });
    solution.linearised += static_cast<int>(due.size());
  };
  // Every segment's quadratic model at `at`: score r_c - S_c (at - x_lin),
  // and the profile chi-square the models predict there. A target's
  // altitude offset is eliminated from the sum of its systems (the models
  // are evaluated at offset zero, their linearisation point; the profile
  // does not depend on where in the offset they are evaluated).
  struct OffsetTerms {
    std::vector<int> radars;  // of the target's systems, ascending
    Eigen::VectorXd cross;    // with the biases, full layout
    double information = 0.0;
    double score = 0.0;
  };
  std::map<std::uint32_t, OffsetTerms> offset_terms;
  auto assemble = [&](const Eigen::VectorXd& at) {
    information = Eigen::MatrixXd::Zero(p, p);
    score = Eigen::VectorXd::Zero(p);
    chi_square = 0.0;
    plots = adsb = nuisance = segments = undetermined = 0;
    offset_terms.clear();
    for (const auto& [key, segment] : segments_) {
      undetermined += segment.undetermined;
      for (const Linearised& stored : segment.systems) {
        const auto k = static_cast<int>(stored.x_lin.size());
        Eigen::VectorXd d = Eigen::VectorXd::Zero(stored.score.size());
        d.head(k) = ml::gather(at, layout, stored.radars) - stored.x_lin;
        const Eigen::VectorXd at_score = stored.score - stored.information * d;
        ml::SegmentSystem at_x;
        at_x.information = stored.information.topLeftCorner(k, k);
        at_x.score = at_score.head(k);
        ml::scatter_add(at_x, stored.radars, layout, &information, &score);
        chi_square += stored.chi_square - 2.0 * stored.score.dot(d) + d.dot(stored.information * d);
        plots += stored.plots;
        adsb += stored.adsb;
        nuisance += stored.nuisance;
        ++segments;
        if (!stored.altitude) continue;
        OffsetTerms& terms = offset_terms[key.second];
        if (terms.cross.size() == 0) terms.cross = Eigen::VectorXd::Zero(p);
        for (std::size_t a = 0; a < stored.radars.size(); ++a) {
          terms.radars.push_back(stored.radars[a]);
          terms.cross.segment(layout.offset(stored.radars[a]), q) +=
              stored.information.block(q * static_cast<int>(a), k, q, 1);
        }
        terms.information += stored.information(k, k);
        terms.score += at_score(k);
      }
    }
    for (auto& [target, terms] : offset_terms) {
      std::sort(terms.radars.begin(), terms.radars.end());
      terms.radars.erase(std::unique(terms.radars.begin(), terms.radars.end()), terms.radars.end());
      if (!(terms.information > 0.0)) continue;
      const Eigen::VectorXd c = ml::gather(terms.cross, layout, terms.radars);
      for (std::size_t a = 0; a < terms.radars.size(); ++a) {
        const int ra = layout.offset(terms.radars[a]);
        const Eigen::VectorXd ca = c.segment(q * static_cast<int>(a), q);
        score.segment(ra, q) -= ca * (terms.score / terms.information);
        for (std::size_t b = 0; b < terms.radars.size(); ++b) {
          information.block(ra, layout.offset(terms.radars[b]), q, q) -=
              ca * c.segment(q * static_cast<int>(b), q).transpose() / terms.information;
        }
      }
      chi_square -= terms.score * terms.score / terms.information;
      ++nuisance;
    }
  };
  // The compact system of the solved radars; the held time offset's row is
  // zero (rows[] keeps the full layout's order, so the compact layout of the
  // solved radars has it at the same place in their blocks).
  const BiasLayout compact{m / q, estimate_elevation, estimate_time, absolute ? -1 : 0};
  auto step_from = [&](double lambda) -> Result<ml::DampedStep> {
    Eigen::MatrixXd s_in(m, m);
    Eigen::VectorXd r_in(m);
    for (int a = 0; a < m; ++a) {
      for (int b = 0; b < m; ++b)
        s_in(a, b) = 0.5 * (information(rows[a], rows[b]) + information(rows[b], rows[a]));
      r_in(a) = score(rows[a]);
    }
    fix_time_gauge(compact, &s_in);
    return ml::damped_step(s_in, r_in, lambda, compact, options_.ml.max_step);
  };
  auto full = [&](const Eigen::VectorXd& compact_x) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(p);
    for (int a = 0; a < m; ++a) v(rows[a]) = compact_x(a);
    return v;
  };

  linearise_at(stale_at(x), x);
  assemble(x);
  if (segments == 0)
    return R::failure("no target is seen by two radars long enough to fit its trajectory");
  ml::Damping damping;
  const int max_steps = std::max(1, options_.ml.max_iterations);
  for (solution.iterations = 0; solution.iterations < max_steps;) {
    auto step = step_from(damping.lambda);
    if (!step) return R::failure(step.error());
    inverse = step->inverse;
    clear_time_gauge(compact, &inverse);
    for (int a = 0; a < m; ++a) sd(rows[a]) = std::sqrt(std::max(0.0, inverse(a, a)));
    if (solution.iterations == 0 && options_.require_well_conditioned_start) {
      // Information too weak to place some radar well inside the box: a
      // step from here could go anywhere; the caller waits for more plots.
      const EstimatedComponents estimated{estimate_elevation, estimate_time};
      for (int i = 0; i < n && solution.well_conditioned; ++i) {
        solution.well_conditioned =
            !in[i] || implausible_component(layout.bias(sd, i), options_.ml.max_step, estimated,
                                            kWellConditionedFraction)
                          .empty();
      }
      if (!solution.well_conditioned) break;
    }
    ++solution.iterations;
    const Eigen::VectorXd trial_x = x + full(step->x);
    const std::vector<Segment*> due = stale_at(trial_x);
    if (due.empty()) {
      // Every stored model holds at the trial point, and the step lowers
      // them (any damped or shortened step lowers a convex quadratic).
      // Their sum is quadratic in x (the offsets' elimination too): its
      // score and chi-square move with the step, its information does not,
      // so the window's segments need not be summed again.
      const Eigen::VectorXd moved_by = trial_x - x;
      const Eigen::VectorXd change = information * moved_by;
      chi_square += -2.0 * score.dot(moved_by) + moved_by.dot(change);
      score -= change;
      x = trial_x;
      if (step->full_gauss_newton) {
        solution.converged = true;  // the models' optimum
        break;
      }
      damping.accepted();
      continue;
    }
    const double cost = chi_square;
    linearise_at(due, trial_x);
    assemble(trial_x);
    if (ml::lowers_cost(chi_square, cost)) {
      x = trial_x;
      damping.accepted();
      continue;
    }
    // Rejected. The due segments' models at x, stale, may be what made the
    // trial look worse: a stale model's chi-square is off by its own error,
    // which the cost test can see (a few hundredths in 2e4 on a window's
    // time offsets, measured), and a step compared against it can be
    // rejected at every lambda. They are linearised at x instead, so that
    // the next trial compares like with like.
    linearise_at(due, x);
    assemble(x);
    if (!damping.rejected()) break;
  }
  put_angles_in_range(layout, &x);

  solution.x = x;
  solution.information = information;
  solution.solved = in;
  solution.chi_square = chi_square;
  const int dof = 3 * (plots + adsb) - (m - (estimate_time && !absolute ? 1 : 0)) - nuisance;
  solution.chi_square_normalised = dof > 0 ? chi_square / dof : 0.0;
  solution.covariance = Eigen::MatrixXd::Zero(p, p);
  const double scale = std::max(1.0, solution.chi_square_normalised);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) solution.covariance(rows[a], rows[b]) = scale * inverse(a, b);
  }
  solution.segments = segments;
  solution.segments_undetermined = undetermined;
  solution.plots_used = plots;
  solution.adsb_used = adsb;
  solution.absolute = absolute;
  solution.plots_used_by_radar.assign(n, 0);
  solution.observations_used_by_radar.assign(n, 0);
  solution.newest_used_time_s.assign(n, kNaN);
  for (const auto& [key, segment] : segments_) {
    if (segment.systems.empty()) continue;
    std::vector<int> count(n, 0);
    int present = 0;
    for (const IndexedPlot& p : segment.plots) {
      if (!in[p.radar_index]) continue;
      present += count[p.radar_index] == 0 ? 1 : 0;
      ++count[p.radar_index];
      double& newest = solution.newest_used_time_s[p.radar_index];
      newest = std::isnan(newest) ? p.plot.time_s : std::max(newest, p.plot.time_s);
    }
    int total = 0;
    for (int i = 0; i < n; ++i) total += count[i];
    for (int i = 0; i < n; ++i) {
      if (count[i] == 0) continue;
      solution.plots_used_by_radar[i] += count[i];
      // Its plots with each other radar, and theirs with it.
      solution.observations_used_by_radar[i] += count[i] * (present - 1) + (total - count[i]);
      solution.observations_used += count[i] * (present - 1);
    }
  }
  return solution;
}

std::vector<AdsbConsistency> MlWindow::adsb_consistency() const {
  std::vector<AdsbConsistency> held;
  for (const auto& [key, segment] : segments_) {
    if (!segment.linearised || adsb_rejected_.contains(key.second)) continue;
    held.insert(held.end(), segment.consistency.begin(), segment.consistency.end());
  }
  return ml::sum_by_address(held);
}

WindowSolve MlWindow::solve_window(const std::vector<RadarModel>& radars,
                                   const std::vector<bool>& in, const EstimatorOptions& options,
                                   const Eigen::VectorXd& x_start) {
  const int n = static_cast<int>(radars.size());
  WindowSolve out;
  out.radars.resize(n);
  if (std::count(in.begin(), in.end(), true) < 2) {
    out.message = "no two radars have common plots yet";
    return out;
  }
  auto solution = solve(radars, in, options.estimate_elevation, options.estimate_time, x_start);
  // An aircraft whose ADS-B the radars contradict is left out, the worst
  // first, until every one used agrees (estimator.cpp's rule, on the window).
  while (solution && solution->converged && solution->well_conditioned && solution->adsb_used > 0) {
    const std::vector<AdsbConsistency> consistency = adsb_consistency();
    const auto worst = std::max_element(
        consistency.begin(), consistency.end(),
        [](const AdsbConsistency& a, const AdsbConsistency& b) { return a.z() < b.z(); });
    if (worst == consistency.end() || !(worst->z() > options.adsb.reject_z)) break;
    adsb_rejected_.insert(worst->address);
    for (auto& [key, segment] : segments_) {
      if (key.second == worst->address) segment.linearised = false;
    }
    solution = solve(radars, in, options.estimate_elevation, options.estimate_time, x_start);
  }
  out.adsb_rejected = adsb_rejected();
  if (!solution) {
    out.rejection = SolveRejection::kFailed;
    out.rejection_detail = solution.error();
    return out;
  }
  if (!solution->well_conditioned) {
    out.rejection = SolveRejection::kIllConditioned;
    out.rejection_detail =
        "the plots held do not yet place every solved radar's biases within a tenth of the "
        "plausibility limits";
    return out;
  }
  if (!solution->converged) {
    out.rejection = SolveRejection::kNotConverged;
    out.rejection_detail = "no convergence in " + std::to_string(solution->iterations) + " steps";
    return out;
  }
  const BiasLayout layout{n, options.estimate_elevation, options.estimate_time, 0};
  const int q = layout.per_radar();
  std::vector<int> rows;
  for (int i = 0; i < n; ++i) {
    for (int c = 0; in[i] && c < q; ++c) rows.push_back(layout.offset(i) + c);
  }
  const int m = static_cast<int>(rows.size());
  Eigen::MatrixXd information(m, m);
  for (int a = 0; a < m; ++a) {
    for (int b = 0; b < m; ++b) information(a, b) = solution->information(rows[a], rows[b]);
  }
  // The first solved radar's time offset is held (unless ADS-B made them
  // absolute): Deg of the rest.
  fix_time_gauge(BiasLayout{m / q, layout.estimate_elevation, layout.estimate_time,
                            solution->absolute ? -1 : 0},
                 &information);
  out.deg = observability(information, options.deg_kind);
  out.covariance_kind = CovarianceKind::kInverseFisher;
  out.clusters = solution->segments;
  out.observations_used = solution->observations_used;
  out.adsb_used = solution->adsb_used;
  out.time_absolute = solution->absolute;
  // The window held the first solved radar's offset, unless ADS-B held none.
  if (!solution->absolute) {
    refer_time_offsets_to_mean(layout, &solution->x, &solution->covariance, in);
  }
  const Eigen::VectorXd& x = solution->x;
  const Eigen::VectorXd sd = solution->covariance.diagonal().cwiseMax(0.0).cwiseSqrt();
  for (int i = 0; i < n; ++i) {
    if (!in[i]) continue;
    WindowRadarSolve& radar = out.radars[i];
    radar.has_solution = true;
    radar.bias = layout.bias(x, i);
    radar.std = layout.bias(sd, i);
    radar.observations_used = solution->observations_used_by_radar[i];
    radar.newest_observation_time_s = solution->newest_used_time_s[i];
  }
  return out;
}

}  // namespace radbias
