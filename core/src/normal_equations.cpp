#include "radbias/normal_equations.h"

namespace radbias {

void add_contribution(const Observation& obs, const BiasLayout& layout, double sign,
                      Eigen::MatrixXd* a, Eigen::VectorXd* b) {
  const int q = layout.per_radar();
  const int oa = layout.offset(obs.radar_a);
  const int ob = layout.offset(obs.radar_b);
  const auto h_a = obs.h_a.leftCols(q);
  const auto h_b = obs.h_b.leftCols(q);
  // H = [.. h_a .. -h_b ..]: four q x q blocks of H^T Q H, two of H^T Q Z.
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 4, 3> qa = h_a.transpose() * obs.weight;
  const Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 4, 3> qb = h_b.transpose() * obs.weight;
  const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4> ab = qa * h_b;
  a->block(oa, oa, q, q) += sign * (qa * h_a);
  a->block(ob, ob, q, q) += sign * (qb * h_b);
  a->block(oa, ob, q, q) -= sign * ab;
  a->block(ob, oa, q, q) -= sign * ab.transpose();
  if (b == nullptr) return;
  b->segment(oa, q) += sign * (qa * obs.z_m);
  b->segment(ob, q) -= sign * (qb * obs.z_m);
}

NormalEquations::NormalEquations(const BiasLayout& layout)
    : layout_(layout),
      a_(Eigen::MatrixXd::Zero(layout.size(), layout.size())),
      b_(Eigen::VectorXd::Zero(layout.size())) {}

void NormalEquations::accumulate(const Observation& observation, double sign) {
  add_contribution(observation, layout_, sign, &a_, &b_);
  count_ += sign > 0 ? 1 : -1;
}

void NormalEquations::contribution(const Observation& observation, const BiasLayout& layout,
                                   Eigen::MatrixXd* information, Eigen::VectorXd* score) {
  *information = Eigen::MatrixXd::Zero(layout.size(), layout.size());
  *score = Eigen::VectorXd::Zero(layout.size());
  add_contribution(observation, layout, 1.0, information, score);
}

}  // namespace radbias
