// radbias-replay: publishes the sites and the plots of a recorded CSV, or of a
// scenario simulated on the fly, on radbias/sites and radbias/plots — in real
// time, N times faster, or as fast as the bus takes them — and can record what
// it sends (interfaces.md sections 1-3).
#include <signal.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <map>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "../common/bus_options.h"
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
  std::int64_t shift_ns = 0;
  const auto first_ns = radbias::wire::file_seconds_to_ns(traffic->plots.front().time_s);
  if (!first_ns) return fail(first_ns.error());
  if (args.time_origin == "now") {
    shift_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                   std::chrono::system_clock::now().time_since_epoch())
                   .count() -
               *first_ns;
  }

  radbias::tools::PlotPublisherOptions options;
  options.bus = args.bus;
  options.participant_name = "radbias-replay";
  options.batch = args.batch;
  options.batch_span_s = args.batch_span_s;
  options.first_sequence = args.first_sequence;
  auto publisher = radbias::tools::PlotPublisher::open(options);
  if (!publisher) return fail(publisher.error());
  const bool batched = (*publisher)->batched();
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
  // little longer.
  const Clock::time_point linger_end =
      Clock::now() +
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(args.linger_s));
  while (!g_interrupted && Clock::now() < linger_end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return g_interrupted ? 130 : 0;
}

}  // namespace

int main(int argc, char** argv) {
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
                 "file: wire times are the file's seconds; now: shifted so the first plot is now")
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
  CLI11_PARSE(app, argc, argv);
  if (args.scenario_path.empty() && args.plots_path.empty()) {
    return fail("give --scenario S.yaml, or --plots P.csv with --sites F.yaml");
  }
  struct sigaction action = {};
  action.sa_handler = on_signal;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return run(args);
}
