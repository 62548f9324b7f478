#include "radbias/ml_estimator.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <map>
#include <thread>

#include "banded_cholesky.h"
#include "ml_segment.h"
#include "radbias/geodesy.h"
#include "radbias/normal_equations.h"
#include "radbias/solver.h"

namespace radbias {
namespace ml {
namespace {

// Fewer plots per spline coefficient than this and a segment's spline gets
// fewer intervals than the knot spacing asks for.
constexpr int kMinPlotsPerBasis = 2;

// A segment that one radar sees needs this many ADS-B measurements to
// carry bias information worth its spline.
constexpr std::size_t kMinAdsbPerSegment = 4;

// Below this many segments per thread, threads cost more than they save.
constexpr int kMinSegmentsPerThread = 16;

using RowMajorMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

bool positive_definite(const Eigen::LDLT<Eigen::MatrixXd>& ldlt) {
  return ldlt.info() == Eigen::Success && (ldlt.vectorD().array() > 0.0).all();
}

}  // namespace

std::vector<Segment> make_segments(const std::vector<RadarModel>& radars,
                                   const std::vector<IndexedPlot>& plots, const MlOptions& options,
                                   std::span<const AdsbMeasurement> adsb,
                                   PlacementCheck placement) {
  std::map<std::uint32_t, std::vector<const AdsbMeasurement*>> adsb_of;
  for (const AdsbMeasurement& m : adsb) adsb_of[m.target_id].push_back(&m);
  for (auto& [target, measurements] : adsb_of) {
    std::stable_sort(
        measurements.begin(), measurements.end(),
        [](const AdsbMeasurement* a, const AdsbMeasurement* b) { return a->time_s < b->time_s; });
  }
  std::map<std::uint32_t, std::vector<const IndexedPlot*>> by_target;
  for (const IndexedPlot& p : plots) {
    // A 2D radar's plot is placed by its Mode C height; one without a
    // height it can reach has nothing to say about the trajectory.
    const RadarModel& radar = radars[p.radar_index];
    if (placement == PlacementCheck::kCheck && radar.is_2d() &&
        !radar.position_ecef(p.plot.measurement).allFinite()) {
      continue;
    }
    if (p.plot.target_id != 0) by_target[p.plot.target_id].push_back(&p);
  }
  std::vector<Segment> segments;
  const double max_gap_s = options.max_gap_knots * options.knot_spacing_s;
  auto close_segment = [&](std::vector<const IndexedPlot*>&& run) {
    Segment segment;
    for (const IndexedPlot* p : run) segment.radars.push_back(p->radar_index);
    std::sort(segment.radars.begin(), segment.radars.end());
    segment.radars.erase(std::unique(segment.radars.begin(), segment.radars.end()),
                         segment.radars.end());
    const int max_intervals = static_cast<int>(run.size()) / kMinPlotsPerBasis - 3;
    if (const auto it = adsb_of.find(run.front()->plot.target_id); it != adsb_of.end()) {
      const double first_s = run.front()->plot.time_s;
      const double last_s = run.back()->plot.time_s;
      for (const AdsbMeasurement* m : it->second) {
        if (m->time_s >= first_s && m->time_s <= last_s) segment.adsb.push_back(m);
      }
    }
    const bool referenced = segment.adsb.size() >= kMinAdsbPerSegment;
    if ((segment.radars.size() < 2 && !referenced) || max_intervals < 1) {
      return;  // no bias information
    }
    segment.spline = CubicBSpline(run.front()->plot.time_s, run.back()->plot.time_s,
                                  options.knot_spacing_s, max_intervals);
    segment.altitude_offset = std::any_of(run.begin(), run.end(), [&](const IndexedPlot* p) {
      return radars[p->radar_index].is_2d();
    });
    segment.plots = std::move(run);
    segments.push_back(std::move(segment));
  };
  for (auto& [target, target_plots] : by_target) {
    std::stable_sort(
        target_plots.begin(), target_plots.end(),
        [](const IndexedPlot* a, const IndexedPlot* b) { return a->plot.time_s < b->plot.time_s; });
    std::vector<const IndexedPlot*> run;
    for (const IndexedPlot* p : target_plots) {
      if (!run.empty() && p->plot.time_s - run.back()->plot.time_s > max_gap_s) {
        close_segment(std::move(run));
        run.clear();
      }
      run.push_back(p);
    }
    close_segment(std::move(run));
  }
  return segments;
}

bool fit_trajectory(const std::vector<RadarModel>& radars, const BiasLayout& layout,
                    const Eigen::VectorXd& x, Segment* segment, FitSources sources,
                    Eigen::MatrixXd* normal_out) {
  const int n = 3 * segment->spline.basis_count();
  SplineCholesky normal;
  normal.reset(n);
  Eigen::VectorXd rhs = Eigen::VectorXd::Zero(n);
  auto add = [&](int first, const std::array<double, 4>& w, const Eigen::Matrix3d& weight,
                 const Eigen::Vector3d& position) {
    const Eigen::Vector3d weighted = weight * position;
    for (int a = 0; a < 4; ++a) {
      rhs.segment<3>(3 * (first + a)) += w[a] * weighted;
      for (int b = 0; b <= a; ++b) {
        normal.add_block(3 * (first + a), 3 * (first + b), w[a] * w[b], weight);
      }
    }
  };
  if (sources != FitSources::kAdsbOnly) {
    for (const IndexedPlot* p : segment->plots) {
      const RadarModel& radar = radars[p->radar_index];
      const RadarBias bias = layout.bias(x, p->radar_index);
      const Polar corrected = remove_bias(p->plot.measurement, bias);
      // position_covariance's J Sigma J^T, from the one placement (a 2D
      // plot's is an iteration on the height).
      Eigen::Matrix3d j;
      const Eigen::Vector3d position = radar.position_ecef(corrected, &j);
      const Eigen::Matrix3d weight =
          (j * radar.noise_covariance() * j.transpose()).eval().inverse();
      std::array<double, 4> w{};
      std::array<double, 4> dw{};
      const int first = layout.estimate_time
                            ? segment->spline.evaluate(correct_time(p->plot.time_s, bias), &w, &dw)
                            : segment->spline.evaluate(p->plot.time_s, &w);
      add(first, w, weight, position);
    }
  }
  if (sources != FitSources::kPlotsOnly) {
    for (const AdsbMeasurement* m : segment->adsb) {
      std::array<double, 4> w{};
      const int first = segment->spline.evaluate(m->time_s, &w);
      add(first, w, m->weight, m->position_ecef_m);
    }
  }
  if (normal_out != nullptr) {
    normal_out->setZero(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = std::max(0, i - SplineCholesky::kBandwidth); j <= i; ++j) {
        (*normal_out)(i, j) = (*normal_out)(j, i) = normal.at(i, j);
      }
    }
  }
  if (!normal.factorise()) return false;
  normal.solve_lower(rhs);
  normal.solve_upper(rhs);
  segment->coefficients = Eigen::VectorXd::Zero(segment->nuisance_count());
  segment->coefficients.head(n) = rhs;  // the altitude offset starts at 0
  return true;
}

PlotResidual plot_residual(const RadarModel& radar, const BiasLayout& layout, const RadarBias& bias,
                           const Segment& segment, const IndexedPlot& plot) {
  const int q = layout.per_radar();
  PlotResidual residual;
  std::array<double, 4> dw{};
  // The plot shows the trajectory at its true time: reported less dt.
  residual.first =
      layout.estimate_time
          ? segment.spline.evaluate(correct_time(plot.plot.time_s, bias), &residual.w, &dw)
          : segment.spline.evaluate(plot.plot.time_s, &residual.w);
  Eigen::Vector3d s = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  for (int a = 0; a < 4; ++a) {
    s += residual.w[a] * segment.coefficients.segment<3>(3 * (residual.first + a));
    velocity += dw[a] * segment.coefficients.segment<3>(3 * (residual.first + a));
  }
  // radar.measure(s); a 2D radar's with the ellipsoid normal at s (below).
  const Eigen::Vector3d enu = radar.frame().enu_from_ecef(s);
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  Polar truth = enu_to_polar(enu);
  if (radar.is_2d()) truth.altitude_m = ellipsoid_height_m(s, &up);
  const Polar predicted = apply_bias(truth, bias);
  const Polar& m = plot.plot.measurement;
  // A 2D radar's middle component is the height: reported minus
  // ellipsoidal minus the segment's altitude offset.
  const double middle = radar.is_2d() ? m.altitude_m - predicted.altitude_m -
                                            segment.coefficients(3 * segment.spline.basis_count())
                                      : m.elevation_rad - predicted.elevation_rad;
  residual.v = Eigen::Vector3d(m.range_m - predicted.range_m, middle,
                               wrap_difference(m.azimuth_rad - predicted.azimuth_rad));
  // d(predicted)/d(position): the inverse measurement Jacobian, the range
  // row scaled by the range gain: the gradient of (r, e, a), or of a 2D
  // radar's (r, h, a), at s. Range and azimuth from the ENU components
  // alone (no angles), rotated to ECEF; the elevation likewise; the height's
  // is the ellipsoid normal at s (the gradient of the geodetic height), so
  // that a 2D plot needs no placement at its height here.
  const double e = enu.x();
  const double n = enu.y();
  const double u = enu.z();
  const double h2 = e * e + n * n;
  if (h2 > 0.0) {
    const double h = std::sqrt(h2);
    const double r2 = h2 + u * u;
    const double r = std::sqrt(r2);
    Eigen::Matrix3d d_polar;                           // rows r, e, a; columns E, N, U
    d_polar << e / r, n / r, u / r,                    //
        -u * e / (r2 * h), -u * n / (r2 * h), h / r2,  //
        n / h2, -e / h2, 0.0;
    residual.d_position = d_polar * radar.frame().enu_to_ecef().transpose();
    if (radar.is_2d()) residual.d_position.row(1) = up.transpose();
  } else {
    Eigen::Matrix3d j;
    radar.position_ecef(truth, &j);
    residual.d_position = j.inverse();
  }
  residual.d_position.row(0) *= 1.0 + bias.range_gain;
  residual.d_bias.resize(3, q);
  residual.d_bias.leftCols(std::min(q, 4)) = radar.bias_jacobian(truth).leftCols(std::min(q, 4));
  if (layout.estimate_time) {
    // A later true time moves the predicted measurement along the
    // trajectory: d(predicted)/d(dt) = -d(predicted)/d(position) v. The
    // held radar's column stays zero (BiasLayout).
    residual.d_bias.col(layout.time_column()) =
        plot.radar_index == layout.time_gauge ? Eigen::Vector3d::Zero()
                                              : Eigen::Vector3d(-(residual.d_position * velocity));
    residual.velocity = velocity;
  }
  return residual;
}

bool linearise(const std::vector<RadarModel>& radars, const BiasLayout& layout,
               const Eigen::VectorXd& x, Segment* segment, SegmentSystem* system,
               bool keep_altitude_offset) {
  const int q = layout.per_radar();
  const int k = static_cast<int>(segment->radars.size());
  const int p = q * k;
  // The compact block of each radar index of the segment.
  auto local = [&](int radar_index) {
    return q * static_cast<int>(
                   std::lower_bound(segment->radars.begin(), segment->radars.end(), radar_index) -
                   segment->radars.begin());
  };
  // The nuisance's normal equations [N_ss n_so; n_so^T n_oo] (spline
  // coefficients s, the altitude offset o if there is one), their cross
  // terms with the biases [N_sx; n_ox] and right-hand side [b_s; b_o].
  // N_ss is a band matrix (banded_cholesky.h), kept as such.
  const int ns = 3 * segment->spline.basis_count();
  const bool offset = segment->altitude_offset;
  SplineCholesky nss;
  nss.reset(ns);
  // Row-major: the band solves below update whole rows (banded_cholesky.h).
  RowMajorMatrix nsx = RowMajorMatrix::Zero(ns, p);
  Eigen::VectorXd bs = Eigen::VectorXd::Zero(ns);
  Eigen::VectorXd nso = Eigen::VectorXd::Zero(offset ? ns : 0);
  Eigen::RowVectorXd nox = Eigen::RowVectorXd::Zero(p);
  double noo = 0.0;
  double bo = 0.0;
  system->information = Eigen::MatrixXd::Zero(p, p);
  system->score = Eigen::VectorXd::Zero(p);
  system->chi_square = 0.0;
  system->plots = 0;
  system->max_range_m = 0.0;
  system->max_speed_mps = 0.0;
  for (const IndexedPlot* plot : segment->plots) {
    const int i = plot->radar_index;
    const int oi = local(i);
    const RadarModel& radar = radars[i];
    const PlotResidual residual = plot_residual(radar, layout, layout.bias(x, i), *segment, *plot);
    const int first = residual.first;
    const std::array<double, 4>& w = residual.w;
    const Eigen::Vector3d& v = residual.v;
    const Eigen::Matrix3d& d = residual.d_position;
    const auto& g = residual.d_bias;
    const Eigen::Vector3d weight = radar.noise_covariance().diagonal().cwiseInverse();
    const Eigen::Matrix3d dtw = d.transpose() * weight.asDiagonal();
    const Eigen::Matrix3d dtwd = dtw * d;
    const PlotResidual::BiasJacobian dtwg = dtw * g;
    const Eigen::Vector3d dtwv = dtw * v;
    for (int a = 0; a < 4; ++a) {
      const int ra = 3 * (first + a);
      for (int b = 0; b <= a; ++b) nss.add_block(ra, 3 * (first + b), w[a] * w[b], dtwd);
      nsx.block(ra, oi, 3, q) += w[a] * dtwg;
      bs.segment<3>(ra) += w[a] * dtwv;
    }
    if (radar.is_2d()) {
      // The predicted height moves by 1 m per metre of offset: the
      // offset's column of d(predicted)/d(nuisance) is e_h.
      const double w_h = weight(1);
      for (int a = 0; a < 4; ++a) nso.segment<3>(3 * (first + a)) += w[a] * dtw.col(1);
      noo += w_h;
      nox.segment(oi, q) += w_h * g.row(1);
      bo += w_h * v(1);
    }
    const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, PlotResidual::kMaxBiasColumns, 3> gtw =
        g.transpose() * weight.asDiagonal();
    system->information.block(oi, oi, q, q) += gtw * g;
    system->score.segment(oi, q) += gtw * v;
    system->chi_square += v.dot(weight.asDiagonal() * v);
    ++system->plots;
    system->max_range_m = std::max(system->max_range_m, plot->plot.measurement.range_m);
    system->max_speed_mps = std::max(system->max_speed_mps, residual.velocity.norm());
  }
  // ADS-B: the trajectory itself, measured without bias; residual m - s(t).
  system->adsb = 0;
  for (const AdsbMeasurement* m : segment->adsb) {
    std::array<double, 4> w{};
    const int first = segment->spline.evaluate(m->time_s, &w);
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    for (int a = 0; a < 4; ++a) s += w[a] * segment->coefficients.segment<3>(3 * (first + a));
    const Eigen::Vector3d v = m->position_ecef_m - s;
    const Eigen::Vector3d wv = m->weight * v;
    for (int a = 0; a < 4; ++a) {
      const int ra = 3 * (first + a);
      for (int b = 0; b <= a; ++b) nss.add_block(ra, 3 * (first + b), w[a] * w[b], m->weight);
      bs.segment<3>(ra) += w[a] * wv;
    }
    system->chi_square += v.dot(wv);
    ++system->adsb;
  }
  // N_ss = L L^T. With W = L^-1 N_sx and u = L^-1 b_s, eliminating the
  // spline takes N_sx^T N_ss^-1 N_sx = W^T W off the information, W^T u off
  // the score and gives b_s^T N_ss^-1 b_s = u^T u; the back-substitution
  // terms are L^-T W and L^-T u.
  if (!nss.factorise()) return false;
  nss.solve_lower(bs);               // u
  if (offset) nss.solve_lower(nso);  // l = L^-1 n_so
  // The offset's pivot in the Cholesky factor of the whole nuisance block:
  // positive if and only if that block is positive definite.
  const double offset_pivot = offset ? noo - nso.squaredNorm() : 1.0;
  if (!(offset_pivot > 0.0)) return false;
  if (keep_altitude_offset && offset) {
    // The offset joins the biases as one more parameter, and only the
    // spline is eliminated: W = L^-1 [N_sx n_so].
    RowMajorMatrix cross(ns, p + 1);
    cross.leftCols(p) = nsx;
    nss.solve_lower(cross.leftCols(p));
    cross.col(p) = nso;
    Eigen::MatrixXd kept(p + 1, p + 1);
    kept.topLeftCorner(p, p) = system->information;
    kept.topRightCorner(p, 1) = nox.transpose();
    kept.bottomLeftCorner(1, p) = nox;
    kept(p, p) = noo;
    kept.noalias() -= cross.transpose() * cross;
    Eigen::VectorXd kept_score(p + 1);
    kept_score << system->score, bo;
    kept_score.noalias() -= cross.transpose() * bs;
    system->nuisance_reduction = bs.squaredNorm();
    system->information = std::move(kept);
    system->score = std::move(kept_score);
    nss.solve_upper(cross);
    nss.solve_upper(bs);
    segment->y_matrix = cross;
    segment->y_vector = std::move(bs);
    return true;
  }
  nss.solve_lower(nsx);  // W
  system->information.noalias() -= nsx.transpose() * nsx;
  system->score.noalias() -= nsx.transpose() * bs;
  system->nuisance_reduction = bs.squaredNorm();
  if (!offset) {
    nss.solve_upper(nsx);
    nss.solve_upper(bs);
    segment->y_matrix = nsx;
    segment->y_vector = std::move(bs);
    return true;
  }
  // The offset, eliminated after the spline: its row of the factor of the
  // whole block is [l^T, sqrt(offset_pivot)], so its row of W is
  // (n_ox - l^T W) / sqrt(offset_pivot) and of u (b_o - l^T u) / sqrt(...).
  const double pivot = std::sqrt(offset_pivot);
  const Eigen::RowVectorXd wo = (nox - nso.transpose() * nsx) / pivot;
  const double uo = (bo - nso.dot(bs)) / pivot;
  system->information.noalias() -= wo.transpose() * wo;
  system->score -= uo * wo.transpose();
  system->nuisance_reduction += uo * uo;
  // Back-substitution through [L 0; l^T pivot]^T: the offset's rows first.
  segment->y_matrix.resize(ns + 1, p);
  segment->y_vector.resize(ns + 1);
  segment->y_matrix.row(ns) = wo / pivot;
  segment->y_vector(ns) = uo / pivot;
  nsx.noalias() -= nso * segment->y_matrix.row(ns);
  bs -= nso * segment->y_vector(ns);
  nss.solve_upper(nsx);
  nss.solve_upper(bs);
  segment->y_matrix.topRows(ns) = nsx;
  segment->y_vector.head(ns) = bs;
  return true;
}

Eigen::VectorXd gather(const Eigen::VectorXd& x, const BiasLayout& layout,
                       const std::vector<int>& radars) {
  const int q = layout.per_radar();
  Eigen::VectorXd compact(q * static_cast<int>(radars.size()));
  for (std::size_t a = 0; a < radars.size(); ++a) {
    compact.segment(q * static_cast<int>(a), q) = x.segment(layout.offset(radars[a]), q);
  }
  return compact;
}

void scatter_add(const SegmentSystem& system, const std::vector<int>& radars,
                 const BiasLayout& layout, Eigen::MatrixXd* information, Eigen::VectorXd* score) {
  const int q = layout.per_radar();
  for (std::size_t a = 0; a < radars.size(); ++a) {
    const int ra = layout.offset(radars[a]);
    const int la = q * static_cast<int>(a);
    score->segment(ra, q) += system.score.segment(la, q);
    for (std::size_t b = 0; b < radars.size(); ++b) {
      information->block(ra, layout.offset(radars[b]), q, q) +=
          system.information.block(la, q * static_cast<int>(b), q, q);
    }
  }
}

void parallel_for(int count, int threads, const std::function<void(int)>& body) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::min(threads, std::max(1, count / kMinSegmentsPerThread));
  if (threads <= 1) {
    for (int k = 0; k < count; ++k) body(k);
    return;
  }
  std::atomic<int> next{0};
  auto work = [&] {
    for (int k = next++; k < count; k = next++) body(k);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
}

Result<DampedStep> damped_step(const Eigen::MatrixXd& information, const Eigen::VectorXd& score,
                               double lambda, const BiasLayout& layout,
                               const PlausibilityLimits& max_step) {
  const int p = static_cast<int>(information.rows());
  Eigen::MatrixXd rhs(p, p + 1);
  rhs << score, Eigen::MatrixXd::Identity(p, p);
  const auto solved = solve_normal_equations(information, rhs);
  if (!solved) return Result<DampedStep>::failure(solved.error());
  DampedStep step;
  step.sd = solved->rightCols(p).diagonal().cwiseMax(0.0).cwiseSqrt();
  step.inverse = solved->rightCols(p);
  if (lambda > 0.0) {
    Eigen::MatrixXd damped = information;
    damped.diagonal() *= 1.0 + lambda;
    const auto x = solve_normal_equations(damped, score);
    if (!x) return Result<DampedStep>::failure(x.error());
    step.x = x->col(0);
  } else {
    step.x = solved->col(0);
  }
  const double factor = bound_step(layout, max_step, &step.x);
  step.full_gauss_newton = lambda == 0.0 && factor == 1.0;
  return step;
}

bool lowers_cost(double trial_chi_square, double chi_square) {
  return std::isfinite(trial_chi_square) &&
         trial_chi_square <= chi_square + kCostTolerance * std::max(1.0, std::abs(chi_square));
}

void Damping::accepted() { lambda = lambda < kMinLambda ? 0.0 : lambda / 10.0; }

bool Damping::rejected() {
  lambda = lambda == 0.0 ? kMinLambda : 10.0 * lambda;
  return lambda <= kMaxLambda;
}

}  // namespace ml

