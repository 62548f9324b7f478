// The system's wall clock in the project's time unit: UTC nanoseconds since
// the Unix epoch, as every time on DDS (interfaces.md section 1). A platform
// helper beside the readers; the method never reads a clock.
#pragma once

#include <chrono>
#include <cstdint>

namespace radbias::io {

inline std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace radbias::io
