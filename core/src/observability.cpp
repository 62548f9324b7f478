#include "radbias/observability.h"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

namespace radbias {

std::string to_string(DegKind kind) { return kind == DegKind::kRaw ? "raw" : "scaled"; }

std::optional<DegKind> deg_kind_from_string(const std::string& name) {
  if (name == "raw") return DegKind::kRaw;
  if (name == "scaled") return DegKind::kScaled;
  return std::nullopt;
}

double observability(const Eigen::MatrixXd& a, DegKind kind) {
  if (a.size() == 0 || !a.allFinite()) return 0.0;
  Eigen::MatrixXd m = a;
  if (kind == DegKind::kScaled) {
    const Eigen::VectorXd d = a.diagonal();
    if ((d.array() <= 0.0).any()) return 0.0;
    const Eigen::VectorXd s = d.array().rsqrt();
    m = s.asDiagonal() * a * s.asDiagonal();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(m, Eigen::EigenvaluesOnly);
  if (eigen.info() != Eigen::Success) return 0.0;
  const Eigen::VectorXd& lambda = eigen.eigenvalues();  // ascending
  const double largest = lambda.cwiseAbs().maxCoeff();
  const double threshold =
      static_cast<double>(m.rows()) * std::numeric_limits<double>::epsilon() * largest;
  if (!(largest > 0.0) || lambda(0) <= threshold) return 0.0;
  return lambda(0) / largest;
}

}  // namespace radbias
