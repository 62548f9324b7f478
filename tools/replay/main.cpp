// radbias-replay: publishes the sites and the plots of a recorded CSV, or of a
// scenario simulated on the fly, on radbias/sites and radbias/plots — in real
// time, N times faster, or as fast as the bus takes them — and can record what
// it sends (interfaces.md sections 1-3).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../common/bus_options.h"
#include "../common/command_line.h"
#include "../common/plot_batcher.h"
#include "../common/plot_publisher.h"
#include "../common/seed.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
#include "radbias/io/dataset.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/scenario_yaml.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/simulator.h"

namespace {

using Clock = std::chrono::steady_clock;
using radbias::Plot;
using radbias::Radar;

std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }

struct ReplayArgs {
  std::string scenario_path;
  std::string seed_text;
  std::string plots_path;
  std::string sites_path;
  std::string rate_text = "1";
  radbias::bus::BusOptions bus;  // domain, QoS file, participant profile
  std::string record_dir;
  int wait_readers = 1;
  double wait_timeout_s = 10.0;
  std::string time_origin = "file";
  double linger_s = 1.0;
  // A gateway that comes back mid-run: skip the first from_s seconds of the
  // traffic (measurement times stay those of the traffic), and number each
  // radar's plots from first_sequence.
  double from_s = 0.0;
  std::uint64_t first_sequence = 0;
  // 0: one plot per sample on radbias/plots; N: up to N plots per sample on
  // radbias/plot_batches, a batch spanning at most batch_span_s.
  int batch = 0;
  double batch_span_s = 0.5;
};

struct Traffic {
  std::vector<Radar> radars;
  std::vector<Plot> plots;  // time order
  std::optional<radbias::Scenario> scenario;
};

int fail(const std::string& message) {
  std::cerr << "radbias-replay: " << message << "\n";
  return 1;
}

// The exit status when the services rejected most of the plots sent
// (interfaces.md section 3).
constexpr int kMostRejected = 3;

// What each service on the bus made of the plots sent, from its
// radbias/status (transient-local: the current one arrives on matching): the
// first status of a service is the baseline, the newest one the outcome.
class StatusWatch {
 public:
  // No reader (nullptr): no status, no report.
  explicit StatusWatch(eprosima::fastdds::dds::DataReader* reader) : reader_(reader) {}

  // Takes every status that arrived.
  void poll() {
    if (reader_ == nullptr) return;
    radbias::EstimatorStatus status;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&status, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      auto [entry, added] = services_.try_emplace(status.estimator_id().to_string());
      if (added) entry->second.baseline = status;
      // A service that restarted counts from 0 again: its plots since then.
      if (status.plots_received() < entry->second.baseline.plots_received()) {
        entry->second.baseline = radbias::EstimatorStatus();
      }
      entry->second.newest = status;
    }
  }
  bool any() const { return !services_.empty(); }
  // Every service's newest status counts the `sent` plots, or (a service
  // that restarted meanwhile, or lost some) was written at or after
  // `delivered_ns` (UTC), when every reader had acknowledged them.
  bool accounted(std::uint64_t sent, std::int64_t delivered_ns) const {
    return std::all_of(services_.begin(), services_.end(), [&](const auto& service) {
      return service.second.received() >= sent || service.second.newest.time_ns() >= delivered_ns;
    });
  }
  // One line per service, with a hint when it rejected most of the plots;
  // true if one did.
  bool report(std::uint64_t sent, bool time_origin_now) const {
    bool most_rejected = false;
    for (const auto& [id, service] : services_) {
      const std::uint64_t received = service.received();
      const std::uint64_t rejected =
          service.newest.plots_rejected() - service.baseline.plots_rejected();
      std::map<std::string, std::uint64_t> reasons;
      for (const radbias::RejectionCount& count : service.newest.rejections()) {
        const std::string reason = count.reason().to_string();
        if (reason.rfind("solve ", 0) == 0) continue;  // solves, not plots
        std::uint64_t before = 0;
        for (const radbias::RejectionCount& old : service.baseline.rejections()) {
          if (old.reason().to_string() == reason) before = old.count();
        }
        if (count.count() > before) reasons[reason] = count.count() - before;
      }
      std::cerr << "radbias-replay: service " << id << " received " << received
                << " plots, rejected " << rejected;
      const char* separator = " (";
      for (const auto& [reason, count] : reasons) {
        std::cerr << separator << reason << ": " << count;
        separator = ", ";
      }
      std::cerr << (reasons.empty() ? "" : ")") << "\n";
      if (2 * rejected <= sent) continue;
      most_rejected = true;
      const auto most =
          std::max_element(reasons.begin(), reasons.end(),
                           [](const auto& a, const auto& b) { return a.second < b.second; });
      const std::string reason = most == reasons.end() ? "" : most->first;
      std::cerr << "radbias-replay: service " << id << " rejected most of the plots sent";
      if (reason == "time backwards" || reason == "duplicate" || reason == "late") {
        std::cerr << " as " << reason << ": it has already seen these measurement times"
                  << (time_origin_now ? "" : " (a replay run before into it?)")
                  << "; restart the service, or replay with --time-origin now\n";
      } else if (reason == "future") {
        std::cerr << " as future: their times are ahead of its clock (max_future_s); check "
                     "the clocks, or replay with --time-origin now\n";
      } else {
        std::cerr << "; its log says why\n";
      }
    }
    return most_rejected;
  }

 private:
  struct Service {
    radbias::EstimatorStatus baseline;
    radbias::EstimatorStatus newest;
    std::uint64_t received() const { return newest.plots_received() - baseline.plots_received(); }
  };
  eprosima::fastdds::dds::DataReader* reader_;
  std::map<std::string, Service> services_;
};

