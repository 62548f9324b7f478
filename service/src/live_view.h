// What the live view (service/web/, GET / of the http port) shows, as the
// JSON of GET /api/state (service/README.md, "Live view"): each radar's
// current estimate and feed counters, the service's Deg and counters, and a
// bounded history of each radar's estimates so that a page opened late still
// draws the curves. Plain data in, JSON out: no HTTP, no locking (the
// endpoint, metrics.h, serialises the service loop and the HTTP thread).
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <nlohmann/json.hpp>

#include "radbias/idl/radbias_types.h"
#include "radbias/measurement.h"
#include "radbias/online_estimator.h"

namespace radbias::service {

struct MetricsExtras;

struct LiveViewOptions {
  // Points kept per radar: 720 is two hours of the deployment's solves
  // (deploy/radbias-service.yaml: one per 10 s of measurement time).
  std::size_t history_points = 720;
  // The estimator solves for the elevation offset (estimator.estimate_elevation);
  // a radar whose solution leaves it out (a 2D radar: standard deviation 0)
  // shows none.
  bool estimate_elevation = false;
};

// One radar's solution as it was published. Units as in RadarBias: metres,
// ratio, radians, seconds; std the standard deviations (1 sigma).
struct LivePoint {
  std::uint64_t index = 0;   // increasing over every radar's points: ?since=
  std::int64_t time_ns = 0;  // measurement clock, UTC ns since the Unix epoch
  std::int64_t wall_ns = 0;  // when the service published it
  BiasStatus status = BiasStatus::kConverging;
  RadarBias bias;
  RadarBias std;
  bool has_elevation = false;    // the solution has an elevation offset
  bool has_time_offset = false;  // ... and a time offset
};

class LiveView {
 public:
  explicit LiveView(LiveViewOptions options)
      : options_(options),
        started_ns_(std::chrono::duration_cast<std::chrono::nanoseconds>(
                        std::chrono::system_clock::now().time_since_epoch())
                        .count()) {}

  // Takes the moment of a radbias/status sample: `status` as published,
  // `estimate` the estimator's, `clock_time_ns` its measurement clock
  // (estimate.clock_s) in UTC ns (0 before the first plot), `wall_ns` now.
  // A radar whose solution or status differs from its last point gets a
  // new one; the oldest beyond history_points is dropped.
  void update(const EstimatorStatus& status, const OnlineEstimate& estimate,
              const MetricsExtras& extras, std::int64_t clock_time_ns, std::int64_t wall_ns);

  // The document of GET /api/state, with each radar's points of index
  // above `since` (0: all held), oldest first.
  nlohmann::json state(std::uint64_t since) const;

  std::size_t points_held(std::uint16_t radar_id, Channel channel = Channel::kWhole) const;

 private:
  LiveViewOptions options_;
  nlohmann::json current_ = nlohmann::json::object();  // state() without the histories
  // Per sensor: radar id | channel << 16 (a whole radar's key is its id).
  std::map<std::uint32_t, std::deque<LivePoint>> history_;
  std::uint64_t last_index_ = 0;
  // When this view began (wall clock, UTC ns): a page that sees it change
  // knows the service restarted and its indices began again.
  std::int64_t started_ns_ = 0;
};

}  // namespace radbias::service
