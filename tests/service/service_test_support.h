// What the end-to-end tests of tests/service/ share: a scratch directory,
// child processes (radbias-service, radbias-replay, radbias-echo) with their
// output in a log file, and a subscriber of radbias/biases and radbias/status
// in the test's own process.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <initializer_list>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.h"
#include "radbias/estimator.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_typesPubSubTypes.h"
#include "radbias/idl/wire.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"

namespace radbias::service_test {

namespace dds = eprosima::fastdds::dds;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

inline const std::string kSource = RADBIAS_SOURCE_DIR;
inline const std::string kQos = kSource + "/deploy/radbias-qos.xml";
inline const std::string kLoopback = "radbias_participant_loopback";

// The options of a test's own participant in `domain_id`: the shipped QoS
// file, its loopback profile, and `name` as the participant's name.
inline bus::BusOptions loopback_options(int domain_id, const std::string& name = "") {
  bus::BusOptions options;
  options.domain_id = domain_id;
  options.qos_file = kQos;
  options.participant_profile = kLoopback;
  if (!name.empty()) options.participant_name = name;
  return options;
}

// A scratch directory per test, removed afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "radbias_service_test_XXXXXX").string();
    path_ = mkdtemp(pattern.data());
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // Writes `text` to the file `name` in it; its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::string path = file(name);
    std::ofstream(path) << text;
    return path;
  }

 private:
  fs::path path_;
};

// A service configuration for a test: loopback, its own domain, the
// deployment's estimator settings (deploy/radbias-service.yaml) with solves
// every 30 s of measurement time.
struct TestServiceConfig {
  std::string estimator_id{};  // key of its radbias/status
  int domain_id = 0;
  double stale_after_s = 30.0;
  double feed_silence_s = 30.0;
  double status_period_s = 0.5;
  std::string extra_yaml{};  // more top-level keys (security, persistence, ...), lines ending in \n
  std::string estimator_yaml{};  // more keys of estimator:, lines "  key: value\n"
};

// Writes `config` as DIR/service.yaml and returns its path.
inline std::string write_service_config(const ScratchDir& dir, const TestServiceConfig& config) {
  std::string path = dir.file("service.yaml");
  std::ofstream(path) << "estimator_id: " << config.estimator_id << "\n"
                      << "domain_id: " << config.domain_id << "\n"
                      << "qos_file: " << kQos << "\n"
                      << "participant_profile: " << kLoopback << "\n"
                      << "log_level: debug\n"
                      << "estimator:\n"
                      << "  deg_kind: scaled\n"
                      << "  min_deg: 1.0e-3\n"
                      << "  min_observations: 300\n"
                      << "  solve_period_s: 30\n"
                      << "  stale_after_s: " << config.stale_after_s << "\n"
                      << config.estimator_yaml << "feed_silence_s: " << config.feed_silence_s
                      << "\n"
                      << "status_period_s: " << config.status_period_s << "\n"
                      << config.extra_yaml;
  return path;
}

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The sites of a sites YAML in the text form of the Cyclone DDS gateway
// (tests/interop/cyclone_gateway.c), as RadarSite has them on the wire
// (degrees; sigma_elevation_rad nan for a 2D radar).
inline std::string write_sites_text(const ScratchDir& dir, const std::string& sites_yaml) {
  const auto radars = io::read_sites_yaml(sites_yaml);
  EXPECT_TRUE(radars.ok()) << radars.error();
  std::string text =
      "# radar_id lat_deg lon_deg height_m sigma_range_m sigma_elevation_rad "
      "sigma_azimuth_rad scan_period_s name\n";
  for (const Radar& radar : radars.ok() ? *radars : std::vector<Radar>{}) {
    const RadarSite site = wire::site_from_radar(radar);
    char line[512];
    std::snprintf(line, sizeof line, "%u %.17g %.17g %.17g %.17g %.17g %.17g %.17g %s\n",
                  static_cast<unsigned>(site.radar_id()), site.latitude_deg(), site.longitude_deg(),
                  site.height_m(), site.sigma_range_m(), site.sigma_elevation_rad(),
                  site.sigma_azimuth_rad(), site.scan_period_s(), site.name().c_str());
    text += line;
  }
  return dir.write("sites.txt", text);
}

// A child process with stdout and stderr in a log file (tools/common/,
// shared with radbias-throughput). The destructor kills it if it is still
// running, so that no test leaves one behind.
using Process = tools::ChildProcess;

// radbias-service on `config`, written into `dir`; its output in
// DIR/service.log.
inline std::unique_ptr<Process> start_service(const ScratchDir& dir,
                                              const TestServiceConfig& config) {
  return std::make_unique<Process>(
      config.estimator_id.empty() ? "radbias-service" : config.estimator_id,
      std::vector<std::string>{RADBIAS_SERVICE, "--config", write_service_config(dir, config)},
      dir.file("service.log"));
}

// radbias-replay on `domain_id` over loopback with the arguments `extra`;
// its output in DIR/`log` (replay.log by default).
inline std::unique_ptr<Process> start_replay(const ScratchDir& dir, int domain_id,
                                             const std::string& log,
                                             const std::vector<std::string>& extra) {
  std::vector<std::string> args = {RADBIAS_REPLAY, "--domain", std::to_string(domain_id),
                                   "--qos",        kQos,       "--participant-profile",
                                   kLoopback};
  args.insert(args.end(), extra.begin(), extra.end());
  return std::make_unique<Process>("radbias-replay", args, dir.file(log));
}
inline std::unique_ptr<Process> start_replay(const ScratchDir& dir, int domain_id,
                                             const std::vector<std::string>& extra) {
  return start_replay(dir, domain_id, "replay.log", extra);
}