// The shift of --time-origin now: the wire times are those of the traffic
// moved so that no plot is sent before its time is past. At rate 1 (or
// slower) the first plot is now; at rate R > 1 the traffic of span S is sent
// in S / R, so the first plot is S (1 - 1/R) before now and the last one is
// now when it is sent; at max, the last plot is now. A service rejects a
// plot ahead of its clock ("future"), never one of the past.
std::int64_t shift_to_now_ns(double rate, double first_s, double last_s, std::int64_t first_ns) {
  const double span_s = last_s - first_s;
  const double behind_s = rate == 0.0 ? span_s : std::max(0.0, span_s * (1.0 - 1.0 / rate));
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::system_clock::now().time_since_epoch())
                                  .count();
  return now_ns - first_ns - static_cast<std::int64_t>(std::llround(behind_s * 1e9));
}

radbias::Result<Traffic> load(const ReplayArgs& args) {
  using R = radbias::Result<Traffic>;
  Traffic traffic;
  if (!args.scenario_path.empty()) {
    auto scenario = radbias::io::read_scenario_yaml(args.scenario_path);
    if (!scenario) return R::failure(scenario.error());
    const auto seed = radbias::tools::parse_seed("--seed", args.seed_text, scenario->seed);
    if (!seed) return R::failure(seed.error());
    for (const radbias::SimulatedPlot& simulated : radbias::simulate(*scenario, *seed)) {
      traffic.plots.push_back(simulated.plot);
    }
    traffic.radars = radbias::scenario_radars(*scenario);
    traffic.scenario = std::move(scenario.value());
  } else {
    auto radars = radbias::io::read_sites_yaml(args.sites_path);
    if (!radars) return R::failure(radars.error());
    auto plots = radbias::io::read_plots_csv(args.plots_path, *radars);
    if (!plots) return R::failure(plots.error());
    traffic.radars = std::move(radars.value());
    traffic.plots = std::move(plots.value());
  }
  if (traffic.plots.empty()) return R::failure("nothing to replay: no plots");
  return traffic;
}

radbias::Result<bool> record(const std::string& dir, const Traffic& traffic,
                             const std::vector<Plot>& sent) {
  return radbias::io::write_dataset(dir, traffic.radars, sent,
                                    traffic.scenario ? &*traffic.scenario : nullptr);
}

