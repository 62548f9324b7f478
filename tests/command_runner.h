// The command-line tests' one way to start a program as a user would: through
// the shell, capturing its output and its exit status.
#pragma once

#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <string>

namespace radbias::testing {

struct CommandResult {
  int status = -1;  // exit status, -1 if it did not exit normally
  std::string out;  // stdout, and stderr unless discarded
};

enum class Stderr { kMerged, kDiscarded };

inline CommandResult run_command(const std::string& command, Stderr stderr_mode = Stderr::kMerged) {
  CommandResult result;
  const std::string line = command + (stderr_mode == Stderr::kMerged ? " 2>&1" : " 2>/dev/null");
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) return result;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe) != nullptr) result.out += buffer.data();
  const int status = pclose(pipe);
  result.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

#ifdef RADBIAS_CLI
// The `radbias` tool under test (RADBIAS_CLI, set by tests/CMakeLists.txt)
// with these arguments; stderr merged into the output unless merge_stderr
// is false (when stdout must parse as JSON).
inline CommandResult run_radbias(const std::string& arguments, bool merge_stderr = true) {
  return run_command(std::string(RADBIAS_CLI) + " " + arguments,
                     merge_stderr ? Stderr::kMerged : Stderr::kDiscarded);
}
#endif

}  // namespace radbias::testing
