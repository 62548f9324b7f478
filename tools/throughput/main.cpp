// radbias-throughput: the end-to-end throughput of radbias-service through
// DDS. It starts the service as a child process on a private domain with the
// loopback participant profile, publishes the sites and the plots of N
// simulated radars at rising rates, and reports for each rate the achieved
// send rate, what the service counted (plots received, rejected, sequence
// gaps, plots missing), the latency from publishing a plot to the first
// BiasEstimate of its radar whose time_ns is at or after the plot's, and the
// service's CPU time and resident memory (docs/performance.md).
#include <signal.h>
#include <sys/resource.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <charconv>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../common/bus_options.h"
#include "../common/child_process.h"
#include "../common/command_line.h"
#include "../common/matched_readers.h"
#include "../common/plot_batcher.h"
#include "metrics_scraper.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
#include "radbias/simulator.h"

namespace {

namespace dds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

// The radbias-service it starts unless told: the one beside it (installed,
// both in bin/), else the build tree's (<build>/service/ from
// <build>/tools/throughput/). No path is compiled in.
std::string default_service_path() {
  const fs::path directory = radbias::bus::executable_directory();
  const fs::path beside = directory / "radbias-service";
  const fs::path build_tree = directory / ".." / ".." / "service" / "radbias-service";
  std::error_code error;
  if (!fs::exists(beside, error) && fs::exists(build_tree, error)) {
    return build_tree.lexically_normal().string();
  }
  return beside.string();
}

std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }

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

int fail(const std::string& message) {
  std::cerr << "radbias-throughput: " << message << "\n";
  return 1;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string tail_of(const std::string& text, std::size_t max_chars) {
  return text.size() <= max_chars ? text : "..." + text.substr(text.size() - max_chars);
}

std::optional<std::vector<double>> parse_rates(const std::string& text) {
  std::vector<double> rates;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double rate = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), rate);
    if (error != std::errc() || end != item.data() + item.size() || !(rate > 0.0) ||
        !std::isfinite(rate)) {
      return std::nullopt;
    }
    rates.push_back(rate);
  }
  if (rates.empty()) return std::nullopt;
  return rates;
}

// ------------------------------------------------------------ the service

struct ProcessUsage {
  double cpu_s = 0.0;  // utime + stime
  double rss_mib = 0.0;
  double peak_rss_mib = 0.0;  // VmHWM
};

std::optional<ProcessUsage> usage_of(pid_t pid) {
  ProcessUsage usage;
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  if (paren == std::string::npos) return std::nullopt;
  std::stringstream fields(stat.substr(paren + 2));
  std::string field;
  // After "(comm)": state is field 3; utime, stime are fields 14, 15.
  std::vector<std::string> values;
  while (fields >> field) values.push_back(field);
  if (values.size() < 13) return std::nullopt;
  const double ticks_per_s = static_cast<double>(sysconf(_SC_CLK_TCK));
  usage.cpu_s = (std::stod(values[11]) + std::stod(values[12])) / ticks_per_s;
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    std::stringstream in(line);
    std::string key;
    double kib = 0.0;
    in >> key >> kib;
    if (key == "VmRSS:") usage.rss_mib = kib / 1024.0;
    if (key == "VmHWM:") usage.peak_rss_mib = kib / 1024.0;
  }
  return usage;
}

// CPU seconds of every thread of a process, by thread id, with its name.
std::map<int, std::pair<std::string, double>> thread_cpu_of(pid_t pid) {
  std::map<int, std::pair<std::string, double>> threads;
  std::error_code error;
  const double ticks_per_s = static_cast<double>(sysconf(_SC_CLK_TCK));
  for (const auto& entry :
       fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", error)) {
    const std::string stat = read_text(entry.path().string() + "/stat");
    const std::size_t open = stat.find('(');
    const std::size_t paren = stat.rfind(')');
    if (open == std::string::npos || paren == std::string::npos) continue;
    std::stringstream fields(stat.substr(paren + 2));
    std::vector<std::string> values;
    std::string field;
    while (fields >> field) values.push_back(field);
    if (values.size() < 13) continue;
    threads[std::atoi(entry.path().filename().c_str())] = {
        stat.substr(open + 1, paren - open - 1),
        (std::stod(values[11]) + std::stod(values[12])) / ticks_per_s};
  }
  return threads;
}