int run(const ReplayArgs& args) {
  const std::optional<double> rate = radbias::tools::parse_rate(args.rate_text);
  if (!rate)
    return fail("--rate must be a positive factor or 'max' (got '" + args.rate_text + "')");
  auto traffic = load(args);
  if (!traffic) return fail(traffic.error());

  // Wire times: the file's seconds as nanoseconds, or shifted so that the
  // first plot is now (UTC) for consumers that want live-looking times.
  const double skip_until_s = traffic->plots.front().time_s + args.from_s;
  std::erase_if(traffic->plots, [&](const Plot& plot) { return plot.time_s < skip_until_s; });
  if (traffic->plots.empty()) {
    return fail("--from-s " + std::to_string(args.from_s) + " is past the last plot");
  }
  const auto first_ns = radbias::wire::file_seconds_to_ns(traffic->plots.front().time_s);
  if (!first_ns) return fail(first_ns.error());

  radbias::tools::PlotPublisherOptions options;
  options.bus = args.bus;
  options.participant_name = "radbias-replay";
  options.batch = args.batch;
  options.batch_span_s = args.batch_span_s;
  options.first_sequence = args.first_sequence;
  auto publisher = radbias::tools::PlotPublisher::open(options);
  if (!publisher) return fail(publisher.error());
  const bool batched = (*publisher)->batched();
  // A secured replay has a gateway's identity, whose permissions do not let
  // it read radbias/status (deploy/security/README.md): it makes no report.
  eprosima::fastdds::dds::DataReader* status_reader = nullptr;
  if (!(*publisher)->bus().secured()) {
    auto created = (*publisher)->bus().create_reader(radbias::bus::Topic::kStatus);
    if (!created) return fail(created.error());
    status_reader = *created;
  }
  StatusWatch statuses(status_reader);
  if (auto written = (*publisher)->write_sites(traffic->radars); !written) {
    return fail(written.error());
  }
  if (args.wait_readers > 0 &&
      !(*publisher)->wait_for_readers(args.wait_readers, args.wait_timeout_s, g_interrupted)) {
    if (g_interrupted) return fail("interrupted");
    return fail(std::string("no reader of ") +
                radbias::bus::topic_name((*publisher)->plot_topic()) +
                " and radbias/sites matched within " + std::to_string(args.wait_timeout_s) +
                " s on DDS domain " + std::to_string(args.bus.domain_id) +
                " (is radbias-service running there?); --wait-readers 0 sends regardless");
  }

  // The services' statuses before the plots: the baseline of what they make
  // of them (each arrives on matching, transient-local).
  if (args.wait_readers > 0) {
    const Clock::time_point deadline = Clock::now() + std::chrono::seconds(2);
    for (statuses.poll(); !statuses.any() && Clock::now() < deadline; statuses.poll()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }
  const std::int64_t shift_ns = args.time_origin == "now"
                                    ? shift_to_now_ns(*rate, traffic->plots.front().time_s,
                                                      traffic->plots.back().time_s, *first_ns)
                                    : 0;

  std::cerr << "radbias-replay: " << traffic->plots.size() << " plots of " << traffic->radars.size()
            << " radars on DDS domain " << args.bus.domain_id << ", rate "
            << (*rate == 0.0 ? std::string("max") : args.rate_text)
            << (batched ? ", batches of up to " + std::to_string(args.batch) + " on " +
                              radbias::bus::topic_name(radbias::bus::Topic::kPlotBatches)
                        : std::string())
            << "\n";
  std::vector<Plot> sent;
  sent.reserve(traffic->plots.size());
  const double first_s = traffic->plots.front().time_s;
  const Clock::time_point start = Clock::now();
  for (const Plot& plot : traffic->plots) {
    if (g_interrupted) break;
    if (*rate > 0.0) {
      const auto due = start + std::chrono::duration_cast<Clock::duration>(
                                   std::chrono::duration<double>((plot.time_s - first_s) / *rate));
      // Batches gather what falls due within 2 ms (what a gateway gathers
      // between two writes); what is due goes out before the pause.
      if (!batched) {
        std::this_thread::sleep_until(due);
      } else if (due > Clock::now() + std::chrono::milliseconds(2)) {
        if (auto flushed = (*publisher)->flush(); !flushed) return fail(flushed.error());
        std::this_thread::sleep_until(due);
      }
    }
    const auto file_ns = radbias::wire::file_seconds_to_ns(plot.time_s);
    if (!file_ns) return fail(file_ns.error());
    const std::int64_t time_ns = *file_ns + shift_ns;
    if (auto published = (*publisher)->publish(plot, time_ns); !published) {
      return fail(published.error());
    }
    Plot as_sent = plot;
    as_sent.time_s = static_cast<double>(time_ns) * 1e-9;
    sent.push_back(as_sent);
  }
  if (auto finished = (*publisher)->finish(); !finished) return fail(finished.error());
  // Every reader has acknowledged every plot (finish): a status written from
  // now on has counted them.
  const std::int64_t delivered_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                        std::chrono::system_clock::now().time_since_epoch())
                                        .count();
  const double elapsed_s = std::chrono::duration<double>(Clock::now() - start).count();
  std::cerr << "radbias-replay: sent " << sent.size() << " plots in " << elapsed_s << " s"
            << (batched ? " in " + std::to_string((*publisher)->batches_written()) + " batches"
                        : std::string())
            << (g_interrupted ? " (interrupted)" : "") << "\n";
  if (!args.record_dir.empty()) {
    if (auto recorded = record(args.record_dir, *traffic, sent); !recorded) {
      return fail(recorded.error());
    }
    std::cerr << "radbias-replay: recorded what was sent in " << args.record_dir << "\n";
  }
  // Late joiners of radbias/sites, and retransmissions, need the writers a
  // little longer; the services' statuses that count every plot sent come
  // meanwhile (a status at least every status_period_s), waited for at most
  // 1 s past the linger.
  const Clock::time_point linger_end =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(args.linger_s));
  const Clock::time_point status_end = linger_end + std::chrono::seconds(1);
  for (;;) {
    statuses.poll();
    const Clock::time_point now = Clock::now();
    const bool lingered = now >= linger_end;
    const bool counted =
        !statuses.any() || statuses.accounted(sent.size(), delivered_ns) || now >= status_end;
    if (g_interrupted || (lingered && counted)) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (g_interrupted) return 130;
  const bool most_rejected = statuses.report(sent.size(), args.time_origin == "now");
  return most_rejected ? kMostRejected : 0;
}

