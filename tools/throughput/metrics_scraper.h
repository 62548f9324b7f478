// radbias-throughput --http-port: reads the service's /metrics while the
// plots flow, as Prometheus would, and what it says at the end of a step, so
// that a run shows whether the metrics stay right under the load
// (docs/performance.md, "Metrics under load").
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace radbias::tools {

// The service-wide counters of one exposition.
struct MetricsTotals {
  std::uint64_t plots_received = 0;   // radbias_service_plots_received_total
  std::uint64_t plots_rejected = 0;   // radbias_service_plots_rejected_total, every reason
  std::uint64_t plots_processed = 0;  // radbias_plots_received_total, every radar
  std::uint64_t queue_depth = 0;      // radbias_queue_depth
};

// The sum of the samples of family `name`, whatever their labels, in a text
// exposition; nothing when it has none or one does not read as a number.
std::optional<double> exposition_sum(const std::string& text, const std::string& name);

// Scrapes http://127.0.0.1:PORT/metrics every `period_ms` on a thread of its
// own between start_step() and end_step().
class MetricsScraper {
 public:
  struct Tally {
    std::uint64_t scrapes = 0;      // answered with both counters
    std::uint64_t failures = 0;     // no answer, an HTTP error, or a counter missing
    std::uint64_t regressions = 0;  // a counter lower than in the scrape before
    std::uint64_t max_queue_depth = 0;
  };

  MetricsScraper(int port, int period_ms);
  ~MetricsScraper();
  MetricsScraper(const MetricsScraper&) = delete;
  MetricsScraper& operator=(const MetricsScraper&) = delete;

  // One scrape now; nothing when it failed.
  std::optional<MetricsTotals> scrape() const;
  void start_step();
  Tally end_step();

 private:
  void loop();
  int port_;
  int period_ms_;
  std::atomic<bool> running_{false};
  std::thread thread_;
  std::mutex mutex_;
  Tally tally_;
  std::optional<MetricsTotals> last_;
};

}  // namespace radbias::tools
