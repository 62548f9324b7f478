// Internal to radbias_io: numbers as text that reads back bit-identical.
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace radbias::io {

// Shortest text that std::from_chars reads back to exactly `value`.
inline std::string shortest_text(double value) {
  char buffer[64];
  const auto [ptr, ec] = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, ec == std::errc() ? ptr : buffer);
}

// NaN ("none") as an empty field, any other value as shortest_text.
inline std::string optional_number_text(double value) {
  return std::isnan(value) ? std::string() : shortest_text(value);
}

}  // namespace radbias::io
