// Maximum likelihood on the raw plots (method.md section 7): every plot
// enters once with its own white noise,
//   m = apply_bias(measure_i(s_T(t)), X_i) + v,   v ~ N(0, Sigma_i),
// each target's trajectory s_T a cubic B-spline nuisance (trajectory.h) over
// each segment of its plots, eliminated per segment by a Schur complement so
// that only the p x p bias system is solved jointly.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/observation.h"
#include "radbias/result.h"

namespace radbias {

// A plot with its radar as an index into the radar list.
struct IndexedPlot {
  int radar_index = 0;
  Plot plot;
};

struct MlOptions {
  double knot_spacing_s = 10.0;
  // A target's plots split into segments at gaps longer than this many knot
  // spacings: a spline cannot be fitted across a gap without data.
  double max_gap_knots = 2.0;
  int max_iterations = 30;
  double step_tolerance_sigma = 1e-4;
  // Threads that linearise the segments (0: one per core); the result is
  // the same for any number.
  int threads = 0;
};

struct MlSolution {
  Eigen::VectorXd x;            // biases, SI, layout of BiasLayout
  Eigen::MatrixXd information;  // S: the Schur complement, p x p
  Eigen::MatrixXd covariance;   // S^-1 scaled by max(1, chi_square_normalised)
  int plots_used = 0;           // plots in segments that two radars or more see
  int segments = 0;
  int segments_undetermined = 0;  // left out: their plots do not fix the spline
  int nuisance_parameters = 0;
  double chi_square = 0.0;
  double chi_square_normalised = 0.0;  // chi_square / (3 plots - p - nuisance)
  int iterations = 0;
  bool converged = false;
};

// Gauss-Newton from the biases x0 (e.g. a WLS estimate); the trajectories
// start from the plots corrected with x0.
Result<MlSolution> solve_ml(const std::vector<RadarModel>& radars,
                            const std::vector<IndexedPlot>& plots, const BiasLayout& layout,
                            const Eigen::VectorXd& x0, const MlOptions& options);

// The bias information S of the model at biases x with the trajectories
// fitted to the plots corrected with x, without iterating: at the true biases
// and noise-free plots this is the Fisher information whose inverse is the
// Cramer-Rao bound.
Result<MlSolution> ml_information(const std::vector<RadarModel>& radars,
                                  const std::vector<IndexedPlot>& plots, const BiasLayout& layout,
                                  const Eigen::VectorXd& x, const MlOptions& options);

}  // namespace radbias
