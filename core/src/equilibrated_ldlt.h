// Internal to radbias_core: the one factorisation and test of positive
// definiteness of the normal and information matrices (the WLS solve,
// solve_normal_equations and Deg): LDL^T of the equilibrated matrix
// S = D^-1/2 A D^-1/2 (D = diag A). The bias components differ by ten orders
// of magnitude in SI units, and equilibration keeps the factorisation
// accurate. A is positive definite here when it is finite, its diagonal is
// positive and every pivot of S is above p * eps times the largest.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <limits>

namespace radbias::detail {

template <typename Matrix = Eigen::MatrixXd>
class EquilibratedLdlt {
 public:
  using Vector = Eigen::Matrix<double, Matrix::RowsAtCompileTime, 1, Eigen::ColMajor,
                               Matrix::MaxRowsAtCompileTime, 1>;

  explicit EquilibratedLdlt(const Matrix& a) {
    const Vector d = a.diagonal();
    if (!a.allFinite() || (d.array() <= 0.0).any()) return;
    scale_ = d.array().rsqrt();
    ldlt_.compute(scale_.asDiagonal() * a * scale_.asDiagonal());
    if (ldlt_.info() != Eigen::Success) return;
    const Vector pivots = ldlt_.vectorD();
    const double tolerance = static_cast<double>(a.rows()) *
                             std::numeric_limits<double>::epsilon() * pivots.cwiseAbs().maxCoeff();
    ok_ = pivots.minCoeff() > tolerance;
  }

  // Whether A is positive definite (the rule above); solve needs it.
  bool ok() const { return ok_; }

  // A^-1 rhs.
  template <typename Rhs>
  Rhs solve(const Rhs& rhs) const {
    return scale_.asDiagonal() * ldlt_.solve(scale_.asDiagonal() * rhs);
  }

 private:
  Vector scale_;
  Eigen::LDLT<Matrix> ldlt_;
  bool ok_ = false;
};

}  // namespace radbias::detail