double own_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// -------------------------------------------------------------- the traffic

// N radars on a ring of 60 km around 45 N 16.8 E, every one seeing every
// target: straight tracks through the middle, flying the whole base duration.
radbias::Scenario make_scenario(const Args& args) {
  constexpr double kEarthRadiusM = 6'371'000.0;
  const double centre_lat_rad = radbias::deg_to_rad(45.0);
  const double centre_lon_rad = radbias::deg_to_rad(16.8);
  auto offset = [&](double east_m, double north_m) {
    return radbias::Waypoint{centre_lat_rad + north_m / kEarthRadiusM,
                             centre_lon_rad + east_m / (kEarthRadiusM * std::cos(centre_lat_rad))};
  };
  std::mt19937_64 random(args.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  radbias::Scenario scenario;
  scenario.name = "throughput";
  scenario.duration_s = args.base_duration_s;
  scenario.seed = args.seed;
  for (int i = 0; i < args.radars; ++i) {
    const double angle_rad = 2.0 * radbias::kPi * i / args.radars;
    const radbias::Waypoint site = offset(60e3 * std::sin(angle_rad), 60e3 * std::cos(angle_rad));
    radbias::SimulatedRadar radar;
    radar.radar.id = static_cast<std::uint16_t>(i + 1);
    radar.radar.name = "radar-" + std::to_string(i + 1);
    radar.radar.site = {site.latitude_rad, site.longitude_rad, 100.0};
    radar.radar.noise = {100.0, 0.0087, 0.0087};
    radar.radar.scan_period_s = args.scan_period_s;
    radar.scan_phase_s = args.scan_period_s * unit(random);
    radar.max_range_m = 400e3;
    radar.min_elevation_rad = 0.0;
    radar.bias = {500.0 + 1000.0 * unit(random), 0.002 + 0.004 * unit(random),
                  0.005 + 0.01 * unit(random), 0.0};
    scenario.radars.push_back(radar);
  }
  for (int i = 0; i < args.targets; ++i) {
    radbias::SimulatedTarget target;
    target.id = static_cast<std::uint32_t>(i + 1);
    target.speed_mps = 200.0 + 80.0 * unit(random);
    target.altitude_m = 6000.0 + 5000.0 * unit(random);
    const double heading_rad = 2.0 * radbias::kPi * unit(random);
    const double half_m = 0.5 * target.speed_mps * args.base_duration_s * 1.05;
    const double east_m = 80e3 * (unit(random) - 0.5);
    const double north_m = 80e3 * (unit(random) - 0.5);
    target.waypoints = {
        offset(east_m - half_m * std::sin(heading_rad), north_m - half_m * std::cos(heading_rad)),
        offset(east_m + half_m * std::sin(heading_rad), north_m + half_m * std::cos(heading_rad))};
    scenario.targets.push_back(target);
  }
  return scenario;
}

// The base simulation played in loops: loop k shifts the times by k base
// durations and the target ids by k * kTargetIdStride (a new track, so that
// no track jumps), and every radar's sequence number goes on by one a plot.
class PlotSource {
 public:
  static constexpr std::uint32_t kTargetIdStride = 100'000;
  PlotSource(std::vector<radbias::Plot> base, double base_duration_s)
      : base_(std::move(base)), base_duration_s_(base_duration_s) {}

  radbias::RadarPlot next() {
    radbias::Plot plot = base_[index_];
    plot.time_s += base_duration_s_ * static_cast<double>(loop_);
    plot.target_id += kTargetIdStride * static_cast<std::uint32_t>(loop_);
    const std::int64_t time_ns = std::llround(plot.time_s * 1e9);
    if (++index_ == base_.size()) {
      index_ = 0;
      ++loop_;
    }
    return radbias::wire::plot_to_wire(plot, sequence_[plot.radar_id]++, time_ns);
  }

 private:
  std::vector<radbias::Plot> base_;
  double base_duration_s_;
  std::size_t index_ = 0;
  std::uint64_t loop_ = 0;
  std::map<std::uint16_t, std::uint64_t> sequence_;
};

// ---------------------------------------------------------- what comes back

// The latest EstimatorStatus of our estimator, and a condition to wait on.
class StatusListener : public dds::DataReaderListener {
 public:
  explicit StatusListener(std::string estimator_id) : estimator_id_(std::move(estimator_id)) {}
  void on_data_available(dds::DataReader* reader) override {
    radbias::EstimatorStatus sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || sample.estimator_id() != estimator_id_) continue;
      std::lock_guard<std::mutex> lock(mutex_);
      latest_ = sample;
      changed_.notify_all();
    }
  }
  std::optional<radbias::EstimatorStatus> latest() {
    std::lock_guard<std::mutex> lock(mutex_);
    return latest_;
  }
  // Waits until done(status) or the deadline; the last status seen.
  template <typename Done>
  std::optional<radbias::EstimatorStatus> wait(Clock::time_point deadline, Done&& done) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!(latest_ && done(*latest_)) && !g_interrupted) {
      if (changed_.wait_until(lock, std::min(deadline, Clock::now() + 50ms)) ==
              std::cv_status::timeout &&
          Clock::now() >= deadline) {
        break;
      }
    }
    return latest_;
  }

 private:
  std::string estimator_id_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::optional<radbias::EstimatorStatus> latest_;
};

