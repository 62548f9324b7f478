#include "radbias/monte_carlo.h"

#include <algorithm>
#include <cmath>

namespace radbias {

Moments moments_of(std::span<const double> values) {
  Moments m;
  if (values.empty()) return m;
  double sum = 0.0;
  for (double v : values) sum += v;
  m.mean = sum / static_cast<double>(values.size());
  if (values.size() > 1) {
    double squares = 0.0;
    for (double v : values) squares += (v - m.mean) * (v - m.mean);
    m.std = std::sqrt(squares / static_cast<double>(values.size() - 1));
  }
  m.min = *std::min_element(values.begin(), values.end());
  m.max = *std::max_element(values.begin(), values.end());
  return m;
}

ParameterStats parameter_stats(std::span<const double> values, std::span<const double> reported_std,
                               double truth, double crlb_std) {
  ParameterStats p;
  p.truth = truth;
  p.crlb_std = crlb_std;
  p.estimate = moments_of(values);
  p.reported_std_mean = moments_of(reported_std).mean;
  if (!values.empty()) {
    double squares = 0.0;
    double covered = 0.0;
    for (std::size_t r = 0; r < values.size(); ++r) {
      const double error = values[r] - truth;
      squares += error * error;
      if (std::abs(error) <= 2.0 * reported_std[r]) covered += 1.0;
    }
    const auto n = static_cast<double>(values.size());
    p.rmse = std::sqrt(squares / n);
    p.coverage_2sigma = covered / n;
  }
  p.reported_over_spread = p.reported_std_mean / p.estimate.std;
  p.spread_over_crlb = p.estimate.std / p.crlb_std;
  return p;
}

}  // namespace radbias
