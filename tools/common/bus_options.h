// The DDS options that every radbias tool takes, declared once.
#pragma once

#include <CLI/CLI.hpp>
#include <memory>
#include <string>

#include "radbias/idl/bus.h"

namespace radbias::tools {

// How a tool's block differs from the common one.
struct BusOptionsForm {
  bool with_profile = true;  // --participant-profile
  // The identity that --security-dir alone uses (radbias-throughput's
  // "bench"); empty: --security-dir and --identity go together.
  std::string default_identity{};
  std::string* security_dir = nullptr;  // if given, receives --security-dir's directory
};

// --domain, --qos, (with form.with_profile) --participant-profile,
// --discovery-server (repeatable), and
// --security-dir D --identity NAME (DDS Security with the files of NAME in D,
// as deploy/security/make-credentials.sh lays them out), into `options`;
// their defaults are options' values.
inline void add_bus_options(CLI::App& app, bus::BusOptions* options,
                            const BusOptionsForm& form = {}) {
  app.add_option("--domain", options->domain_id, "DDS domain id")
      ->check(CLI::Range(0, bus::kMaxDomainId))
      ->capture_default_str();
  app.add_option(
      "--qos", options->qos_file,
      "Fast DDS profiles (default: $RADBIAS_QOS_FILE, else share/radbias/radbias-qos.xml "
      "above the program)");
  if (form.with_profile) {
    app.add_option("--participant-profile", options->participant_profile,
                   "radbias_participant or radbias_participant_loopback")
        ->capture_default_str();
  }
  app.add_option("--discovery-server", options->discovery_servers,
                 "a Fast DDS discovery server ADDRESS:PORT instead of multicast discovery; "
                 "repeat for servers 0, 1, ... of `fastdds discovery -i N`")
      ->check([](const std::string& value) {
        const auto list = bus::discovery_server_list({value});
        return list ? std::string() : list.error();
      });
  // CLI11 runs the callbacks in the order the options were added: the
  // directory is known when --identity's callback runs, and a given
  // --identity overrides the default identity.
  auto dir = std::make_shared<std::string>();
  CLI::Option* security_dir = app.add_option_function<std::string>(
      "--security-dir",
      [options, dir, form](const std::string& value) {
        *dir = value;
        if (form.security_dir != nullptr) *form.security_dir = value;
        if (!form.default_identity.empty()) {
          options->security = bus::security_files_in(value, form.default_identity);
        }
      },
      "DDS Security: the output directory of make-credentials.sh");
  CLI::Option* identity = app.add_option_function<std::string>(
      "--identity",
      [options, dir](const std::string& name) {
        options->security = bus::security_files_in(*dir, name);
      },
      form.default_identity.empty()
          ? "DDS Security: the identity to use from --security-dir (service, gateway-1, "
            "subscriber ...)"
          : "DDS Security: the identity to use from --security-dir (default: " +
                form.default_identity + ")");
  identity->needs(security_dir);
  if (form.default_identity.empty()) security_dir->needs(identity);
}

}  // namespace radbias::tools
