#include "redundant_copies.h"

#include <algorithm>
#include <functional>
#include <string_view>

namespace radbias::tools {

RedundantCopies::RedundantCopies(double window_s, std::size_t max_held)
    : window_s_(window_s), max_held_(std::max<std::size_t>(max_held, 1)) {}

void RedundantCopies::forget_oldest() {
  const Held& oldest = held_.front();
  auto [begin, end] = by_hash_.equal_range(oldest.hash);
  for (auto it = begin; it != end; ++it) {
    if (it->second == first_) {
      by_hash_.erase(it);
      break;
    }
  }
  held_.pop_front();
  ++first_;
}

bool RedundantCopies::is_copy(std::span<const std::uint8_t> payload, double now_s) {
  while (!held_.empty() && now_s - held_.front().time_s > window_s_) forget_oldest();
  const std::size_t hash = std::hash<std::string_view>{}(
      std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size()));
  auto [begin, end] = by_hash_.equal_range(hash);
  for (auto it = begin; it != end; ++it) {
    const Held& original = held_[it->second - first_];
    if (std::ranges::equal(original.payload, payload)) {
      ++copies_;
      return true;
    }
  }
  if (held_.size() >= max_held_) {
    forget_oldest();
    ++forgotten_early_;
  }
  by_hash_.emplace(hash, first_ + held_.size());
  held_.push_back(Held{now_s, hash, std::vector<std::uint8_t>(payload.begin(), payload.end())});
  return false;
}

}  // namespace radbias::tools