namespace {

struct BiasSystem {
  Eigen::MatrixXd information;  // S
  Eigen::VectorXd score;        // r
  double chi_square = 0.0;
  int plots = 0;
  int adsb = 0;
  int nuisance = 0;
};

// One Gauss-Newton linearisation over all segments at (x, coefficients),
// each segment's trajectory eliminated by its Schur complement. The segments
// are linearised in parallel and summed in their order.
Result<BiasSystem> accumulate(const std::vector<RadarModel>& radars, const BiasLayout& layout,
                              const Eigen::VectorXd& x, std::vector<ml::Segment>* segments,
                              int threads) {
  const int count = static_cast<int>(segments->size());
  std::vector<ml::SegmentSystem> systems(segments->size());
  std::vector<char> determined(segments->size(), 0);
  ml::parallel_for(count, threads, [&](int k) {
    determined[k] = ml::linearise(radars, layout, x, &(*segments)[k], &systems[k]) ? 1 : 0;
  });
  BiasSystem system;
  system.information = Eigen::MatrixXd::Zero(layout.size(), layout.size());
  system.score = Eigen::VectorXd::Zero(layout.size());
  for (int k = 0; k < count; ++k) {
    if (!determined[k]) {
      return Result<BiasSystem>::failure("a target's trajectory is not determined by its plots");
    }
    ml::scatter_add(systems[k], (*segments)[k].radars, layout, &system.information, &system.score);
    system.chi_square += systems[k].chi_square;
    system.plots += systems[k].plots;
    system.adsb += systems[k].adsb;
    system.nuisance += (*segments)[k].nuisance_count();
  }
  system.information = 0.5 * (system.information + system.information.transpose()).eval();
  fix_time_gauge(layout, &system.information);
  return system;
}

MlSolution make_solution(const BiasSystem& system, const Eigen::VectorXd& x,
                         const Eigen::MatrixXd& inverse, int segments, const BiasLayout& layout) {
  MlSolution solution;
  solution.x = x;
  solution.information = system.information;
  solution.plots_used = system.plots;
  solution.adsb_used = system.adsb;
  solution.segments = segments;
  solution.nuisance_parameters = system.nuisance;
  solution.chi_square = system.chi_square;
  const int dof = 3 * (system.plots + system.adsb) - layout.free_parameters() - system.nuisance;
  solution.chi_square_normalised = dof > 0 ? system.chi_square / dof : 0.0;
  solution.covariance = inverse * std::max(1.0, solution.chi_square_normalised);
  clear_time_gauge(layout, &solution.covariance);
  return solution;
}

Result<std::vector<ml::Segment>> prepared_segments(
    const std::vector<RadarModel>& radars, const std::vector<IndexedPlot>& plots,
    const BiasLayout& layout, const Eigen::VectorXd& x, const MlOptions& options,
    std::span<const AdsbMeasurement> adsb, int* undetermined) {
  std::vector<ml::Segment> segments = ml::make_segments(radars, plots, options, adsb);
  if (segments.empty()) {
    return Result<std::vector<ml::Segment>>::failure(
        "no target is seen by two radars (or by a radar and ADS-B) long enough to fit its "
        "trajectory");
  }
  // A segment whose plots leave its spline undetermined (too few of them in
  // some knot interval, as after pruning) carries no usable information: it
  // is left out and counted, not allowed to fail the estimate.
  std::vector<char> fitted(segments.size(), 0);
  ml::parallel_for(static_cast<int>(segments.size()), options.threads, [&](int k) {
    fitted[k] = ml::fit_trajectory(radars, layout, x, &segments[k]) ? 1 : 0;
  });
  std::vector<ml::Segment> determined;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    if (fitted[k]) {
      determined.push_back(std::move(segments[k]));
    } else {
      ++*undetermined;
    }
  }
  if (determined.empty()) {
    return Result<std::vector<ml::Segment>>::failure(
        "no target's trajectory is determined by its plots");
  }
  return determined;
}

}  // namespace

