// What every program that publishes plots does the same way (radbias-replay,
// radbias-gateway): join the bus, write the sites on radbias/sites and
// radbias/v2/sites, wait for the service, then the plots on radbias/plots (or
// radbias/plot_batches) numbered per radar, paced by the readers'
// acknowledgements. The plots of a radar whose channels are separate go on
// radbias/v2/plot_batches only, with their detection type (interfaces.md
// section 6): a subscriber of the older plot topics does not see them.
#pragma once

#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <system_error>
#include <thread>
#include <vector>

#include "matched_readers.h"
#include "plot_batcher.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias::tools {

// --rate: 0 for "max" (as fast as the bus takes them), else the speed-up
// factor; empty for anything else.
inline std::optional<double> parse_rate(const std::string& text) {
  if (text == "max") return 0.0;
  double rate = 0.0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), rate);
  if (error != std::errc() || end != text.data() + text.size() || !(rate > 0.0) ||
      !std::isfinite(rate)) {
    return std::nullopt;
  }
  return rate;
}

struct PlotPublisherOptions {
  bus::BusOptions bus;
  std::string participant_name;
  // 0: one plot per sample on radbias/plots; N: up to N plots per sample on
  // radbias/plot_batches, a batch spanning at most batch_span_s.
  int batch = 0;
  double batch_span_s = 0.5;
  std::uint64_t first_sequence = 0;  // each radar's first plot's sequence number
};

class PlotPublisher {
 public:
  // After this many single-plot writes the publisher waits for every
  // reader's acknowledgement: the plots profile keeps the last 1000 plots
  // per radar, and a writer that ran further ahead would overwrite plots not
  // yet delivered. This is what "as fast as the bus takes them" means.
  // Batches need no such wait: their writer is KEEP_ALL and waits in write().
  static constexpr int kPlotsPerAcknowledgement = 900;

  static Result<std::unique_ptr<PlotPublisher>> open(const PlotPublisherOptions& options) {
    using R = Result<std::unique_ptr<PlotPublisher>>;
    bus::BusOptions bus_options = options.bus;
    bus_options.participant_name = options.participant_name;
    auto joined = bus::Bus::join(bus_options);
    if (!joined) return R::failure(joined.error());
    auto site_writer = (*joined)->create_writer(bus::Topic::kSites);
    if (!site_writer) return R::failure(site_writer.error());
    auto plot_writer =
        (*joined)->create_writer(options.batch > 0 ? bus::Topic::kPlotBatches : bus::Topic::kPlots);
    if (!plot_writer) return R::failure(plot_writer.error());
    // The channels' topics: credentials made before they existed do not
    // grant them, which matters only once a radar's channels are separate
    // (write_sites).
    auto site_v2_writer = (*joined)->create_writer(bus::Topic::kSitesV2);
    auto plot_v2_writer = (*joined)->create_writer(bus::Topic::kPlotBatchesV2);
    std::unique_ptr<PlotPublisher> publisher(
        new PlotPublisher(options, std::move(joined.value()), *site_writer, *plot_writer));
    if (site_v2_writer && plot_v2_writer) {
      publisher->site_v2_writer_ = *site_v2_writer;
      publisher->plot_v2_writer_ = *plot_v2_writer;
      publisher->batcher_v2_.emplace(*plot_v2_writer,
                                     options.batch > 0 ? options.batch : kMaxBatchPlots,
                                     options.batch_span_s);
    } else {
      publisher->v2_error_ = site_v2_writer ? plot_v2_writer.error() : site_v2_writer.error();
    }
    return publisher;
  }

  bool batched() const { return options_.batch > 0; }
  bus::Topic plot_topic() const {
    return batched() ? bus::Topic::kPlotBatches : bus::Topic::kPlots;
  }

  // One RadarSite per radar on radbias/sites (2D radars with
  // sigma_elevation_rad NaN, wire.h) and one v2::RadarSite on
  // radbias/v2/sites, first, so that the service knows a radar's channels
  // before its first plot. Fails for a radar with separate channels when the
  // v2 topics cannot be written.
  Result<bool> write_sites(const std::vector<Radar>& radars) {
    for (const Radar& radar : radars) {
      if (radar.separate_channels && site_v2_writer_ == nullptr) {
        return Result<bool>::failure("radar " + std::to_string(radar.id) +
                                     " has separate channels, which need radbias/v2/sites and "
                                     "radbias/v2/plot_batches: " +
                                     v2_error_);
      }
      if (site_v2_writer_ != nullptr) {
        v2::RadarSite site = wire::site_v2_from_radar(radar);
        if (!site_v2_writer_->write(&site)) {
          return Result<bool>::failure("cannot write the v2 site of radar " +
                                       std::to_string(radar.id));
        }
      }
      if (radar.separate_channels) {
        separate_.insert(radar.id);
      } else {
        separate_.erase(radar.id);
      }
      RadarSite site = wire::site_from_radar(radar);
      if (!site_writer_->write(&site)) {
        return Result<bool>::failure("cannot write the site of radar " + std::to_string(radar.id));
      }
    }
    return true;
  }

