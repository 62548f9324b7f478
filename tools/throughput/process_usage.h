// What radbias-throughput measures of a process from /proc and getrusage:
// the service's CPU time, resident memory and per-thread CPU, and its own
// CPU time (docs/performance.md).
#pragma once

#include <sys/types.h>

#include <map>
#include <optional>
#include <string>
#include <utility>

namespace radbias::tools::throughput {

struct ProcessUsage {
  double cpu_s = 0.0;  // utime + stime
  double rss_mib = 0.0;
  double peak_rss_mib = 0.0;  // VmHWM
};

// The CPU time and memory of process `pid`; nullopt if /proc has no such process.
std::optional<ProcessUsage> usage_of(pid_t pid);

// CPU seconds of every thread of a process, by thread id, with its name.
std::map<int, std::pair<std::string, double>> thread_cpu_of(pid_t pid);

// CPU seconds of this process (user + system).
double own_cpu_s();

}  // namespace radbias::tools::throughput