Result<MlSolution> ml_information(const std::vector<RadarModel>& radars,
                                  const std::vector<IndexedPlot>& plots, const BiasLayout& layout,
                                  const Eigen::VectorXd& x, const MlOptions& options,
                                  std::span<const AdsbMeasurement> adsb) {
  int undetermined = 0;
  auto segments = prepared_segments(radars, plots, layout, x, options, adsb, &undetermined);
  if (!segments) return Result<MlSolution>::failure(segments.error());
  const auto system = accumulate(radars, layout, x, &*segments, options.threads);
  if (!system) return Result<MlSolution>::failure(system.error());
  const int p = layout.size();
  const auto inverse = solve_normal_equations(system->information, Eigen::MatrixXd::Identity(p, p));
  if (!inverse) return Result<MlSolution>::failure(inverse.error());
  MlSolution solution =
      make_solution(*system, x, *inverse, static_cast<int>(segments->size()), layout);
  solution.converged = true;
  solution.segments_undetermined = undetermined;
  return solution;
}

Result<MlSolution> solve_ml(const std::vector<RadarModel>& radars,
                            const std::vector<IndexedPlot>& plots, const BiasLayout& layout,
                            const Eigen::VectorXd& x0, const MlOptions& options,
                            std::span<const AdsbMeasurement> adsb) {
  int undetermined = 0;
  auto segments = prepared_segments(radars, plots, layout, x0, options, adsb, &undetermined);
  if (!segments) return Result<MlSolution>::failure(segments.error());
  auto phase_done = [&](EstimatePhase phase) {
    if (options.phase_done) options.phase_done(phase);
  };
  phase_done(EstimatePhase::kSegments);
  const int p = layout.size();
  Eigen::VectorXd x = x0;
  auto system = accumulate(radars, layout, x, &*segments, options.threads);
  if (!system) return Result<MlSolution>::failure(system.error());
  // Levenberg-Marquardt on the joint chi-square of biases and trajectories:
  // the first trial is the Gauss-Newton step (lambda 0), so a well-started
  // solve takes exactly Gauss-Newton's steps.
  ml::Damping damping;
  bool converged = false;
  int iteration = 0;
  while (iteration < options.max_iterations && !converged) {
    ++iteration;
    const auto step = ml::damped_step(system->information, system->score, damping.lambda, layout,
                                      options.max_step);
    if (!step) return Result<MlSolution>::failure(step.error());
    std::vector<Eigen::VectorXd> kept(segments->size());
    for (std::size_t k = 0; k < segments->size(); ++k) {
      ml::Segment& segment = (*segments)[k];
      kept[k] = segment.coefficients;
      segment.coefficients +=
          segment.y_vector - segment.y_matrix * ml::gather(step->x, layout, segment.radars);
    }
    const Eigen::VectorXd trial_x = x + step->x;
    auto trial = accumulate(radars, layout, trial_x, &*segments, options.threads);
    if (trial && ml::lowers_cost(trial->chi_square, system->chi_square)) {
      x = trial_x;
      system = std::move(trial);
      converged =
          step->full_gauss_newton &&
          (step->x.cwiseAbs().array() <= options.step_tolerance_sigma * step->sd.array()).all();
      damping.accepted();
      continue;
    }
    // Rejected: back to the last accepted point, more damping.
    for (std::size_t k = 0; k < segments->size(); ++k) (*segments)[k].coefficients = kept[k];
    if (!damping.rejected()) break;
    // The back-substitution terms belong to the rejected trial: linearise
    // at the accepted point again.
    system = accumulate(radars, layout, x, &*segments, options.threads);
    if (!system) return Result<MlSolution>::failure(system.error());
  }
  phase_done(EstimatePhase::kLikelihood);
  // The information and chi-square at the final estimate.
  const auto inverse = solve_normal_equations(system->information, Eigen::MatrixXd::Identity(p, p));
  if (!inverse) return Result<MlSolution>::failure(inverse.error());
  put_angles_in_range(layout, &x);
  MlSolution solution =
      make_solution(*system, x, *inverse, static_cast<int>(segments->size()), layout);
  solution.iterations = iteration;
  solution.converged = converged;
  solution.segments_undetermined = undetermined;
  phase_done(EstimatePhase::kCovariance);
  return solution;
}