  // Waits until `readers` readers of the plots and of the sites topic have
  // matched (false on timeout or when *interrupted), then for the sites'
  // acknowledgement: a plot of a radar whose site has not arrived is rejected.
  bool wait_for_readers(int readers, double timeout_s, const std::atomic<bool>& interrupted) {
    using Clock = std::chrono::steady_clock;
    const Clock::time_point deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                          std::chrono::duration<double>(timeout_s));
    std::vector<eprosima::fastdds::dds::DataWriter*> writers = {plot_writer_, site_writer_};
    // A radar with separate channels: the readers of its plots and sites too.
    if (!separate_.empty()) writers.insert(writers.end(), {plot_v2_writer_, site_v2_writer_});
    for (auto* writer : writers) {
      if (!wait_for_matched_readers(writer, readers, deadline,
                                    [&interrupted] { return interrupted.load(); })) {
        return false;
      }
    }
    site_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    if (!separate_.empty()) {
      site_v2_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0));
    }
    return true;
  }

  // Publishes one plot measured at time_ns (UTC ns on the wire) with its
  // radar's next sequence number.
  Result<bool> publish(const Plot& plot, std::int64_t time_ns) {
    if (!batched() && ++since_acknowledgement_ >= kPlotsPerAcknowledgement) {
      plot_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0));
      since_acknowledgement_ = 0;
    }
    auto next = sequence_.try_emplace(plot.radar_id, options_.first_sequence).first;
    if (separate_.contains(plot.radar_id)) {
      const v2::RadarPlot wire = wire::plot_to_wire_v2(plot, next->second++, time_ns);
      if (auto added = batcher_v2_->add(wire, plot.time_s); !added) return added;
      ++plots_published_;
      return true;
    }
    RadarPlot wire = wire::plot_to_wire(plot, next->second++, time_ns);
    if (batched()) {
      if (auto added = batcher_.add(wire, plot.time_s); !added) return added;
    } else if (!plot_writer_->write(&wire)) {
      return Result<bool>::failure("cannot write a plot of radar " + std::to_string(plot.radar_id));
    }
    ++plots_published_;
    return true;
  }

  // Writes the batches waiting (nothing without --batch), e.g. before a
  // paced sender sleeps.
  Result<bool> flush() {
    if (batcher_v2_) {
      if (auto flushed = batcher_v2_->flush(); !flushed) return flushed;
    }
    if (!batched()) return true;
    return batcher_.flush();
  }

  // flush(), then waits (at most timeout_s) for the readers' acknowledgement.
  Result<bool> finish(double timeout_s = 10.0) {
    if (auto flushed = flush(); !flushed) return flushed;
    const eprosima::fastrtps::Duration_t timeout(
        static_cast<std::int32_t>(timeout_s),
        static_cast<std::uint32_t>((timeout_s - std::floor(timeout_s)) * 1e9));
    plot_writer_->wait_for_acknowledgments(timeout);
    if (!separate_.empty()) plot_v2_writer_->wait_for_acknowledgments(timeout);
    return true;
  }

  // The bus joined, for a program's other writers (radbias-gateway's ADS-B).
  bus::Bus& bus() { return *bus_; }

  std::uint64_t plots_published() const { return plots_published_; }
  std::uint64_t batches_written() const {
    return batcher_.batches_written() + (batcher_v2_ ? batcher_v2_->batches_written() : 0);
  }

 private:
  PlotPublisher(const PlotPublisherOptions& options, std::unique_ptr<bus::Bus> joined,
                eprosima::fastdds::dds::DataWriter* site_writer,
                eprosima::fastdds::dds::DataWriter* plot_writer)
      : options_(options),
        bus_(std::move(joined)),
        site_writer_(site_writer),
        plot_writer_(plot_writer),
        batcher_(plot_writer, options.batch, options.batch_span_s) {}

  PlotPublisherOptions options_;
  std::unique_ptr<bus::Bus> bus_;
  eprosima::fastdds::dds::DataWriter* site_writer_;
  eprosima::fastdds::dds::DataWriter* plot_writer_;
  PlotBatcher batcher_;
  // radbias/v2/sites and radbias/v2/plot_batches, when they could be
  // created (else why not), and the radars whose plots go there.
  eprosima::fastdds::dds::DataWriter* site_v2_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* plot_v2_writer_ = nullptr;
  std::optional<PlotBatcherV2> batcher_v2_;
  std::string v2_error_;
  std::set<std::uint16_t> separate_;
  std::map<std::uint16_t, std::uint64_t> sequence_;
  int since_acknowledgement_ = 0;
  std::uint64_t plots_published_ = 0;
};

}  // namespace radbias::tools
