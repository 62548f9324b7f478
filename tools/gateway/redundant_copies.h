// The second copy of a datagram received over redundant networks: a radar
// network that sends every datagram on two LANs (or two groups) reaches the
// gateway twice, and the gateway forwards the first copy only
// (tools/gateway/README.md, "Redundant networks").
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <unordered_map>
#include <vector>

namespace radbias::tools {

// A copy is a datagram whose payload equals, octet for octet, one taken
// (not itself a copy) at most window_s before it, over any endpoint. The
// datagrams taken are held, keyed by a hash of their payload, for window_s;
// at most max_held of them (the oldest forgotten first: a copy arriving
// after its original was forgotten is forwarded, and the service then
// rejects its plots as duplicates). A payload that differs in one octet is
// not a copy, whatever its hash.
class RedundantCopies {
 public:
  explicit RedundantCopies(double window_s = 2.0, std::size_t max_held = 16384);

  // True when `payload`, arrived at now_s (a monotonic clock, seconds), is
  // a copy: drop it. Otherwise it is held as an original and false.
  // now_s does not decrease from call to call.
  bool is_copy(std::span<const std::uint8_t> payload, double now_s);

  std::uint64_t copies() const { return copies_; }
  // Originals forgotten before their window ended, max_held being reached.
  std::uint64_t forgotten_early() const { return forgotten_early_; }
  std::size_t held() const { return held_.size(); }
  double window_s() const { return window_s_; }

 private:
  struct Held {
    double time_s;
    std::size_t hash;
    std::vector<std::uint8_t> payload;
  };
  void forget_oldest();

  double window_s_;
  std::size_t max_held_;
  std::deque<Held> held_;  // by arrival; held_[i] has sequence number first_ + i
  std::unordered_multimap<std::size_t, std::uint64_t> by_hash_;  // hash -> sequence number
  std::uint64_t first_ = 0;
  std::uint64_t copies_ = 0;
  std::uint64_t forgotten_early_ = 0;
};

}  // namespace radbias::tools