// Every BiasEstimate a subscriber took, per radar, in arrival order.
using History = std::map<std::uint16_t, std::vector<BiasEstimate>>;

inline std::optional<BiasEstimate> latest_of(const History& history, std::uint16_t radar_id) {
  const auto it = history.find(radar_id);
  if (it == history.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

inline std::optional<BiasEstimate> last_with(const History& history, std::uint16_t radar_id,
                                             EstimateStatus status) {
  const auto it = history.find(radar_id);
  if (it == history.end()) return std::nullopt;
  const auto found = std::find_if(it->second.rbegin(), it->second.rend(),
                                  [&](const BiasEstimate& e) { return e.status() == status; });
  if (found == it->second.rend()) return std::nullopt;
  return *found;
}

// What a subscriber in this process has seen on radbias/biases and
// radbias/status.
class Subscriber {
 public:
  explicit Subscriber(int domain_id) : biases_(this), statuses_(this) {
    bus::BusOptions options = loopback_options(domain_id, "e2e subscriber");
    auto joined = bus::Bus::join(options);
    if (!joined) {
      error_ = joined.error();
      return;
    }
    bus_ = std::move(joined.value());
    auto bias_reader = bus_->create_reader(bus::Topic::kBiases, &biases_);
    auto status_reader = bus_->create_reader(bus::Topic::kStatus, &statuses_);
    if (!bias_reader || !status_reader) error_ = "cannot create the readers";
  }
  ~Subscriber() { bus_.reset(); }  // no callback after the listeners go

  const std::string& error() const { return error_; }

  // Waits until `done` holds over what was seen; false on timeout.
  bool wait_until(const std::function<bool(const Subscriber&)>& done,
                  std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, [&] { return done(*this); });
  }

  // These read without locking: for wait_until's predicates, which run
  // under its lock. Elsewhere, read a snapshot().
  const std::optional<EstimatorStatus>& status() const { return status_; }
  std::optional<BiasEstimate> latest(std::uint16_t radar_id) const {
    return latest_of(history_, radar_id);
  }
  const History& history() const { return history_; }
  History snapshot() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return history_;
  }
  std::optional<EstimatorStatus> status_snapshot() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return status_;
  }
  std::string summary() {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::ostringstream out;
    for (const auto& [id, list] : history_) {
      out << "radar " << id << ": " << list.size() << " estimates";
      if (!list.empty()) out << ", last " << wire::status_name(list.back().status());
      out << "\n";
    }
    if (status_) out << "status: plots " << status_->plots_received() << "\n";
    return out.str();
  }

 private:
  template <typename T>
  class Listener : public dds::DataReaderListener {
   public:
    explicit Listener(Subscriber* owner) : owner_(owner) {}
    void on_data_available(dds::DataReader* reader) override {
      bus::take_in_writer_order<T>(reader, [this](T&& sample) { owner_->keep(std::move(sample)); });
    }

   private:
    Subscriber* owner_;
  };

  void keep(BiasEstimate&& e) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      history_[e.radar_id()].push_back(std::move(e));
    }
    changed_.notify_all();
  }
  void keep(EstimatorStatus&& s) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      status_ = std::move(s);
    }
    changed_.notify_all();
  }

  Listener<BiasEstimate> biases_;
  Listener<EstimatorStatus> statuses_;
  std::unique_ptr<bus::Bus> bus_;
  std::string error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  History history_;
  std::optional<EstimatorStatus> status_;
};

// The offline estimate of a sites file and a plots CSV, with the service's
// options: ml, as the service runs by default.
inline Estimate offline_estimate(const std::string& sites, const std::string& plots,
                                 EstimationMethod method = EstimationMethod::kMl) {
  const auto radars = io::read_sites_yaml(sites);
  EXPECT_TRUE(radars.ok()) << radars.error();
  const auto read = io::read_plots_csv(plots, *radars);
  EXPECT_TRUE(read.ok()) << read.error();
  EstimatorOptions options;
  options.method = method;
  options.deg_kind = DegKind::kScaled;
  auto estimate = estimate_biases(*radars, *read, options);
  EXPECT_TRUE(estimate.ok()) << estimate.error();
  return *estimate;
}

// The feed ended: the latest estimate of each radar is STALE and carries the
// solution of everything held (not the STALE of a service that has heard
// nothing yet).
inline bool all_final(const Subscriber& s, std::initializer_list<std::uint16_t> radars) {
  for (const std::uint16_t radar : radars) {
    const auto e = s.latest(radar);
    if (!e || e->status() != STALE || e->observations_used() == 0) return false;
  }
  return true;
}

// A status of one radar's feed: `plots` received, 2 of them rejected as
// late (the unit tests of what the http port renders).
inline EstimatorStatus status_with_feed(std::uint16_t radar_id, std::uint64_t plots) {
  EstimatorStatus status;
  status.estimator_id("unit");
  status.deg_kind("scaled");
  status.plots_received(plots);
  RadarFeed feed;
  feed.radar_id(radar_id);
  feed.plots_received(plots);
  RejectionCount late;
  late.reason("late");
  late.count(2);
  feed.rejections().push_back(late);
  status.radars().push_back(feed);
  status.rejections().push_back(late);
  return status;
}

}  // namespace radbias::service_test
