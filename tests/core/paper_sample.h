// The paper-like sample recording (samples/paper-two-radar) as core types,
// read once per test program (tests run from the source root), and the
// service's estimator options for it.
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/measurement.h"
#include "radbias/online_estimator.h"

namespace radbias::test {

struct Sample {
  std::vector<Radar> radars;
  std::vector<Plot> plots;
};

inline const Sample& paper_sample() {
  static const Sample sample = [] {
    Sample s;
    auto radars = io::read_sites_yaml("samples/paper-two-radar/sites.yaml");
    EXPECT_TRUE(radars.ok()) << radars.error();
    auto plots = io::read_plots_csv("samples/paper-two-radar/plots.csv", *radars);
    EXPECT_TRUE(plots.ok()) << plots.error();
    s.radars = *radars;
    s.plots = *plots;
    return s;
  }();
  return sample;
}

// The estimator settings of deploy/radbias-service.yaml, with a solve every
// 30 s of measurement time.
inline OnlineEstimatorOptions service_like_options() {
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kWls;
  options.estimator.deg_kind = DegKind::kScaled;
  options.min_deg = 1e-3;
  options.min_observations = 300;
  options.solve_period_s = 30.0;
  return options;
}

}  // namespace radbias::test
