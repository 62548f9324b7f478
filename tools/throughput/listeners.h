// What radbias-throughput reads back from the service over DDS: its
// EstimatorStatus (the counters of a step) and the BiasEstimates that time
// the latency of sampled plots.
#pragma once

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_types.h"
#include "run_control.h"

namespace radbias::tools::throughput {

namespace dds = eprosima::fastdds::dds;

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
      if (changed_.wait_until(lock,
                              std::min(deadline, Clock::now() + std::chrono::milliseconds(50))) ==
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

// The counters of `status` (all zero without one).
Counters counters_of(const std::optional<radbias::EstimatorStatus>& status);

}  // namespace radbias::tools::throughput
