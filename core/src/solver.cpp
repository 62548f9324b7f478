#include "radbias/solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <unordered_map>
#include <utility>
#include <vector>

#include "equilibrated_ldlt.h"
#include "radbias/normal_equations.h"

namespace radbias {
namespace {

using detail::EquilibratedLdlt;

struct ClusterKeyHash {
  std::size_t operator()(const std::pair<std::uint32_t, long long>& key) const {
    // Unsigned: wraps instead of overflowing.
    return std::hash<unsigned long long>()(
        static_cast<unsigned long long>(key.second) * 1000003ULL + key.first);
  }
};

constexpr double kLongestBucket_s = 120.0;
constexpr double kShortestBucket_s = 30.0;
constexpr double kClustersPerParameter = 4.0;

// The bucket that gives kClustersPerParameter clusters per unknown over the
// summed time span of the targets' observations, within [30, 120] s.
double automatic_bucket_s(std::span<const Observation> observations, const std::vector<bool>& used,
                          int parameters) {
  std::unordered_map<std::uint32_t, std::pair<double, double>> span_s;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (!used.empty() && !used[k]) continue;
    const Observation& obs = observations[k];
    auto [it, inserted] = span_s.try_emplace(obs.target_id, obs.time_s, obs.time_s);
    it->second.first = std::min(it->second.first, obs.time_s);
    it->second.second = std::max(it->second.second, obs.time_s);
  }
  // Summed in target order, so that the bucket does not depend on hashing.
  std::vector<std::pair<std::uint32_t, double>> spans;
  spans.reserve(span_s.size());
  for (const auto& [target, span] : span_s) spans.emplace_back(target, span.second - span.first);
  std::sort(spans.begin(), spans.end());
  double total_s = 0.0;
  for (const auto& [target, span] : spans) total_s += span;
  return automatic_cluster_bucket_s(total_s, parameters);
}

}  // namespace

double automatic_cluster_bucket_s(double total_span_s, int parameters) {
  return std::clamp(total_span_s / (kClustersPerParameter * parameters), kShortestBucket_s,
                    kLongestBucket_s);
}

std::string to_string(CovarianceKind kind) {
  switch (kind) {
    case CovarianceKind::kClusterJackknife:
      return "cluster-jackknife";
    case CovarianceKind::kInverseNormal:
      return "inverse-normal";
    case CovarianceKind::kInverseFisher:
      return "inverse-fisher";
  }
  return "unknown";
}

Result<Eigen::MatrixXd> solve_normal_equations(const Eigen::MatrixXd& a,
                                               const Eigen::MatrixXd& rhs) {
  const EquilibratedLdlt<> ldlt(a);
  if (!ldlt.ok()) {
    return Result<Eigen::MatrixXd>::failure(
        "the normal matrix is not positive definite: the biases are not observable from these "
        "observations");
  }
  return ldlt.solve(rhs);
}

