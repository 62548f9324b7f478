// radbias-service --config C.yaml [--log-level L]: the DDS estimator service
// (interfaces.md section 3). Runs until SIGINT or SIGTERM.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include "command_line.h"
#include "estimator_service.h"
#include "service_config.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"radbias-service: estimates radar biases from the plots on DDS"};
  std::string config_path;
  std::string log_level;
  app.add_option("--config", config_path, "service configuration YAML (service/README.md)")
      ->required();
  app.add_option("--log-level", log_level,
                 "trace, debug, info, warn, error, critical or off; overrides the configuration");
  radbias::tools::add_version_flag(app, "radbias-service");
  if (const auto done = radbias::tools::parse_command_line(app, "radbias-service", argc, argv)) {
    return *done;
  }

  // Blocked before any thread exists (spdlog's, Fast DDS's), so that every
  // thread inherits the mask and only sigwait below sees these signals.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  auto config = radbias::service::read_service_config(config_path);
  if (!config) {
    std::cerr << "radbias-service: " << config.error() << "\n";
    return 1;
  }
  if (!log_level.empty()) {
    if (!radbias::service::is_log_level(log_level)) {
      std::cerr << "radbias-service: --log-level must be one of trace, debug, info, warn, error, "
                   "critical, off (got "
                << log_level << ")\n";
      return 1;
    }
    config->log_level = log_level;
  }

  auto log = spdlog::stderr_color_mt("radbias-service");
  log->set_pattern("%Y-%m-%dT%H:%M:%S.%e %^%l%$ %v");
  log->set_level(spdlog::level::from_str(config->log_level));
  log->flush_on(spdlog::level::info);

  auto service = radbias::service::EstimatorService::start(*config, log);
  if (!service) {
    log->error("{}", service.error());
    return 1;
  }
  int received = 0;
  sigwait(&stop_signals, &received);
  log->info("{}: shutting down", received == SIGINT ? "SIGINT" : "SIGTERM");
  service.value().reset();
  log->info("stopped");
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return radbias::tools::guarded_main("radbias-service", [&] { return run(argc, argv); });
}
