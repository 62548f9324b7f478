// Internal to radbias_core: the extreme eigenpairs of a symmetric positive
// definite matrix from nearby vectors, certified, for any Eigen matrix type
// (the pruning pass uses fixed-size and stack-allocated ones).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace radbias::detail {

// Iteration budget: a start vector from a slightly different matrix needs one
// or two steps; beyond this the gap is small and a full decomposition is
// cheaper.
constexpr int kMaxExtremeIterations = 30;
// The power iteration for lambda_max gives up sooner: past a few steps its
// eigenvalue gap is small and the eigen-solver is cheaper.
constexpr int kMaxPowerIterations = 6;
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

// True when the symmetric matrix is positive definite: a Cholesky
// factorisation of its lower triangle that stops at the first non-positive
// pivot. Plain loops, which the compiler unrolls for fixed sizes; the
// certificates below need only this yes or no.
template <typename Matrix>
bool is_positive_definite(Matrix* a) {
  const int n = static_cast<int>(a->rows());
  for (int j = 0; j < n; ++j) {
    double pivot = (*a)(j, j);
    for (int k = 0; k < j; ++k) pivot -= (*a)(j, k) * (*a)(j, k);
    if (!(pivot > 0.0)) return false;
    pivot = std::sqrt(pivot);
    (*a)(j, j) = pivot;
    for (int i = j + 1; i < n; ++i) {
      double sum = (*a)(i, j);
      for (int k = 0; k < j; ++k) sum -= (*a)(i, k) * (*a)(j, k);
      (*a)(i, j) = sum / pivot;
    }
  }
  return true;
}

// True when bound (1 + margin) I - S is positive definite, i.e. no eigenvalue
// of the symmetric S reaches bound (1 + margin). S's largest eigenvalue is
// near `bound`, so rounding (eps times it) stays far below the margin.
template <typename Matrix>
bool no_eigenvalue_above(const Matrix& s, double bound, Matrix* work) {
  *work = -s;
  work->diagonal().array() += bound * (1.0 + kCertificateMargin);
  return is_positive_definite(work);
}

// The largest eigenvalue of the symmetric S by power iteration from v: each
// Rayleigh quotient is a lower bound, accepted once the certificate shows no
// eigenvalue above it by more than the margin. False if the budget runs out.
template <typename Matrix, typename Vector>
bool certified_largest(const Matrix& s, Vector* v, double* lambda, Matrix* work,
                       int max_iterations = kMaxExtremeIterations) {
  Vector y = v->normalized();
  Vector z;
  for (int k = 0; k < max_iterations; ++k) {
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
// iteration on the equilibrated Cholesky factor, as 1 / x^T M^-1 x (an upper
// bound that keeps its relative accuracy when cond(M) is large), certified by
// the inertia of s M s - (lambda / (1 + margin)) s^2, congruent to M - sigma I
// but well conditioned. Both start from v_min and v_max, which are updated.
// When an iteration stalls (near-degenerate extreme eigenvalues) that
// eigenvalue comes from a symmetric eigen-solver instead, on M for lambda_max
// and on M^-1 for lambda_min, as deg_spectrum does. On kConverged each
// eigenvalue is within a relative 1e-9 of the truth: lambda_max in
// [returned, returned (1 + 1e-9)], lambda_min in [returned / (1 + 1e-9),
// returned] when certified, and to the solver's accuracy otherwise.
template <typename Matrix, typename Vector>
ExtremeOutcome extreme_eigenpairs(const Matrix& m, Vector* v_min, Vector* v_max, double* lambda_min,
                                  double* lambda_max) {
  if (!m.allFinite() || (m.diagonal().array() <= 0.0).any()) {
    return ExtremeOutcome::kNotPositiveDefinite;
  }
  // Cholesky of the equilibrated s M s: it exists iff M is positive
  // definite, and serves the inverse iteration below.
  const Vector scale = m.diagonal().array().rsqrt();
  const Matrix equilibrated = scale.asDiagonal() * m * scale.asDiagonal();
  const Eigen::LLT<Matrix> llt(equilibrated);
  if (llt.info() != Eigen::Success) return ExtremeOutcome::kNotPositiveDefinite;
  Matrix work(m.rows(), m.cols());
  if (!certified_largest(m, v_max, lambda_max, &work, kMaxPowerIterations)) {
    // Near-degenerate largest eigenvalues (symmetric geometries of three
    // radars and more) stall the power iteration; a symmetric eigen-solver
    // of this small size gives lambda_max to its own relative accuracy.
    const Eigen::SelfAdjointEigenSolver<Matrix> eigen(m);
    if (eigen.info() != Eigen::Success) return ExtremeOutcome::kNotConverged;
    const int p = static_cast<int>(m.rows());
    *lambda_max = eigen.eigenvalues()(p - 1);
    *v_max = eigen.eigenvectors().col(p - 1);
  }
  Vector x = v_min->normalized();
  Vector z;
  for (int k = 0; k < kMaxPowerIterations; ++k) {
    z = scale.asDiagonal() * llt.solve(scale.asDiagonal() * x);
    const double quotient = x.dot(z);  // x^T M^-1 x <= 1 / lambda_min
    if (quotient > 0.0) {
      const double sigma = 1.0 / (quotient * (1.0 + kCertificateMargin));
      work = equilibrated;
      work.diagonal() -= sigma * scale.cwiseAbs2();
      if (is_positive_definite(&work)) {
        *lambda_min = 1.0 / quotient;
        *v_min = x;
        return ExtremeOutcome::kConverged;
      }
    }
    x = z.normalized();
  }
  // Near-degenerate smallest eigenvalues: the eigen-solver on M^-1, whose
  // largest eigenvalue 1 / lambda_min it gives to its own relative accuracy.
  const int p = static_cast<int>(m.rows());
  Matrix inverse = Matrix::Identity(p, p);
  inverse = scale.asDiagonal() * llt.solve(scale.asDiagonal() * inverse);
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(0.5 * (inverse + inverse.transpose()));
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(p - 1) > 0.0)) {
    return ExtremeOutcome::kNotConverged;
  }
  *lambda_min = 1.0 / eigen.eigenvalues()(p - 1);
  *v_min = eigen.eigenvectors().col(p - 1);
  return ExtremeOutcome::kConverged;
}

}  // namespace radbias::detail
