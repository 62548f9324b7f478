// radbias-gateway: the sensor gateway. Reads ASTERIX CAT048/CAT034/CAT021
// live from UDP multicast groups or from a capture, and publishes the radars
// of a sites file on radbias/sites and their plots on radbias/plots (or
// radbias/plot_batches), numbered per radar, as radbias-replay does, and the
// ADS-B reports on radbias/adsb (interfaces.md sections 1 and 4;
// tools/gateway/README.md). With --cat063-out it also sends the corrections
// of radbias/biases to trackers as ASTERIX CAT063, with or without plot
// input (interfaces.md section 5).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <deque>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../common/asterix_counters.h"
#include "../common/bus_options.h"
#include "../common/command_line.h"
#include "../common/plot_batcher.h"
#include "../common/plot_publisher.h"
#include "cat063_forwarder.h"
#include "gateway_config.h"
#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/capture.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/plots.h"
#include "radbias/asterix/radar_sites.h"
#include "radbias/asterix/udp_receiver.h"
#include "radbias/idl/wire.h"
#include "radbias/io/sites_yaml.h"
#include "redundant_copies.h"

namespace {

using Clock = std::chrono::steady_clock;
using radbias::Plot;
using radbias::Radar;
namespace asterix = radbias::asterix;

std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }

using radbias::tools::GatewayArgs;
using radbias::tools::kWaitReadersAuto;

int fail(const std::string& message) {
  std::cerr << "radbias-gateway: " << message << "\n";
  return 1;
}

// What the gateway read, skipped and published, over its whole run.
struct GatewayCounters {
  asterix::CaptureCounters capture;      // --pcap only
  std::uint64_t datagrams_received = 0;  // --udp only: of every endpoint, copies included
  // While it runs: --udp the datagrams per endpoint and those of other
  // sources (the receiver's); both the redundant copies dropped.
  const asterix::UdpMulticastReceiver* receiver = nullptr;
  const radbias::tools::RedundantCopies* copies = nullptr;
  asterix::DecodeCounters decode;
  asterix::PlotCounters plot;
  std::uint64_t unknown_radar = 0;  // plots of radars not in the sites file
  std::set<std::uint16_t> unknown_radar_ids;
  std::uint64_t unpublishable = 0;  // plot times the wire cannot carry
  asterix::AdsbCounters adsb;
  std::uint64_t adsb_published = 0;
  std::uint64_t adsb_unpublishable = 0;       // ADS-B times the wire cannot carry
  std::uint64_t adsb_not_allowed = 0;         // no radbias/adsb writer (permissions without it)
  std::set<std::uint16_t> sites_from_cat034;  // radars published with the site of I034/120
};

std::string describe(const GatewayCounters& c, const radbias::tools::PlotPublisher& publisher,
                     bool from_capture) {
  std::ostringstream text;
  if (from_capture) {
    text << "read " << c.capture.packets << " packets, " << c.capture.datagrams << " UDP datagrams";
    if (c.copies != nullptr) {
      text << ", forwarded " << c.capture.datagrams - c.copies->copies() << "; dropped "
           << c.copies->copies() << " redundant copies";
    }
  } else {
    text << "received " << c.datagrams_received << " UDP datagrams";
    if (c.receiver != nullptr) {
      const auto& endpoints = c.receiver->endpoints();
      std::uint64_t other_source = 0;
      text << " (";
      for (std::size_t i = 0; i < endpoints.size(); ++i) {
        text << (i > 0 ? ", " : "") << asterix::to_string(endpoints[i]) << " "
             << c.receiver->received(i);
        other_source += c.receiver->from_other_source(i);
      }
      text << ")";
      const std::uint64_t copies = c.copies != nullptr ? c.copies->copies() : 0;
      text << ", forwarded " << c.datagrams_received - copies << "; dropped " << copies
           << " redundant copies, " << other_source << " from other sources";
    }
  }
  text << "; decoded " << c.decode.blocks << " data blocks, " << c.decode.cat048_records
       << " CAT048 records, " << c.decode.cat034_records << " CAT034 records, "
       << c.decode.cat021_records << " CAT021 records; plots " << c.plot.plots
       << " (without Mode S address " << c.plot.without_mode_s << ", without valid Mode C "
       << c.plot.without_mode_c << "); published " << publisher.plots_published() << " plots";
  if (publisher.batched()) text << " in " << publisher.batches_written() << " batches";
  text << ", " << c.adsb_published << " ADS-B reports";
  text << "\n"
       << radbias::tools::skipped_lines(from_capture ? &c.capture : nullptr, c.decode, c.plot);
  if (c.decode.cat021_records > 0) {
    text << radbias::tools::adsb_lines(c.adsb) << "  skipped ADS-B reports: "
         << radbias::tools::nonzero({{"bad time", c.adsb_unpublishable},
                                     {"radbias/adsb not allowed", c.adsb_not_allowed}})
         << "\n";
  }
  if (!c.sites_from_cat034.empty()) {
    text << "  sites from I034/120:";
    for (std::uint16_t id : c.sites_from_cat034) text << " " << id;
    text << "\n";
  }
  text << "  skipped plots: "
       << radbias::tools::nonzero(
              {{"radar not in the sites file", c.unknown_radar}, {"bad time", c.unpublishable}});
  if (!c.unknown_radar_ids.empty()) {
    text << " (radars";
    for (std::uint16_t id : c.unknown_radar_ids) text << " " << id;
    text << ")";
  }
  text << "\n";
  return text.str();
}

