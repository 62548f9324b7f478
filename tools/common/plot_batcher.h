// Gathers plots into radbias/plot_batches samples, one batch per radar, for
// the tools that publish plots (radbias-replay, radbias-throughput).
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>

#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_types.h"
#include "radbias/result.h"

namespace radbias::tools {

// The most plots in one batch: sequence<RadarPlot, 512> of the IDL.
inline constexpr int kMaxBatchPlots = 512;

// --batch N (0: one plot per sample on radbias/plots) and --batch-span-s S,
// into *batch and *span_s; their defaults are their values.
inline void add_batch_options(CLI::App& app, int* batch, double* span_s) {
  app.add_option("--batch", *batch,
                 "0: one plot per sample on radbias/plots; N (1-512): up to N plots of a radar "
                 "per sample on radbias/plot_batches")
      ->check(CLI::Range(0, kMaxBatchPlots))
      ->capture_default_str();
  app.add_option("--batch-span-s", *span_s,
                 "a batch holds at most this much measurement time (keep it well inside the "
                 "service's reorder window)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
}

// A radar's batch is written when it holds max_plots, or when a plot comes
// more than span_s of measurement time after the oldest plot waiting in any
// batch (then every batch is written): the service puts plots in time order
// over its reorder window (2 s by default), and batches that spanned more
// would reach it out of that order. flush() writes what waits, e.g. before a
// paced sender sleeps, so that batching adds no delay of its own.
//
// The batches writer is KEEP_ALL (deploy/radbias-qos.xml): write() waits up
// to the profile's max_blocking_time while the reader has not acknowledged
// enough; a batch is retried until timeout_s, then the write fails.
//
// Of either plot type: RadarPlot on radbias/plot_batches (PlotBatcher), or
// v2::RadarPlot on radbias/v2/plot_batches (PlotBatcherV2).
template <class Batch, class WirePlot>
class BasicPlotBatcher {
 public:
  BasicPlotBatcher(eprosima::fastdds::dds::DataWriter* writer, int max_plots, double span_s,
                   double timeout_s = 10.0)
      : writer_(writer), max_plots_(max_plots), span_s_(span_s), timeout_s_(timeout_s) {}

  // Queues one plot measured at time_s (any epoch, the traffic's time order).
  Result<bool> add(const WirePlot& plot, double time_s) {
    if (waiting_ > 0 && time_s - oldest_s_ > span_s_) {
      if (auto flushed = flush(); !flushed) return flushed;
    }
    if (waiting_ == 0) oldest_s_ = time_s;
    Batch& batch = batches_[plot.radar_id()];
    batch.radar_id(plot.radar_id());
    batch.plots().push_back(plot);
    ++waiting_;
    if (static_cast<int>(batch.plots().size()) >= max_plots_) return write(&batch);
    return true;
  }

  // Writes every batch that holds a plot.
  Result<bool> flush() {
    for (auto& [radar_id, batch] : batches_) {
      if (batch.plots().empty()) continue;
      if (auto written = write(&batch); !written) return written;
    }
    waiting_ = 0;
    return true;
  }

  std::uint64_t batches_written() const { return batches_written_; }
  std::uint64_t write_waits() const {
    return write_waits_;
  }  // writes that timed out and were retried

 private:
  Result<bool> write(Batch* batch) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point deadline =
        Clock::now() +
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s_));
    for (;;) {
      const ReturnCode_t code = writer_->write(batch, eprosima::fastdds::dds::HANDLE_NIL);
      if (code == ReturnCode_t::RETCODE_OK) break;
      if (code != ReturnCode_t::RETCODE_TIMEOUT || Clock::now() >= deadline) {
        return Result<bool>::failure(
            "cannot write a batch of " + std::to_string(batch->plots().size()) +
            " plots of radar " + std::to_string(batch->radar_id()) +
            (code == ReturnCode_t::RETCODE_TIMEOUT
                 ? ": no reader acknowledged for " + std::to_string(timeout_s_) + " s"
                 : std::string()));
      }
      ++write_waits_;
    }
    waiting_ -= static_cast<int>(batch->plots().size());
    batch->plots().clear();
    ++batches_written_;
    return true;
  }

  eprosima::fastdds::dds::DataWriter* writer_;
  int max_plots_;
  double span_s_;
  double timeout_s_;
  std::map<std::uint16_t, Batch> batches_;
  int waiting_ = 0;  // plots in batches_
  double oldest_s_ = 0.0;
  std::uint64_t batches_written_ = 0;
  std::uint64_t write_waits_ = 0;
};

using PlotBatcher = BasicPlotBatcher<RadarPlotBatch, RadarPlot>;
using PlotBatcherV2 = BasicPlotBatcher<v2::RadarPlotBatch, v2::RadarPlot>;

}  // namespace radbias::tools