// Sampled plots waiting for an estimate that includes them, per radar, in
// time order; a BiasEstimate of time_ns T takes every waiting plot of its
// radar at or before T.
class LatencyMeter : public dds::DataReaderListener {
 public:
  void add(std::uint16_t radar_id, std::int64_t time_ns, Clock::time_point sent) {
    std::lock_guard<std::mutex> lock(mutex_);
    waiting_[radar_id].push_back({time_ns, sent});
  }
  void on_data_available(dds::DataReader* reader) override {
    radbias::BiasEstimate sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || sample.time_ns() == 0) continue;
      const Clock::time_point now = Clock::now();
      std::lock_guard<std::mutex> lock(mutex_);
      ++estimates_;
      std::deque<Waiting>& waiting = waiting_[sample.radar_id()];
      while (!waiting.empty() && waiting.front().time_ns <= sample.time_ns()) {
        latencies_s_.push_back(std::chrono::duration<double>(now - waiting.front().sent).count());
        waiting.pop_front();
      }
    }
  }
  // The latencies measured since the last call, the plots still waiting
  // (forgotten: a later step would time them over its pause), and the
  // estimates taken.
  struct Harvest {
    std::vector<double> latencies_s;
    std::size_t still_waiting = 0;
    std::uint64_t estimates = 0;
  };
  Harvest harvest() {
    std::lock_guard<std::mutex> lock(mutex_);
    Harvest harvest;
    harvest.latencies_s.swap(latencies_s_);
    for (auto& [radar_id, waiting] : waiting_) {
      harvest.still_waiting += waiting.size();
      waiting.clear();
    }
    harvest.estimates = estimates_;
    estimates_ = 0;
    return harvest;
  }

 private:
  struct Waiting {
    std::int64_t time_ns;
    Clock::time_point sent;
  };
  std::mutex mutex_;
  std::map<std::uint16_t, std::deque<Waiting>> waiting_;
  std::vector<double> latencies_s_;
  std::uint64_t estimates_ = 0;
};