// Decodes one datagram, dated by reference_utc_s, and publishes its plots of
// known radars, and its ADS-B reports (of any ground station) on adsb_writer
// (none: counted as not allowed). A radar the sites file lacks that sends
// its position (I034/120) is published with that site and known from then
// on; a sites-file position further than site_mismatch_m from it is warned
// of (interfaces.md section 5).
class DatagramPublisher {
 public:
  DatagramPublisher(radbias::tools::PlotPublisher* publisher,
                    eprosima::fastdds::dds::DataWriter* adsb_writer,
                    const std::vector<Radar>& radars, double site_mismatch_m,
                    asterix::DecodeOptions decode_options, GatewayCounters* counters)
      : publisher_(publisher),
        adsb_writer_(adsb_writer),
        site_mismatch_m_(site_mismatch_m),
        decode_options_(decode_options),
        counters_(counters) {
    for (const Radar& radar : radars) {
      known_.insert(radar.id);
      sites_.emplace(radar.id, radar);
    }
  }

  radbias::Result<bool> publish(std::span<const std::uint8_t> payload, double reference_utc_s) {
    records_.cat048.clear();
    records_.cat034.clear();
    records_.cat021.clear();
    records_.cat063.clear();
    asterix::decode_blocks(payload, reference_utc_s, records_, counters_->decode, decode_options_);
    for (const asterix::Cat034Message& message : records_.cat034) {
      if (auto taken = take_site(message); !taken) return taken;
    }
    for (const asterix::Cat021Report& report : records_.cat021) {
      const std::optional<radbias::AdsbReport> adsb =
          asterix::adsb_from_report(report, counters_->adsb);
      if (!adsb) continue;
      const auto time_ns = radbias::wire::file_seconds_to_ns(adsb->time_s);
      if (!time_ns) {
        ++counters_->adsb_unpublishable;
        continue;
      }
      if (adsb_writer_ == nullptr) {
        ++counters_->adsb_not_allowed;
        continue;
      }
      radbias::AdsbTargetReport wire = radbias::wire::adsb_to_wire(*adsb, *time_ns);
      if (!adsb_writer_->write(&wire)) {
        return radbias::Result<bool>::failure("cannot write an ADS-B report of address " +
                                              std::to_string(adsb->address));
      }
      ++counters_->adsb_published;
    }
    for (const asterix::Cat048Report& report : records_.cat048) {
      const std::optional<Plot> plot = asterix::plot_from_report(report, counters_->plot);
      if (!plot) continue;
      if (!known_.contains(plot->radar_id)) {
        ++counters_->unknown_radar;
        if (counters_->unknown_radar_ids.size() < 16) {
          counters_->unknown_radar_ids.insert(plot->radar_id);
        }
        continue;
      }
      const auto time_ns = radbias::wire::file_seconds_to_ns(plot->time_s);
      if (!time_ns) {
        ++counters_->unpublishable;
        continue;
      }
      if (auto published = publisher_->publish(*plot, *time_ns); !published) return published;
    }
    return true;
  }

