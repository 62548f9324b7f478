// The DDS options that every radbias tool takes, declared once.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "radbias/idl/bus.h"

namespace radbias::tools {

// --domain, --qos, (unless with_profile is false) --participant-profile, and
// --security-dir D --identity NAME (DDS Security with the files of NAME in D,
// as deploy/security/make-credentials.sh lays them out), into `options`;
// their defaults are options' values.
inline void add_bus_options(CLI::App& app, bus::BusOptions* options, bool with_profile = true) {
  app.add_option("--domain", options->domain_id, "DDS domain id")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option(
      "--qos", options->qos_file,
      "Fast DDS profiles (default: $RADBIAS_QOS_FILE, else share/radbias/radbias-qos.xml "
      "above the program)");
  if (with_profile) {
    app.add_option("--participant-profile", options->participant_profile,
                   "radbias_participant or radbias_participant_loopback")
        ->capture_default_str();
  }
  // CLI11 runs the callbacks in the order the options were added: the
  // directory is known when --identity's callback runs.
  auto dir = std::make_shared<std::string>();
  CLI::Option* security_dir = app.add_option(
      "--security-dir", *dir, "DDS Security: the output directory of make-credentials.sh");
  CLI::Option* identity = app.add_option_function<std::string>(
      "--identity",
      [options, dir](const std::string& name) {
        options->security = bus::security_files_in(*dir, name);
      },
      "DDS Security: the identity to use from --security-dir (service, gateway-1, subscriber ...)");
  security_dir->needs(identity);
  identity->needs(security_dir);
}

}  // namespace radbias::tools
