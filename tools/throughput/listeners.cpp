// The counters of a status (listeners.h).
#include "listeners.h"

namespace radbias::tools::throughput {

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

}  // namespace radbias::tools::throughput