  // Waits (at most timeout_s) for the readers' acknowledgement of the ADS-B
  // reports, as PlotPublisher::finish does for the plots.
  void finish(double timeout_s) {
    if (adsb_writer_ == nullptr) return;
    adsb_writer_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(
        static_cast<std::int32_t>(timeout_s),
        static_cast<std::uint32_t>((timeout_s - std::floor(timeout_s)) * 1e9)));
  }

 private:
  // A new or moved I034/120 of a radar: published if the sites file lacks
  // the radar, compared with the sites file's position if not.
  radbias::Result<bool> take_site(const asterix::Cat034Message& message) {
    if (!asterix::update_reported_site(message, reported_)) return true;
    const asterix::ReportedSite& site = reported_.at(message.source->radar_id());
    const auto listed = sites_.find(site.radar_id);
    if (listed != sites_.end()) {
      const double distance_m = asterix::site_distance_m(listed->second.site, site.position);
      if (distance_m > site_mismatch_m_) {
        std::cerr << "radbias-gateway: warning: "
                  << asterix::mismatch_warning(listed->second, site, distance_m, site_mismatch_m_)
                  << "\n";
      }
      return true;
    }
    if (auto written = publisher_->write_sites({asterix::radar_from_reported_site(site)});
        !written) {
      return written;
    }
    std::cerr << "radbias-gateway: warning: " << asterix::added_site_warning(site)
              << "; published on radbias/sites\n";
    known_.insert(site.radar_id);
    counters_->sites_from_cat034.insert(site.radar_id);
    return true;
  }

  radbias::tools::PlotPublisher* publisher_;
  eprosima::fastdds::dds::DataWriter* adsb_writer_;
  double site_mismatch_m_;
  asterix::DecodeOptions decode_options_;
  GatewayCounters* counters_;
  std::set<std::uint16_t> known_;
  std::map<std::uint16_t, Radar> sites_;  // the sites file's
  std::map<std::uint16_t, asterix::ReportedSite> reported_;
  asterix::DecodedRecords records_;
};

// Logs the counters every interval_s of wall clock.
class PeriodicLog {
 public:
  explicit PeriodicLog(double interval_s)
      : interval_(
            std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(interval_s))),
        next_(Clock::now() + interval_) {}
  bool due() {
    const Clock::time_point now = Clock::now();
    if (now < next_) return false;
    next_ = now + interval_;
    return true;
  }

 private:
  Clock::duration interval_;
  Clock::time_point next_;
};

void linger(double linger_s) {
  const Clock::time_point end = Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                                   std::chrono::duration<double>(linger_s));
  while (!g_interrupted && Clock::now() < end)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
}

// The exit status of a capture damaged part way (interfaces.md section 3).
constexpr int kDamagedCapture = 3;

// --pcap: the datagrams by packet time, real time, rate times faster, or
// (rate 0) as fast as the bus takes them.
int run_pcap(const GatewayArgs& args, double rate, radbias::tools::PlotPublisher& publisher,
             DatagramPublisher& datagrams, GatewayCounters& counters) {
  PeriodicLog log(args.stats_interval_s);
  // A capture of redundant networks holds each datagram twice: the copies
  // are dropped as live, by packet time.
  radbias::tools::RedundantCopies copies(args.copy_window_s);
  counters.copies = &copies;
  std::optional<double> first_packet_s;
  Clock::time_point start;
  std::string failure;
  std::string damage;
  const Clock::time_point started = Clock::now();
  const auto read = asterix::read_pcap_datagrams(
      args.pcap_path,
      [&](std::span<const std::uint8_t> payload, double packet_time_s) {
        if (g_interrupted || !failure.empty()) return;
        if (copies.is_copy(payload, packet_time_s)) return;
        if (rate > 0.0) {
          if (!first_packet_s) {
            first_packet_s = packet_time_s;
            start = Clock::now();
          }
          const auto due =
              start + std::chrono::duration_cast<Clock::duration>(
                          std::chrono::duration<double>((packet_time_s - *first_packet_s) / rate));
          // What is due goes out before the pause (batches included).
          if (due > Clock::now() + std::chrono::milliseconds(2)) {
            if (auto flushed = publisher.flush(); !flushed) failure = flushed.error();
            while (!g_interrupted && Clock::now() < due) {
              std::this_thread::sleep_until(
                  std::min(due, Clock::now() + std::chrono::milliseconds(100)));
            }
          }
        }
        if (auto published = datagrams.publish(payload, packet_time_s); !published) {
          failure = published.error();
        }
        if (log.due()) std::cerr << "radbias-gateway: " << describe(counters, publisher, true);
      },
      counters.capture, &damage);
  if (!read) return fail(args.pcap_path + ": " + read.error());
  if (!failure.empty()) return fail(failure);
  if (auto finished = publisher.finish(); !finished) return fail(finished.error());
  datagrams.finish(10.0);
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - started).count();
  std::cerr << "radbias-gateway: " << args.pcap_path << (g_interrupted ? " (interrupted)" : "")
            << ": " << publisher.plots_published() << " plots in " << elapsed_s << " s ("
            << (elapsed_s > 0.0 ? static_cast<double>(publisher.plots_published()) / elapsed_s
                                : 0.0)
            << " plots/s)\n";
  linger(args.linger_s);
  std::cerr << "radbias-gateway: " << describe(counters, publisher, true);
  counters.copies = nullptr;
  if (!damage.empty()) {
    // What preceded the damage was sent; the exit status says it is not all.
    std::cerr << "radbias-gateway: " << args.pcap_path << ": capture " << damage
              << "; sent what precedes it, exit " << kDamagedCapture << "\n";
    return kDamagedCapture;
  }
  return 0;
}

