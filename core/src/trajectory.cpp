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

int CubicBSpline::evaluate(double time_s, std::array<double, 4>* weights) const {
  const double x =
      std::clamp((time_s - start_s_) / interval_s_, 0.0, static_cast<double>(intervals_));
  const int j = std::min(static_cast<int>(x), intervals_ - 1);
  const double u = x - j;
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double v = 1.0 - u;
  (*weights)[0] = v * v * v / 6.0;
  (*weights)[1] = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
  (*weights)[2] = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
  (*weights)[3] = u3 / 6.0;
  return j;
}

int CubicBSpline::evaluate(double time_s, std::array<double, 4>* weights,
                           std::array<double, 4>* derivatives) const {
  const double x = (time_s - start_s_) / interval_s_;
  const int j = std::clamp(static_cast<int>(std::floor(x)), 0, intervals_ - 1);
  const double u = x - j;
  const double u2 = u * u;
  const double u3 = u2 * u;
  const double v = 1.0 - u;
  (*weights)[0] = v * v * v / 6.0;
  (*weights)[1] = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
  (*weights)[2] = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0;
  (*weights)[3] = u3 / 6.0;
  const double per_s = 1.0 / interval_s_;
  (*derivatives)[0] = -0.5 * v * v * per_s;
  (*derivatives)[1] = (1.5 * u2 - 2.0 * u) * per_s;
  (*derivatives)[2] = (-1.5 * u2 + u + 0.5) * per_s;
  (*derivatives)[3] = 0.5 * u2 * per_s;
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