int run(int argc, char** argv) {
  CLI::App app{
      "radbias-replay: publishes radar sites and plots (recorded or simulated) on DDS "
      "(radbias/sites, radbias/plots)"};
  ReplayArgs args;
  auto* scenario = app.add_option("--scenario", args.scenario_path,
                                  "simulate this scenario on the fly (scenarios/README.md)");
  app.add_option("--seed", args.seed_text, "seed of the simulation (default: the scenario's)")
      ->needs(scenario);
  auto* plots = app.add_option("--plots", args.plots_path, "replay this plots CSV instead")
                    ->excludes(scenario);
  auto* sites =
      app.add_option("--sites", args.sites_path, "the sites YAML of --plots")->excludes(scenario);
  plots->needs(sites);
  sites->needs(plots);
  app.add_option("--rate", args.rate_text,
                 "1 = real time, N = N times faster, max = as fast as the bus takes them")
      ->capture_default_str();
  radbias::tools::add_bus_options(app, &args.bus);
  app.add_option("--record", args.record_dir,
                 "write what was sent to DIR/plots.csv, DIR/sites.yaml (and DIR/truth.json)");
  app.add_option("--wait-readers", args.wait_readers,
                 "wait for this many readers of radbias/plots before sending (0: do not wait)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--wait-timeout-s", args.wait_timeout_s, "give up waiting after this long")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--time-origin", args.time_origin,
                 "file: wire times are the file's seconds; now: shifted so that every plot's time "
                 "is past when it is sent (at rate 1 the first plot is now, faster the last)")
      ->check(CLI::IsMember({"file", "now"}))
      ->capture_default_str();
  app.add_option("--linger-s", args.linger_s, "stay on the bus this long after the last plot")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--from-s", args.from_s,
                 "start this many seconds into the traffic (a gateway that comes back mid-run)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  radbias::tools::add_batch_options(app, &args.batch, &args.batch_span_s);
  app.add_option("--first-sequence", args.first_sequence,
                 "sequence number of each radar's first plot sent")
      ->capture_default_str();
  radbias::tools::add_version_flag(app, "radbias-replay");
  if (const auto done = radbias::tools::parse_command_line(app, "radbias-replay", argc, argv)) {
    return *done;
  }
  if (args.scenario_path.empty() && args.plots_path.empty()) {
    return fail("give --scenario S.yaml, or --plots P.csv with --sites F.yaml");
  }
  struct sigaction action = {};
  action.sa_handler = on_signal;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return run(args);
}

}  // namespace

int main(int argc, char** argv) {
  return radbias::tools::guarded_main("radbias-replay", [&] { return run(argc, argv); });
}
