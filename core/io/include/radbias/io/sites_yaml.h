// Radar sites, YAML (interfaces.md section 2).
#pragma once

#include <yaml-cpp/yaml.h>

#include <set>
#include <string>
#include <vector>

#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias::io {

// Reads a sites file (through yaml_reader.h: no key given twice, no unknown
// key). Checks: a non-empty `radars` list; each radar has id (1..65535, in
// decimal or 0x hexadecimal, unique), lat_deg in [-90, 90], lon_deg in
// [-180, 360), finite height_m, positive finite sigmas and scan period.
// Errors read "FILE:LINE: reason".
Result<std::vector<Radar>> read_sites_yaml(const std::string& path);

// The same checks on YAML text already in memory; `path` stands for the file
// in messages.
Result<std::vector<Radar>> parse_sites_yaml(const std::string& text, const std::string& path);

// Parses one radar mapping (shared with the scenario reader and the
// service's inline radars), a node of a file that load_yaml_file or
// load_yaml_text (yaml_reader.h) loaded, which refuse keys given twice.
// `where` prefixes messages, e.g. "sites.yaml".
// A key that is neither a sites-file key nor one of `more_keys` (the
// scenario's own) is an error: a misspelt sigma_elevation_rad would
// otherwise make a 3D radar 2D without a word.
Result<Radar> parse_radar(const YAML::Node& node, const std::string& where,
                          const std::set<std::string>& more_keys = {});

// Writes a sites file that read_sites_yaml reads back to the same radars.
Result<bool> write_sites_yaml(const std::string& path, const std::vector<Radar>& radars);

}  // namespace radbias::io
