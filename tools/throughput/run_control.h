// What every part of a radbias-throughput run shares: its clock, a
// duration of that clock from seconds, and the flag that SIGINT and SIGTERM
// set (main.cpp), which every loop and wait of the run looks at.
#pragma once

#include <atomic>
#include <chrono>

namespace radbias::tools::throughput {

using Clock = std::chrono::steady_clock;

inline std::atomic<bool> g_interrupted{false};

inline Clock::duration seconds(double s) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

}  // namespace radbias::tools::throughput
