// The steps of radbias-throughput: at each rate, send the plots for a
// step's time, wait for the service to put them all through its estimator,
// and take what it counted, the latency of the sampled plots and the CPU and
// memory of both processes over the step.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "args.h"
#include "bench.h"
#include "listeners.h"
#include "metrics_scraper.h"
#include "radbias/result.h"
#include "traffic.h"

namespace radbias::tools::throughput {

// What one step measured.
struct StepResult {
  double target_rate_per_s = 0.0;
  std::uint64_t sent = 0;
  double send_s = 0.0;
  double achieved_rate_per_s = 0.0;
  std::uint64_t ack_timeouts = 0;
  Counters delta;  // the service's counters over the step
  bool drained = false;
  double drain_s = 0.0;  // from the last plot sent until the service had processed every plot
  bool kept_up = false;  // drained within max_drain_s
  bool lossless = false;
  std::size_t latency_samples = 0;
  std::size_t latency_unmatched = 0;
  double latency_p50_ms = 0.0, latency_p90_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;
  std::uint64_t estimates_seen = 0;
  double service_cpu_s = 0.0;  // over the step, pause included
  double service_cpu_percent = 0.0;
  double service_rss_mib = 0.0;
  double service_peak_rss_mib = 0.0;
  double tool_cpu_percent = 0.0;
  double step_wall_s = 0.0;
  double busiest_thread_cpu_percent = 0.0;  // of the service, over the step
  std::string busiest_thread;
  bool rate_reached = false;  // achieved at least 95 % of the target
  // --http-port: the scrapes of /metrics during the step, and what it said
  // once the step was drained; agree: every scrape answered, no counter
  // went back, and the end's counters are the status's.
  bool metrics_scraped = false;
  radbias::tools::MetricsScraper::Tally metrics_tally;
  std::optional<radbias::tools::MetricsTotals> metrics_end;
  bool metrics_agree = false;
};

// Every rate in turn: one StepResult each, until all are done or interrupted.
radbias::Result<std::vector<StepResult>> run_steps(const Args& args,
                                                   const std::vector<double>& rates, int ack_every,
                                                   PlotSource* source, Bench* bench);

// The highest achieved rate of a step with no loss that the service kept up with.
std::optional<double> sustained_rate(const std::vector<StepResult>& results);

}  // namespace radbias::tools::throughput
