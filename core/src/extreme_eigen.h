// Internal to radbias_core: the extreme eigenpairs of a symmetric positive
// definite matrix from nearby vectors, certified, for any Eigen matrix type
// (the pruning pass uses fixed-size and stack-allocated ones).
#pragma once

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>

namespace radbias::detail {

// Iteration budget: a start vector from a slightly different matrix needs one
// or two steps; beyond this the gap is small and a full decomposition is
// cheaper.
constexpr int kMaxExtremeIterations = 30;
// The relative width within which the certificates bound each eigenvalue.
constexpr double kCertificateMargin = 1e-9;

// LDLT of the equilibrated s M s (s = diag(M)^-1/2); false if M is not
// positive definite (a pivot not above p * eps times the largest).
template <typename Matrix, typename Vector>
bool factorise_equilibrated(const Matrix& m, Vector* scale, Eigen::LDLT<Matrix>* ldlt) {
  if (!m.allFinite() || (m.diagonal().array() <= 0.0).any()) return false;
  *scale = m.diagonal().array().rsqrt();
  ldlt->compute(scale->asDiagonal() * m * scale->asDiagonal());
  if (ldlt->info() != Eigen::Success) return false;
  const double tolerance = static_cast<double>(m.rows()) * std::numeric_limits<double>::epsilon() *
                           ldlt->vectorD().cwiseAbs().maxCoeff();
  return ldlt->vectorD().minCoeff() > tolerance;
}

// True when bound (1 + margin) I - S is positive definite, i.e. no eigenvalue
// of the symmetric S reaches bound (1 + margin). S's largest eigenvalue is
// near `bound`, so rounding (eps times it) stays far below the margin.
template <typename Matrix>
bool no_eigenvalue_above(const Matrix& s, double bound, Matrix* work) {
  *work = -s;
  work->diagonal().array() += bound * (1.0 + kCertificateMargin);
  // A Cholesky factorisation exists iff the matrix is positive definite.
  return Eigen::LLT<Matrix>(*work).info() == Eigen::Success;
}

// The largest eigenvalue of the symmetric S by power iteration from v: each
// Rayleigh quotient is a lower bound, accepted once the certificate shows no
// eigenvalue above it by more than the margin. False if the budget runs out.
template <typename Matrix, typename Vector>
bool certified_largest(const Matrix& s, Vector* v, double* lambda, Matrix* work) {
  Vector y = v->normalized();
  Vector z;
  for (int k = 0; k < kMaxExtremeIterations; ++k) {
    z.noalias() = s * y;
    const double quotient = y.dot(z);
    if (quotient > 0.0 && no_eigenvalue_above(s, quotient, work)) {
      *lambda = quotient;
      *v = y;
      return true;
    }
    y = z.normalized();
  }
  return false;
}

enum class ExtremeOutcome { kConverged, kNotPositiveDefinite, kNotConverged };

// lambda_max of M by certified power iteration; lambda_min by inverse
// iteration on the equilibrated LDLT, as 1 / x^T M^-1 x (an upper bound that
// keeps its relative accuracy when cond(M) is large), certified by the
// inertia of s M s - (lambda / (1 + margin)) s^2, congruent to M - sigma I but
// well conditioned. Both start from v_min and v_max, which are updated. On
// kConverged lambda_max lies in [returned, returned (1 + 1e-9)] and
// lambda_min in [returned / (1 + 1e-9), returned].
template <typename Matrix, typename Vector>
ExtremeOutcome extreme_eigenpairs(const Matrix& m, Vector* v_min, Vector* v_max, double* lambda_min,
                                  double* lambda_max) {
  Vector scale;
  Eigen::LDLT<Matrix> ldlt;
  if (!factorise_equilibrated(m, &scale, &ldlt)) return ExtremeOutcome::kNotPositiveDefinite;
  Matrix work(m.rows(), m.cols());
  if (!certified_largest(m, v_max, lambda_max, &work)) return ExtremeOutcome::kNotConverged;
  const Matrix equilibrated = scale.asDiagonal() * m * scale.asDiagonal();
  Vector x = v_min->normalized();
  Vector z;
  for (int k = 0; k < kMaxExtremeIterations; ++k) {
    z = scale.asDiagonal() * ldlt.solve(scale.asDiagonal() * x);
    const double quotient = x.dot(z);  // x^T M^-1 x <= 1 / lambda_min
    if (quotient > 0.0) {
      const double sigma = 1.0 / (quotient * (1.0 + kCertificateMargin));
      work = equilibrated;
      work.diagonal() -= sigma * scale.cwiseAbs2();
      if (Eigen::LLT<Matrix>(work).info() == Eigen::Success) {
        *lambda_min = 1.0 / quotient;
        *v_min = x;
        return ExtremeOutcome::kConverged;
      }
    }
    x = z.normalized();
  }
  return ExtremeOutcome::kNotConverged;
}

}  // namespace radbias::detail
