// Sending, draining and measuring the steps of radbias-throughput (steps.h).
#include "steps.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <map>
#include <memory>
#include <thread>
#include <utility>

#include "process_usage.h"
#include "run_control.h"

namespace radbias::tools::throughput {

namespace {

using namespace std::chrono_literals;

double percentile(std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const std::size_t i =
      std::min(sorted.size() - 1,
               static_cast<std::size_t>(std::ceil(p * static_cast<double>(sorted.size()))) -
                   (p > 0 ? 1 : 0));
  return sorted[i];
}

// Sends `rate_per_s` plots/s for args.step_s (at most twice that long, when
// the rate cannot be reached): r->sent, send_s, achieved rate, ack timeouts.
radbias::Result<bool> send_step(const Args& args, double rate_per_s, int ack_every,
                                PlotSource* source, Bench* bench, StepResult* r) {
  using R = radbias::Result<bool>;
  const bool batched = bench->batched;
  const auto count = static_cast<std::uint64_t>(std::llround(rate_per_s * args.step_s));
  const Clock::time_point send_deadline = Clock::now() + seconds(2.0 * args.step_s + 1.0);
  const Clock::time_point step_start = Clock::now();
  int since_ack = 0;
  for (std::uint64_t i = 0; i < count && !g_interrupted; ++i) {
    const Clock::time_point due = step_start + seconds(static_cast<double>(i) / rate_per_s);
    const Clock::time_point now = Clock::now();
    // Batches are paced in steps of 2 ms (what a gateway gathers between
    // two writes), single plots in steps of 0.2 ms.
    if (due > now + (batched ? 2000us : 200us)) {
      // What is due goes before the pause: batching adds no delay of its own.
      if (batched) {
        if (auto flushed = bench->batcher->flush(); !flushed) return flushed;
      }
      std::this_thread::sleep_until(due);
    }
    if ((i & 255) == 0 && now > send_deadline) break;
    // Batches need no explicit wait: their writer is KEEP_ALL and waits in write().
    if (!batched && ++since_ack >= ack_every) {
      if (bench->plot_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0)) !=
          ReturnCode_t::RETCODE_OK) {
        ++r->ack_timeouts;
      }
      since_ack = 0;
    }
    radbias::RadarPlot plot = source->next();
    if (i % static_cast<std::uint64_t>(args.sample_every) == 0) {
      bench->latency.add(plot.radar_id(), plot.time_ns(), Clock::now());
    }
    if (batched) {
      if (auto added = bench->batcher->add(plot, 1e-9 * static_cast<double>(plot.time_ns()));
          !added) {
        return R::failure(bench->service_failure(added.error()));
      }
    } else if (!bench->plot_writer->write(&plot)) {
      return R::failure("cannot write a plot");
    }
    ++r->sent;
  }
  if (batched) {
    if (auto flushed = bench->batcher->flush(); !flushed) {
      return R::failure(bench->service_failure(flushed.error()));
    }
  }
  r->send_s = std::chrono::duration<double>(Clock::now() - step_start).count();
  r->achieved_rate_per_s = static_cast<double>(r->sent) / r->send_s;
  r->rate_reached = r->achieved_rate_per_s >= 0.95 * r->target_rate_per_s;
  return true;
}

// After the sending: waits until the service has put every plot sent
// through its estimator (not only taken it from DDS into its queue), or the
// drain timeout, and fills in what it counted over the step and its latency.
radbias::Result<bool> drain_step(const Args& args, Bench* bench, Counters* before, StepResult* r) {
  const Clock::time_point send_end = Clock::now();
  bench->plot_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
  const std::uint64_t expected = before->processed + r->sent;
  bench->status.wait(Clock::now() + seconds(args.drain_timeout_s),
                     [&](const auto& s) { return counters_of(s).processed >= expected; });
  r->drain_s = std::chrono::duration<double>(Clock::now() - send_end).count();
  if (!bench->service->running()) {
    return radbias::Result<bool>::failure(
        bench->service_failure("the service died during the step"));
  }
  std::this_thread::sleep_for(300ms);  // one more status period: its last solve
  const Counters after = counters_of(bench->status.latest());
  r->drained = after.processed >= expected;
  if (!r->drained) r->drain_s = std::nan("");
  r->kept_up = r->drained && r->drain_s <= args.max_drain_s;
  r->delta = {after.received - before->received,   after.processed - before->processed,
              after.rejected - before->rejected,   after.queue_full - before->queue_full,
              after.gaps - before->gaps,           after.missing - before->missing,
              after.estimates - before->estimates, after.observations_held};
  // Plots still queued at the end of the drain are not lost, only late:
  // that step did not keep up.
  r->lossless = r->delta.received == r->sent && r->delta.rejected == 0 && r->delta.gaps == 0 &&
                r->delta.missing == 0;
  *before = after;

  LatencyMeter::Harvest harvest = bench->latency.harvest();
  std::sort(harvest.latencies_s.begin(), harvest.latencies_s.end());
  r->latency_samples = harvest.latencies_s.size();
  r->latency_unmatched = harvest.still_waiting;
  r->estimates_seen = harvest.estimates;
  r->latency_p50_ms = 1e3 * percentile(harvest.latencies_s, 0.50);
  r->latency_p90_ms = 1e3 * percentile(harvest.latencies_s, 0.90);
  r->latency_p99_ms = 1e3 * percentile(harvest.latencies_s, 0.99);
  r->latency_max_ms = harvest.latencies_s.empty() ? std::nan("") : 1e3 * harvest.latencies_s.back();
  return true;
}

