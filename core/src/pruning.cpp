#include "radbias/pruning.h"

#include <algorithm>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "extreme_eigen.h"
#include "radbias/normal_equations.h"
#include "radbias/pruning_oracle.h"

namespace radbias {
namespace {

// Bound decisions keep an observation only when the bound is below Deg by
// this relative margin, far above the rounding of the quotients.
constexpr double kBoundMargin = 1e-9;
// Deg from certified eigenvalues is known within a relative 2e-9
// (extreme_eigen.h); closer calls than this go to the full decomposition.
constexpr double kTieWidth = 1e-8;

// Up to 16 radars with 4 unknowns each the pass runs on stack matrices: the
// per-observation work is a few small products, where heap allocation of
// temporaries would cost more than the arithmetic.
constexpr int kMaxStackParameters = 64;
using StackMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                                  kMaxStackParameters, kMaxStackParameters>;
using StackVector =
    Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxStackParameters, 1>;

// The information of the observations, the held time offset given its
// decoupled diagonal entry (fix_time_gauge): the matrix whose Deg the pass
// compares, that of the determinable unknowns.
Eigen::MatrixXd information_of(std::span<const Observation> observations,
                               const BiasLayout& layout) {
  NormalEquations normal(layout);
  for (const Observation& obs : observations) normal.add(obs);
  Eigen::MatrixXd a = normal.a();
  fix_time_gauge(layout, &a);
  return a;
}

// A - C_m of a gauge-fixed A, gauge-fixed again. C_m has a zero row and
// column at the held time offset (set_time_columns), but the entry there,
// the largest other diagonal entry, may have been C_m's: it is taken again
// from A - C_m, as the plain pass takes it, so that it stays inside the
// spectrum of the rest.
template <typename Matrix>
void remove_information(const Observation& obs, const BiasLayout& layout, Matrix* a) {
  add_information(obs, layout, -1.0, a);
  fix_time_gauge(layout, a);
}

// v^T C_m v = (H_m v)^T Q_m (H_m v), from the two non-zero blocks of H_m.
template <typename Vector>
double information_along(const Observation& obs, const BiasLayout& layout, const Vector& v) {
  const int q = layout.per_radar();
  const Eigen::Vector3d hv = obs.h_a.leftCols(q) * v.segment(layout.offset(obs.radar_a), q) -
                             obs.h_b.leftCols(q) * v.segment(layout.offset(obs.radar_b), q);
  return hv.dot(obs.weight * hv);
}

// The Rayleigh quotients (v_min^T M' v_min, v_max^T M' v_max) of the Deg
// matrix M' of A - C_m at the unit vectors v_min, v_max; lambda_min and
// lambda_max are those of the Deg matrix of A at the same vectors (used in
// SI units only). Empty when M' has a non-positive diagonal.
template <typename Matrix, typename Vector>
std::optional<std::pair<double, double>> quotients_without(const Observation& obs,
                                                           const BiasLayout& layout, DegKind kind,
                                                           const Matrix& a, const Vector& v_min,
                                                           double lambda_min, const Vector& v_max,
                                                           double lambda_max) {
  if (kind == DegKind::kRaw) {
    // For an eigenpair (lambda, v) of A, v^T (A - C) v = lambda - v^T C v,
    // without the cancellation of forming A - C.
    return std::pair{lambda_min - information_along(obs, layout, v_min),
                     lambda_max - information_along(obs, layout, v_max)};
  }
  // Scaled: M' = D'^-1/2 (A - C) D'^-1/2 with D' = diag(A - C); the quotient
  // of v on M' is that of y = D'^-1/2 v on A - C.
  const int q = layout.per_radar();
  Vector d_without = a.diagonal();
  d_without.segment(layout.offset(obs.radar_a), q) -=
      (obs.h_a.leftCols(q).transpose() * obs.weight * obs.h_a.leftCols(q)).diagonal();
  d_without.segment(layout.offset(obs.radar_b), q) -=
      (obs.h_b.leftCols(q).transpose() * obs.weight * obs.h_b.leftCols(q)).diagonal();
  if ((d_without.array() <= 0.0).any()) return std::nullopt;
  const Vector s = d_without.array().rsqrt();
  auto quotient = [&](const Vector& v) {
    const Vector y = s.cwiseProduct(v);
    return (y.dot(a * y) - information_along(obs, layout, y)) / v.squaredNorm();
  };
  return std::pair{quotient(v_min), quotient(v_max)};
}

// An upper bound of Deg(A - C_m): lambda_min(M') <= u^T M' u and
// lambda_max(M') >= w^T M' w for unit u, w, taken at the current extreme
// eigenvectors; +infinity when it says nothing.
template <typename Matrix, typename Vector>
double deg_upper_bound(const Observation& obs, const BiasLayout& layout, DegKind kind,
                       const Matrix& a, const Vector& v_min, double lambda_min, const Vector& v_max,
                       double lambda_max) {
  const auto quotients =
      quotients_without(obs, layout, kind, a, v_min, lambda_min, v_max, lambda_max);
  if (!quotients || !(quotients->second > 0.0)) return std::numeric_limits<double>::infinity();
  return quotients->first / quotients->second;
}

// k: the block size of the eigen-iterations (extreme_eigen.h).
template <typename Matrix, typename Vector, int k>
PruneResult fast_pass(std::span<const Observation> observations, const BiasLayout& layout,
                      DegKind kind) {
  PruneResult result;
  result.kept.assign(observations.size(), true);
  Matrix a = Matrix::Zero(layout.size(), layout.size());
  for (const Observation& obs : observations) add_information(obs, layout, 1.0, &a);
  fix_time_gauge(layout, &a);
  const DegSpectrum initial = deg_spectrum(deg_matrix(Eigen::MatrixXd(a), kind));
  // The blocks of the extreme Ritz vectors (extreme_eigen.h), column 0 the
  // extreme one, and those columns as vectors for the bound.
  using Block = detail::BlockOf<Matrix, k>;
  const Block axes = Block::Identity(layout.size(), k);
  Block x_min = axes;
  Block x_max = axes;
  if (initial.positive_definite) {
    x_min = detail::block_starting_with(Vector(initial.v_min), axes);
    x_max = detail::block_starting_with(Vector(initial.v_max), axes);
  }
  Vector v_min = x_min.col(0);
  Vector v_max = x_max.col(0);
  double lambda_min = initial.lambda_min;
  double lambda_max = initial.lambda_max;
  bool positive_definite = initial.positive_definite;
  double deg = initial.deg();
  result.deg_before = deg;
  Matrix a_without(a.rows(), a.cols());
  Matrix m_without(a.rows(), a.cols());
  for (std::size_t m = 0; m < observations.size(); ++m) {
    const Observation& obs = observations[m];
    if (positive_definite && deg_upper_bound(obs, layout, kind, a, v_min, lambda_min, v_max,
                                             lambda_max) <= deg * (1.0 - kBoundMargin)) {
      continue;  // provably Deg(A - C_m) < Deg(A): kept, as the plain pass would
    }
    ++result.exact_checks;
    a_without = a;
    remove_information(obs, layout, &a_without);
    // In SI units the Deg matrix is A itself: no copy.
    if (kind == DegKind::kScaled) {
      m_without = a_without;
      if (!to_deg_matrix(kind, &m_without)) continue;  // a zero diagonal: singular, Deg 0
    }
    const Matrix& deg_without_matrix = kind == DegKind::kRaw ? a_without : m_without;
    Block u = positive_definite ? x_min : axes;
    Block w = positive_definite ? x_max : axes;
    double low = 0.0;
    double high = 0.0;
    const detail::ExtremeOutcome outcome =
        detail::extreme_eigenpairs(deg_without_matrix, &u, &w, &low, &high);
    if (outcome == detail::ExtremeOutcome::kNotPositiveDefinite) continue;  // Deg 0: kept
    if (outcome == detail::ExtremeOutcome::kNotConverged) {
      const DegSpectrum full = deg_spectrum(Eigen::MatrixXd(deg_without_matrix));
      if (!full.positive_definite) continue;
      u = detail::block_starting_with(Vector(full.v_min), u);
      w = detail::block_starting_with(Vector(full.v_max), w);
      low = full.lambda_min;
      high = full.lambda_max;
    }
    double deg_without = low / high;
    double deg_now = deg;
    if (std::abs(deg_without - deg) <= kTieWidth * deg) {
      // Too close to call within the certificates' width: decide as the
      // plain pass does, on full decompositions of both matrices.
      Matrix m_now = a;
      to_deg_matrix(kind, &m_now);
      deg_now = deg_spectrum(Eigen::MatrixXd(m_now)).deg();
      const DegSpectrum full = deg_spectrum(Eigen::MatrixXd(deg_without_matrix));
      deg_without = full.deg();
      u = detail::block_starting_with(Vector(full.v_min), u);
      w = detail::block_starting_with(Vector(full.v_max), w);
      low = full.lambda_min;
      high = full.lambda_max;
      ++result.tie_checks;
    }
    if (deg_without > deg_now) {
      result.kept[m] = false;
      ++result.dropped;
      a.swap(a_without);
      x_min = u;
      x_max = w;
      v_min = u.col(0);
      v_max = w.col(0);
      lambda_min = low;
      lambda_max = high;
      positive_definite = true;
      deg = deg_without;
    }
  }
  result.deg_after = deg;
  return result;
}

}  // namespace

PruneResult prune_observations(std::span<const Observation> observations, const BiasLayout& layout,
                               DegKind kind) {
  // Fixed sizes for the common layouts (2, 3, 4 radars; 2 and 3 with the
  // elevation offset) let Eigen unroll the small products.
  switch (layout.size()) {
    case 6:
      return fast_pass<Eigen::Matrix<double, 6, 6>, Eigen::Matrix<double, 6, 1>, 1>(observations,
                                                                                    layout, kind);
    case 8:
      return fast_pass<Eigen::Matrix<double, 8, 8>, Eigen::Matrix<double, 8, 1>, 1>(observations,
                                                                                    layout, kind);
    case 9:
      return fast_pass<Eigen::Matrix<double, 9, 9>, Eigen::Matrix<double, 9, 1>, 3>(observations,
                                                                                    layout, kind);
    case 12:
      return fast_pass<Eigen::Matrix<double, 12, 12>, Eigen::Matrix<double, 12, 1>, 3>(
          observations, layout, kind);
    default:
      break;
  }
  static_assert(kMaxExactPruningParameters <= kMaxStackParameters);
  if (layout.size() <= kMaxExactPruningParameters) {
    return fast_pass<StackMatrix, StackVector, 3>(observations, layout, kind);
  }
  return prune_observations_first_order(observations, layout, kind);
}

PruneResult prune_observations_first_order(std::span<const Observation> observations,
                                           const BiasLayout& layout, DegKind kind,
                                           int refresh_drops) {
  PruneResult result;
  result.first_order = true;
  result.kept.assign(observations.size(), true);
  Eigen::MatrixXd a = information_of(observations, layout);
  DegSpectrum spectrum = deg_spectrum(deg_matrix(a, kind));
  result.deg_before = spectrum.deg();
  result.deg_after = result.deg_before;
  // A singular A stays singular whatever is removed: nothing to drop.
  if (!spectrum.positive_definite) return result;
  // The state at the last refresh, exact: A, its Deg and extreme eigenpairs.
  Eigen::MatrixXd a_refreshed = a;
  DegSpectrum refreshed = spectrum;
  // The Rayleigh quotients of the current Deg matrix at the refreshed
  // vectors: its extreme eigenvalues at a refresh, first-order estimates
  // after the drops since.
  double low = refreshed.lambda_min;
  double high = refreshed.lambda_max;
  std::vector<std::size_t> batch;  // dropped since the last refresh
  std::size_t batch_start = 0;     // the first observation after it
  if (refresh_drops <= 0) {
    refresh_drops = static_cast<int>(std::clamp<std::size_t>(
        observations.size() / kFirstOrderRefreshFraction, 1, kFirstOrderRefreshDrops));
  }
  int interval = refresh_drops;
  // Recomputes the spectrum after a batch of drops. A batch that did not
  // raise Deg (each C_m large against A, where first order misleads) is
  // undone: a single drop is then kept for good, a longer batch replayed
  // from its start at half the interval. Returns where to go on.
  auto refresh = [&](std::size_t next) {
    fix_time_gauge(layout, &a);  // its entry went stale with the drops
    spectrum = deg_spectrum(deg_matrix(a, kind));
    ++result.refreshes;
    if (spectrum.positive_definite && spectrum.deg() > refreshed.deg()) {
      a_refreshed = a;
      refreshed = spectrum;
      batch.clear();
      batch_start = next;
      interval = std::min(2 * interval, refresh_drops);
    } else {
      a = a_refreshed;
      for (std::size_t m : batch) result.kept[m] = true;
      result.dropped -= static_cast<int>(batch.size());
      if (batch.size() == 1) {
        batch_start = next;
      } else {
        interval = std::max(1, static_cast<int>(batch.size()) / 2);
      }
      batch.clear();
    }
    low = refreshed.lambda_min;
    high = refreshed.lambda_max;
    return batch_start;
  };
  std::size_t m = 0;
  while (m < observations.size() || !batch.empty()) {
    if (m == observations.size()) {
      m = refresh(m);
      continue;
    }
    const Observation& obs = observations[m];
    const auto quotients =
        quotients_without(obs, layout, kind, a, refreshed.v_min, low, refreshed.v_max, high);
    ++m;
    if (!quotients || !(quotients->first > 0.0) || !(quotients->second > 0.0)) continue;
    if (quotients->first / quotients->second <= low / high) continue;  // kept
    result.kept[m - 1] = false;
    ++result.dropped;
    batch.push_back(m - 1);
    add_information(obs, layout, -1.0, &a);
    low = quotients->first;
    high = quotients->second;
    if (static_cast<int>(batch.size()) >= interval) m = refresh(m);
  }
  result.deg_after = refreshed.deg();
  return result;
}

PruneResult prune_observations_plain(std::span<const Observation> observations,
                                     const BiasLayout& layout, DegKind kind) {
  PruneResult result;
  result.kept.assign(observations.size(), true);
  Eigen::MatrixXd a = information_of(observations, layout);
  double deg = observability(a, kind);
  result.deg_before = deg;
  Eigen::MatrixXd a_without(a.rows(), a.cols());
  for (std::size_t m = 0; m < observations.size(); ++m) {
    a_without = a;
    remove_information(observations[m], layout, &a_without);
    ++result.exact_checks;
    const double deg_without = observability(a_without, kind);
    if (deg_without > deg) {
      result.kept[m] = false;
      ++result.dropped;
      a.swap(a_without);
      deg = deg_without;
    }
  }
  result.deg_after = deg;
  return result;
}

}  // namespace radbias
