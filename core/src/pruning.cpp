#include "radbias/pruning.h"

#include "radbias/normal_equations.h"

namespace radbias {

PruneResult prune_observations(const std::vector<Observation>& observations,
                               const BiasLayout& layout, DegKind kind) {
  PruneResult result;
  result.kept.assign(observations.size(), true);
  NormalEquations normal(layout);
  for (const Observation& obs : observations) normal.add(obs);
  Eigen::MatrixXd a = normal.a();
  double deg = observability(a, kind);
  result.deg_before = deg;
  // Steps a-d: one pass in arrival order; A(k) shrinks as observations go.
  Eigen::MatrixXd a_without(a.rows(), a.cols());
  for (std::size_t m = 0; m < observations.size(); ++m) {
    a_without = a;
    add_contribution(observations[m], layout, -1.0, &a_without, nullptr);
    const double deg_without = observability(a_without, kind);
    if (deg_without > deg) {
      result.kept[m] = false;
      ++result.dropped;
      a.swap(a_without);
      deg = deg_without;
    }
  }
  result.deg_after = deg;
  return result;
}

}  // namespace radbias
