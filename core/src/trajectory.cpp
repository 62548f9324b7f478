#include "radbias/trajectory.h"

#include <algorithm>
#include <cmath>

namespace radbias {

CubicBSpline::CubicBSpline(double start_s, double end_s, double max_knot_spacing_s,
                           int max_intervals)
    : start_s_(start_s) {
  const double span_s = std::max(end_s - start_s, 1e-9);
  intervals_ = std::clamp(static_cast<int>(std::ceil(span_s / max_knot_spacing_s)), 1,
                          std::max(1, max_intervals));
  interval_s_ = span_s / intervals_;
}

namespace {

// The four basis values (and their derivatives in 1/interval, if asked) at
// u in interval j's own parameter (0 at its start, 1 at its end; beyond
// them the interval's cubic goes on).
void basis_at(double u, std::array<double, 4>* weights, std::array<double, 4>* derivatives) {
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double v = 1.0 - u;
  (*weights)[0] = v * v * v / 6.0;
  (*weights)[1] = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
  (*weights)[2] = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
  (*weights)[3] = u3 / 6.0;
  if (derivatives == nullptr) return;
  (*derivatives)[0] = -0.5 * v * v;
  (*derivatives)[1] = 1.5 * u2 - 2.0 * u;
  (*derivatives)[2] = -1.5 * u2 + u + 0.5;
  (*derivatives)[3] = 0.5 * u2;
}

}  // namespace

int CubicBSpline::evaluate(double time_s, std::array<double, 4>* weights) const {
  const double x =
      std::clamp((time_s - start_s_) / interval_s_, 0.0, static_cast<double>(intervals_));
  const int j = std::min(static_cast<int>(x), intervals_ - 1);
  basis_at(x - j, weights, nullptr);
  return j;
}

int CubicBSpline::evaluate(double time_s, std::array<double, 4>* weights,
                           std::array<double, 4>* derivatives) const {
  const double x = (time_s - start_s_) / interval_s_;
  const int j = std::clamp(static_cast<int>(std::floor(x)), 0, intervals_ - 1);
  basis_at(x - j, weights, derivatives);
  for (double& d : *derivatives) d /= interval_s_;
  return j;
}

Eigen::Vector3d CubicBSpline::position(double time_s, const Eigen::VectorXd& coefficients) const {
  std::array<double, 4> w{};
  const int first = evaluate(time_s, &w);
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (int k = 0; k < 4; ++k) p += w[k] * coefficients.segment<3>(3 * (first + k));
  return p;
}

}  // namespace radbias
