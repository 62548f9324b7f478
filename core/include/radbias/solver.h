// Weighted least squares on the normal equations and an honest covariance
// (method.md section 4).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radbias/observation.h"
#include "radbias/result.h"

namespace radbias {

// A^-1 rhs by an LDLT factorisation of the equilibrated A (never an explicit
// inverse). Fails if A is not positive definite.
Result<Eigen::MatrixXd> solve_normal_equations(const Eigen::MatrixXd& a,
                                               const Eigen::MatrixXd& rhs);

// How the reported covariance was obtained.
enum class CovarianceKind {
  kClusterJackknife,  // (G-1)/G sum_c u_c u_c^T over clusters (target x time bucket)
  kInverseNormal,     // A^-1 scaled by the normalised chi-square: too few clusters
  kInverseFisher,     // ml: S^-1 of the plot model, scaled by max(1, chi-square)
};
std::string to_string(CovarianceKind kind);

struct WlsOptions {
  // Clusters of the jackknife: one target over one bucket of this length,
  // across all radar pairs (a track feeds every pair it is in). 0 chooses it:
  // 120 s (method.md section 4), shortened to give at least 4 clusters per
  // unknown when the targets' tracks are short in all (a single target over
  // 20 minutes), but never below 30 s, where buckets stop being independent.
  double cluster_bucket_s = 0.0;
  // Below this many clusters per parameter the jackknife is not trusted and
  // A^-1 (scaled by the chi-square) is reported instead.
  double min_clusters_per_parameter = 3.0;
};

struct WlsSolution {
  Eigen::VectorXd x;               // bias state, SI, layout of BiasLayout
  Eigen::MatrixXd covariance;      // reported covariance of x (p x p)
  Eigen::MatrixXd normal;          // A = sum H_k^T Q_k H_k over the observations used
  Eigen::MatrixXd inverse_normal;  // A^-1: the covariance if the Z_k were independent
  CovarianceKind covariance_kind = CovarianceKind::kClusterJackknife;
  int observations = 0;                // n used
  int clusters = 0;                    // G
  double cluster_bucket_s = 0.0;       // the bucket used
  double chi_square = 0.0;             // sum_k r_k^T Q_k r_k, r_k = Z_k - H_k x
  double chi_square_normalised = 0.0;  // chi_square / (3 n - p)
};

// The cluster bucket that WlsOptions::cluster_bucket_s = 0 chooses for
// `parameters` unknowns when the targets' observations span total_span_s
// seconds in all (each target's last minus first observation time, summed in
// target order).
double automatic_cluster_bucket_s(double total_span_s, int parameters);

// Solves the WLS problem over the observations with used[k] true (all if used
// is empty) and computes the covariance. Fails if A is not positive definite.
Result<WlsSolution> solve_wls(std::span<const Observation> observations,
                              const std::vector<bool>& used, const BiasLayout& layout,
                              const WlsOptions& options = {});

}  // namespace radbias
