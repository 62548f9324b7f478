// `radbias trace --sites F --plots P --json out.json`: how the estimate grows
// with the data. The plots are cut into K growing time prefixes; each prefix
// is estimated on all its observations and on the pruned set, and Deg(n) of
// all observations is traced at every observation (method.md section 4: the
// paper's finding that Deg(n) does not grow monotonically, and its pruning
// remedy). The JSON feeds tools/figures/make_figures.py.
//
// The synchroniser is causal (a plot pairs only with tracks of earlier
// plots), so the observations of a time prefix of the plots are a prefix of
// the observations of all of them: n counts observations in arrival order.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "commands.h"
#include "radbias/estimator.h"
#include "radbias/io/estimate_json.h"
#include "radbias/io/memory_advice.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/io/text_file.h"
#include "radbias/normal_equations.h"
#include "radbias/observability.h"

namespace radbias::tools {
namespace {

// Deg(n) of all observations is written at most this many times, evenly in
// n: enough for a figure, small enough for a file.
constexpr int kMaxDegCurvePoints = 4000;

struct TraceArgs {
  std::string sites_path;
  std::string plots_path;
  std::string method = "ml";  // the default of radbias estimate
  std::string deg = "raw";
  int points = 40;
  std::string json_path;
  double cluster_s = 120.0;
  double knot_spacing_s = 10.0;
};

int fail(const std::string& message) {
  std::cerr << "radbias trace: " << message << "\n";
  return 1;
}

// One estimate of a prefix as JSON: the estimate JSON of `radbias estimate`
// (io::estimate_json) with "ok": true; a failure (too few observations early
// on, typically) is kept with its reason.
nlohmann::json estimate_entry(const Result<Estimate>& estimate) {
  if (!estimate) return {{"ok", false}, {"error", estimate.error()}};
  nlohmann::json entry = io::estimate_json(*estimate);
  entry["ok"] = true;
  return entry;
}

int run_trace(const TraceArgs& args) {
  const auto radars = io::read_sites_yaml(args.sites_path);
  if (!radars) return fail(radars.error());
  const auto plots = io::read_plots_csv(args.plots_path, *radars);
  if (!plots) return fail(plots.error());
  if (plots->empty()) return fail(args.plots_path + ": no plots");
  // Fail on an unwritable output before the work.
  if (auto written = io::write_text_file(args.json_path, ""); !written) {
    return fail(written.error());
  }

  EstimatorOptions options;
  options.advise_buffer = io::advise_huge_pages;
  options.method = *estimation_method_from_string(args.method);  // CLI11 checked the names
  options.deg_kind = *deg_kind_from_string(args.deg);
  options.wls.cluster_bucket_s = args.cluster_s;
  options.trajectory.knot_spacing_s = args.knot_spacing_s;

  // Deg(n) of the first n observations, all kept.
  const BiasLayout layout{static_cast<int>(radars->size()), options.estimate_elevation};
  const auto observations = form_observations(*radars, *plots, layout, options.sync,
                                              /*counters=*/nullptr, {}, options.advise_buffer);
  if (!observations) return fail(args.plots_path + ": " + observations.error());
  if (observations->empty()) {
    return fail(args.plots_path +
                ": no observations: no two radars saw the same target within a scan period");
  }
  const int total = static_cast<int>(observations->size());
  const int stride = std::max(1, (total + kMaxDegCurvePoints - 1) / kMaxDegCurvePoints);
  nlohmann::json curve_n = nlohmann::json::array();
  nlohmann::json curve_deg = nlohmann::json::array();
  nlohmann::json curve_time = nlohmann::json::array();
  NormalEquations normal(layout);
  for (int k = 0; k < total; ++k) {
    normal.add((*observations)[k]);
    const int n = k + 1;
    if (n % stride != 0 && n != total) continue;
    curve_n.push_back(n);
    curve_time.push_back((*observations)[k].time_s);
    curve_deg.push_back(observability(normal.a(), options.deg_kind));
  }

  // The estimates on K growing time prefixes, all and pruned.
  const double start_s = plots->front().time_s;
  const double end_s = plots->back().time_s;
  nlohmann::json points = nlohmann::json::array();
  std::vector<Plot> prefix;
  std::size_t next = 0;
  for (int k = 1; k <= args.points; ++k) {
    const double cut_s = k == args.points ? end_s : start_s + (end_s - start_s) * k / args.points;
    while (next < plots->size() && (*plots)[next].time_s <= cut_s)
      prefix.push_back((*plots)[next++]);
    EstimatorOptions all = options;
    all.prune = false;
    EstimatorOptions pruned = options;
    pruned.prune = true;
    points.push_back({{"end_time_s", cut_s},
                      {"plots", prefix.size()},
                      {"all", estimate_entry(estimate_biases(*radars, prefix, all))},
                      {"pruned", estimate_entry(estimate_biases(*radars, prefix, pruned))}});
  }

  nlohmann::json ids = nlohmann::json::array();
  for (const Radar& radar : *radars) ids.push_back(radar.id);
  const nlohmann::json out = {
      {"sites_file", args.sites_path},
      {"plots_file", args.plots_path},
      {"method", args.method},
      {"deg_kind", args.deg},
      {"radar_ids", std::move(ids)},
      {"observations_total", total},
      {"deg_curve",
       {{"observations", std::move(curve_n)},
        {"time_s", std::move(curve_time)},
        {"deg", std::move(curve_deg)}}},
      {"points", std::move(points)},
  };
  if (auto written = io::write_text_file(args.json_path, out.dump(1) + "\n"); !written) {
    return fail(written.error());
  }
  return 0;
}

}  // namespace

Command add_trace_command(CLI::App& app) {
  auto args = std::make_shared<TraceArgs>();
  CLI::App* sub = app.add_subcommand(
      "trace",
      "bias estimates, reported stds and Deg as the observations grow (all and pruned); JSON");
  sub->add_option("--sites", args->sites_path, "radar sites YAML")->required();
  sub->add_option("--plots", args->plots_path, "plots CSV")->required();
  sub->add_option("--method", args->method, "estimator: wls, iterated or ml (as radbias estimate)")
      ->check(CLI::IsMember({"wls", "iterated", "ml"}))
      ->capture_default_str();
  sub->add_option("--deg", args->deg, "observability measure: raw (SI units) or scaled")
      ->check(CLI::IsMember({"raw", "scaled"}))
      ->capture_default_str();
  sub->add_option("--points", args->points, "number of growing time prefixes to estimate")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  sub->add_option("--json", args->json_path, "output file")->required();
  sub->add_option("--cluster-s", args->cluster_s,
                  "time bucket of the cluster jackknife covariance, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  sub->add_option("--knot-s", args->knot_spacing_s,
                  "ml: knot spacing of each target's trajectory spline, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  return [args] { return run_trace(*args); };
}

}  // namespace radbias::tools
