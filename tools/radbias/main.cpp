// radbias: offline commands over the estimation core (interfaces.md section 3).
#include <CLI/CLI.hpp>
#include <iostream>
#include <map>

#include "../common/command_line.h"
#include "commands.h"

namespace {

int run(int argc, char** argv) {
  CLI::App app{"radbias: radar bias estimation from multi-radar plots"};
  app.require_subcommand(1);
  std::map<std::string, radbias::tools::Command> commands;
  commands["simulate"] = radbias::tools::add_simulate_command(app);
  commands["estimate"] = radbias::tools::add_estimate_command(app);
  commands["montecarlo"] = radbias::tools::add_montecarlo_command(app);
  commands["trace"] = radbias::tools::add_trace_command(app);
  commands["decode"] = radbias::tools::add_decode_command(app);
  commands["coldstart"] = radbias::tools::add_coldstart_command(app);
  radbias::tools::add_version_flag(app, "radbias");
  if (const auto done = radbias::tools::parse_command_line(app, "radbias", argc, argv)) {
    return *done;
  }
  for (const auto* sub : app.get_subcommands()) {
    return commands.at(sub->get_name())();
  }
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  return radbias::tools::guarded_main("radbias", [&] { return run(argc, argv); });
}
