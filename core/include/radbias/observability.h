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
// matrix has Deg = 0: its smallest eigenvalue is not above p * eps * the
// largest.
double observability(const Eigen::MatrixXd& a, DegKind kind);

}  // namespace radbias
