// Observability Deg = 1 / cond2(A) = min |lambda| / max |lambda| (method.md
// section 4), raw (SI units) or scaled (on D^-1/2 A D^-1/2, D = diag(A)).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace radbias {

enum class DegKind { kRaw, kScaled };

std::string to_string(DegKind kind);
std::optional<DegKind> deg_kind_from_string(const std::string& name);

// Deg of a symmetric matrix, in (0, 1]. A singular, indefinite or non-finite
// matrix has Deg = 0 (its equilibrated LDLT has a pivot not above p * eps
// times the largest).
double observability(const Eigen::MatrixXd& a, DegKind kind);

// The matrix whose extreme eigenvalues define Deg: A, or D^-1/2 A D^-1/2
// (p x p). Empty when the scaled kind meets a non-positive diagonal.
Eigen::MatrixXd deg_matrix(const Eigen::MatrixXd& a, DegKind kind);

// deg_matrix in place, for any Eigen matrix type (the fixed sizes of the
// pruning pass); false, and *a unchanged, when the scaled kind meets a
// non-positive diagonal.
template <typename Matrix>
bool to_deg_matrix(DegKind kind, Matrix* a) {
  if (kind == DegKind::kRaw) return true;
  if ((a->diagonal().array() <= 0.0).any()) return false;
  const auto s = a->diagonal().array().rsqrt().matrix().eval();
  *a = s.asDiagonal() * *a * s.asDiagonal();
  return true;
}

// The extreme eigenpairs of a Deg matrix M. In SI units cond(A) reaches
// 1e12, where a symmetric eigen-solver's lambda_min (absolute error about
// eps * lambda_max) keeps only a few digits; lambda_min is therefore taken
// as 1 / lambda_max(M^-1), with M^-1 from an equilibrated LDLT, which keeps
// its relative accuracy.
struct DegSpectrum {
  bool positive_definite = false;
  double lambda_min = 0.0;
  double lambda_max = 0.0;
  Eigen::VectorXd v_min;  // unit eigenvectors (p)
  Eigen::VectorXd v_max;
  double deg() const { return positive_definite ? lambda_min / lambda_max : 0.0; }
};

// From a full eigen-decomposition of M and of M^-1. (The pruning pass
// refines these after each small change instead: pruning.h.)
DegSpectrum deg_spectrum(const Eigen::MatrixXd& m);

}  // namespace radbias
