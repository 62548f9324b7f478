#include "radbias/normal_equations.h"

namespace radbias {

void add_contribution(const Observation& obs, const BiasLayout& layout, double sign,
                      Eigen::MatrixXd* a, Eigen::VectorXd* b) {
  add_information(obs, layout, sign, a);
  if (b == nullptr) return;
  const int q = layout.per_radar();
  const Eigen::Vector3d qz = obs.weight * obs.z_m;
  b->segment(layout.offset(obs.radar_a), q) += sign * (obs.h_a.leftCols(q).transpose() * qz);
  b->segment(layout.offset(obs.radar_b), q) -= sign * (obs.h_b.leftCols(q).transpose() * qz);
}

NormalEquations::NormalEquations(const BiasLayout& layout)
    : layout_(layout),
      a_(Eigen::MatrixXd::Zero(layout.size(), layout.size())),
      b_(Eigen::VectorXd::Zero(layout.size())) {}

// (C_k, c_k) added in the four non-zero q x q blocks only.
void NormalEquations::add(const Observation& observation) {
  add_contribution(observation, layout_, 1.0, &a_, &b_);
  ++count_;
}

void NormalEquations::add(const NormalEquations& other) {
  a_ += other.a_;
  b_ += other.b_;
  count_ += other.count_;
}

void NormalEquations::contribution(const Observation& observation, const BiasLayout& layout,
                                   Eigen::MatrixXd* information, Eigen::VectorXd* score) {
  *information = Eigen::MatrixXd::Zero(layout.size(), layout.size());
  *score = Eigen::VectorXd::Zero(layout.size());
  add_contribution(observation, layout, 1.0, information, score);
}

}  // namespace radbias
