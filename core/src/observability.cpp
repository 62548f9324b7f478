#include "radbias/observability.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <limits>

#include "equilibrated_ldlt.h"
#include "extreme_eigen.h"

namespace radbias {

std::string to_string(DegKind kind) { return kind == DegKind::kRaw ? "raw" : "scaled"; }

std::optional<DegKind> deg_kind_from_string(const std::string& name) {
  if (name == "raw") return DegKind::kRaw;
  if (name == "scaled") return DegKind::kScaled;
  return std::nullopt;
}

Eigen::MatrixXd deg_matrix(const Eigen::MatrixXd& a, DegKind kind) {
  Eigen::MatrixXd m = a;
  if (!to_deg_matrix(kind, &m)) return {};
  return m;
}

DegSpectrum deg_spectrum(const Eigen::MatrixXd& m) {
  DegSpectrum spectrum;
  if (m.size() == 0) return spectrum;
  const detail::EquilibratedLdlt<> ldlt(m);
  if (!ldlt.ok()) return spectrum;
  const int p = static_cast<int>(m.rows());
  const Eigen::MatrixXd inverse = ldlt.solve(Eigen::MatrixXd(Eigen::MatrixXd::Identity(p, p)));
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> of_m(m);
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> of_inverse(0.5 *
                                                                  (inverse + inverse.transpose()));
  if (of_m.info() != Eigen::Success || of_inverse.info() != Eigen::Success) return spectrum;
  spectrum.lambda_max = of_m.eigenvalues()(p - 1);
  spectrum.v_max = of_m.eigenvectors().col(p - 1);
  spectrum.lambda_min = 1.0 / of_inverse.eigenvalues()(p - 1);
  spectrum.v_min = of_inverse.eigenvectors().col(p - 1);
  spectrum.positive_definite = spectrum.lambda_max > 0.0 && spectrum.lambda_min > 0.0;
  return spectrum;
}

double observability(const Eigen::MatrixXd& a, DegKind kind) {
  if (a.size() == 0 || !a.allFinite()) return 0.0;
  return deg_spectrum(deg_matrix(a, kind)).deg();
}

}  // namespace radbias
