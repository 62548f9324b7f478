// The configuration of radbias-service, YAML; the schema is documented in
// service/README.md and deploy/radbias-service.yaml is an example.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "radbias/idl/bus.h"
#include "radbias/measurement.h"
#include "radbias/online_estimator.h"
#include "radbias/result.h"

namespace radbias::service {

struct ServiceConfig {
  std::string estimator_id = "radbias";  // key of radbias/status, at most 64 characters
  int domain_id = 0;
  std::string qos_file;  // empty: the default of bus::BusOptions
  std::string participant_profile = "radbias_participant";
  // Fast DDS discovery servers, ADDRESS:PORT, the Nth of `fastdds discovery
  // -i N` (bus::BusOptions::discovery_servers). Empty: the profile's
  // discovery, by multicast.
  std::vector<std::string> discovery_servers;
  // DDS Security (the security block; deploy/security/README.md). None set:
  // unsecured.
  bus::SecurityFiles security;
  std::string log_level = "info";  // trace, debug, info, warn, error, critical, off
  // Radars of the configuration (sites.file and sites.radars). They win over
  // a different site on radbias/sites, which is then logged.
  std::vector<Radar> radars;
  bool learn_sites = true;  // take radars that are not configured from radbias/sites
  // Wall-clock seconds that the plots of a radar without a site wait for it
  // on radbias/sites (estimator.pending_site_s); 0: rejected at once.
  double pending_site_s = 60.0;
  // The service's estimator: ml on the window unless the file says
  // method: wls.
  OnlineEstimatorOptions estimator = ml_options();
  static OnlineEstimatorOptions ml_options() {
    OnlineEstimatorOptions options;
    options.estimator.method = EstimationMethod::kMl;
    return options;
  }
  // estimator.adsb.use: subscribe radbias/adsb and give its reports to the
  // estimator (ml; OnlineEstimator::add_adsb). false: ADS-B is not read.
  bool use_adsb = true;
  // Wall-clock seconds without any plot after which every radar is STALE
  // (a stopped feed stops the measurement clock too).
  double feed_silence_s = 30.0;
  double status_period_s = 1.0;  // wall clock, between EstimatorStatus samples
  // Plots handed over by DDS and not yet processed (a batch counts its
  // plots; the key keeps its first name); beyond it plots are dropped and
  // counted ("queue full").
  std::size_t max_queued_samples = 1'000'000;
  // Wall-clock seconds without a plot of one radar after which it alone is
  // STALE; the radars of a writer that left the bus (its participant's lease
  // expired) are STALE at once. 0: off, radars go STALE on measurement time
  // and feed_silence_s only.
  double radar_silence_s = 0.0;
  // persistence: the snapshot file (empty: off; service/README.md, "Restart
  // without loss") and the wall-clock period between snapshots.
  std::string snapshot_file;
  double snapshot_period_s = 10.0;
  // A plot stamped more than this many seconds after the service's wall
  // clock is rejected ("future"); past times never are (a replay of recorded
  // traffic). The measurement epoch is taken from the first plot within it.
  double max_future_s = 10.0;
  // Wall-clock seconds between two warnings of the same radar and reason; the
  // line counts those suppressed in between. 0: every one is logged.
  double log_interval_s = 10.0;
  // Hot standby (service/README.md): the bias topics with EXCLUSIVE
  // ownership at this strength, so that subscribers that ask for exclusive
  // ownership take the strongest live service's corrections only. Absent:
  // today's shared ownership, which every existing subscriber matches.
  std::optional<std::uint32_t> ownership_strength;
  // http: {port: N}: /metrics (Prometheus text), /healthz and the live view
  // on this TCP port of every interface (service/README.md, "Metrics",
  // "Live view"). Absent: none.
  std::optional<int> http_port;
  // http.web_dir: the live view's files; empty: share/radbias/web above the
  // executable (bus::share_path).
  std::string http_web_dir;
  // http.history_points: the points of each radar's history /api/state keeps.
  std::size_t http_history_points = 720;
};

// Reads and checks a configuration. Relative paths in it (qos_file,
// sites.file, the security files, http.web_dir) are relative to the file's
// directory. Read through radbias/io/yaml_reader.h: unknown keys, keys given
// twice, numbers that are not finite and integers out of range are errors;
// every error reads "FILE:LINE: reason".
Result<ServiceConfig> read_service_config(const std::string& path);

// Whether `level` is a log level name above.
bool is_log_level(const std::string& level);

}  // namespace radbias::service
