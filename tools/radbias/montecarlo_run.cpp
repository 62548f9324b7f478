// One run of `radbias montecarlo`: simulate a seed, estimate it with every
// variant of the table (montecarlo_run.h).
#include "montecarlo_run.h"

#include <algorithm>
#include <chrono>
#include <exception>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "radbias/io/memory_advice.h"
#include "radbias/online_estimator.h"

namespace radbias::tools {
namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

EstimatorOptions options_for(const Variant& variant, const MonteCarloArgs& args, DegKind deg) {
  EstimatorOptions options;
  options.advise_buffer = io::advise_huge_pages;
  options.method = variant.method;
  options.prune = variant.pruned;
  options.deg_kind = deg;
  options.wls.cluster_bucket_s = args.cluster_s;
  options.trajectory.knot_spacing_s = args.knot_spacing_s;
  options.estimate_time = args.time_offset;
  options.time_reference = args.time_reference_id;
  return options;
}

// The service's estimator: deployed_service_options(), the one statement of
// the estimator that deploy/radbias-service.yaml configures (held to it by
// ServiceConfig.TheShippedExampleIsTheDeployedEstimator), on one thread (the
// runs are spread over the threads already). What the table sets for every
// row it sets here too: the Deg measure (--deg) and the knot spacing of the
// trajectories (--knot-s, which the bound also takes). The service's Deg
// floor (min_deg) is a value of its own measure; under another measure it
// has no counterpart and is left off, so that the status then turns on the
// observation counts and the covariance alone.
OnlineEstimatorOptions online_options(const MonteCarloArgs& args, DegKind deg) {
  OnlineEstimatorOptions options = deployed_service_options();
  options.threads = 1;
  if (deg != options.estimator.deg_kind) options.min_deg = 0.0;
  options.estimator.deg_kind = deg;
  options.estimator.trajectory.knot_spacing_s = args.knot_spacing_s;
  return options;
}

// estimate_biases, with an exception (not expected of the core) turned into
// a failed run: counted like any failure instead of taking every other run
// down with the process.
Result<Estimate> estimate_guarded(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                                  const EstimatorOptions& options,
                                  const std::vector<AdsbReport>& adsb) {
  try {
    return estimate_biases(radars, plots, options, adsb);
  } catch (const std::exception& error) {
    return Result<Estimate>::failure(std::string("exception: ") + error.what());
  }
}

// The service's estimator in process (online_options), plots in time order.
// Its outcome is the estimate after the last plot (the feed then flushed);
// it converged if every radar was VALID before the flush.
Outcome estimate_online(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                        const MonteCarloArgs& args, DegKind deg) {
  Outcome outcome;
  try {
    OnlineEstimator estimator(online_options(args, deg));
    for (const Radar& radar : radars) {
      if (auto added = estimator.set_radar(radar); !added) {
        outcome.error = added.error();
        return outcome;
      }
    }
    for (const Plot& plot : plots) estimator.add_plot(plot);
    outcome.converged = true;
    for (const RadarEstimateState& state : estimator.estimate().radars) {
      outcome.converged = outcome.converged && state.status == BiasStatus::kValid;
    }
    estimator.flush_silent();
    const OnlineEstimate& estimate = estimator.estimate();
    for (const RadarEstimateState& state : estimate.radars) {
      if (!state.has_solution) {
        outcome.error = estimate.message.empty() ? "a radar has no solution" : estimate.message;
        return outcome;
      }
      for (int k = 0; k < parameters_per_radar(args); ++k) {
        outcome.value.push_back(component(state.bias, k));
        outcome.std.push_back(component(state.std, k));
      }
    }
    outcome.ok = true;
    outcome.deg = estimate.deg;
    outcome.deg_all = estimate.deg;
    outcome.observations_used = estimate.observations_used;
    outcome.observations_total = estimator.observations_held();
    outcome.iterations = estimate.solves;
    outcome.covariance_kind = to_string(estimate.covariance_kind);
  } catch (const std::exception& error) {
    outcome.error = std::string("exception: ") + error.what();
  }
  return outcome;
}

Outcome estimate_offline(const std::vector<Radar>& radars, const std::vector<Plot>& plots,
                         const std::vector<AdsbReport>& adsb, const Variant& variant,
                         const MonteCarloArgs& args, DegKind deg) {
  Outcome outcome;
  const Result<Estimate> estimate =
      estimate_guarded(radars, plots, options_for(variant, args, deg), adsb);
  if (!estimate) {
    outcome.error = estimate.error();
    return outcome;
  }
  outcome.ok = true;
  for (const RadarEstimate& radar : estimate->radars) {
    for (int k = 0; k < parameters_per_radar(args); ++k) {
      outcome.value.push_back(component(radar.bias, k));
      outcome.std.push_back(component(radar.std, k));
    }
  }
  outcome.deg = estimate->deg;
  outcome.deg_all = estimate->deg_all;
  outcome.observations_used = estimate->observations_used;
  outcome.observations_total = estimate->observations_total;
  outcome.iterations = estimate->iterations;
  outcome.converged = estimate->converged;
  outcome.covariance_kind = to_string(estimate->solution.covariance_kind);
  return outcome;
}

}  // namespace

Result<std::vector<Variant>> parse_methods(const std::string& text) {
  using R = Result<std::vector<Variant>>;
  std::vector<Variant> methods;
  std::stringstream stream(text);
  std::string name;
  while (std::getline(stream, name, ',')) {
    Variant variant;
    if (name == "online") {
      variant.method = EstimationMethod::kMl;
      variant.online = true;
    } else if (const auto method = estimation_method_from_string(name)) {
      variant.method = *method;
    } else {
      return R::failure("--methods: unknown method '" + name +
                        "' (known: wls, iterated, ml, online)");
    }
    if (std::any_of(methods.begin(), methods.end(),
                    [&](const Variant& v) { return v.name() == variant.name(); })) {
      return R::failure("--methods: '" + name + "' is listed twice");
    }
    methods.push_back(variant);
  }
  if (methods.empty() || text.back() == ',') {
    return R::failure(
        "--methods: expected a comma-separated list of wls, iterated, ml, online (got '" + text +
        "')");
  }
  return methods;
}

double component(const RadarBias& bias, int k) {
  switch (k) {
    case 0:
      return bias.range_offset_m;
    case 1:
      return bias.range_gain;
    case 2:
      return bias.azimuth_offset_rad;
    default:
      return bias.time_offset_s;
  }
}

RunRecord run_one(const Scenario& scenario, const std::vector<Radar>& radars, std::uint64_t seed,
                  const std::vector<Variant>& variants, const MonteCarloArgs& args, DegKind deg) {
  RunRecord record;
  record.seed = seed;
  const auto simulate_start = std::chrono::steady_clock::now();
  const std::vector<SimulatedPlot> simulated = simulate(scenario, seed);
  std::vector<Plot> plots;
  plots.reserve(simulated.size());
  for (const SimulatedPlot& p : simulated) plots.push_back(p.plot);
  record.plots = static_cast<int>(plots.size());
  const std::vector<AdsbReport> adsb =
      args.use_adsb ? simulate_adsb(scenario, seed) : std::vector<AdsbReport>{};
  record.simulate_seconds = seconds_since(simulate_start);

  for (const Variant& variant : variants) {
    const auto start = std::chrono::steady_clock::now();
    Outcome outcome = variant.online ? estimate_online(radars, plots, args, deg)
                                     : estimate_offline(radars, plots, adsb, variant, args, deg);
    outcome.seconds = seconds_since(start);
    record.outcomes.push_back(std::move(outcome));
  }
  return record;
}

}  // namespace radbias::tools
