#include "radbias/solver.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

#include "radbias/normal_equations.h"

namespace radbias {
namespace {

// LDLT of the equilibrated matrix S = D^-1/2 A D^-1/2 (D = diag A): the bias
// components differ by ten orders of magnitude in SI units, and equilibration
// keeps the factorisation accurate.
class EquilibratedLdlt {
 public:
  explicit EquilibratedLdlt(const Eigen::MatrixXd& a) {
    const Eigen::VectorXd d = a.diagonal();
    if (!a.allFinite() || (d.array() <= 0.0).any()) return;
    scale_ = d.array().rsqrt();
    ldlt_.compute(scale_.asDiagonal() * a * scale_.asDiagonal());
    if (ldlt_.info() != Eigen::Success) return;
    const Eigen::VectorXd pivots = ldlt_.vectorD();
    const double tolerance = static_cast<double>(a.rows()) *
                             std::numeric_limits<double>::epsilon() * pivots.cwiseAbs().maxCoeff();
    ok_ = pivots.minCoeff() > tolerance;
  }

  bool ok() const { return ok_; }

  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs) const {
    return scale_.asDiagonal() * ldlt_.solve(scale_.asDiagonal() * rhs);
  }

 private:
  Eigen::VectorXd scale_;
  Eigen::LDLT<Eigen::MatrixXd> ldlt_;
  bool ok_ = false;
};

constexpr double kLongestBucket_s = 120.0;
constexpr double kShortestBucket_s = 30.0;
constexpr double kClustersPerParameter = 4.0;

// The bucket that gives kClustersPerParameter clusters per unknown over the
// summed time span of the targets' observations, within [30, 120] s.
double automatic_bucket_s(const std::vector<Observation>& observations,
                          const std::vector<bool>& used, int parameters) {
  std::map<std::uint32_t, std::pair<double, double>> span_s;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (!used.empty() && !used[k]) continue;
    const Observation& obs = observations[k];
    auto [it, inserted] = span_s.try_emplace(obs.target_id, obs.time_s, obs.time_s);
    it->second.first = std::min(it->second.first, obs.time_s);
    it->second.second = std::max(it->second.second, obs.time_s);
  }
  double total_s = 0.0;
  for (const auto& [target, span] : span_s) total_s += span.second - span.first;
  return std::clamp(total_s / (kClustersPerParameter * parameters), kShortestBucket_s,
                    kLongestBucket_s);
}

}  // namespace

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
  const EquilibratedLdlt ldlt(a);
  if (!ldlt.ok()) {
    return Result<Eigen::MatrixXd>::failure(
        "the normal matrix is not positive definite: the biases are not observable from these "
        "observations");
  }
  return ldlt.solve(rhs);
}

Result<WlsSolution> solve_wls(const std::vector<Observation>& observations,
                              const std::vector<bool>& used, const BiasLayout& layout,
                              const WlsOptions& options) {
  const int p = layout.size();
  auto is_used = [&](std::size_t k) { return used.empty() || used[k]; };

  NormalEquations normal(layout);
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (is_used(k)) normal.add(observations[k]);
  }
  WlsSolution solution;
  solution.observations = normal.count();
  const EquilibratedLdlt ldlt(normal.a());
  if (!ldlt.ok()) {
    return Result<WlsSolution>::failure(
        "the normal matrix of " + std::to_string(normal.count()) +
        " observations is not positive definite: the biases are not observable");
  }
  solution.x = ldlt.solve(normal.b());
  solution.inverse_normal = ldlt.solve(Eigen::MatrixXd::Identity(p, p));

  solution.cluster_bucket_s = options.cluster_bucket_s > 0.0
                                  ? options.cluster_bucket_s
                                  : automatic_bucket_s(observations, used, p);
  // Per cluster (one target over one time bucket, all radar pairs): its
  // information C_c and its score G_c = sum H_k^T Q_k r_k at the solution.
  std::map<std::pair<std::uint32_t, long long>, int> cluster_index;
  std::vector<Eigen::MatrixXd> information;
  std::vector<Eigen::VectorXd> score;
  for (std::size_t k = 0; k < observations.size(); ++k) {
    if (!is_used(k)) continue;
    const Observation& obs = observations[k];
    const Eigen::Vector3d residual = obs.z_m - obs.predict(solution.x, layout);
    solution.chi_square += residual.dot(obs.weight * residual);
    const auto key = std::make_pair(
        obs.target_id, static_cast<long long>(std::floor(obs.time_s / solution.cluster_bucket_s)));
    const auto [it, inserted] =
        cluster_index.try_emplace(key, static_cast<int>(information.size()));
    if (inserted) {
      information.push_back(Eigen::MatrixXd::Zero(p, p));
      score.push_back(Eigen::VectorXd::Zero(p));
    }
    Observation at_residual = obs;
    at_residual.z_m = residual;
    add_contribution(at_residual, layout, 1.0, &information[it->second], &score[it->second]);
  }
  const int dof = 3 * solution.observations - p;
  solution.chi_square_normalised = dof > 0 ? solution.chi_square / dof : 0.0;
  solution.clusters = static_cast<int>(information.size());

  // Cluster jackknife: u_c = (A - C_c)^-1 G_c is exactly x - x_{-c}, the shift
  // of the estimate when cluster c is left out.
  const double min_clusters = options.min_clusters_per_parameter * p;
  bool jackknife_ok = solution.clusters >= min_clusters && solution.clusters > 1;
  Eigen::MatrixXd jackknife = Eigen::MatrixXd::Zero(p, p);
  for (int c = 0; jackknife_ok && c < solution.clusters; ++c) {
    const EquilibratedLdlt without(normal.a() - information[c]);
    if (!without.ok()) {
      jackknife_ok = false;  // one cluster carries information no other has
      break;
    }
    const Eigen::VectorXd shift = without.solve(score[c]);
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
  return solution;
}

}  // namespace radbias
