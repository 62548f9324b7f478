// Internal to radbias_core: the extreme eigenpairs of a symmetric positive
// definite matrix from nearby vectors, certified, for any Eigen matrix type
// (the pruning pass uses fixed-size and stack-allocated ones).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace radbias::detail {

// Iteration budget of each block iteration: a start block from a slightly
// different matrix needs one or two steps; past a few the cluster at that end
// is wider than the block and the eigen-solver of this small size is cheaper.
constexpr int kMaxBlockIterations = 6;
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

enum class ExtremeOutcome { kConverged, kNotPositiveDefinite, kNotConverged };

// The iterations below work on blocks of k vectors (subspace iteration with
// Rayleigh-Ritz): with three radars and more, the two or three extreme
// eigenvalues of the information matrix are often nearly equal, where a
// single vector converges at the ratio of two neighbours (close to 1) and a
// block of three at the ratio to the fourth. With two radars one vector
// (k = 1) converges in a step or two and costs a third.
// p x k, column 0 the extreme Ritz vector, for a matrix type.
template <typename Matrix, int k>
using BlockOf = Eigen::Matrix<double, Matrix::RowsAtCompileTime, k, Eigen::ColMajor,
                              Matrix::MaxRowsAtCompileTime, k>;

// Orthonormalises the columns of x in place (modified Gram-Schmidt, twice);
// a column that vanishes is replaced by the unit vector least represented.
template <typename Block>
void orthonormalise(Block* x) {
  const int p = static_cast<int>(x->rows());
  for (int j = 0; j < static_cast<int>(x->cols()); ++j) {
    for (int pass = 0; pass < 2; ++pass) {
      for (int i = 0; i < j; ++i) x->col(j) -= x->col(i).dot(x->col(j)) * x->col(i);
    }
    double norm = x->col(j).norm();
    if (!(norm > 1e-8)) {
      // Replace by the coordinate axis with the least weight in the others.
      int axis = 0;
      double least = std::numeric_limits<double>::infinity();
      for (int r = 0; r < p; ++r) {
        const double weight = x->leftCols(j).row(r).squaredNorm();
        if (weight < least) {
          least = weight;
          axis = r;
        }
      }
      x->col(j).setZero();
      (*x)(axis, j) = 1.0;
      for (int pass = 0; pass < 2; ++pass) {
        for (int i = 0; i < j; ++i) x->col(j) -= x->col(i).dot(x->col(j)) * x->col(i);
      }
      norm = x->col(j).norm();
    }
    x->col(j) /= norm;
  }
}

// Rotates the orthonormal block x to the Ritz vectors of t = x^T S x,
// largest Ritz value first, and z = S x with it; returns that value.
template <typename Block>
double rotate_to_ritz(
    const Eigen::Matrix<double, Block::ColsAtCompileTime, Block::ColsAtCompileTime>& t, Block* x,
    Block* z) {
  constexpr int k = Block::ColsAtCompileTime;
  if constexpr (k == 1) {
    return t(0, 0);
  } else {
    using Small = Eigen::Matrix<double, k, k>;
    // The closed form of a 2 x 2 or 3 x 3 problem: its rounding only costs
    // an iteration, the certificates decide.
    Eigen::SelfAdjointEigenSolver<Small> ritz;
    ritz.computeDirect(0.5 * (t + t.transpose()));
    // Ascending eigenvalues: reverse so that column 0 is the largest.
    const Small rotation = ritz.eigenvectors().rowwise().reverse();
    *x = (*x * rotation).eval();
    *z = (*z * rotation).eval();
    return ritz.eigenvalues()(k - 1);
  }
}

// A block whose column 0 is v and whose other columns come from `previous`
// (a subspace of the same end), orthonormalised.
template <typename Block, typename Vector>
Block block_starting_with(const Vector& v, const Block& previous) {
  Block x = previous;
  x.col(0) = v;
  orthonormalise(&x);
  return x;
}

