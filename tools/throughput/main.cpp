// radbias-throughput: the end-to-end throughput of radbias-service through
// DDS. It starts the service as a child process on a private domain with the
// loopback participant profile, publishes the sites and the plots of N
// simulated radars at rising rates, and reports for each rate the achieved
// send rate, what the service counted (plots received, rejected, sequence
// gaps, plots missing), the latency from publishing a plot to the first
// BiasEstimate of its radar whose time_ns is at or after the plot's, and the
// service's CPU time and resident memory (docs/performance.md).
//
// This file holds the program: its options and the run; the parts of a run
// are args.h (the options), traffic.h (the plots sent), bench.h (the service
// and the bus), listeners.h (what comes back), steps.h (a step at one rate),
// process_usage.h (CPU and memory), report.h (the table and the JSON).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "../common/bus_options.h"
#include "../common/command_line.h"
#include "args.h"
#include "bench.h"
#include "radbias/idl/bus.h"
#include "report.h"
#include "run_control.h"
#include "steps.h"
#include "traffic.h"

namespace {

using namespace radbias::tools::throughput;
namespace fs = std::filesystem;
using namespace std::chrono_literals;

void on_signal(int) { g_interrupted = true; }

int fail(const std::string& message) {
  std::cerr << "radbias-throughput: " << message << "\n";
  return 1;
}

int run(const Args& args) {
  const auto rates = parse_rates(args.rates_text);
  if (!rates) {
    return fail("--rates must be a comma-separated list of positive plots/s (got '" +
                args.rates_text + "')");
  }
  if (!fs::exists(args.service_path)) return fail(args.service_path + ": no such service binary");
  const std::string qos_file = radbias::bus::qos_file_of(args.bus);
  if (!fs::exists(qos_file)) return fail(qos_file + ": no such QoS profiles file");

  const radbias::Scenario scenario = make_scenario(args);
  std::optional<PlotSource> source = simulate_traffic(args, scenario);
  if (!source) return fail("the generated scenario has no plots");

  const ScratchDir dir(args.keep_log);  // outlives the service, which writes its log there
  if (!dir.made()) return fail("cannot create a scratch directory");
  const std::string estimator_id = "throughput-" + std::to_string(args.bus.domain_id);
  const std::string config = write_config(args, dir.path(), estimator_id, qos_file);
  Bench bench(estimator_id);
  if (auto started = start_bench(args, scenario, config, dir.path(), &bench); !started) {
    return fail(started.error());
  }
  std::cerr << "radbias-throughput: radbias-service (pid " << bench.service->pid()
            << ") on DDS domain " << args.bus.domain_id << ", " << rates->size() << " steps of "
            << args.step_s << " s\n";

  const int ack_every = args.ack_every > 0 ? args.ack_every : 900 * args.radars;
  const auto results = run_steps(args, *rates, ack_every, &*source, &bench);
  if (!results) return fail(results.error());
  if (g_interrupted) return fail("interrupted");

  print_table(*results);
  const std::optional<double> sustained = sustained_rate(*results);
  print_sustained(args, sustained);
  if (!args.json_path.empty()) {
    if (auto written = write_json(args, *results, sustained, ack_every, *bench.batcher); !written) {
      return fail(written.error());
    }
  }
  if (!bench.service->stop(5s)) std::cerr << "radbias-throughput: the service had to be killed\n";
  const bool any_loss = std::any_of(results->begin(), results->end(),
                                    [](const StepResult& r) { return !r.lossless; });
  if (args.fail_on_loss && any_loss) return 3;
  return 0;
}

int run_program(int argc, char** argv) {
  CLI::App app{
      "radbias-throughput: starts radbias-service on a private DDS domain (loopback), drives it "
      "with the plots of N simulated radars at rising rates and reports the sustained plots/s, "
      "latency, CPU and memory"};
  Args args;
  app.add_option("--service", args.service_path,
                 "the radbias-service binary (default: the one beside this program, else the "
                 "build tree's service/radbias-service)");
  radbias::tools::add_bus_options(
      app, &args.bus,
      {.with_profile = false, .default_identity = "bench", .security_dir = &args.security_dir});
  app.add_option("--rates", args.rates_text, "target rates, plots/s, comma-separated")
      ->capture_default_str();
  app.add_option("--step-s", args.step_s, "seconds of sending per rate")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--radars", args.radars, "simulated radars")
      ->check(CLI::Range(2, 200))
      ->capture_default_str();
  app.add_option("--targets", args.targets, "simulated targets, seen by every radar")
      ->check(CLI::Range(1, 99'999))
      ->capture_default_str();
  app.add_option("--scan-period-s", args.scan_period_s, "radar scan period")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--base-duration-s", args.base_duration_s,
                 "measurement time simulated once and played in loops")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--seed", args.seed, "seed of the scenario and the simulation")
      ->capture_default_str();
  app.add_option("--sample-every", args.sample_every, "time the latency of every k-th plot")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--ack-every", args.ack_every,
                 "wait for the service's acknowledgement every k plots (0: 900 per radar)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  // With --batch, --ack-every does nothing: the batches writer waits itself.
  radbias::tools::add_batch_options(app, &args.batch, &args.batch_span_s);
  app.add_option("--max-drain-s", args.max_drain_s,
                 "a step is kept up with if the service has processed every plot this soon "
                 "after the last one was sent")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--drain-timeout-s", args.drain_timeout_s,
                 "after a step, wait at most this long for the service to count every plot")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--start-timeout-s", args.start_timeout_s,
                 "wait at most this long for the service to join the domain")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--solve-period-s", args.solve_period_s,
                 "the service's estimator.solve_period_s (measurement time)")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--window-s", args.window_s,
                 "the service's estimator.window_s (measurement time; 0: all)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  app.add_option("--json", args.json_path, "also write the results as JSON to this file");
  app.add_flag("--fail-on-loss", args.fail_on_loss, "exit 3 if any step lost plots");
  app.add_flag("--keep-log", args.keep_log, "keep the scratch directory with the service's log");
  app.add_option("--http-port", args.http_port,
                 "the service serves /metrics on this TCP port; each step scrapes it ten times a "
                 "second and checks its counters against the status (0: off)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  radbias::tools::add_version_flag(app, "radbias-throughput");
  if (const auto done = radbias::tools::parse_command_line(app, "radbias-throughput", argc, argv)) {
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
  return radbias::tools::guarded_main("radbias-throughput",
                                      [&] { return run_program(argc, argv); });
}
