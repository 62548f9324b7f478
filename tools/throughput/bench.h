// The bench of radbias-throughput: the service under test, started as a
// child process with a configuration of its own in a scratch directory, and
// this driver's side of the bus (its readers and writers), up to the sites
// published.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include "../common/child_process.h"
#include "../common/plot_batcher.h"
#include "args.h"
#include "listeners.h"
#include "radbias/idl/bus.h"
#include "radbias/result.h"
#include "radbias/simulator.h"

namespace radbias::tools::throughput {

// A scratch directory for the service's configuration and log, removed at
// the end unless kept (--keep-log).
class ScratchDir {
 public:
  explicit ScratchDir(bool keep);
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  bool made() const { return !path_.empty(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  bool keep_;
};

// The service's configuration (service.yaml in `dir`): the options' solve
// period, window, domain and security, learning the sites from DDS; its path.
std::string write_config(const Args& args, const std::filesystem::path& dir,
                         const std::string& estimator_id, const std::string& qos_file);

// The service under test and this driver's side of the bus. The members go
// in reverse order: the bus before the service stops, the listeners last.
struct Bench {
  explicit Bench(const std::string& estimator_id) : status(estimator_id) {}

  // `what` failed, with how the service ended and the end of its output.
  std::string service_failure(const std::string& what);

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
                                  const std::string& config, const std::filesystem::path& dir,
                                  Bench* bench);

}  // namespace radbias::tools::throughput
