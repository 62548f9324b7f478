// The service under test and the driver's side of the bus (bench.h).
#include "bench.h"

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <system_error>
#include <vector>

#include "../common/matched_readers.h"
#include "radbias/idl/wire.h"
#include "run_control.h"

namespace radbias::tools::throughput {

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

std::string tail_of(const std::string& text, std::size_t max_chars) {
  return text.size() <= max_chars ? text : "..." + text.substr(text.size() - max_chars);
}

}  // namespace

ScratchDir::ScratchDir(bool keep) : keep_(keep) {
  std::string pattern = (fs::temp_directory_path() / "radbias_throughput_XXXXXX").string();
  if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
}

ScratchDir::~ScratchDir() {
  std::error_code ignored;
  if (!keep_ && !path_.empty()) fs::remove_all(path_, ignored);
}

std::string Bench::service_failure(const std::string& what) {
  std::string message = what + "; radbias-service " + service->describe_exit();
  const std::string log = service->output();
  if (!log.empty()) message += ", its output:\n" + tail_of(log, 2000);
  return message;
}

std::string write_config(const Args& args, const fs::path& dir, const std::string& estimator_id,
                         const std::string& qos_file) {
  std::string path = (dir / "service.yaml").string();
  std::ofstream(path) << "estimator_id: " << estimator_id << "\n"
                      << "domain_id: " << args.bus.domain_id << "\n"
                      << "qos_file: " << qos_file << "\n"
                      << "participant_profile: radbias_participant_loopback\n"
                      << "log_level: warn\n"
                      << "sites:\n"
                      << "  learn_from_dds: true\n"
                      << "estimator:\n"
                      << "  solve_period_s: " << args.solve_period_s << "\n"
                      << "  window_s: " << args.window_s << "\n"
                      << "feed_silence_s: 30\n"
                      << "status_period_s: 0.2\n";
  if (args.http_port > 0)
    std::ofstream(path, std::ios::app) << "http:\n  port: " << args.http_port << "\n";
  if (!args.security_dir.empty()) {
    std::ofstream(path, std::ios::app)
        << "security:\n  dir: " << fs::absolute(args.security_dir).string()
        << "\n  identity: service\n";
  }
  return path;
}

radbias::Result<bool> start_bench(const Args& args, const radbias::Scenario& scenario,
                                  const std::string& config, const fs::path& dir, Bench* bench) {
  using R = radbias::Result<bool>;
  bench->service = std::make_unique<radbias::tools::ChildProcess>(
      "radbias-service", std::vector<std::string>{args.service_path, "--config", config},
      (dir / "service.log").string());
  bench->service->set_stop_grace(3s);
  if (!bench->service->started()) return R::failure("cannot start " + args.service_path);

  auto bus = radbias::bus::Bus::join(args.bus);
  if (!bus) return R::failure(bus.error());
  bench->bus = std::move(bus.value());
  auto status_reader = bench->bus->create_reader(radbias::bus::Topic::kStatus, &bench->status);
  if (!status_reader) return R::failure(status_reader.error());
  auto bias_reader = bench->bus->create_reader(radbias::bus::Topic::kBiases, &bench->latency);
  if (!bias_reader) return R::failure(bias_reader.error());
  auto site_writer = bench->bus->create_writer(radbias::bus::Topic::kSites);
  if (!site_writer) return R::failure(site_writer.error());
  bench->site_writer = *site_writer;
  auto plot_writer = bench->bus->create_writer(args.batch > 0 ? radbias::bus::Topic::kPlotBatches
                                                              : radbias::bus::Topic::kPlots);
  if (!plot_writer) return R::failure(plot_writer.error());
  bench->plot_writer = *plot_writer;
  bench->batcher =
      std::make_unique<radbias::tools::PlotBatcher>(*plot_writer, args.batch, args.batch_span_s);
  bench->batched = args.batch > 0;

  const Clock::time_point deadline = Clock::now() + seconds(args.start_timeout_s);
  auto give_up = [bench] { return g_interrupted || !bench->service->running(); };
  if (!radbias::tools::wait_for_matched_readers(bench->plot_writer, 1, deadline, give_up) ||
      !radbias::tools::wait_for_matched_readers(bench->site_writer, 1, deadline, give_up) ||
      !bench->status.wait(deadline, [](const auto&) { return true; })) {
    if (g_interrupted) return R::failure("interrupted");
    return R::failure(bench->service_failure("the service did not join DDS domain " +
                                             std::to_string(args.bus.domain_id) + " within " +
                                             std::to_string(args.start_timeout_s) + " s"));
  }
  for (const radbias::Radar& radar : radbias::scenario_radars(scenario)) {
    radbias::RadarSite site = radbias::wire::site_from_radar(radar);
    if (!bench->site_writer->write(&site)) return R::failure("cannot write a site");
  }
  if (bench->site_writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(5, 0)) !=
      ReturnCode_t::RETCODE_OK) {
    return R::failure(
        bench->service_failure("the service did not acknowledge the sites within 5 s"));
  }
  return true;
}

}  // namespace radbias::tools::throughput
