// The options of radbias-throughput (main.cpp registers them on the command
// line) and the parsing of the one that CLI11 cannot check alone, --rates.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "../common/bus_options.h"

namespace radbias::tools::throughput {

// The radbias-service it starts unless told: the one beside it (installed,
// both in bin/), else the build tree's (<build>/service/ from
// <build>/tools/throughput/). No path is compiled in.
std::string default_service_path();

struct Args {
  std::string service_path = default_service_path();
  // Domain 77, loopback; with --security-dir, make-credentials.sh's output
  // with a --bench identity: the service runs as `service`, this driver as
  // --identity (default bench).
  radbias::bus::BusOptions bus = [] {
    radbias::bus::BusOptions options;
    options.domain_id = 77;
    options.participant_profile = "radbias_participant_loopback";
    options.participant_name = "radbias-throughput";
    return options;
  }();
  std::string security_dir;
  std::string rates_text = "10000,20000,50000,100000,200000";
  double step_s = 3.0;
  int radars = 8;
  int targets = 200;
  double scan_period_s = 4.0;
  double base_duration_s = 600.0;
  std::uint64_t seed = 1;
  int sample_every = 20;
  int ack_every = 0;  // 0: 900 per radar (the plots history keeps 1000 per radar)
  int batch = 0;      // 0: radbias/plots; N: up to N plots a sample on radbias/plot_batches
  double batch_span_s = 0.5;
  double drain_timeout_s = 10.0;
  double max_drain_s = 0.5;  // a step is kept up with if the service is done this soon
  double start_timeout_s = 15.0;
  double solve_period_s = 10.0;
  double window_s = 120.0;
  std::string json_path;
  bool fail_on_loss = false;
  bool keep_log = false;
  int http_port = 0;  // 0: no /metrics; N: the service serves it there, each step scrapes it
};

// "10000,20000" -> the rates, plots/s; nullopt unless every item is a
// positive finite number.
std::optional<std::vector<double>> parse_rates(const std::string& text);

}  // namespace radbias::tools::throughput
