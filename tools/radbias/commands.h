// Subcommands of the `radbias` tool. Each registers its options on the CLI11
// app and returns the function that runs it (exit status).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace radbias::tools {

using Command = std::function<int()>;

Command add_simulate_command(CLI::App& app);
Command add_estimate_command(CLI::App& app);
Command add_montecarlo_command(CLI::App& app);
Command add_trace_command(CLI::App& app);
Command add_decode_command(CLI::App& app);
Command add_coldstart_command(CLI::App& app);

}  // namespace radbias::tools
