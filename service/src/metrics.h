// The service's state in Prometheus's text exposition format (version 0.0.4)
// and the HTTP endpoint that serves it: /metrics and /healthz on the port of
// the configuration's http block (service/README.md, "Metrics"), with the
// live view beside them: its page (service/web/) and GET /api/state
// (live_view.h; service/README.md, "Live view").
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "live_view.h"
#include "radbias/idl/radbias_types.h"
#include "radbias/online_estimator.h"
#include "radbias/result.h"

namespace httplib {
class Server;
}

namespace radbias::service {

// ADS-B as the service read it (radbias/adsb; docs/online.md, "ADS-B").
// radbias/status is a @final type without room for it: /metrics and the
// live view say it.
struct AdsbExtras {
  std::uint64_t received = 0;  // samples of radbias/adsb handed over by DDS
  std::uint64_t accepted = 0;  // held by the estimator's window
  // Not held, by reason (AdsbRejection's names, then "queue full").
  std::vector<std::pair<std::string, std::uint64_t>> rejected;
  std::uint64_t held = 0;  // in the window now
  std::uint64_t used = 0;  // in the likelihood of the accepted solution
  // Aircraft whose ADS-B the radars contradict (24-bit addresses, ascending).
  std::vector<std::uint32_t> addresses_rejected;
};

// What the metrics say beyond the status the service publishes.
struct MetricsExtras {
  std::uint64_t queue_depth =
      0;  // plots handed over by DDS, not yet processed (a batch: its plots)
  // Wall-clock seconds of the service loop's batch in which the last solve
  // ran; absent before the first.
  std::optional<double> last_solve_s;
  // Wall-clock seconds since the last snapshot was written; absent without
  // snapshots or before the first.
  std::optional<double> snapshot_age_s;
  // A hot standby's: the ownership strength its bias writers have now
  // (ownership_gate.h); absent without ownership_strength.
  std::optional<std::uint32_t> ownership_strength;
  // The estimator solves for elevation offsets (estimator.estimate_elevation):
  // without, /metrics has no elevation offset gauges.
  bool estimate_elevation = false;
  // With radbias/adsb read (estimator.adsb.use, method ml).
  std::optional<AdsbExtras> adsb;
};

// The exposition of one moment: the counters of `status` (the EstimatorStatus
// just published), each radar's estimate, and the extras. Every name starts
// radbias_, counters end _total, units are SI and named (Prometheus's
// conventions).
std::string render_metrics(const EstimatorStatus& status, const OnlineEstimate& estimate,
                           const MetricsExtras& extras);

// An HTTP server on its own thread: GET /metrics returns the last text given
// to publish(), GET /healthz 200 "ok" while the service loop has beaten
// within `stall_s`, else 503. GET /api/state[?since=INDEX] the live view's
// state (LiveView::state) as of the last publish_live(); GET / the page
// index.html of `web_dir` and GET /NAME.{html,js,css,svg,png} its other
// files, read at each request (a missing directory or file: 404 naming it;
// the rest keeps working).
class MetricsEndpoint {
 public:
  // Binds the port (0.0.0.0) or fails naming it.
  static Result<std::unique_ptr<MetricsEndpoint>> start(int port, double stall_s,
                                                        LiveViewOptions live = {},
                                                        std::filesystem::path web_dir = {});
  ~MetricsEndpoint();
  MetricsEndpoint(const MetricsEndpoint&) = delete;
  MetricsEndpoint& operator=(const MetricsEndpoint&) = delete;

  void publish(std::string text);
  // The moment of a radbias/status sample for the live view (LiveView::update).
  void publish_live(const EstimatorStatus& status, const OnlineEstimate& estimate,
                    const MetricsExtras& extras, std::int64_t clock_time_ns, std::int64_t wall_ns);
  void beat();  // the service loop is alive now

 private:
  MetricsEndpoint(double stall_s, LiveViewOptions live, std::filesystem::path web_dir);
  double stall_s_;
  std::filesystem::path web_dir_;
  std::unique_ptr<httplib::Server> server_;
  std::thread thread_;
  std::mutex mutex_;
  std::string text_;
  LiveView live_;  // under mutex_
  std::atomic<std::int64_t> last_beat_ns_{0};
};

}  // namespace radbias::service
