// The normal equations A = sum_k H_k^T Q_k H_k, b = sum_k H_k^T Q_k Z_k
// (method.md section 4), summed observation by observation. Pruning takes
// one observation's share out of such sums (add_information below, with a
// sign of -1).
#pragma once

#include <Eigen/Core>
#include <algorithm>

#include "radbias/observation.h"

namespace radbias {

class NormalEquations {
 public:
  explicit NormalEquations(const BiasLayout& layout);

  void add(const Observation& observation);
  // Adds the sums of another set of observations of the same layout: the
  // equations of the union of two disjoint sets.
  void add(const NormalEquations& other);

  const BiasLayout& layout() const { return layout_; }
  const Eigen::MatrixXd& a() const { return a_; }  // p x p
  const Eigen::VectorXd& b() const { return b_; }  // p
  int count() const { return count_; }

  // C_k = H_k^T Q_k H_k (p x p) and c_k = H_k^T Q_k Z_k (p) of one observation.
  static void contribution(const Observation& observation, const BiasLayout& layout,
                           Eigen::MatrixXd* information, Eigen::VectorXd* score);

 private:
  BiasLayout layout_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
  int count_ = 0;
};

// Adds sign * C_k and sign * c_k of one observation into (a, b) in place;
// b may be null when only the information matters.
void add_contribution(const Observation& observation, const BiasLayout& layout, double sign,
                      Eigen::MatrixXd* a, Eigen::VectorXd* b);

namespace detail {
// The four q x q blocks of sign * H^T Q H; Q is the number of unknowns per
// radar (3, 4 or 5 with the elevation and time offsets).
template <int Q, typename Matrix>
void add_information_blocks(const Observation& obs, const BiasLayout& layout, double sign,
                            Matrix* a) {
  const int q = layout.per_radar();
  const int oa = layout.offset(obs.radar_a);
  const int ob = layout.offset(obs.radar_b);
  const auto h_a = obs.h_a.template leftCols<Q>(q);
  const auto h_b = obs.h_b.template leftCols<Q>(q);
  const Eigen::Matrix<double, Q, 3> qa = h_a.transpose() * obs.weight;
  const Eigen::Matrix<double, Q, 3> qb = h_b.transpose() * obs.weight;
  const Eigen::Matrix<double, Q, Q> ab = qa * h_b;
  a->template block<Q, Q>(oa, oa, q, q) += sign * (qa * h_a);
  a->template block<Q, Q>(ob, ob, q, q) += sign * (qb * h_b);
  a->template block<Q, Q>(oa, ob, q, q) -= sign * ab;
  a->template block<Q, Q>(ob, oa, q, q) -= sign * ab.transpose();
}
}  // namespace detail

// Adds sign * C_k into any p x p Eigen matrix (H = [.. h_a .. -h_b ..]:
// four q x q blocks of H^T Q H).
template <typename Matrix>
void add_information(const Observation& obs, const BiasLayout& layout, double sign, Matrix* a) {
  switch (layout.per_radar()) {
    case 3:
      detail::add_information_blocks<3>(obs, layout, sign, a);
      break;
    case 4:
      detail::add_information_blocks<4>(obs, layout, sign, a);
      break;
    default:
      detail::add_information_blocks<5>(obs, layout, sign, a);
  }
}

// The held time offset (BiasLayout::gauge_index) has a zero row and column
// in every normal matrix; this gives it a decoupled diagonal entry, so that
// the matrix can be factorised and the solve keeps that offset where it is
// (its right-hand side is zero). The entry is the largest other diagonal
// entry: it lies inside the spectrum of the rest, so Deg (either kind) is
// that of the determinable unknowns alone. Does nothing without time offsets.
template <typename Matrix>
void fix_time_gauge(const BiasLayout& layout, Matrix* a) {
  const int g = layout.gauge_index();
  if (g < 0) return;
  a->row(g).setZero();
  a->col(g).setZero();
  double largest = 0.0;
  for (int k = 0; k < a->rows(); ++k) largest = std::max(largest, (*a)(k, k));
  (*a)(g, g) = largest > 0.0 ? largest : 1.0;
}

// Zeroes the held time offset's row and column of a covariance: that
// offset is held, not estimated.
template <typename Matrix>
void clear_time_gauge(const BiasLayout& layout, Matrix* covariance) {
  const int g = layout.gauge_index();
  if (g < 0) return;
  covariance->row(g).setZero();
  covariance->col(g).setZero();
}

}  // namespace radbias