// The service's cumulative counters, as one status states them.
struct Counters {
  std::uint64_t received = 0;   // taken from DDS (EstimatorStatus.plots_received)
  std::uint64_t processed = 0;  // through the estimator (sum of RadarFeed.plots_received)
  std::uint64_t rejected = 0;
  std::uint64_t queue_full = 0;
  std::uint64_t gaps = 0;
  std::uint64_t missing = 0;
  std::uint64_t estimates = 0;
  std::uint64_t observations_held = 0;
};

Counters counters_of(const std::optional<radbias::EstimatorStatus>& status) {
  Counters c;
  if (!status) return c;
  c.received = status->plots_received();
  c.rejected = status->plots_rejected();
  for (const radbias::RejectionCount& r : status->rejections()) {
    if (r.reason() == "queue full") c.queue_full = r.count();
  }
  for (const radbias::RadarFeed& feed : status->radars()) {
    c.processed += feed.plots_received();
    c.gaps += feed.sequence_gaps();
    c.missing += feed.plots_missing();
  }
  c.estimates = status->estimates_computed();
  c.observations_held = status->observations_held();
  return c;
}

double percentile(std::vector<double>& sorted, double p) {
  if (sorted.empty()) return std::nan("");
  const std::size_t i = std::min(
      sorted.size() - 1, static_cast<std::size_t>(std::ceil(p * sorted.size())) - (p > 0 ? 1 : 0));
  return sorted[i];
}

struct StepResult {
  double target_rate_per_s = 0.0;
  std::uint64_t sent = 0;
  double send_s = 0.0;
  double achieved_rate_per_s = 0.0;
  std::uint64_t ack_timeouts = 0;
  Counters delta;  // the service's counters over the step
  bool drained = false;
  double drain_s = 0.0;  // from the last plot sent until the service had processed every plot
  bool kept_up = false;  // drained within max_drain_s
  bool lossless = false;
  std::size_t latency_samples = 0;
  std::size_t latency_unmatched = 0;
  double latency_p50_ms = 0.0, latency_p90_ms = 0.0, latency_p99_ms = 0.0, latency_max_ms = 0.0;
  std::uint64_t estimates_seen = 0;
  double service_cpu_s = 0.0;  // over the step, pause included
  double service_cpu_percent = 0.0;
  double service_rss_mib = 0.0;
  double service_peak_rss_mib = 0.0;
  double tool_cpu_percent = 0.0;
  double step_wall_s = 0.0;
  double busiest_thread_cpu_percent = 0.0;  // of the service, over the step
  std::string busiest_thread;
  bool rate_reached = false;  // achieved at least 95 % of the target
  // --http-port: the scrapes of /metrics during the step, and what it said
  // once the step was drained; agree: every scrape answered, no counter
  // went back, and the end's counters are the status's.
  bool metrics_scraped = false;
  radbias::tools::MetricsScraper::Tally metrics_tally;
  std::optional<radbias::tools::MetricsTotals> metrics_end;
  bool metrics_agree = false;
};

