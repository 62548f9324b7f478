// The statistics, table and JSON of `radbias montecarlo` (montecarlo_report.h).
#include "montecarlo_report.h"

#include <cmath>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace radbias::tools {

const char* const kParameterKeys[kMaxParametersPerRadar] = {"range_offset_m", "range_gain",
                                                            "azimuth_offset_rad", "time_offset_s"};

namespace {

// Units for people: drb in m, drg in %, da in mrad (method.md section 2), dt in ms.
const char* const kParameterLabels[kMaxParametersPerRadar] = {"drb", "drg", "da", "dt"};
const char* const kParameterUnits[kMaxParametersPerRadar] = {"m", "%", "mrad", "ms"};
const double kDisplayScale[kMaxParametersPerRadar] = {1.0, 100.0, 1000.0, 1000.0};

std::string number(double value, int decimals) {
  if (!std::isfinite(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string general(double value) {
  if (!std::isfinite(value)) return "nan";
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", value);
  return text;
}

// Decimals of a "mean / std" cell per parameter kind (in display units):
// drb in m to 0.1, drg in % to 1e-4, da in mrad to 1e-3.
const int kDecimals[kMaxParametersPerRadar] = {1, 4, 3, 2};

std::string parameter_label(const Report& report, std::size_t k) {
  const std::size_t radar = k / report.per_radar;
  const int kind = static_cast<int>(k % report.per_radar);
  // A separate radar's channel after its id: "drb2-psr m".
  std::string label = kParameterLabels[kind];
  label += std::to_string(report.radar_ids[radar]);
  if (radar < report.channels.size() && report.channels[radar] != Channel::kWhole) {
    label += '-';
    label += to_string(report.channels[radar]);
  }
  label += ' ';
  label += kParameterUnits[kind];
  return label;
}

double display(const Report& report, double si, std::size_t k) {
  return si * kDisplayScale[k % static_cast<std::size_t>(report.per_radar)];
}

nlohmann::json moments_json(const Moments& m) {
  return {{"mean", m.mean}, {"std", m.std}, {"min", m.min}, {"max", m.max}};
}

}  // namespace

VariantStats aggregate(const std::vector<RunRecord>& records, std::size_t variant,
                       const std::vector<double>& truth, const std::vector<double>& crlb_std) {
  VariantStats stats;
  std::vector<double> deg, deg_all, used, total, iterations;
  const std::size_t parameters = truth.size();
  std::vector<std::vector<double>> values(parameters), stds(parameters);
  for (const RunRecord& record : records) {
    const Outcome& o = record.outcomes[variant];
    stats.seconds_total += o.seconds;
    if (!o.ok) {
      ++stats.failures;
      ++stats.errors[o.error];
      continue;
    }
    ++stats.ok;
    if (!o.converged) ++stats.not_converged;
    ++stats.covariance_kinds[o.covariance_kind];
    deg.push_back(o.deg);
    deg_all.push_back(o.deg_all);
    used.push_back(o.observations_used);
    total.push_back(o.observations_total);
    iterations.push_back(o.iterations);
    for (std::size_t k = 0; k < parameters; ++k) {
      values[k].push_back(o.value[k]);
      stds[k].push_back(o.std[k]);
    }
  }
  stats.deg = moments_of(deg);
  stats.deg_all = moments_of(deg_all);
  stats.observations_used_mean = moments_of(used).mean;
  stats.observations_total_mean = moments_of(total).mean;
  stats.iterations_mean = moments_of(iterations).mean;
  for (std::size_t k = 0; k < parameters; ++k) {
    stats.parameters.push_back(parameter_stats(values[k], stds[k], truth[k], crlb_std[k]));
  }
  return stats;
}

void print_table(const Report& report) {
  const Scenario& scenario = *report.scenario;
  const std::size_t parameters = report.truth.size();
  const int runs = report.args->runs;
  std::printf("radbias montecarlo: %s, %d runs (seeds %llu..%llu), Deg %s, %d threads, %.1f s\n",
              scenario.name.c_str(), runs, static_cast<unsigned long long>(report.seed0),
              static_cast<unsigned long long>(report.seed0 + static_cast<std::uint64_t>(runs) - 1),
              to_string(report.deg).c_str(), report.threads, report.wall_s);
  std::printf("\nmean / standard deviation over the runs (drb in m, drg in %%, da in mrad%s)\n",
              report.per_radar == 4 ? ", dt in ms" : "");
  constexpr int kCell = 20;
  std::printf("%-16s", "method, set");
  for (std::size_t k = 0; k < parameters; ++k) {
    std::printf("%*s", kCell, parameter_label(report, k).c_str());
  }
  std::printf("\n%-16s", "truth");
  for (std::size_t k = 0; k < parameters; ++k) {
    std::printf(
        "%*s", kCell,
        number(display(report, report.truth[k], k), kDecimals[k % report.per_radar]).c_str());
  }
  std::printf("\n");
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    std::printf("%-16s", report.variants[v].name().c_str());
    for (std::size_t k = 0; k < parameters; ++k) {
      const ParameterStats& p = report.stats[v].parameters[k];
      const int decimals = kDecimals[k % report.per_radar];
      const std::string cell = number(display(report, p.estimate.mean, k), decimals) + " / " +
                               number(display(report, p.estimate.std, k), decimals + 1);
      std::printf("%*s", kCell, cell.c_str());
    }
    std::printf("\n");
  }
  std::printf("%-16s", "CRLB std");
  for (std::size_t k = 0; k < parameters; ++k) {
    std::printf("%*s", kCell,
                number(display(report, report.crlb_std[k], k), kDecimals[k % report.per_radar] + 1)
                    .c_str());
  }
  std::printf("\n");
  if (!report.bound) std::printf("(the Cramer-Rao bound failed: %s)\n", report.bound_error.c_str());

  struct Row {
    const char* name;
    double ParameterStats::*field;
    bool scaled;  // in display units (otherwise a ratio)
  };
  const Row rows[] = {
      {"RMSE", &ParameterStats::rmse, true},
      {"reported std", &ParameterStats::reported_std_mean, true},
      {"reported/spread", &ParameterStats::reported_over_spread, false},
      {"spread/CRLB", &ParameterStats::spread_over_crlb, false},
      {"within 2 rep. std", &ParameterStats::coverage_2sigma, false},
  };
  for (const Row& row : rows) {
    std::printf("\n%s\n%-16s", row.name, "method, set");
    for (std::size_t k = 0; k < parameters; ++k) {
      std::printf("%*s", kCell, parameter_label(report, k).c_str());
    }
    std::printf("\n");
    for (std::size_t v = 0; v < report.variants.size(); ++v) {
      std::printf("%-16s", report.variants[v].name().c_str());
      for (std::size_t k = 0; k < parameters; ++k) {
        const double value = report.stats[v].parameters[k].*row.field;
        const std::string cell =
            row.scaled ? number(display(report, value, k), kDecimals[k % report.per_radar] + 1)
                       : number(value, 3);
        std::printf("%*s", kCell, cell.c_str());
      }
      std::printf("\n");
    }
  }

  std::printf("\n%-16s %8s %8s %10s %10s %10s %10s %10s %8s %10s\n", "method, set", "ok", "failed",
              "Deg mean", "Deg min", "Deg max", "Deg(all)", "obs used", "iter", "estimate s");
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    const VariantStats& s = report.stats[v];
    std::printf("%-16s %8d %8d %10s %10s %10s %10s %10s %8s %10.1f\n",
                report.variants[v].name().c_str(), s.ok, s.failures, general(s.deg.mean).c_str(),
                general(s.deg.min).c_str(), general(s.deg.max).c_str(),
                general(s.deg_all.mean).c_str(), number(s.observations_used_mean, 0).c_str(),
                number(s.iterations_mean, 1).c_str(), s.seconds_total);
  }
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    const VariantStats& s = report.stats[v];
    if (s.not_converged > 0) {
      std::printf("%s: %d runs did not converge (included above)\n",
                  report.variants[v].name().c_str(), s.not_converged);
    }
    for (const auto& [message, count] : s.errors) {
      std::printf("%s: %d runs failed: %s\n", report.variants[v].name().c_str(), count,
                  message.c_str());
    }
    std::string kinds;
    for (const auto& [kind, count] : s.covariance_kinds) {
      kinds += (kinds.empty() ? "" : ", ") + kind + " " + std::to_string(count);
    }
    std::printf("%s: covariance %s\n", report.variants[v].name().c_str(), kinds.c_str());
  }
  std::printf("simulation %.1f s, estimates in the last column, summed over the threads\n",
              report.simulate_seconds_total);
}

