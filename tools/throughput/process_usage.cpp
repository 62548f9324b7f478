// The /proc and getrusage readings of radbias-throughput (process_usage.h).
#include "process_usage.h"

#include <sys/resource.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

namespace radbias::tools::throughput {

namespace {

namespace fs = std::filesystem;

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::optional<ProcessUsage> usage_of(pid_t pid) {
  ProcessUsage usage;
  const std::string stat = read_text("/proc/" + std::to_string(pid) + "/stat");
  const std::size_t paren = stat.rfind(')');
  if (paren == std::string::npos) return std::nullopt;
  std::stringstream fields(stat.substr(paren + 2));
  std::string field;
  // After "(comm)": state is field 3; utime, stime are fields 14, 15.
  std::vector<std::string> values;
  while (fields >> field) values.push_back(field);
  if (values.size() < 13) return std::nullopt;
  const auto ticks_per_s = static_cast<double>(sysconf(_SC_CLK_TCK));
  usage.cpu_s = (std::stod(values[11]) + std::stod(values[12])) / ticks_per_s;
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  std::string line;
  while (std::getline(status, line)) {
    std::stringstream in(line);
    std::string key;
    double kib = 0.0;
    in >> key >> kib;
    if (key == "VmRSS:") usage.rss_mib = kib / 1024.0;
    if (key == "VmHWM:") usage.peak_rss_mib = kib / 1024.0;
  }
  return usage;
}

std::map<int, std::pair<std::string, double>> thread_cpu_of(pid_t pid) {
  std::map<int, std::pair<std::string, double>> threads;
  std::error_code error;
  const auto ticks_per_s = static_cast<double>(sysconf(_SC_CLK_TCK));
  for (const auto& entry :
       fs::directory_iterator("/proc/" + std::to_string(pid) + "/task", error)) {
    const std::string stat = read_text(entry.path().string() + "/stat");
    const std::size_t open = stat.find('(');
    const std::size_t paren = stat.rfind(')');
    if (open == std::string::npos || paren == std::string::npos) continue;
    std::stringstream fields(stat.substr(paren + 2));
    std::vector<std::string> values;
    std::string field;
    while (fields >> field) values.push_back(field);
    if (values.size() < 13) continue;
    threads[std::atoi(entry.path().filename().c_str())] = {
        stat.substr(open + 1, paren - open - 1),
        (std::stod(values[11]) + std::stod(values[12])) / ticks_per_s};
  }
  return threads;
}

double own_cpu_s() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

}  // namespace radbias::tools::throughput
