// The Cramer-Rao lower bound of the biases (method.md section 7): the inverse
// Fisher information at the true values of the ml method's model (the raw
// plots with white noise, each target's trajectory a cubic B-spline nuisance).
#pragma once

#include <Eigen/Core>
#include <vector>

#include "radbias/estimator.h"
#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias {

struct BiasBound {
  Eigen::MatrixXd covariance;  // p x p, layout of BiasLayout
  // bias = the truth (time offsets against the estimate's reference), std =
  // the bound's std.
  std::vector<RadarEstimate> radars;
};

// The bound for the plot times and true geometry of one simulated run
// (`plots` from simulate(); only their times, radars and true measurements
// are used). The radars are those of scenario_radars(scenario).
// With ADS-B reports (simulate_adsb) the bound is that of ml registered
// against them: absolute, each report at its aircraft's true position with
// the noise of options.adsb; the reports of a faulty transponder (its
// fault_enu_m non-zero), which the estimator leaves out, are left out.
Result<BiasBound> cramer_rao_bound(const Scenario& scenario,
                                   const std::vector<SimulatedPlot>& plots,
                                   const EstimatorOptions& options,
                                   const std::vector<AdsbReport>& adsb = {});

}  // namespace radbias