nlohmann::json report_json(const Report& report, const std::vector<RunRecord>& records) {
  using nlohmann::json;
  const std::size_t parameters = report.truth.size();
  // A separate radar's channel beside its id ("ssr", "psr"); none for a
  // radar that is one sensor.
  const auto add_channel = [&report](std::size_t radar, json* entry) {
    if (radar < report.channels.size() && report.channels[radar] != Channel::kWhole) {
      (*entry)["channel"] = to_string(report.channels[radar]);
    }
  };
  json truth = json::array();
  json crlb = json::array();
  for (std::size_t radar = 0; radar < report.radar_ids.size(); ++radar) {
    json entry = {{"id", report.radar_ids[radar]}};
    json bound_entry = {{"id", report.radar_ids[radar]}};
    add_channel(radar, &entry);
    add_channel(radar, &bound_entry);
    for (int k = 0; k < report.per_radar; ++k) {
      const std::size_t index = radar * report.per_radar + static_cast<std::size_t>(k);
      entry[kParameterKeys[k]] = report.truth[index];
      bound_entry[std::string("std_") + kParameterKeys[k]] =
          report.bound ? component(report.bound->radars[radar].std, k) : kNaN;
    }
    truth.push_back(std::move(entry));
    crlb.push_back(std::move(bound_entry));
  }
  json results = json::array();
  for (std::size_t v = 0; v < report.variants.size(); ++v) {
    const VariantStats& s = report.stats[v];
    json parameter_stats = json::array();
    for (std::size_t k = 0; k < parameters; ++k) {
      const ParameterStats& p = s.parameters[k];
      json stats_entry = {
          {"radar_id", report.radar_ids[k / report.per_radar]},
          {"name", kParameterKeys[k % report.per_radar]},
          {"truth", p.truth},
          {"mean", p.estimate.mean},
          {"std", p.estimate.std},
          {"bias", p.estimate.mean - p.truth},
          {"rmse", p.rmse},
          {"reported_std_mean", p.reported_std_mean},
          {"reported_over_spread", p.reported_over_spread},
          {"crlb_std", p.crlb_std},
          {"spread_over_crlb", p.spread_over_crlb},
          {"coverage_2sigma", p.coverage_2sigma},
      };
      add_channel(k / report.per_radar, &stats_entry);
      parameter_stats.push_back(std::move(stats_entry));
    }
    // Per-run values for histograms: null where the run failed.
    json per_run = {{"seed", json::array()},       {"ok", json::array()},
                    {"deg", json::array()},        {"observations_used", json::array()},
                    {"estimate_s", json::array()}, {"error", json::array()}};
    std::vector<json> value_columns(parameters, json::array());
    std::vector<json> std_columns(parameters, json::array());
    for (const RunRecord& record : records) {
      const Outcome& o = record.outcomes[v];
      per_run["seed"].push_back(record.seed);
      per_run["ok"].push_back(o.ok);
      per_run["deg"].push_back(o.ok ? json(o.deg) : json(nullptr));
      per_run["observations_used"].push_back(o.ok ? json(o.observations_used) : json(nullptr));
      per_run["estimate_s"].push_back(o.seconds);
      per_run["error"].push_back(o.ok ? json(nullptr) : json(o.error));
      for (std::size_t k = 0; k < parameters; ++k) {
        value_columns[k].push_back(o.ok ? json(o.value[k]) : json(nullptr));
        std_columns[k].push_back(o.ok ? json(o.std[k]) : json(nullptr));
      }
    }
    json per_run_radars = json::array();
    for (std::size_t radar = 0; radar < report.radar_ids.size(); ++radar) {
      json entry = {{"id", report.radar_ids[radar]}};
      add_channel(radar, &entry);
      for (int k = 0; k < report.per_radar; ++k) {
        const std::size_t index = radar * report.per_radar + static_cast<std::size_t>(k);
        entry[kParameterKeys[k]] = std::move(value_columns[index]);
        entry[std::string("std_") + kParameterKeys[k]] = std::move(std_columns[index]);
      }
      per_run_radars.push_back(std::move(entry));
    }
    per_run["radars"] = std::move(per_run_radars);
    json errors = json::array();
    for (const auto& [message, count] : s.errors) {
      errors.push_back({{"message", message}, {"count", count}});
    }
    results.push_back({
        {"method", report.variants[v].method_name()},
        {"set", report.variants[v].pruned ? "pruned" : "all"},
        {"runs_ok", s.ok},
        {"failures", s.failures},
        {"errors", std::move(errors)},
        {"not_converged", s.not_converged},
        {"covariance_kinds", s.covariance_kinds},
        {"deg", moments_json(s.deg)},
        {"deg_all_observations", moments_json(s.deg_all)},
        {"observations_used_mean", s.observations_used_mean},
        {"observations_total_mean", s.observations_total_mean},
        {"iterations_mean", s.iterations_mean},
        {"estimate_seconds_total", s.seconds_total},
        {"parameters", std::move(parameter_stats)},
        {"per_run", std::move(per_run)},
    });
  }
  json plots = json::array();
  for (const RunRecord& record : records) plots.push_back(record.plots);
  return {
      {"scenario", report.scenario->name},
      {"scenario_file", report.args->scenario_path},
      {"runs", report.args->runs},
      {"seed0", report.seed0},
      {"deg_kind", to_string(report.deg)},
      {"cluster_bucket_s", report.args->cluster_s},
      {"knot_spacing_s", report.args->knot_spacing_s},
      {"time_offsets", report.args->time_offset},
      {"time_reference", !report.args->time_offset ? json(nullptr)
                         : report.args->use_adsb   ? json("adsb")
                                                   : json(report.args->time_reference)},
      {"adsb", report.args->use_adsb},
      {"no_adsb", report.args->no_adsb},
      {"threads", report.threads},
      {"wall_time_s", report.wall_s},
      {"simulate_seconds_total", report.simulate_seconds_total},
      {"truth", {{"radars", std::move(truth)}}},
      {"crlb",
       {{"ok", report.bound.has_value()},
        {"error", report.bound_error},
        {"seed", report.seed0},
        {"radars", std::move(crlb)}}},
      {"plots_per_run", std::move(plots)},
      {"results", std::move(results)},
  };
}

}  // namespace radbias::tools