// The receiving thread's datagrams, to the publishing thread.
class DatagramQueue {
 public:
  void push(asterix::ReceivedDatagram datagram) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back(std::move(datagram));
    }
    ready_.notify_one();
  }
  void fail(const std::string& message) {
    {
      std::lock_guard lock(mutex_);
      if (failure_.empty()) failure_ = message;
    }
    ready_.notify_one();
  }
  // Waits up to timeout for a datagram; empty on timeout.
  std::optional<asterix::ReceivedDatagram> pop(std::chrono::milliseconds timeout,
                                               std::string* failure) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [this] { return !queue_.empty() || !failure_.empty(); });
    *failure = failure_;
    if (queue_.empty()) return std::nullopt;
    asterix::ReceivedDatagram datagram = std::move(queue_.front());
    queue_.pop_front();
    return datagram;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<asterix::ReceivedDatagram> queue_;
  std::string failure_;
};

// Live: one thread receives from the sockets of every --udp endpoint (one
// poll over them all, not a thread per group) into a queue, so that a DDS
// write that waits for the readers leaves no socket unread; this thread
// drops the redundant copies, counted, and decodes and publishes the rest.
int run_udp(const GatewayArgs& args, asterix::UdpMulticastReceiver& receiver,
            radbias::tools::PlotPublisher& publisher, DatagramPublisher& datagrams,
            GatewayCounters& counters) {
  DatagramQueue queue;
  std::atomic<bool> stop{false};
  std::thread receiving([&queue, &stop, &receiver] {
    while (!stop) {
      auto received = receiver.receive(100);
      if (!received) {
        queue.fail(received.error());
        return;
      }
      if (*received) queue.push(std::move(**received));
    }
  });
  PeriodicLog log(args.stats_interval_s);
  radbias::tools::RedundantCopies copies(args.copy_window_s);
  counters.receiver = &receiver;
  counters.copies = &copies;
  std::string failure;
  const Clock::time_point started = Clock::now();
  while (!g_interrupted) {
    std::optional<asterix::ReceivedDatagram> datagram =
        queue.pop(std::chrono::milliseconds(100), &failure);
    if (!failure.empty()) break;
    if (datagram) {
      ++counters.datagrams_received;
      // The window on this thread's monotonic clock: the queue hands the
      // datagrams over in their order of arrival.
      const double now_s = std::chrono::duration<double>(Clock::now() - started).count();
      if (copies.is_copy(datagram->payload, now_s)) continue;
      if (auto published = datagrams.publish(datagram->payload, datagram->arrival_utc_s);
          !published) {
        failure = published.error();
        break;
      }
    } else if (auto flushed = publisher.flush(); !flushed) {  // a quiet moment: batches out
      failure = flushed.error();
      break;
    }
    if (log.due()) std::cerr << "radbias-gateway: " << describe(counters, publisher, false);
  }
  stop = true;
  receiving.join();
  if (failure.empty()) {
    if (auto finished = publisher.finish(2.0); !finished) failure = finished.error();
    datagrams.finish(2.0);
  }
  std::cerr << "radbias-gateway: " << describe(counters, publisher, false);
  counters.receiver = nullptr;
  counters.copies = nullptr;
  return failure.empty() ? 0 : fail(failure);
}

