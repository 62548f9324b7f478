// The seed options of the tools (--seed, --seed0), parsed once.
#pragma once

#include <charconv>
#include <cstdint>
#include <string>

#include "radbias/result.h"

namespace radbias::tools {

// `text` as a seed in 0..2^64-1, or `fallback` (the scenario's seed) when
// empty. Parsed here, not by CLI11, which wraps "-4" and saturates 2^64
// silently; the error names `option`.
inline Result<std::uint64_t> parse_seed(const std::string& option, const std::string& text,
                                        std::uint64_t fallback) {
  if (text.empty()) return fallback;
  std::uint64_t seed = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), seed);
  if (error != std::errc() || end != text.data() + text.size()) {
    return Result<std::uint64_t>::failure(option + " must be an integer in 0..2^64-1 (got '" +
                                          text + "')");
  }
  return seed;
}

}  // namespace radbias::tools
