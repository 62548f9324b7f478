#include "metrics_scraper.h"

#include <chrono>
#include <cmath>
#include <sstream>

// Last: a macro of resolv.h, which it includes, breaks other headers.
#include <httplib.h>

namespace radbias::tools {

std::optional<double> exposition_sum(const std::string& text, const std::string& name) {
  std::optional<double> sum;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.size() <= name.size() || line.compare(0, name.size(), name) != 0 ||
        (line[name.size()] != ' ' && line[name.size()] != '{')) {
      continue;
    }
    try {
      sum = sum.value_or(0.0) + std::stod(line.substr(line.rfind(' ') + 1));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return sum;
}

MetricsScraper::MetricsScraper(int port, int period_ms) : port_(port), period_ms_(period_ms) {}

MetricsScraper::~MetricsScraper() {
  if (running_) end_step();
}

std::optional<MetricsTotals> MetricsScraper::scrape() const {
  httplib::Client client("127.0.0.1", port_);
  client.set_connection_timeout(1, 0);
  client.set_read_timeout(2, 0);
  const auto response = client.Get("/metrics");
  if (!response || response->status != 200) return std::nullopt;
  const std::string& text = response->body;
  const auto received = exposition_sum(text, "radbias_service_plots_received_total");
  // No reason yet: none rejected.
  const double rejected = exposition_sum(text, "radbias_service_plots_rejected_total").value_or(0);
  const double processed = exposition_sum(text, "radbias_plots_received_total").value_or(0);
  const auto depth = exposition_sum(text, "radbias_queue_depth");
  if (!received || !depth) return std::nullopt;
  const auto count = [](double v) { return static_cast<std::uint64_t>(std::llround(v)); };
  return MetricsTotals{count(*received), count(rejected), count(processed), count(*depth)};
}

void MetricsScraper::start_step() {
  {
    const std::lock_guard<std::mutex> lock(mutex_);
    tally_ = {};
  }
  running_ = true;
  thread_ = std::thread([this] { loop(); });
}

MetricsScraper::Tally MetricsScraper::end_step() {
  running_ = false;
  if (thread_.joinable()) thread_.join();
  const std::lock_guard<std::mutex> lock(mutex_);
  return tally_;
}

void MetricsScraper::loop() {
  while (running_) {
    const auto next = std::chrono::steady_clock::now() + std::chrono::milliseconds(period_ms_);
    const std::optional<MetricsTotals> now = scrape();
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!now) {
        ++tally_.failures;
      } else {
        ++tally_.scrapes;
        if (last_ && (now->plots_received < last_->plots_received ||
                      now->plots_rejected < last_->plots_rejected ||
                      now->plots_processed < last_->plots_processed)) {
          ++tally_.regressions;
        }
        if (now->queue_depth > tally_.max_queue_depth) tally_.max_queue_depth = now->queue_depth;
        last_ = now;
      }
    }
    std::this_thread::sleep_until(next);
  }
}

}  // namespace radbias::tools
