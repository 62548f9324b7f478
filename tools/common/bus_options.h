// The DDS options that every radbias tool takes, declared once.
#pragma once

#include <CLI/CLI.hpp>

#include "radbias/idl/bus.h"

namespace radbias::tools {

// --domain, --qos and (unless with_profile is false) --participant-profile,
// into `options`; their defaults are options' values.
inline void add_bus_options(CLI::App& app, bus::BusOptions* options, bool with_profile = true) {
  app.add_option("--domain", options->domain_id, "DDS domain id")
      ->check(CLI::Range(0, 232))
      ->capture_default_str();
  app.add_option("--qos", options->qos_file,
                 "Fast DDS profiles (default: $RADBIAS_QOS_FILE, else deploy/radbias-qos.xml)");
  if (with_profile) {
    app.add_option("--participant-profile", options->participant_profile,
                   "radbias_participant or radbias_participant_loopback")
        ->capture_default_str();
  }
}

}  // namespace radbias::tools
