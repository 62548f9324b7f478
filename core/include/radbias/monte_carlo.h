// How an estimator fares over Monte-Carlo runs (docs/results.md): the
// spread of its estimates of one parameter against the truth, the standard
// deviations it reported, and the Cramer-Rao bound (bound.h).
#pragma once

#include <limits>
#include <span>

namespace radbias {

// Mean, sample standard deviation (n - 1), minimum and maximum; NaN where
// undefined (no value; the standard deviation of one value).
struct Moments {
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std = std::numeric_limits<double>::quiet_NaN();
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
};

Moments moments_of(std::span<const double> values);

// One parameter over the runs, in its SI unit; NaN where undefined.
struct ParameterStats {
  double truth = 0.0;
  Moments estimate;
  double rmse = std::numeric_limits<double>::quiet_NaN();  // sqrt(mean((x - truth)^2))
  double reported_std_mean = std::numeric_limits<double>::quiet_NaN();
  double reported_over_spread = std::numeric_limits<double>::quiet_NaN();  // honest near 1
  double crlb_std = std::numeric_limits<double>::quiet_NaN();
  double spread_over_crlb = std::numeric_limits<double>::quiet_NaN();  // efficient near 1
  // Share of runs with |x - truth| <= 2 reported std (0.954 for an honest
  // Gaussian estimate).
  double coverage_2sigma = std::numeric_limits<double>::quiet_NaN();
};

// values[r] and reported_std[r] are run r's estimate and its reported
// standard deviation (same length); crlb_std the bound's standard deviation
// of the parameter, NaN if there is none.
ParameterStats parameter_stats(std::span<const double> values, std::span<const double> reported_std,
                               double truth, double crlb_std);

}  // namespace radbias
