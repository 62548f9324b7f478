// What the tests that read a subscriber process's JSON lines share:
// radbias-echo --json (hosts_test) and the Cyclone DDS subscriber
// (interop_test) print one object per sample, with "topic", an estimate's
// "source" (the estimator_id of the service that wrote it, or null) and
// "received_ns" (wall clock, UTC).
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "common/child_process.h"
#include "radbias/io/wall_clock.h"

namespace radbias::service_test {

using Lines = std::vector<nlohmann::json>;

// The JSON lines of a log so far; other lines, and a line still being
// written, are left out.
inline Lines lines_of(const std::string& text) {
  Lines lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line.front() != '{') continue;
    nlohmann::json parsed = nlohmann::json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (!parsed.is_discarded()) lines.push_back(std::move(parsed));
  }
  return lines;
}

inline bool is_bias(const nlohmann::json& line) {
  return line.value("topic", "") == "radbias/biases";
}

// The line's source, empty when it is null.
inline std::string source_of(const nlohmann::json& line) {
  return line["source"].is_string() ? line["source"].get<std::string>() : std::string();
}

// Polls `done` on the process's output until it holds or `timeout` ends.
template <typename T>
std::optional<T> wait_for(const tools::ChildProcess& process,
                          const std::function<std::optional<T>(const Lines&)>& done,
                          std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (auto value = done(lines_of(process.output()))) return value;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return done(lines_of(process.output()));
}

// Now, as the lines' received_ns.
using io::wall_now_ns;

}  // namespace radbias::service_test