// lambda_max of M by certified block power iteration; lambda_min by block
// inverse iteration on the equilibrated Cholesky factor, with Rayleigh-Ritz
// on M^-1 so that 1 / (largest Ritz value) is an upper bound of lambda_min
// that keeps its relative accuracy when cond(M) is large, certified by the
// inertia of s M s - (lambda / (1 + margin)) s^2, congruent to M - sigma I but
// well conditioned. Both start from the blocks x_min and x_max (column 0
// the extreme vector), which are updated to the Ritz vectors. When an
// iteration stalls (a cluster wider than the block) that eigenvalue comes
// from a symmetric eigen-solver instead, on M for lambda_max and on M^-1 for
// lambda_min, as deg_spectrum does. On kConverged each eigenvalue is within
// a relative 1e-9 of the truth: lambda_max in [returned, returned (1 +
// 1e-9)], lambda_min in [returned / (1 + 1e-9), returned] when certified, and
// to the solver's accuracy otherwise.
template <typename Matrix, typename Block>
ExtremeOutcome extreme_eigenpairs(const Matrix& m, Block* x_min, Block* x_max, double* lambda_min,
                                  double* lambda_max) {
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, Eigen::ColMajor,
                               Matrix::MaxRowsAtCompileTime, 1>;
  constexpr int k = Block::ColsAtCompileTime;
  using Small = Eigen::Matrix<double, k, k>;
  if (!m.allFinite() || (m.diagonal().array() <= 0.0).any()) {
    return ExtremeOutcome::kNotPositiveDefinite;
  }
  const int p = static_cast<int>(m.rows());
  // Cholesky of the equilibrated s M s: it exists iff M is positive
  // definite, and serves the inverse iteration below.
  const Vector scale = m.diagonal().array().rsqrt();
  const Matrix equilibrated = scale.asDiagonal() * m * scale.asDiagonal();
  const Eigen::LLT<Matrix> llt(equilibrated);
  if (llt.info() != Eigen::Success) return ExtremeOutcome::kNotPositiveDefinite;
  Matrix work(m.rows(), m.cols());

  bool have_max = false;
  Block z(m.rows(), k);
  for (int k = 0; k < kMaxBlockIterations && !have_max; ++k) {
    z.noalias() = m * *x_max;
    const Small t = x_max->transpose() * z;
    const double quotient = rotate_to_ritz(t, x_max, &z);
    const bool certified = quotient > 0.0 && no_eigenvalue_above(m, quotient, &work);
    // The next block spans M times this one (also when certified: the
    // start block of the next call, one step closer).
    *x_max = z;
    orthonormalise(x_max);
    if (certified) {
      *lambda_max = quotient;
      have_max = true;
    }
  }
  if (!have_max) {
    const Eigen::SelfAdjointEigenSolver<Matrix> eigen(m);
    if (eigen.info() != Eigen::Success) return ExtremeOutcome::kNotConverged;
    *lambda_max = eigen.eigenvalues()(p - 1);
    *x_max = block_starting_with(Vector(eigen.eigenvectors().col(p - 1)), *x_max);
  }

  for (int k = 0; k < kMaxBlockIterations; ++k) {
    z = scale.asDiagonal() * llt.solve(scale.asDiagonal() * *x_min);
    const Small t = x_min->transpose() * z;  // Ritz on M^-1: largest <= 1 / lambda_min
    const double quotient = rotate_to_ritz(t, x_min, &z);
    if (quotient > 0.0) {
      const double sigma = 1.0 / (quotient * (1.0 + kCertificateMargin));
      work = equilibrated;
      work.diagonal() -= sigma * scale.cwiseAbs2();
      if (is_positive_definite(&work)) {
        // The block returned is M^-1 times the Ritz block: each step damps
        // the components along the large eigenvalues by lambda_min /
        // lambda, which in the raw kind's SI units (cond ~1e12) a Ritz
        // combination alone would leave large enough to spoil v^T M v.
        *x_min = z;
        orthonormalise(x_min);
        *lambda_min = 1.0 / quotient;
        return ExtremeOutcome::kConverged;
      }
    }
    *x_min = z;  // the next block spans M^-1 times this one
    orthonormalise(x_min);
  }
  // A cluster of smallest eigenvalues wider than the block: the eigen-solver
  // on M^-1, whose largest eigenvalue 1 / lambda_min it gives to its own
  // relative accuracy.
  Matrix inverse = Matrix::Identity(p, p);
  inverse = scale.asDiagonal() * llt.solve(scale.asDiagonal() * inverse);
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(0.5 * (inverse + inverse.transpose()));
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(p - 1) > 0.0)) {
    return ExtremeOutcome::kNotConverged;
  }
  *lambda_min = 1.0 / eigen.eigenvalues()(p - 1);
  *x_min = block_starting_with(Vector(eigen.eigenvectors().col(p - 1)), *x_min);
  return ExtremeOutcome::kConverged;
}

}  // namespace radbias::detail