namespace {

// solve_wls on Matrix (p x p) and Vector (p) types: fixed sizes for the
// common layouts keep the per-observation and per-cluster work off the heap.
template <typename Matrix, typename Vector>
Result<WlsSolution> solve_wls_sized(std::span<const Observation> observations,
                                    const std::vector<bool>& used, const BiasLayout& layout,
                                    const WlsOptions& options) {
  const int p = layout.size();
  const int q = layout.per_radar();
  auto is_used = [&](std::size_t k) { return used.empty() || used[k]; };
  // sign * H_k^T Q_k r into score (the b part of add_contribution).
  auto add_score = [&](const Observation& obs, const Eigen::Vector3d& r, Vector* score) {
    const Eigen::Vector3d qr = obs.weight * r;
    score->segment(layout.offset(obs.radar_a), q) += obs.h_a.leftCols(q).transpose() * qr;
    score->segment(layout.offset(obs.radar_b), q) -= obs.h_b.leftCols(q).transpose() * qr;
  };

  WlsSolution solution;
  solution.cluster_bucket_s = options.cluster_bucket_s > 0.0
                                  ? options.cluster_bucket_s
                                  : automatic_bucket_s(observations, used, p);
  // Clusters (one target over one time bucket, all radar pairs) are
  // numbered in order of first appearance; the map only finds them.
  std::unordered_map<std::pair<std::uint32_t, long long>, int, ClusterKeyHash> cluster_index;
  auto cluster_of = [&](const Observation& obs) {
    const auto key = std::make_pair(
        obs.target_id, static_cast<long long>(std::floor(obs.time_s / solution.cluster_bucket_s)));
    return cluster_index.try_emplace(key, static_cast<int>(cluster_index.size())).first->second;
  };
  // The altitude offset of a target seen by a 2D radar (Observation::
  // altitude_column w_k) is a nuisance per target, eliminated from the
  // normal equations: with U_T = sum H^T Q w, S_T = sum w^T Q w and
  // t_T = sum w^T Q Z over the target's observations, A -= U_T U_T^T / S_T
  // and b -= U_T t_T / S_T; the target's offset is d_T = (t_T - U_T^T x) / S_T.
  // The same sums per cluster (u_c, s_c, t_c) give the leave-one-cluster-out
  // shift exactly, the target's offset re-estimated without the cluster.
  struct AltitudeSums {
    Vector u;
    double s = 0.0;
    double t = 0.0;
    double offset(const Vector& x) const { return s > 0.0 ? (t - u.dot(x)) / s : 0.0; }
  };
  const AltitudeSums no_sums{Vector(Vector::Zero(p)), 0.0, 0.0};
  std::unordered_map<std::uint32_t, AltitudeSums> target_sums;
  std::vector<AltitudeSums> cluster_sums;
  std::vector<std::uint32_t> cluster_target;
  auto add_sums = [&](const Observation& obs, AltitudeSums* sums) {
    const Eigen::Vector3d qw = obs.weight * obs.altitude_column;
    sums->u.segment(layout.offset(obs.radar_a), q) += obs.h_a.leftCols(q).transpose() * qw;
    sums->u.segment(layout.offset(obs.radar_b), q) -= obs.h_b.leftCols(q).transpose() * qw;
    sums->s += obs.altitude_column.dot(qw);
    sums->t += obs.z_m.dot(qw);
  };

  Matrix a = Matrix::Zero(p, p);
  Vector b = Vector::Zero(p);
  int count = 0;
  bool any_altitude = false;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (!is_used(k)) continue;
    add_information(observations[k], layout, 1.0, &a);
    add_score(observations[k], observations[k].z_m, &b);
    any_altitude = any_altitude || !observations[k].altitude_column.isZero();
    ++count;
  }
  int altitude_offsets = 0;
  if (any_altitude) {
    for (std::size_t k = 0; k < observations.size(); ++k) {
      if (!is_used(k)) continue;
      const Observation& obs = observations[k];
      const int c = cluster_of(obs);
      if (c >= static_cast<int>(cluster_sums.size())) {
        cluster_sums.resize(c + 1, no_sums);
        cluster_target.resize(c + 1, obs.target_id);
      }
      add_sums(obs, &cluster_sums[c]);
      add_sums(obs, &target_sums.try_emplace(obs.target_id, no_sums).first->second);
    }
    for (const auto& [target, sums] : target_sums) {
      if (!(sums.s > 0.0)) continue;
      a -= sums.u * sums.u.transpose() / sums.s;
      b -= sums.u * (sums.t / sums.s);
      ++altitude_offsets;
    }
  }
  fix_time_gauge(layout, &a);
  solution.observations = count;
  solution.normal = a;
  const EquilibratedLdlt<Matrix> ldlt(a);
  if (!ldlt.ok()) {
    return Result<WlsSolution>::failure(
        "the normal matrix of " + std::to_string(count) +
        " observations is not positive definite: the biases are not observable");
  }
  const Vector x = ldlt.solve(b);
  solution.x = x;
  solution.inverse_normal = ldlt.solve(Matrix(Matrix::Identity(p, p)));

