// The table and the JSON of radbias-throughput (report.h).
#include "report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "radbias/io/json_number.h"

namespace radbias::tools::throughput {

namespace {

using io::number_or_null;

nlohmann::json metrics_json(const StepResult& r) {
  if (!r.metrics_scraped) return nullptr;
  nlohmann::json out = {{"scrapes", r.metrics_tally.scrapes},
                        {"failed_scrapes", r.metrics_tally.failures},
                        {"counter_regressions", r.metrics_tally.regressions},
                        {"max_queue_depth", r.metrics_tally.max_queue_depth},
                        {"agree", r.metrics_agree}};
  if (r.metrics_end) {
    out["plots_received_total"] = r.metrics_end->plots_received;
    out["plots_rejected_total"] = r.metrics_end->plots_rejected;
    out["radar_plots_received_total"] = r.metrics_end->plots_processed;
  }
  return out;
}

nlohmann::json to_json(const StepResult& r) {
  return {{"target_rate_plots_per_s", r.target_rate_per_s},
          {"plots_sent", r.sent},
          {"send_s", r.send_s},
          {"achieved_rate_plots_per_s", r.achieved_rate_per_s},
          {"ack_timeouts", r.ack_timeouts},
          {"plots_received", r.delta.received},
          {"plots_processed", r.delta.processed},
          {"plots_rejected", r.delta.rejected},
          {"plots_queue_full", r.delta.queue_full},
          {"sequence_gaps", r.delta.gaps},
          {"plots_missing", r.delta.missing},
          {"drained", r.drained},
          {"drain_s", number_or_null(r.drain_s)},
          {"kept_up", r.kept_up},
          {"lossless", r.lossless},
          {"estimates_computed", r.delta.estimates},
          {"observations_held", r.delta.observations_held},
          {"latency_samples", r.latency_samples},
          {"latency_unmatched", r.latency_unmatched},
          {"latency_p50_ms", number_or_null(r.latency_p50_ms)},
          {"latency_p90_ms", number_or_null(r.latency_p90_ms)},
          {"latency_p99_ms", number_or_null(r.latency_p99_ms)},
          {"latency_max_ms", number_or_null(r.latency_max_ms)},
          {"service_cpu_s", r.service_cpu_s},
          {"service_cpu_percent", r.service_cpu_percent},
          {"service_rss_mib", r.service_rss_mib},
          {"service_peak_rss_mib", r.service_peak_rss_mib},
          {"tool_cpu_percent", r.tool_cpu_percent},
          {"step_wall_s", r.step_wall_s},
          {"rate_reached", r.rate_reached},
          {"service_busiest_thread", r.busiest_thread},
          {"service_busiest_thread_cpu_percent", r.busiest_thread_cpu_percent},
          {"metrics", metrics_json(r)}};
}

}  // namespace

void print_table(const std::vector<StepResult>& results) {
  std::printf("%9s %9s %8s %8s %6s %5s %7s %5s %7s %8s %8s %8s %6s %6s %6s %7s %6s\n", "target/s",
              "sent/s", "sent", "received", "reject", "gaps", "missing", "loss", "drain s",
              "p50 ms", "p90 ms", "p99 ms", "solves", "cpu %", "thr %", "rss MiB", "tool %");
  for (const StepResult& r : results) {
    const char* loss = !r.lossless ? "YES" : !r.kept_up ? "lag" : r.rate_reached ? "no" : "no*";
    std::printf(
        "%9.0f %9.0f %8llu %8llu %6llu %5llu %7llu %5s %7.2f %8.1f %8.1f %8.1f %6llu %6.0f %6.0f "
        "%7.1f %6.0f\n",
        r.target_rate_per_s, r.achieved_rate_per_s, static_cast<unsigned long long>(r.sent),
        static_cast<unsigned long long>(r.delta.received),
        static_cast<unsigned long long>(r.delta.rejected),
        static_cast<unsigned long long>(r.delta.gaps),
        static_cast<unsigned long long>(r.delta.missing), loss, r.drain_s, r.latency_p50_ms,
        r.latency_p90_ms, r.latency_p99_ms, static_cast<unsigned long long>(r.delta.estimates),
        r.service_cpu_percent, r.busiest_thread_cpu_percent, r.service_rss_mib, r.tool_cpu_percent);
  }
}

void print_sustained(const Args& args, const std::optional<double>& sustained) {
  if (sustained) {
    std::printf(
        "sustained: %.0f plots/s with no loss, kept up with (%d radars, %d targets; no*: "
        "lossless but below 95 %% of its target rate; lag: lossless, but the service needed "
        "more than %.1f s after the last plot to process them all)\n",
        *sustained, args.radars, args.targets, args.max_drain_s);
  } else {
    std::printf("sustained: none (every step lost plots or fell behind)\n");
  }
}

radbias::Result<bool> write_json(const Args& args, const std::vector<StepResult>& results,
                                 const std::optional<double>& sustained, int ack_every,
                                 const radbias::tools::PlotBatcher& batcher) {
  nlohmann::json out = {
      {"radars", args.radars},
      {"targets", args.targets},
      {"step_s", args.step_s},
      {"domain_id", args.bus.domain_id},
      {"solve_period_s", args.solve_period_s},
      {"window_s", args.window_s},
      {"ack_every", args.batch > 0 ? nlohmann::json(nullptr) : nlohmann::json(ack_every)},
      {"batch", args.batch},
      {"batch_span_s", args.batch_span_s},
      {"batches_written", batcher.batches_written()},
      {"batch_write_waits", batcher.write_waits()},
      {"sample_every", args.sample_every},
      {"sustained_plots_per_s", sustained ? nlohmann::json(*sustained) : nlohmann::json(nullptr)},
      {"steps", nlohmann::json::array()}};
  for (const StepResult& r : results) out["steps"].push_back(to_json(r));
  std::ofstream file(args.json_path);
  file << out.dump(2) << "\n";
  if (!file) return radbias::Result<bool>::failure(args.json_path + ": cannot write");
  return true;
}

}  // namespace radbias::tools::throughput
