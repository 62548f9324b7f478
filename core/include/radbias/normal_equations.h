// The normal equations A = sum_k H_k^T Q_k H_k, b = sum_k H_k^T Q_k Z_k
// (method.md section 4), kept so that any observation's contribution can be
// removed again (pruning, a sliding window).
#pragma once

#include <Eigen/Core>

#include "radbias/observation.h"

namespace radbias {

class NormalEquations {
 public:
  explicit NormalEquations(const BiasLayout& layout);

  void add(const Observation& observation) { accumulate(observation, 1.0); }
  void remove(const Observation& observation) { accumulate(observation, -1.0); }

  const BiasLayout& layout() const { return layout_; }
  const Eigen::MatrixXd& a() const { return a_; }  // p x p
  const Eigen::VectorXd& b() const { return b_; }  // p
  int count() const { return count_; }

  // C_k = H_k^T Q_k H_k (p x p) and c_k = H_k^T Q_k Z_k (p) of one observation.
  static void contribution(const Observation& observation, const BiasLayout& layout,
                           Eigen::MatrixXd* information, Eigen::VectorXd* score);

 private:
  // Adds sign * (C_k, c_k), touching only the four non-zero q x q blocks.
  void accumulate(const Observation& observation, double sign);

  BiasLayout layout_;
  Eigen::MatrixXd a_;
  Eigen::VectorXd b_;
  int count_ = 0;
};

// Adds sign * C_k and sign * c_k of one observation into (a, b) in place;
// b may be null when only the information matters.
void add_contribution(const Observation& observation, const BiasLayout& layout, double sign,
                      Eigen::MatrixXd* a, Eigen::VectorXd* b);

}  // namespace radbias
