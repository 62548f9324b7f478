// The hand-over between DDS listener threads and the service's own thread:
// a listener only pushes what it took; all the work happens on the other side.
#pragma once

#include <fastdds/rtps/common/Guid.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <variant>
#include <vector>

#include "radbias/idl/radbias_types.h"

namespace radbias::service {

// A plot and the writer that sent it.
struct ReceivedPlot {
  RadarPlot plot;
  eprosima::fastrtps::rtps::GUID_t writer;
};
// A batch of plots (radbias/plot_batches) and the writer that sent it.
struct ReceivedBatch {
  RadarPlotBatch batch;
  eprosima::fastrtps::rtps::GUID_t writer;
};
// A batch of plots with their detection (radbias/v2/plot_batches).
struct ReceivedBatchV2 {
  v2::RadarPlotBatch batch;
  eprosima::fastrtps::rtps::GUID_t writer;
};
// A writer of radbias/plots or radbias/plot_batches is gone: deleted, or its participant's lease
// ran out (a gateway that was killed).
struct WriterLost {
  eprosima::fastrtps::rtps::GUID_t writer;
};

using Sample = std::variant<RadarSite, ReceivedPlot, ReceivedBatch, WriterLost, AdsbTargetReport,
                            v2::RadarSite, ReceivedBatchV2>;

// What a sample counts against the capacity: a batch its plots, others one.
inline std::size_t weight_of(const Sample& sample) {
  if (const auto* received = std::get_if<ReceivedBatch>(&sample)) {
    return std::max<std::size_t>(1, received->batch.plots().size());
  }
  if (const auto* received = std::get_if<ReceivedBatchV2>(&sample)) {
    return std::max<std::size_t>(1, received->batch.plots().size());
  }
  return 1;
}

class SampleQueue {
 public:
  // capacity: in plots (a batch weighs its plots, anything else one).
  explicit SampleQueue(std::size_t capacity) : capacity_(capacity) {}

  // False when the queue is full (the sample is dropped) or closed.
  bool push(Sample sample) {
    const std::size_t weight = weight_of(sample);
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (closed_ || weight_ + weight > capacity_) return false;
      weight_ += weight;
      samples_.push_back(std::move(sample));
    }
    ready_.notify_one();
    return true;
  }

  // Waits while the queue is full, then queues the sample; false only once
  // closed. A sample heavier than the whole capacity goes in when the queue
  // is empty, so that it cannot wait for ever.
  bool push_waiting(Sample sample) {
    const std::size_t weight = weight_of(sample);
    {
      std::unique_lock<std::mutex> lock(mutex_);
      room_.wait(lock, [&] { return closed_ || weight_ == 0 || weight_ + weight <= capacity_; });
      if (closed_) return false;
      weight_ += weight;
      samples_.push_back(std::move(sample));
    }
    ready_.notify_one();
    return true;
  }

  // Everything queued, in arrival order, after waiting at most `wait` for the
  // first sample. Empty on timeout or once closed.
  std::vector<Sample> pop_all(std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, wait, [this] { return closed_ || !samples_.empty(); });
    std::vector<Sample> out(std::make_move_iterator(samples_.begin()),
                            std::make_move_iterator(samples_.end()));
    samples_.clear();
    weight_ = 0;
    lock.unlock();
    room_.notify_all();
    return out;
  }

  // Plots queued now (a batch weighs its plots).
  std::size_t depth() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return weight_;
  }

  void close() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
    room_.notify_all();
  }

 private:
  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable room_;  // push_waiting: the service thread emptied the queue
  std::deque<Sample> samples_;
  std::size_t weight_ = 0;  // of samples_
  bool closed_ = false;
};

}  // namespace radbias::service
