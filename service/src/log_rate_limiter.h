// At most one log line per key (a radar and a reason) per interval of the
// wall clock: a gateway that sends nothing but bad plots, thousands a
// second, must not fill the disk nor slow the service thread with logging.
// The counts stay exact in radbias/status; the line says how many of the
// same it stands for.
#pragma once

#include <chrono>
#include <cstdint>
#include <map>
#include <optional>
#include <utility>

namespace radbias::service {

class LogRateLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  // (radar id, reason index): at most 65536 radar ids times the reasons, so
  // the memory stays bounded whatever arrives.
  using Key = std::pair<std::uint16_t, int>;

  explicit LogRateLimiter(double interval_s)
      : interval_(std::chrono::duration_cast<Clock::duration>(
            std::chrono::duration<double>(interval_s))) {}

  // One event of `key` at `now`. Returns the number of events of that key
  // suppressed since its last line when a line is due now (the first event
  // of a key is due at once), nothing when this one is to be suppressed.
  std::optional<std::uint64_t> admit(const Key& key, Clock::time_point now) {
    const auto [it, first] = keys_.try_emplace(key);
    Entry& entry = it->second;
    if (!first && now - entry.last_line < interval_) {
      ++entry.suppressed;
      return std::nullopt;
    }
    const std::uint64_t suppressed = entry.suppressed;
    entry.last_line = now;
    entry.suppressed = 0;
    return suppressed;
  }

  std::size_t keys() const { return keys_.size(); }

 private:
  struct Entry {
    Clock::time_point last_line;
    std::uint64_t suppressed = 0;
  };
  Clock::duration interval_;
  std::map<Key, Entry> keys_;
};

}  // namespace radbias::service
