// Internal to radbias_core: the extreme eigenpairs of a symmetric positive
// definite matrix from nearby vectors, certified, for any Eigen matrix type
// (the pruning pass uses fixed-size and stack-allocated ones).
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace radbias::detail {

// Iteration budget of each block iteration: a start block from a slightly
// different matrix needs one or two steps; past a few the cluster at that end
// is wider than the block and the eigen-solver of this small size is cheaper.
constexpr int kMaxBlockIterations = 6;
// The relative width within which the certificates bound each eigenvalue.
constexpr double kCertificateMargin = 1e-9;

// The size of a square matrix type, a compile-time constant when it has one
// (the loops below then unroll completely).
template <typename Matrix>
int size_of(const Matrix& a) {
  if constexpr (Matrix::RowsAtCompileTime != Eigen::Dynamic) {
    return Matrix::RowsAtCompileTime;
  } else {
    return static_cast<int>(a.rows());
  }
}

// True when the symmetric matrix is positive definite: an LDL^T
// factorisation of its lower triangle that stops at the first pivot d_j
// that is not positive. Plain loops, which the compiler unrolls for fixed
// sizes, and no square roots: at 9 x 9 this is three times as fast as
// Eigen's LLT. It leaves D on the diagonal and L D below it (entry (i, j)
// is L_ij d_j), which ldl_solve takes; the certificates below need only the
// yes or no.
template <typename Matrix>
bool is_positive_definite(Matrix* a) {
  const int n = size_of(*a);
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, Eigen::ColMajor,
                               Matrix::MaxRowsAtCompileTime, 1>;
  Vector inverse(n);  // 1 / d_k
#pragma GCC unroll 16
  for (int j = 0; j < n; ++j) {
    double pivot = (*a)(j, j);
#pragma GCC unroll 16
    for (int k = 0; k < j; ++k) pivot -= (*a)(j, k) * (*a)(j, k) * inverse(k);
    if (!(pivot > 0.0)) return false;
    (*a)(j, j) = pivot;
    inverse(j) = 1.0 / pivot;
#pragma GCC unroll 16
    for (int i = j + 1; i < n; ++i) {
      double sum = (*a)(i, j);
#pragma GCC unroll 16
      for (int k = 0; k < j; ++k) sum -= (*a)(i, k) * (*a)(j, k) * inverse(k);
      (*a)(i, j) = sum;
    }
  }
  return true;
}

// Solves L D L^T y = b for every column of b in place, with `factor` as
// is_positive_definite leaves it. Plain loops for the same reason: Eigen's
// triangular solver takes its blocked, dynamic-size path even for these
// 9 x 3 systems. The columns of b go side by side (independent chains).
template <typename Matrix, typename Block>
void ldl_solve(const Matrix& factor, Block* b) {
  const int n = size_of(factor);
  const int columns = Block::ColsAtCompileTime != Eigen::Dynamic ? Block::ColsAtCompileTime
                                                                 : static_cast<int>(b->cols());
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, Eigen::ColMajor,
                               Matrix::MaxRowsAtCompileTime, 1>;
  const Vector inverse = factor.diagonal().cwiseInverse();
  Block y = *b;  // a local copy: no aliasing with factor for the compiler to fear
  // Forward: y <- D^-1 L^-1 b, with L_ik = factor(i, k) / d_k.
#pragma GCC unroll 16
  for (int k = 0; k < n; ++k) {
    for (int c = 0; c < columns; ++c) y(k, c) *= inverse(k);
#pragma GCC unroll 16
    for (int i = k + 1; i < n; ++i) {
      for (int c = 0; c < columns; ++c) y(i, c) -= factor(i, k) * y(k, c);
    }
  }
  // Backward: y <- L^-T y.
#pragma GCC unroll 16
  for (int i = n - 1; i >= 0; --i) {
    for (int c = 0; c < columns; ++c) {
      double sum = 0.0;
#pragma GCC unroll 16
      for (int k = i + 1; k < n; ++k) sum += factor(k, i) * y(k, c);
      y(i, c) -= sum * inverse(i);
    }
  }
  *b = y;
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

// Orthonormalises the columns of x in place (modified Gram-Schmidt; a
// second pass for a column whose first pass removed more than 1 - 1/sqrt(2)
// of its norm, the Daniel-Gragg-Kaufman-Stewart criterion: "twice is
// enough"); a column that vanishes is replaced by the unit vector least
// represented. The blocks here come from one iteration step and are nearly
// orthogonal already, so the second pass is rarely needed.
template <typename Block>
void orthonormalise(Block* x) {
  // The criterion on squared norms: norm > before / sqrt(2) without the
  // square roots, which would lengthen the chain of dependent operations.
  constexpr double kReorthogonalise2 = 0.5;
  const int p = static_cast<int>(x->rows());
  for (int j = 0; j < static_cast<int>(x->cols()); ++j) {
    const double before2 = j > 0 ? x->col(j).squaredNorm() : 0.0;
    for (int i = 0; i < j; ++i) x->col(j) -= x->col(i).dot(x->col(j)) * x->col(i);
    double norm2 = x->col(j).squaredNorm();
    if (j > 0 && !(norm2 > kReorthogonalise2 * before2)) {
      for (int i = 0; i < j; ++i) x->col(j) -= x->col(i).dot(x->col(j)) * x->col(i);
      norm2 = x->col(j).squaredNorm();
    }
    double norm = std::sqrt(norm2);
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
    x->col(j) *= 1.0 / norm;
  }
}

// The largest eigenvalue of the symmetric 3 x 3 matrix t, by the closed form
// of its characteristic cubic (the trigonometric solution, after the shift
// by trace / 3 that keeps it accurate for clustered eigenvalues), and a unit
// eigenvector of it from the cross products of the rows of t - value I.
// False when that eigenvector is not well determined (a repeated largest
// eigenvalue, or t a multiple of I) or t is not finite.
inline bool largest_eigenpair(const Eigen::Matrix3d& t, double* value, Eigen::Vector3d* vector) {
  const double shift = t.trace() / 3.0;
  const double off = t(0, 1) * t(0, 1) + t(0, 2) * t(0, 2) + t(1, 2) * t(1, 2);
  const Eigen::Vector3d d = t.diagonal().array() - shift;
  const double spread2 = d.squaredNorm() + 2.0 * off;
  if (!(spread2 > 0.0) || !std::isfinite(spread2)) return false;
  const double spread = std::sqrt(spread2 / 6.0);
  Eigen::Matrix3d b = t;
  b.diagonal().array() -= shift;
  b /= spread;
  const double half_determinant = std::clamp(b.determinant() / 2.0, -1.0, 1.0);
  *value = shift + 2.0 * spread * std::cos(std::acos(half_determinant) / 3.0);
  Eigen::Matrix3d s = t;
  s.diagonal().array() -= *value;
  const Eigen::Vector3d crosses[3] = {s.row(0).cross(s.row(1)), s.row(0).cross(s.row(2)),
                                      s.row(1).cross(s.row(2))};
  int best = 0;
  for (int i = 1; i < 3; ++i) {
    if (crosses[i].squaredNorm() > crosses[best].squaredNorm()) best = i;
  }
  const double norm2 = crosses[best].squaredNorm();
  // Rows of t - value I of rank 1 (or less): no single eigenvector.
  const double scale2 = s.squaredNorm();
  if (!(norm2 > 1e-20 * scale2 * scale2)) return false;
  *vector = crosses[best] / std::sqrt(norm2);
  return true;
}

// With z = S x for an orthonormal block x and t = x^T S x, rotates z so
// that its column 0 is S times the Ritz vector of the largest Ritz value of
// t, and returns that value; the other columns keep the span. (x itself is
// not needed again: the iterations go on from z.)
template <typename Block>
double rotate_to_ritz(
    const Eigen::Matrix<double, Block::ColsAtCompileTime, Block::ColsAtCompileTime>& t, Block* z) {
  constexpr int k = Block::ColsAtCompileTime;
  if constexpr (k == 1) {
    return t(0, 0);
  } else {
    using Small = Eigen::Matrix<double, k, k>;
    const Small symmetric = 0.5 * (t + t.transpose());
    if constexpr (k == 3) {
      // Only the extreme Ritz pair matters (the subspace iteration needs the
      // span, the bounds column 0): column 0 becomes z r, and the columns of
      // z but the one r leans on most keep the span.
      double value = 0.0;
      Eigen::Vector3d r;
      if (largest_eigenpair(symmetric, &value, &r)) {
        int replaced = 0;
        r.cwiseAbs().maxCoeff(&replaced);
        Block rotated(z->rows(), k);
        rotated.col(0) = z->lazyProduct(r);
        for (int i = 0, column = 1; i < k; ++i) {
          if (i != replaced) rotated.col(column++) = z->col(i);
        }
        *z = rotated;
        return value;
      }
    }
    // The closed form of a 2 x 2 or 3 x 3 problem: its rounding only costs
    // an iteration, the certificates decide.
    Eigen::SelfAdjointEigenSolver<Small> ritz;
    ritz.computeDirect(symmetric);
    // Ascending eigenvalues: reverse so that column 0 is the largest.
    const Small rotation = ritz.eigenvectors().rowwise().reverse();
    *z = z->lazyProduct(rotation).eval();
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
// inverse iteration on the equilibrated LDL^T factor, with Rayleigh-Ritz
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
  // LDL^T of the equilibrated s M s: it exists iff M is positive
  // definite, and serves the inverse iteration below.
  const Vector scale = m.diagonal().array().rsqrt();
  const Matrix equilibrated = scale.asDiagonal() * m * scale.asDiagonal();
  Matrix factor = equilibrated;
  if (!is_positive_definite(&factor)) return ExtremeOutcome::kNotPositiveDefinite;
  // s M^-1 s y for every column y of a block, in place.
  auto solve_scaled = [&](auto* y) {
    *y = scale.asDiagonal() * *y;
    ldl_solve(factor, y);
    *y = scale.asDiagonal() * *y;
  };
  Matrix work(m.rows(), m.cols());

  bool have_max = false;
  Block z(m.rows(), k);
  for (int k = 0; k < kMaxBlockIterations && !have_max; ++k) {
    // Lazy (coefficient-wise) products: at these sizes Eigen's general
    // product would pack and block as for large matrices.
    z.noalias() = m.lazyProduct(*x_max);
    const Small t = x_max->transpose().lazyProduct(z);
    const double quotient = rotate_to_ritz(t, &z);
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
    z = *x_min;
    solve_scaled(&z);
    const Small t = x_min->transpose().lazyProduct(z);  // Ritz on M^-1: largest <= 1 / lambda_min
    const double quotient = rotate_to_ritz(t, &z);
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
  solve_scaled(&inverse);
  const Eigen::SelfAdjointEigenSolver<Matrix> eigen(0.5 * (inverse + inverse.transpose()));
  if (eigen.info() != Eigen::Success || !(eigen.eigenvalues()(p - 1) > 0.0)) {
    return ExtremeOutcome::kNotConverged;
  }
  *lambda_min = 1.0 / eigen.eigenvalues()(p - 1);
  *x_min = block_starting_with(Vector(eigen.eigenvectors().col(p - 1)), *x_min);
  return ExtremeOutcome::kConverged;
}

}  // namespace radbias::detail
