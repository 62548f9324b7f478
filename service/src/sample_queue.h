// The hand-over between DDS listener threads and the service's own thread:
// a listener only pushes what it took; all the work happens on the other side.
#pragma once

#include <fastdds/rtps/common/Guid.h>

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
// A writer of radbias/plots is gone: deleted, or its participant's lease ran
// out (a gateway that was killed).
struct WriterLost {
  eprosima::fastrtps::rtps::GUID_t writer;
};

using Sample = std::variant<RadarSite, ReceivedPlot, WriterLost>;

class SampleQueue {
 public:
  explicit SampleQueue(std::size_t capacity) : capacity_(capacity) {}

  // False when the queue is full (the sample is dropped) or closed.
  bool push(Sample sample) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (closed_ || samples_.size() >= capacity_) return false;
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
    return out;
  }

  void close() {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

 private:
  const std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Sample> samples_;
  bool closed_ = false;
};

}  // namespace radbias::service