// --cat063-out alone: the corrections to the trackers until SIGINT or SIGTERM.
int run_cat063_only(const GatewayArgs& args, radbias::tools::Cat063Forwarder& forwarder) {
  radbias::bus::BusOptions options = args.bus;
  options.participant_name = "radbias-gateway";
  auto bus = radbias::bus::Bus::join(options);
  if (!bus) return fail(bus.error());
  if (auto attached = forwarder.attach(**bus); !attached) return fail(attached.error());
  std::cerr << "radbias-gateway: radbias/biases on DDS domain " << args.bus.domain_id
            << " to CAT063 (" << args.cat063_out.size() << " destination(s)), no plot input\n";
  PeriodicLog log(args.stats_interval_s);
  while (!g_interrupted) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (log.due()) std::cerr << "radbias-gateway: " << forwarder.describe() << "\n";
  }
  std::cerr << "radbias-gateway: " << forwarder.describe() << "\n";
  return 0;
}

// The CAT063 settings of the arguments, or why they do not make a whole.
radbias::Result<radbias::tools::Cat063Settings> cat063_settings(const GatewayArgs& args) {
  using R = radbias::Result<radbias::tools::Cat063Settings>;
  radbias::tools::Cat063Settings settings;
  settings.out = args.cat063_out;
  if (args.cat063_sac < 0 || args.cat063_sic < 0) {
    return R::failure(
        "--cat063-out needs radbias's own data source, --cat063-sac and --cat063-sic (0..255)");
  }
  settings.own = asterix::DataSource{static_cast<std::uint8_t>(args.cat063_sac),
                                     static_cast<std::uint8_t>(args.cat063_sic)};
  settings.service_id = static_cast<std::uint8_t>(args.cat063_service_id);
  settings.exclusive = args.cat063_exclusive;
  if (args.cat063_refresh_s > 0.0 && args.cat063_refresh_s < settings.interval_s) {
    return R::failure("--cat063-refresh-s must be 0 (no refresh) or at least " +
                      std::to_string(static_cast<int>(settings.interval_s)) +
                      " s, the records' pacing (got " + std::to_string(args.cat063_refresh_s) +
                      ")");
  }
  settings.refresh_s = args.cat063_refresh_s;
  return settings;
}

