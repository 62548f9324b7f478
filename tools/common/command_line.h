// Every program's command line the same way (radbias, radbias-service and the
// DDS tools): --version prints the program's name and the project's version;
// a usage error prints the program's name and CLI11's reason on stderr and
// exits 2 (interfaces.md section 3, "Exit statuses").
#pragma once

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "radbias/version.h"

namespace radbias::tools {

inline constexpr int kUsageError = 2;

// "PROGRAM VERSION", as --version prints it.
inline std::string version_line(const std::string& program) { return program + " " + kVersion; }

// Adds --version to `app` (call before parse_command_line).
inline void add_version_flag(CLI::App& app, const std::string& program) {
  app.set_version_flag("--version", version_line(program));
}

// Parses the command line. Empty when the program goes on; else the status
// main returns: 0 after --help or --version (printed on stdout), kUsageError
// after a usage error (printed on stderr with the program's name).
inline std::optional<int> parse_command_line(CLI::App& app, const std::string& program, int argc,
                                             char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::Success& success) {
    app.exit(success);
    return 0;
  } catch (const CLI::ParseError& error) {
    // CLI11 checks the required options before the arguments it did not
    // expect: those, if any, are the likelier mistake.
    std::string reason = error.what();
    if (const std::vector<std::string> extras = app.remaining(true); !extras.empty()) {
      reason = "not expected:";
      for (const std::string& extra : extras) reason += " " + extra;
    }
    std::cerr << program << ": " << reason << "\n"
              << program << ": run '" << program << " --help' for the usage\n";
    return kUsageError;
  }
  return std::nullopt;
}

// main's body, run so that whatever escapes it (an allocation that fails, a
// library's exception) ends the process with the program's name, the reason
// and status 1 instead of std::terminate's abort:
//   int main(int argc, char** argv) {
//     return guarded_main("radbias-x", [&] { return run(argc, argv); });
//   }
template <typename Body>
int guarded_main(const char* program, Body&& body) noexcept {
  try {
    return body();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected error: %s\n", program, e.what());
  } catch (...) {
    std::fprintf(stderr, "%s: unexpected error\n", program);
  }
  return 1;
}

}  // namespace radbias::tools
