// The Cholesky factor of a symmetric positive definite band matrix: the
// normal matrix of a segment's spline coefficients (ml_segment.h). A plot
// touches four consecutive basis functions, three coefficients each, so a
// coefficient couples only with those of the three basis functions on
// either side: 3K x 3K with a lower bandwidth of 11, whatever K. Factorising
// and solving cost O(n w^2) and O(n w) per column (w the bandwidth) instead
// of a dense matrix's O(n^3) and O(n^2).
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace radbias::ml {

template <int Bandwidth>
class BandCholesky {
 public:
  static constexpr int kBandwidth = Bandwidth;   // below the diagonal
  static constexpr int kWidth = kBandwidth + 1;  // stored entries per row

  // An n x n zero matrix.
  void reset(int n) {
    n_ = n;
    band_.assign(static_cast<std::size_t>(n) * kWidth, 0.0);
  }
  int rows() const { return n_; }

  // Entry (row, col) of the lower triangle, row - kBandwidth <= col <= row.
  // Before factorise() the matrix, after it the factor L.
  double& at(int row, int col) { return band_[index(row, col)]; }
  double at(int row, int col) const { return band_[index(row, col)]; }

  // Adds s * m to the 3 x 3 block whose top-left entry is (row, col), row >=
  // col, wholly inside the band; of a diagonal block (row == col) only its
  // lower triangle is kept.
  void add_block(int row, int col, double s, const Eigen::Matrix3d& m) {
    for (int r = 0; r < 3; ++r) {
      const int c_end = row == col ? r + 1 : 3;
      double* out = &band_[index(row + r, col)];
      for (int c = 0; c < c_end; ++c) out[c] += s * m(r, c);
    }
  }

  // L L^T = the matrix, in place. False unless it is positive definite:
  // every pivot positive and above rounding of its diagonal entry (a
  // coefficient that no data reaches, or that the others fix, leaves a
  // pivot of zero or of rounding).
  bool factorise() {
    constexpr double kRelativePivot = 64.0 * std::numeric_limits<double>::epsilon();
    for (int i = 0; i < n_; ++i) {
      const int first = std::max(0, i - kBandwidth);
      double* row_i = &band_[index(i, first)];
      for (int j = first; j < i; ++j) {
        const int from = std::max(first, j - kBandwidth);
        const double* row_j = &band_[index(j, from)];
        const double* ri = row_i + (from - first);
        double sum = row_i[j - first];
        for (int k = 0; k < j - from; ++k) sum -= ri[k] * row_j[k];
        row_i[j - first] = sum / row_j[j - from];
      }
      double pivot = row_i[i - first];
      const double diagonal = pivot;
      for (int k = 0; k < i - first; ++k) pivot -= row_i[k] * row_i[k];
      if (!(pivot > kRelativePivot * std::abs(diagonal)) || !std::isfinite(pivot)) return false;
      row_i[i - first] = std::sqrt(pivot);
    }
    return true;
  }

  // X = L^-1 X, each column of x (n rows). x is an Eigen expression
  // written in place: a matrix, a vector or a block of one, as Eigen's
  // documentation writes such arguments. A row-major x is solved a row at a
  // time, the updates vectorised along its rows: the way for many columns.
  template <typename Derived>
  void solve_lower(const Eigen::MatrixBase<Derived>& x_in) const {
    auto& x = const_cast<Eigen::MatrixBase<Derived>&>(x_in);
    if constexpr (Derived::IsRowMajor) {
      for (int i = 0; i < n_; ++i) {
        const int first = std::max(0, i - kBandwidth);
        const double* row_i = &band_[index(i, first)];
        for (int k = first; k < i; ++k) x.row(i) -= row_i[k - first] * x.row(k);
        x.row(i) /= row_i[i - first];
      }
    } else {
      for (Eigen::Index c = 0; c < x.cols(); ++c) {
        for (int i = 0; i < n_; ++i) {
          const int first = std::max(0, i - kBandwidth);
          const double* row_i = &band_[index(i, first)];
          double sum = x(i, c);
          for (int k = first; k < i; ++k) sum -= row_i[k - first] * x(k, c);
          x(i, c) = sum / row_i[i - first];
        }
      }
    }
  }

  // X = L^-T X, as solve_lower.
  template <typename Derived>
  void solve_upper(const Eigen::MatrixBase<Derived>& x_in) const {
    auto& x = const_cast<Eigen::MatrixBase<Derived>&>(x_in);
    if constexpr (Derived::IsRowMajor) {
      for (int i = n_ - 1; i >= 0; --i) {
        const int first = std::max(0, i - kBandwidth);
        const double* row_i = &band_[index(i, first)];
        x.row(i) /= row_i[i - first];
        for (int k = first; k < i; ++k) x.row(k) -= row_i[k - first] * x.row(i);
      }
    } else {
      for (Eigen::Index c = 0; c < x.cols(); ++c) {
        for (int i = n_ - 1; i >= 0; --i) {
          const int first = std::max(0, i - kBandwidth);
          const double* row_i = &band_[index(i, first)];
          x(i, c) /= row_i[i - first];
          const double xi = x(i, c);
          for (int k = first; k < i; ++k) x(k, c) -= row_i[k - first] * xi;
        }
      }
    }
  }

 private:
  std::size_t index(int row, int col) const {
    return static_cast<std::size_t>(row) * kWidth +
           static_cast<std::size_t>(col - row + kBandwidth);
  }

  int n_ = 0;
  // Row i holds columns i - kBandwidth .. i at 0 .. kBandwidth (those left
  // of column 0 unused).
  std::vector<double> band_;
};

// The spline's normal matrix: 3 coefficients per basis function, four
// basis functions per plot.
using SplineCholesky = BandCholesky<11>;

}  // namespace radbias::ml