int run(const GatewayArgs& args) {
  const bool from_capture = !args.pcap_path.empty();
  const bool cat063 = !args.cat063_out.empty();
  if (from_capture && !args.udp.empty()) {
    return fail(
        "give either --udp GROUP:PORT[@IFACE][/from=SOURCE] (repeatable) or --pcap FILE, not both");
  }
  if (!from_capture && args.udp.empty() && !cat063) {
    return fail(
        "give either --udp GROUP:PORT[@IFACE][/from=SOURCE] (repeatable) or --pcap FILE (or "
        "--cat063-out "
        "ADDRESS:PORT[@IFACE] alone)");
  }
  // Made before the bus, which it must outlive (its readers call it).
  std::unique_ptr<radbias::tools::Cat063Forwarder> forwarder;
  if (cat063) {
    auto settings = cat063_settings(args);
    if (!settings) return fail(settings.error());
    auto opened = radbias::tools::Cat063Forwarder::open(*settings);
    if (!opened) return fail(opened.error());
    forwarder = std::move(opened.value());
    if (!from_capture && args.udp.empty()) return run_cat063_only(args, *forwarder);
  }
  if (args.sites_path.empty()) return fail("--sites F.yaml is required");
  const std::optional<double> rate = radbias::tools::parse_rate(args.rate_text);
  if (!rate)
    return fail("--rate must be a positive factor or 'max' (got '" + args.rate_text + "')");
  const std::optional<asterix::Cat021Edition> edition =
      asterix::parse_cat021_edition(args.cat021_edition);
  if (!edition)
    return fail("--cat021-edition: " + radbias::tools::cat021_edition_error(args.cat021_edition));
  auto radars = radbias::io::read_sites_yaml(args.sites_path);
  if (!radars) return fail(radars.error());
  if (radars->empty()) return fail(args.sites_path + ": no radar");

  std::unique_ptr<asterix::UdpMulticastReceiver> receiver;
  if (from_capture) {
    if (auto format = asterix::detect_format(args.pcap_path); !format) {
      return fail(args.pcap_path + ": " + format.error());
    } else if (*format == asterix::InputFormat::kRawAsterix) {
      return fail(args.pcap_path +
                  ": a raw ASTERIX stream has no packet times; --pcap takes "
                  "a pcap or pcapng capture");
    } else if (auto readable = asterix::check_pcap(args.pcap_path); !readable) {
      return fail(args.pcap_path + ": " + readable.error());
    }
  } else {
    std::vector<asterix::UdpEndpoint> endpoints;
    for (const std::string& text : args.udp) {
      auto endpoint = asterix::parse_udp_endpoint(text);
      if (!endpoint) return fail("--udp " + text + ": " + endpoint.error());
      endpoints.push_back(*endpoint);
    }
    auto opened = asterix::UdpMulticastReceiver::open(endpoints);
    if (!opened) return fail("--udp " + opened.error());
    receiver = std::move(opened.value());
  }

  radbias::tools::PlotPublisherOptions options;
  options.bus = args.bus;
  options.participant_name = "radbias-gateway";
  options.batch = args.batch;
  options.batch_span_s = args.batch_span_s;
  auto publisher = radbias::tools::PlotPublisher::open(options);
  if (!publisher) return fail(publisher.error());
  if (auto written = (*publisher)->write_sites(*radars); !written) return fail(written.error());
  // ADS-B on radbias/adsb. A secured gateway whose permissions predate the
  // topic goes on with the plots and counts the reports it cannot publish.
  eprosima::fastdds::dds::DataWriter* adsb_writer = nullptr;
  if (auto created = (*publisher)->bus().create_writer(radbias::bus::Topic::kAdsb); created) {
    adsb_writer = *created;
  } else if ((*publisher)->bus().secured()) {
    std::cerr << "radbias-gateway: " << created.error()
              << "; ADS-B reports are counted, not published\n";
  } else {
    return fail(created.error());
  }
  const int wait_readers =
      args.wait_readers == kWaitReadersAuto ? (from_capture ? 1 : 0) : args.wait_readers;
  if (wait_readers > 0 &&
      !(*publisher)->wait_for_readers(wait_readers, args.wait_timeout_s, g_interrupted)) {
    if (g_interrupted) return fail("interrupted");
    return fail(std::string("no reader of ") +
                radbias::bus::topic_name((*publisher)->plot_topic()) +
                " and radbias/sites matched within " + std::to_string(args.wait_timeout_s) +
                " s on DDS domain " + std::to_string(args.bus.domain_id) +
                " (is radbias-service running there?); --wait-readers 0 sends regardless");
  }
  std::cerr << "radbias-gateway: " << radars->size() << " radars of " << args.sites_path
            << " on DDS domain " << args.bus.domain_id << ", plots on "
            << radbias::bus::topic_name((*publisher)->plot_topic()) << ", from "
            << (from_capture ? args.pcap_path + " at rate " + args.rate_text
                             : std::to_string(receiver->endpoints().size()) + " UDP group(s)")
            << ", CAT021 edition " << asterix::to_string(*edition) << "\n";

  if (forwarder) {
    if (auto attached = forwarder->attach((*publisher)->bus()); !attached) {
      return fail(attached.error());
    }
  }
  GatewayCounters counters;
  DatagramPublisher datagrams(publisher->get(), adsb_writer, *radars, args.site_mismatch_m,
                              asterix::DecodeOptions{*edition}, &counters);
  const int status = from_capture ? run_pcap(args, *rate, **publisher, datagrams, counters)
                                  : run_udp(args, *receiver, **publisher, datagrams, counters);
  if (forwarder) std::cerr << "radbias-gateway: " << forwarder->describe() << "\n";
  return status;
}

// The value of --config in argv, if given: read before the command line is
// parsed, so that the options given there win over the file.
std::optional<std::string> config_argument(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--config" && i + 1 < argc) return std::string(argv[i + 1]);
    if (arg.rfind("--config=", 0) == 0) return arg.substr(9);
  }
  return std::nullopt;
}