// The CPU of this driver and of the service (and its busiest thread) over
// the step, and the service's memory at its end.
void measure_usage(double tool_cpu_before_s, const std::optional<ProcessUsage>& usage_before,
                   const std::map<int, std::pair<std::string, double>>& threads_before,
                   const std::optional<ProcessUsage>& usage_after,
                   const std::map<int, std::pair<std::string, double>>& threads_after,
                   StepResult* r) {
  r->tool_cpu_percent = 100.0 * (own_cpu_s() - tool_cpu_before_s) / r->send_s;
  if (usage_after && usage_before) {
    r->service_cpu_s = usage_after->cpu_s - usage_before->cpu_s;
    r->service_cpu_percent = 100.0 * r->service_cpu_s / r->step_wall_s;
    r->service_rss_mib = usage_after->rss_mib;
    r->service_peak_rss_mib = usage_after->peak_rss_mib;
  }
  for (const auto& [tid, name_cpu] : threads_after) {
    const auto old = threads_before.find(tid);
    const double cpu_s = name_cpu.second - (old == threads_before.end() ? 0.0 : old->second.second);
    const double percent = 100.0 * cpu_s / r->step_wall_s;
    if (percent > r->busiest_thread_cpu_percent) {
      r->busiest_thread_cpu_percent = percent;
      r->busiest_thread = name_cpu.first;
    }
  }
}

}  // namespace

radbias::Result<std::vector<StepResult>> run_steps(const Args& args,
                                                   const std::vector<double>& rates, int ack_every,
                                                   PlotSource* source, Bench* bench) {
  using R = radbias::Result<std::vector<StepResult>>;
  std::vector<StepResult> results;
  Counters before = counters_of(bench->status.latest());
  std::optional<ProcessUsage> usage_before = usage_of(bench->service->pid());
  // As Prometheus would, ten times a second.
  std::unique_ptr<radbias::tools::MetricsScraper> scraper;
  if (args.http_port > 0) {
    scraper = std::make_unique<radbias::tools::MetricsScraper>(args.http_port, 100);
  }
  bench->latency.harvest();
  for (const double rate_per_s : rates) {
    if (g_interrupted) break;
    StepResult r;
    r.target_rate_per_s = rate_per_s;
    const double tool_cpu_before_s = own_cpu_s();
    const auto threads_before = thread_cpu_of(bench->service->pid());
    const Clock::time_point step_start = Clock::now();
    if (scraper) scraper->start_step();
    if (auto sent = send_step(args, rate_per_s, ack_every, source, bench, &r); !sent) {
      return R::failure(sent.error());
    }
    if (auto drained = drain_step(args, bench, &before, &r); !drained) {
      return R::failure(drained.error());
    }
    if (scraper) {
      r.metrics_scraped = true;
      r.metrics_tally = scraper->end_step();
      // Drained, no plot in flight: the exposition must say what the
      // status says (both are made from one moment of the service).
      r.metrics_end = scraper->scrape();
      r.metrics_agree = r.metrics_end && r.metrics_tally.scrapes > 0 &&
                        r.metrics_tally.failures == 0 && r.metrics_tally.regressions == 0 &&
                        r.metrics_end->plots_received == before.received &&
                        r.metrics_end->plots_rejected == before.rejected &&
                        r.metrics_end->plots_processed == before.processed;
    }
    r.step_wall_s = std::chrono::duration<double>(Clock::now() - step_start).count();
    const std::optional<ProcessUsage> usage_after = usage_of(bench->service->pid());
    measure_usage(tool_cpu_before_s, usage_before, threads_before, usage_after,
                  thread_cpu_of(bench->service->pid()), &r);
    usage_before = usage_after;
    std::cerr << "radbias-throughput: " << rate_per_s << " plots/s: sent " << r.sent << " in "
              << r.send_s << " s, service received " << r.delta.received
              << (r.lossless ? ", no loss" : ", LOSS");
    if (r.metrics_scraped) {
      std::cerr << "; /metrics scraped " << r.metrics_tally.scrapes << " times ("
                << r.metrics_tally.failures << " failed), "
                << (r.metrics_agree ? "agrees with the status" : "DISAGREES with the status");
    }
    std::cerr << "\n";
    results.push_back(r);
  }
  return results;
}

std::optional<double> sustained_rate(const std::vector<StepResult>& results) {
  std::optional<double> sustained;
  for (const StepResult& r : results) {
    if (r.lossless && r.kept_up) {
      sustained = std::max(sustained.value_or(0.0), r.achieved_rate_per_s);
    }
  }
  return sustained;
}

}  // namespace radbias::tools::throughput