nlohmann::json number_or_null(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json metrics_json(const StepResult& r) {
  if (!r.metrics_scraped) return nullptr;
  nlohmann::json out = {{"scrapes", r.metrics_tally.scrapes},
                        {"failed_scrapes", r.metrics_tally.failures},
                        {"counter_regressions", r.metrics_tally.regressions},
                        {"max_queue_depth", r.metrics_tally.max_queue_depth},
                        {"agree", r.metrics_agree}};
  if (r.metrics_end) {
    out["plots_received_total"] = r.metrics_end->plots_received;
    out["plots_rejected_total"] = r.metrics_end->plots_rejected;
    out["radar_plots_received_total"] = r.metrics_end->plots_processed;
  }
  return out;
}

nlohmann::json to_json(const StepResult& r) {
  return {{"target_rate_plots_per_s", r.target_rate_per_s},
          {"plots_sent", r.sent},
          {"send_s", r.send_s},
          {"achieved_rate_plots_per_s", r.achieved_rate_per_s},
          {"ack_timeouts", r.ack_timeouts},
          {"plots_received", r.delta.received},
          {"plots_processed", r.delta.processed},
          {"plots_rejected", r.delta.rejected},
          {"plots_queue_full", r.delta.queue_full},
          {"sequence_gaps", r.delta.gaps},
          {"plots_missing", r.delta.missing},
          {"drained", r.drained},
          {"drain_s", number_or_null(r.drain_s)},
          {"kept_up", r.kept_up},
          {"lossless", r.lossless},
          {"estimates_computed", r.delta.estimates},
          {"observations_held", r.delta.observations_held},
          {"latency_samples", r.latency_samples},
          {"latency_unmatched", r.latency_unmatched},
          {"latency_p50_ms", number_or_null(r.latency_p50_ms)},
          {"latency_p90_ms", number_or_null(r.latency_p90_ms)},
          {"latency_p99_ms", number_or_null(r.latency_p99_ms)},
          {"latency_max_ms", number_or_null(r.latency_max_ms)},
          {"service_cpu_s", r.service_cpu_s},
          {"service_cpu_percent", r.service_cpu_percent},
          {"service_rss_mib", r.service_rss_mib},
          {"service_peak_rss_mib", r.service_peak_rss_mib},
          {"tool_cpu_percent", r.tool_cpu_percent},
          {"step_wall_s", r.step_wall_s},
          {"rate_reached", r.rate_reached},
          {"service_busiest_thread", r.busiest_thread},
          {"service_busiest_thread_cpu_percent", r.busiest_thread_cpu_percent},
          {"metrics", metrics_json(r)}};
}

void print_table(const std::vector<StepResult>& results) {
  std::printf("%9s %9s %8s %8s %6s %5s %7s %5s %7s %8s %8s %8s %6s %6s %6s %7s %6s\n", "target/s",
              "sent/s", "sent", "received", "reject", "gaps", "missing", "loss", "drain s",
              "p50 ms", "p90 ms", "p99 ms", "solves", "cpu %", "thr %", "rss MiB", "tool %");
  for (const StepResult& r : results) {
    const char* loss = !r.lossless ? "YES" : !r.kept_up ? "lag" : r.rate_reached ? "no" : "no*";
    std::printf(
        "%9.0f %9.0f %8llu %8llu %6llu %5llu %7llu %5s %7.2f %8.1f %8.1f %8.1f %6llu %6.0f %6.0f "
        "%7.1f %6.0f\n",
        r.target_rate_per_s, r.achieved_rate_per_s, static_cast<unsigned long long>(r.sent),
        static_cast<unsigned long long>(r.delta.received),
        static_cast<unsigned long long>(r.delta.rejected),
        static_cast<unsigned long long>(r.delta.gaps),
        static_cast<unsigned long long>(r.delta.missing), loss, r.drain_s, r.latency_p50_ms,
        r.latency_p90_ms, r.latency_p99_ms, static_cast<unsigned long long>(r.delta.estimates),
        r.service_cpu_percent, r.busiest_thread_cpu_percent, r.service_rss_mib, r.tool_cpu_percent);
  }
}

std::string write_config(const Args& args, const fs::path& dir, const std::string& estimator_id,
                         const std::string& qos_file) {
  const std::string path = (dir / "service.yaml").string();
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

Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

// The base simulation that PlotSource plays in loops; the traffic is made
// before the service starts, which should not wait for it.
std::optional<PlotSource> simulate_traffic(const Args& args, const radbias::Scenario& scenario) {
  const Clock::time_point start = Clock::now();
  std::vector<radbias::Plot> base;
  for (const radbias::SimulatedPlot& p : radbias::simulate(scenario, args.seed)) {
    base.push_back(p.plot);
  }
  if (base.empty()) return std::nullopt;
  std::cerr << "radbias-throughput: simulated " << base.size() << " plots of " << args.radars
            << " radars and " << args.targets << " targets over " << args.base_duration_s << " s ("
            << std::lround(static_cast<double>(base.size()) / args.base_duration_s)
            << " plots per measurement second) in "
            << std::chrono::duration<double>(Clock::now() - start).count() << " s\n";
  return PlotSource(std::move(base), args.base_duration_s);
}

// A scratch directory for the service's configuration and log, removed at
// the end unless kept (--keep-log).
class ScratchDir {
 public:
  explicit ScratchDir(bool keep) : keep_(keep) {
    std::string pattern = (fs::temp_directory_path() / "radbias_throughput_XXXXXX").string();
    if (mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    if (!keep_ && !path_.empty()) fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  bool made() const { return !path_.empty(); }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
  bool keep_;
};

// The service under test and this driver's side of the bus. The members go
// in reverse order: the bus before the service stops, the listeners last.
struct Bench {
  explicit Bench(const std::string& estimator_id) : status(estimator_id) {}

  // `what` failed, with how the service ended and the end of its output.
  std::string service_failure(const std::string& what) {
    std::string message = what + "; radbias-service " + service->describe_exit();
    const std::string log = service->output();
    if (!log.empty()) message += ", its output:\n" + tail_of(log, 2000);
    return message;
  }

  StatusListener status;
  LatencyMeter latency;
  std::unique_ptr<radbias::tools::ChildProcess> service;
  std::unique_ptr<radbias::bus::Bus> bus;
  dds::DataWriter* site_writer = nullptr;
  dds::DataWriter* plot_writer = nullptr;  // radbias/plots, or radbias/plot_batches with --batch
  std::unique_ptr<radbias::tools::PlotBatcher> batcher;
  bool batched = false;  // --batch N: plots go in batches
};

// Starts the service, joins the bus, waits for the service to match this
// driver's writers and publish a status, and publishes the sites.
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

// Every rate in turn: one StepResult each, until all are done or interrupted.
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

// The highest achieved rate of a step with no loss that the service kept up with.
std::optional<double> sustained_rate(const std::vector<StepResult>& results) {
  std::optional<double> sustained;
  for (const StepResult& r : results) {
    if (r.lossless && r.kept_up) {
      sustained = std::max(sustained.value_or(0.0), r.achieved_rate_per_s);
    }
  }
  return sustained;
}

void print_sustained(const Args& args, const std::optional<double>& sustained) {
  if (sustained) {
    std::printf(
        "sustained: %.0f plots/s with no loss, kept up with (%d radars, %d targets; no*: "
        "lossless but below 95 %% of its target rate; lag: lossless, but the service needed "
        "more than %.1f s after the last plot to process them all)\n",
        *sustained, args.radars, args.targets, args.max_drain_s);
  } else {
    std::printf("sustained: none (every step lost plots or fell behind)\n");
  }
}

radbias::Result<bool> write_json(const Args& args, const std::vector<StepResult>& results,
                                 const std::optional<double>& sustained, int ack_every,
                                 const radbias::tools::PlotBatcher& batcher) {
  nlohmann::json out = {
      {"radars", args.radars},
      {"targets", args.targets},
      {"step_s", args.step_s},
      {"domain_id", args.bus.domain_id},
      {"solve_period_s", args.solve_period_s},
      {"window_s", args.window_s},
      {"ack_every", args.batch > 0 ? nlohmann::json(nullptr) : nlohmann::json(ack_every)},
      {"batch", args.batch},
      {"batch_span_s", args.batch_span_s},
      {"batches_written", batcher.batches_written()},
      {"batch_write_waits", batcher.write_waits()},
      {"sample_every", args.sample_every},
      {"sustained_plots_per_s", sustained ? nlohmann::json(*sustained) : nlohmann::json(nullptr)},
      {"steps", nlohmann::json::array()}};
  for (const StepResult& r : results) out["steps"].push_back(to_json(r));
  std::ofstream file(args.json_path);
  file << out.dump(2) << "\n";
  if (!file) return radbias::Result<bool>::failure(args.json_path + ": cannot write");
  return true;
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

}  // namespace

int main(int argc, char** argv) {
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