double AdsbConsistency::z() const {
  if (dof <= 0) return 0.0;
  const double k = dof;
  const double c = 2.0 / (9.0 * k);
  return (std::cbrt(chi_square / k) - (1.0 - c)) / std::sqrt(c);
}

std::vector<AdsbConsistency> adsb_consistency(const std::vector<RadarModel>& radars,
                                              const std::vector<IndexedPlot>& plots,
                                              const BiasLayout& layout, const Eigen::VectorXd& x,
                                              const MlOptions& options,
                                              std::span<const AdsbMeasurement> adsb) {
  std::vector<AdsbConsistency> per_segment;
  for (ml::Segment& segment : ml::make_segments(radars, plots, options, adsb)) {
    if (segment.adsb.size() < ml::kMinAdsbPerSegment) continue;
    ml::Segment from_radars = segment;
    ml::Segment from_adsb = segment;
    Eigen::MatrixXd normal_radars;
    Eigen::MatrixXd normal_adsb;
    if (!ml::fit_trajectory(radars, layout, x, &from_radars, ml::FitSources::kPlotsOnly,
                            &normal_radars) ||
        !ml::fit_trajectory(radars, layout, x, &from_adsb, ml::FitSources::kAdsbOnly,
                            &normal_adsb)) {
      continue;  // one side alone does not fix the spline: nothing to compare
    }
    const int n = static_cast<int>(normal_radars.rows());
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd covariance = Eigen::LDLT<Eigen::MatrixXd>(normal_radars).solve(identity) +
                                       Eigen::LDLT<Eigen::MatrixXd>(normal_adsb).solve(identity);
    const Eigen::LDLT<Eigen::MatrixXd> of_covariance(covariance);
    if (!ml::positive_definite(of_covariance)) continue;
    const Eigen::VectorXd dc = from_adsb.coefficients.head(n) - from_radars.coefficients.head(n);
    const Eigen::VectorXd m_dc = of_covariance.solve(dc);
    double chi_square = dc.dot(m_dc);
    int dof = n;
    if (segment.altitude_offset) {
      // Mode C heights differ from geometric ones by an offset of the
      // aircraft's: it is left free (the B-spline basis sums to one, so
      // adding u to every coefficient lifts the trajectory by u).
      const Eigen::Vector3d mean_position =
          from_adsb.coefficients.head(n).reshaped(3, n / 3).rowwise().mean();
      const Eigen::Vector3d up = mean_position.normalized();
      const Eigen::VectorXd g = up.replicate(n / 3, 1);
      const Eigen::VectorXd m_g = of_covariance.solve(g);
      chi_square -= std::pow(g.dot(m_dc), 2) / g.dot(m_g);
      --dof;
    }
    per_segment.push_back({.address = segment.plots.front()->plot.target_id,
                           .chi_square = chi_square,
                           .dof = dof,
                           .measurements = static_cast<int>(segment.adsb.size())});
  }
  return ml::sum_by_address(per_segment);
}

std::vector<AdsbConsistency> ml::sum_by_address(std::span<const AdsbConsistency> entries) {
  std::map<std::uint32_t, AdsbConsistency> by_address;
  for (const AdsbConsistency& c : entries) {
    AdsbConsistency& sum = by_address[c.address];
    sum.address = c.address;
    sum.chi_square += c.chi_square;
    sum.dof += c.dof;
    sum.measurements += c.measurements;
  }
  std::vector<AdsbConsistency> all;
  all.reserve(by_address.size());
  for (const auto& [address, sum] : by_address) all.push_back(sum);
  return all;
}

}  // namespace radbias
