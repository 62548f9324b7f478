// Maximum likelihood on the raw plots (method.md section 7): every plot
// enters once with its own white noise,
//   m = apply_bias(measure_i(s_T(t)), X_i) + v,   v ~ N(0, Sigma_i),
// each target's trajectory s_T a cubic B-spline nuisance (trajectory.h) over
// each segment of its plots, eliminated per segment by a Schur complement so
// that only the p x p bias system is solved jointly.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <vector>

#include "radbias/estimate_phase.h"
#include "radbias/measurement.h"
#include "radbias/observation.h"
#include "radbias/plausibility.h"
#include "radbias/result.h"

namespace radbias {

// A plot with its radar as an index into the radar list.
struct IndexedPlot {
  int radar_index = 0;
  Plot plot;
};

// An ADS-B position as a measurement of a target's trajectory, unbiased:
// the absolute reference (adsb.h). Its time is true (GNSS) time.
struct AdsbMeasurement {
  double time_s = 0.0;
  std::uint32_t target_id = 0;  // the aircraft's address, as the plots' target_id
  Eigen::Vector3d position_ecef_m = Eigen::Vector3d::Zero();
  Eigen::Matrix3d weight = Eigen::Matrix3d::Zero();  // inverse covariance, ECEF, 1/m^2
};

struct MlOptions {
  double knot_spacing_s = 10.0;
  // A target's plots split into segments at gaps longer than this many knot
  // spacings: a spline cannot be fitted across a gap without data.
  double max_gap_knots = 2.0;
  // Trial steps of the damped Gauss-Newton (Levenberg-Marquardt) at most.
  int max_iterations = 30;
  double step_tolerance_sigma = 1e-4;
  // A step moves no bias component by more than this (the whole step is
  // scaled down): a first step from a poor start cannot throw the estimate
  // to where the model means nothing.
  PlausibilityLimits max_step;
  // Threads that linearise the segments (0: one per core); the result is
  // the same for any number.
  int threads = 0;
  // Called as each phase of solve_ml ends (kSegments, kLikelihood,
  // kCovariance); empty: not called.
  PhaseDone phase_done;
};

struct MlSolution {
  Eigen::VectorXd x;            // biases, SI, layout of BiasLayout
  Eigen::MatrixXd information;  // S: the Schur complement, p x p
  Eigen::MatrixXd covariance;   // S^-1 scaled by max(1, chi_square_normalised)
  int plots_used = 0;           // plots in segments that two radars or more see
  int adsb_used = 0;            // ADS-B measurements in the likelihood
  int segments = 0;
  int segments_undetermined = 0;  // left out: their plots do not fix the spline
  int nuisance_parameters = 0;
  double chi_square = 0.0;
  double chi_square_normalised = 0.0;  // chi_square / (3 plots - p - nuisance)
  int iterations = 0;
  bool converged = false;
};

// Damped Gauss-Newton (Levenberg-Marquardt: a step is accepted only when the
// chi-square decreases, the damping grows until it does, and every step is
// bounded by options.max_step) from the biases x0 (e.g. a WLS estimate);
// the azimuth and elevation offsets of the result are in [-pi, pi). The trajectories
// start from the plots corrected with x0. ADS-B measurements of a target
// inside one of its segments' time spans enter that segment's likelihood:
// with them, a segment that one radar sees carries bias information, and
// the biases (time offsets too) are absolute.
Result<MlSolution> solve_ml(const std::vector<RadarModel>& radars,
                            const std::vector<IndexedPlot>& plots, const BiasLayout& layout,
                            const Eigen::VectorXd& x0, const MlOptions& options,
                            std::span<const AdsbMeasurement> adsb = {});

// The bias information S of the model at biases x with the trajectories
// fitted to the plots corrected with x, without iterating: at the true biases
// and noise-free plots this is the Fisher information whose inverse is the
// Cramer-Rao bound.
Result<MlSolution> ml_information(const std::vector<RadarModel>& radars,
                                  const std::vector<IndexedPlot>& plots, const BiasLayout& layout,
                                  const Eigen::VectorXd& x, const MlOptions& options,
                                  std::span<const AdsbMeasurement> adsb = {});

// How far one aircraft's ADS-B is from what the radars see of it at biases
// x: per segment with ADS-B, the trajectory fitted to the radars' plots
// alone against the one fitted to the ADS-B alone, chi_square =
// dc^T (N_radar^-1 + N_adsb^-1)^-1 dc over their spline coefficients (a
// common vertical offset left free where a 2D radar's Mode C heights place
// the plots), summed over the aircraft's segments. Chi-square distributed
// with `dof` degrees of freedom when its ADS-B is right.
struct AdsbConsistency {
  std::uint32_t address = 0;
  double chi_square = 0.0;
  int dof = 0;
  int measurements = 0;
  // The chi-square as a standard normal deviate (Wilson-Hilferty): above 5
  // is a one-in-3.5-million chance for a right transponder.
  double z() const;
};
std::vector<AdsbConsistency> adsb_consistency(const std::vector<RadarModel>& radars,
                                              const std::vector<IndexedPlot>& plots,
                                              const BiasLayout& layout, const Eigen::VectorXd& x,
                                              const MlOptions& options,
                                              std::span<const AdsbMeasurement> adsb);

}  // namespace radbias
