// A target's trajectory as a smooth nuisance of the ml method (method.md
// section 7): a uniform cubic B-spline of ECEF position over a time span.
#pragma once

#include <Eigen/Core>
#include <array>

namespace radbias {

class CubicBSpline {
 public:
  // Uniform knots over [start_s, end_s] (end_s > start_s), intervals of at most
  // max_knot_spacing_s but at most max_intervals of them.
  CubicBSpline(double start_s, double end_s, double max_knot_spacing_s, int max_intervals);

  // Number of basis functions K; the coefficients are 3K (x, y, z per basis).
  int basis_count() const { return intervals_ + 3; }

  // The four non-zero basis values at time_s and the index of the first;
  // times outside the span are clamped to it.
  int evaluate(double time_s, std::array<double, 4>* weights) const;
  // The same with d(weight)/d(time) (1/s) in *derivatives; a time outside
  // the span extends the cubic of the nearest interval instead of clamping
  // (a plot whose time correction moves it just past the ends).
  int evaluate(double time_s, std::array<double, 4>* weights,
               std::array<double, 4>* derivatives) const;

  // Position (ECEF, m) from coefficients (3K: basis k at rows 3k..3k+2).
  Eigen::Vector3d position(double time_s, const Eigen::VectorXd& coefficients) const;

 private:
  double start_s_;
  double interval_s_;
  int intervals_;
};

}  // namespace radbias