  // Per cluster: its information C_c and its score G_c = sum H_k^T Q_k r_k
  // at the solution, r_k without the altitude offset.
  std::vector<Matrix> information;
  std::vector<Vector> score;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (!is_used(k)) continue;
    const Observation& obs = observations[k];
    const int c = cluster_of(obs);
    const Eigen::Vector3d residual =
        obs.z_m - (obs.h_a.leftCols(q) * x.segment(layout.offset(obs.radar_a), q) -
                   obs.h_b.leftCols(q) * x.segment(layout.offset(obs.radar_b), q));
    if (any_altitude) {
      const Eigen::Vector3d r =
          residual - obs.altitude_column * target_sums.at(obs.target_id).offset(x);
      solution.chi_square += r.dot(obs.weight * r);
    } else {
      solution.chi_square += residual.dot(obs.weight * residual);
    }
    // First seen in the same order as in the first pass: c is the next index.
    if (c >= static_cast<int>(information.size())) {
      information.push_back(Matrix::Zero(p, p));
      score.push_back(Vector::Zero(p));
    }
    add_information(obs, layout, 1.0, &information[c]);
    add_score(obs, residual, &score[c]);
  }
  // With altitude offsets, what leaving cluster c out removes from A is C_c
  // minus the change of its target's elimination term, and from the score
  // at x, G_c - U_T d_T + (U_T - u_c) d_T' with d_T' the target's offset
  // without the cluster (x held).
  for (std::size_t c = 0; any_altitude && c < information.size(); ++c) {
    const AltitudeSums& whole = target_sums.at(cluster_target[c]);
    if (!(whole.s > 0.0)) continue;
    const AltitudeSums rest{Vector(whole.u - cluster_sums[c].u), whole.s - cluster_sums[c].s,
                            whole.t - cluster_sums[c].t};
    information[c] -= whole.u * whole.u.transpose() / whole.s;
    score[c] -= whole.u * whole.offset(x);
    if (rest.s > 1e-12 * whole.s) {
      information[c] += rest.u * rest.u.transpose() / rest.s;
      score[c] += rest.u * rest.offset(x);
    }
  }
  const int dof = 3 * solution.observations - layout.free_parameters() - altitude_offsets;
  solution.chi_square_normalised = dof > 0 ? solution.chi_square / dof : 0.0;
  solution.clusters = static_cast<int>(information.size());

  // Cluster jackknife: u_c = (A - C_c)^-1 G_c is exactly x - x_{-c}, the shift
  // of the estimate when cluster c is left out.
  const double min_clusters = options.min_clusters_per_parameter * p;
  bool jackknife_ok = solution.clusters >= min_clusters && solution.clusters > 1;
  Matrix jackknife = Matrix::Zero(p, p);
  for (int c = 0; jackknife_ok && c < solution.clusters; ++c) {
    const EquilibratedLdlt<Matrix> without(Matrix(a - information[c]));
    if (!without.ok()) {
      jackknife_ok = false;  // one cluster carries information no other has
      break;
    }
    const Vector shift = without.solve(score[c]);
    jackknife += shift * shift.transpose();
  }
  if (jackknife_ok) {
    const double g = solution.clusters;
    solution.covariance = (g - 1.0) / g * jackknife;
    solution.covariance_kind = CovarianceKind::kClusterJackknife;
  } else {
    solution.covariance = solution.inverse_normal * std::max(1.0, solution.chi_square_normalised);
    solution.covariance_kind = CovarianceKind::kInverseNormal;
  }
  clear_time_gauge(layout, &solution.inverse_normal);
  clear_time_gauge(layout, &solution.covariance);
  return solution;
}

}  // namespace

Result<WlsSolution> solve_wls(std::span<const Observation> observations,
                              const std::vector<bool>& used, const BiasLayout& layout,
                              const WlsOptions& options) {
  switch (layout.size()) {
    case 6:
      return solve_wls_sized<Eigen::Matrix<double, 6, 6>, Eigen::Matrix<double, 6, 1>>(
          observations, used, layout, options);
    case 9:
      return solve_wls_sized<Eigen::Matrix<double, 9, 9>, Eigen::Matrix<double, 9, 1>>(
          observations, used, layout, options);
    case 12:
      return solve_wls_sized<Eigen::Matrix<double, 12, 12>, Eigen::Matrix<double, 12, 1>>(
          observations, used, layout, options);
    default:
      return solve_wls_sized<Eigen::MatrixXd, Eigen::VectorXd>(observations, used, layout, options);
  }
}

}  // namespace radbias