int run(int argc, char** argv) {
  CLI::App app{
      "radbias-gateway: ASTERIX CAT048/CAT034/CAT021 (live UDP multicast or a capture) to DDS "
      "(radbias/sites, radbias/plots, radbias/adsb), and radbias/biases to ASTERIX CAT063"};
  GatewayArgs args;
  if (const auto config = config_argument(argc, argv)) {
    if (auto read = radbias::tools::read_gateway_config(*config, &args); !read) {
      return fail(read.error());
    }
  }
  app.add_option("--config", args.config_path,
                 "gateway.yaml: the same settings as keys (deploy/radbias-gateway.yaml); the "
                 "command line wins");
  app.add_option("--udp", args.udp,
                 "receive live from this multicast group (or unicast address), "
                 "GROUP:PORT[@IFACE][/from=SOURCE] (repeatable: many groups and ports, the "
                 "redundant networks); each datagram dated by the system clock");
  app.add_option("--copy-window-s", args.copy_window_s,
                 "a datagram equal octet for octet to one received this long before (over any "
                 "--udp; with --pcap, by packet time) is a redundant copy, dropped and counted")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--pcap", args.pcap_path, "replay this pcap/pcapng capture by packet time");
  app.add_option("--cat021-edition", args.cat021_edition,
                 "the edition of the CAT021 records (ADS-B), which they do not say: 2.1 ... 2.6 "
                 "(one UAP) or 0.23")
      ->check(CLI::Validator(radbias::tools::cat021_edition_error, "EDITION"))
      ->capture_default_str();
  app.add_option("--rate", args.rate_text,
                 "--pcap: 1 = real time, N = N times faster, max = as fast as the bus takes them")
      ->capture_default_str();
  app.add_option("--sites", args.sites_path, "the radars' sites YAML (interfaces.md section 2)");
  radbias::tools::add_bus_options(app, &args.bus);
  radbias::tools::add_batch_options(app, &args.batch, &args.batch_span_s);
  app.add_option("--wait-readers", args.wait_readers,
                 "wait for this many readers of the plots before sending (default: 1 with "
                 "--pcap, 0 live)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--wait-timeout-s", args.wait_timeout_s, "give up waiting after this long")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--linger-s", args.linger_s,
                 "--pcap: stay on the bus this long after the last plot")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--stats-interval-s", args.stats_interval_s,
                 "log the counters this often (wall clock)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--site-mismatch-m", args.site_mismatch_m,
                 "warn when a radar's I034/120 is further than this from its sites-file "
                 "position (a radar missing from the sites file takes its site from I034/120)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--cat063-out", args.cat063_out,
                 "send the corrections of radbias/biases as ASTERIX CAT063 to this "
                 "ADDRESS:PORT[@IFACE], multicast or unicast (repeatable); alone, without "
                 "--udp or --pcap, until SIGTERM");
  app.add_option("--cat063-sac", args.cat063_sac, "CAT063: radbias's own SAC (I063/010)")
      ->check(CLI::Range(0, 255));
  app.add_option("--cat063-sic", args.cat063_sic, "CAT063: radbias's own SIC (I063/010)")
      ->check(CLI::Range(0, 255));
  app.add_option("--cat063-service-id", args.cat063_service_id,
                 "CAT063: the service identification (I063/015)")
      ->check(CLI::Range(0, 255))
      ->capture_default_str();
  app.add_option("--cat063-refresh-s", args.cat063_refresh_s,
                 "CAT063: send a radar's last record again after this many seconds without "
                 "one, for trackers that join late (0: never)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_flag("--cat063-exclusive", args.cat063_exclusive,
               "CAT063: read radbias/biases with the exclusive reader profiles (a hot-standby "
               "pair's services, service/README.md)");
  radbias::tools::add_version_flag(app, "radbias-gateway");
  if (const auto done = radbias::tools::parse_command_line(app, "radbias-gateway", argc, argv)) {
    return *done;
  }
  struct sigaction action = {};
  action.sa_handler = on_signal;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return run(args);
}

}  // namespace

int main(int argc, char** argv) {
  return radbias::tools::guarded_main("radbias-gateway", [&] { return run(argc, argv); });
}
