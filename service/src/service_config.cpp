#include "service_config.h"

#include <tinyxml2.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <string_view>

#include "radbias/io/sites_yaml.h"
#include "radbias/io/yaml_reader.h"

namespace radbias::service {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kMaxEstimatorIdChars = 64;  // string<64> on the wire

class ConfigParser {
 public:
  explicit ConfigParser(const io::YamlReader& reader) : reader_(reader) {}

  ServiceConfig parse(const YAML::Node& root) const {
    // An empty file has no mark: its first line is where the mapping should be.
    if (!root.IsMap()) {
      if (root.Mark().is_null())
        throw io::YamlError{reader_.path() + ":1: expected a mapping (service/README.md)"};
      reader_.fail(root, "expected a mapping (service/README.md)");
    }
    reader_.check_keys(
        root,
        {"estimator_id", "domain_id", "qos_file", "participant_profile", "log_level", "sites",
         "estimator", "feed_silence_s", "status_period_s", "max_queued_samples", "security",
         "radar_silence_s", "persistence", "max_future_s", "log_interval_s", "ownership_strength",
         "http", "discovery_servers"},
        "");
    ServiceConfig config;
    if (root["estimator_id"]) {
      config.estimator_id = reader_.text(root["estimator_id"], "estimator_id");
      if (config.estimator_id.empty() || config.estimator_id.size() > kMaxEstimatorIdChars) {
        reader_.fail(root["estimator_id"], "estimator_id must have 1 to 64 characters");
      }
    }
    if (root["domain_id"]) {
      config.domain_id =
          static_cast<int>(reader_.integer(root["domain_id"], "domain_id", 0, bus::kMaxDomainId));
    }
    if (root["qos_file"]) {
      config.qos_file = relative_path(reader_.text(root["qos_file"], "qos_file"));
      std::error_code error;
      if (!fs::is_regular_file(config.qos_file, error)) {
        reader_.fail(root["qos_file"], "qos_file: " + config.qos_file + ": no such file");
      }
    }
    if (root["participant_profile"]) {
      config.participant_profile = reader_.text(root["participant_profile"], "participant_profile");
    }
    check_participant_profile(root, config);
    if (root["log_level"]) {
      config.log_level = reader_.text(root["log_level"], "log_level");
      if (!is_log_level(config.log_level)) {
        reader_.fail(root["log_level"],
                     "log_level must be one of trace, debug, info, warn, error, "
                     "critical, off (got " +
                         config.log_level + ")");
      }
    }
    if (root["security"]) security(root["security"], &config.security);
    if (root["sites"]) sites(root["sites"], &config);
    if (root["estimator"]) {
      estimator(root["estimator"], &config.estimator, &config.pending_site_s, &config.use_adsb);
    }
    if (root["feed_silence_s"]) {
      config.feed_silence_s = reader_.positive(root["feed_silence_s"], "feed_silence_s");
    }
    if (root["status_period_s"]) {
      config.status_period_s = reader_.positive(root["status_period_s"], "status_period_s");
    }
    if (root["max_queued_samples"]) {
      config.max_queued_samples = static_cast<std::size_t>(
          reader_.integer(root["max_queued_samples"], "max_queued_samples", 1, 1'000'000'000));
    }
    if (root["radar_silence_s"]) {
      config.radar_silence_s = reader_.non_negative(root["radar_silence_s"], "radar_silence_s");
    }
    if (root["persistence"]) persistence(root["persistence"], &config);
    if (root["max_future_s"]) {
      config.max_future_s = reader_.positive(root["max_future_s"], "max_future_s");
      // Beyond a year the bound no longer protects the epoch (and its
      // nanoseconds would near the int64 limit).
      if (config.max_future_s > 3.2e7)
        reader_.fail(root["max_future_s"], "max_future_s must be <= 3.2e7");
    }
    if (root["log_interval_s"]) {
      config.log_interval_s = reader_.non_negative(root["log_interval_s"], "log_interval_s");
    }
    if (root["ownership_strength"]) {
      // DDS's strength is a 32-bit integer; non-negative keeps it one on
      // every vendor (the specification's long, Fast DDS's unsigned).
      config.ownership_strength = static_cast<std::uint32_t>(
          reader_.integer(root["ownership_strength"], "ownership_strength", 0, 2'147'483'647));
    }
    if (root["discovery_servers"]) {
      const YAML::Node servers = root["discovery_servers"];
      if (!servers.IsSequence() || servers.size() == 0) {
        reader_.fail(servers,
                     "discovery_servers must be a list of ADDRESS:PORT, e.g. [10.0.0.1:11811]");
      }
      for (const YAML::Node& server : servers) {
        config.discovery_servers.push_back(reader_.text(server, "discovery_servers' entry"));
        if (const auto list = bus::discovery_server_list({config.discovery_servers.back()});
            !list) {
          reader_.fail(server, list.error());
        }
      }
    }
    if (root["http"]) {
      const YAML::Node http = root["http"];
      if (!http.IsMap()) reader_.fail(http, "http must be a mapping: http: {port: N}");
      reader_.check_keys(http, {"port", "web_dir", "history_points"}, "http: ");
      if (!http["port"]) reader_.fail(http, "http: port is missing");
      config.http_port = static_cast<int>(reader_.integer(http["port"], "http.port", 1, 65535));
      // Not checked here: without the live view's files the service still
      // estimates, and says at start that the page is missing.
      if (http["web_dir"]) {
        config.http_web_dir = relative_path(reader_.text(http["web_dir"], "http.web_dir"));
      }
      if (http["history_points"]) {
        config.http_history_points = static_cast<std::size_t>(
            reader_.integer(http["history_points"], "http.history_points", 1, 100000));
      }
    }
    if (const Result<bool> checked = check_options(config.estimator); !checked) {
      reader_.fail(root["estimator"], "estimator: " + checked.error());
    }
    return config;
  }

 private:
  std::string relative_path(const std::string& path) const {
    const fs::path p(path);
    if (p.is_absolute()) return path;
    return (fs::path(reader_.path()).parent_path() / p).lexically_normal().string();
  }

  void add_radar(const Radar& radar, const YAML::Node& node, ServiceConfig* config) const {
    for (const Radar& known : config->radars) {
      if (known.id == radar.id) {
        reader_.fail(node, "radar " + std::to_string(radar.id) + " is configured twice");
      }
    }
    config->radars.push_back(radar);
  }

  void sites(const YAML::Node& node, ServiceConfig* config) const {
    if (!node.IsMap()) reader_.fail(node, "sites must be a mapping (learn_from_dds, file, radars)");
    reader_.check_keys(node, {"learn_from_dds", "file", "radars"}, "sites: ");
    if (node["learn_from_dds"]) {
      config->learn_sites = reader_.boolean(node["learn_from_dds"], "sites.learn_from_dds");
    }
    if (node["file"]) {
      const std::string file = relative_path(reader_.text(node["file"], "sites.file"));
      const Result<std::vector<Radar>> radars = io::read_sites_yaml(file);
      if (!radars) reader_.fail(node["file"], "sites.file: " + radars.error());
      for (const Radar& radar : *radars) add_radar(radar, node["file"], config);
    }
    if (node["radars"]) {
      if (!node["radars"].IsSequence()) reader_.fail(node["radars"], "sites.radars must be a list");
      for (const YAML::Node& entry : node["radars"]) {
        const Result<Radar> radar = io::parse_radar(entry, reader_.path());
        if (!radar) throw io::YamlError{radar.error()};
        add_radar(*radar, entry, config);
      }
    }
  }

  // security: {dir: D, identity: NAME} (the layout of make-credentials.sh),
  // any of the six files given explicitly instead or on top.
  void security(const YAML::Node& node, bus::SecurityFiles* files) const {
    if (!node.IsMap())
      reader_.fail(node, "security must be a mapping (dir, identity or the six files)");
    reader_.check_keys(node,
                       {"dir", "identity", "identity_ca", "identity_certificate", "private_key",
                        "permissions_ca", "governance", "permissions"},
                       "security: ");
    if (node["identity"] && !node["dir"]) {
      reader_.fail(node["identity"], "security.identity needs security.dir");
    }
    if (node["dir"]) {
      const std::string identity =
          node["identity"] ? reader_.text(node["identity"], "security.identity") : "service";
      if (identity.empty()) reader_.fail(node["identity"], "security.identity must not be empty");
      *files = bus::security_files_in(relative_path(reader_.text(node["dir"], "security.dir")),
                                      identity);
    }
    const std::pair<const char*, std::string*> explicit_files[] = {
        {"identity_ca", &files->identity_ca},
        {"identity_certificate", &files->identity_certificate},
        {"private_key", &files->private_key},
        {"permissions_ca", &files->permissions_ca},
        {"governance", &files->governance},
        {"permissions", &files->permissions},
    };
    for (const auto& [key, path] : explicit_files) {
      if (node[key]) *path = relative_path(reader_.text(node[key], std::string("security.") + key));
    }
    if (const Result<bool> checked = bus::check_security_files(*files); !checked) {
      reader_.fail(node, checked.error());
    }
  }

  // persistence: {file: PATH, period_s: S}; an empty or absent file is off.
  void persistence(const YAML::Node& node, ServiceConfig* config) const {
    if (!node.IsMap()) reader_.fail(node, "persistence must be a mapping (file, period_s)");
    reader_.check_keys(node, {"file", "period_s"}, "persistence: ");
    if (node["file"] && !node["file"].IsNull()) {
      const std::string file = reader_.text(node["file"], "persistence.file");
      config->snapshot_file = file.empty() ? "" : relative_path(file);
    }
    if (node["period_s"]) {
      config->snapshot_period_s = reader_.positive(node["period_s"], "persistence.period_s");
    }
  }

  void estimator(const YAML::Node& node, OnlineEstimatorOptions* options, double* pending_site_s,
                 bool* use_adsb) const {
    if (!node.IsMap()) reader_.fail(node, "estimator must be a mapping");
    reader_.check_keys(node,
                       {"method",
                        "knot_spacing_s",
                        "segment_s",
                        "relinearise_sigma",
                        "relinearise_shift_m",
                        "threads",
                        "deg_kind",
                        "min_deg",
                        "min_observations",
                        "require_cluster_covariance",
                        "solve_period_s",
                        "solve_every_observations",
                        "stale_after_s",
                        "reorder_window_s",
                        "window_s",
                        "max_observations",
                        "prune",
                        "estimate_elevation",
                        "estimate_time",
                        "cluster_bucket_s",
                        "time_backwards_tolerance_s",
                        "duplicate_memory",
                        "pending_site_s",
                        "pending_site_plots",
                        "plausibility",
                        "adsb"},
                       "estimator: ");
    EstimatorOptions& offline = options->estimator;
    if (node["method"]) {
      const std::string method = reader_.text(node["method"], "estimator.method");
      const std::optional<EstimationMethod> parsed = estimation_method_from_string(method);
      if (!parsed || *parsed == EstimationMethod::kIterated) {
        reader_.fail(node["method"], "estimator.method must be ml or wls");
      }
      offline.method = *parsed;
    }
    if (node["knot_spacing_s"]) {
      offline.trajectory.knot_spacing_s =
          reader_.positive(node["knot_spacing_s"], "estimator.knot_spacing_s");
    }
    if (node["segment_s"])
      options->ml_segment_s = reader_.positive(node["segment_s"], "estimator.segment_s");
    if (node["relinearise_sigma"]) {
      options->ml_relinearise_sigma =
          reader_.positive(node["relinearise_sigma"], "estimator.relinearise_sigma");
    }
    if (node["relinearise_shift_m"]) {
      options->ml_relinearise_shift_m =
          reader_.non_negative(node["relinearise_shift_m"], "estimator.relinearise_shift_m");
    }
    if (node["threads"]) {
      options->threads =
          static_cast<int>(reader_.integer(node["threads"], "estimator.threads", 0, 256));
    }
    if (node["deg_kind"]) {
      const std::string kind = reader_.text(node["deg_kind"], "estimator.deg_kind");
      const std::optional<DegKind> parsed = deg_kind_from_string(kind);
      if (!parsed) reader_.fail(node["deg_kind"], "estimator.deg_kind must be raw or scaled");
      offline.deg_kind = *parsed;
    }
    if (node["min_deg"])
      options->min_deg = reader_.non_negative(node["min_deg"], "estimator.min_deg");
    if (node["min_observations"]) {
      options->min_observations = static_cast<int>(reader_.integer(
          node["min_observations"], "estimator.min_observations", 1, 1'000'000'000));
    }
    if (node["require_cluster_covariance"]) {
      options->require_cluster_covariance = reader_.boolean(node["require_cluster_covariance"],
                                                            "estimator.require_cluster_covariance");
    }
    if (node["solve_period_s"]) {
      options->solve_period_s =
          reader_.non_negative(node["solve_period_s"], "estimator.solve_period_s");
    }
    if (node["solve_every_observations"]) {
      options->solve_every_observations =
          static_cast<int>(reader_.integer(node["solve_every_observations"],
                                           "estimator.solve_every_observations", 0, 1'000'000'000));
    }
    if (node["stale_after_s"]) {
      options->stale_after_s = reader_.positive(node["stale_after_s"], "estimator.stale_after_s");
    }
    if (node["reorder_window_s"]) {
      options->reorder_window_s =
          reader_.non_negative(node["reorder_window_s"], "estimator.reorder_window_s");
    }
    if (node["window_s"])
      options->window_s = reader_.non_negative(node["window_s"], "estimator.window_s");
    if (node["time_backwards_tolerance_s"]) {
      options->time_backwards_tolerance_s = reader_.non_negative(
          node["time_backwards_tolerance_s"], "estimator.time_backwards_tolerance_s");
    }
    if (node["duplicate_memory"]) {
      options->duplicate_memory = static_cast<int>(
          reader_.integer(node["duplicate_memory"], "estimator.duplicate_memory", 1, 10'000'000));
    }
    if (node["max_observations"]) {
      options->max_observations = static_cast<int>(reader_.integer(
          node["max_observations"], "estimator.max_observations", 0, 1'000'000'000));
    }
    if (node["prune"]) offline.prune = reader_.boolean(node["prune"], "estimator.prune");
    if (node["estimate_elevation"]) {
      offline.estimate_elevation =
          reader_.boolean(node["estimate_elevation"], "estimator.estimate_elevation");
    }
    if (node["estimate_time"]) {
      offline.estimate_time = reader_.boolean(node["estimate_time"], "estimator.estimate_time");
    }
    if (node["cluster_bucket_s"]) {
      offline.wls.cluster_bucket_s =
          reader_.positive(node["cluster_bucket_s"], "estimator.cluster_bucket_s");
    }
    if (node["plausibility"]) plausibility(node["plausibility"], &options->limits);
    if (node["adsb"]) adsb(node["adsb"], &offline.adsb, use_adsb);
    if (node["pending_site_s"]) {
      *pending_site_s = reader_.non_negative(node["pending_site_s"], "estimator.pending_site_s");
    }
    if (node["pending_site_plots"]) {
      options->pending_site_plots = static_cast<int>(reader_.integer(
          node["pending_site_plots"], "estimator.pending_site_plots", 1, 10'000'000));
    }
  }

  void adsb(const YAML::Node& node, AdsbOptions* options, bool* use) const {
    if (!node.IsMap()) reader_.fail(node, "estimator.adsb must be a mapping");
    reader_.check_keys(node, {"use", "reject_z", "sigma_horizontal_m", "sigma_vertical_m"},
                       "estimator.adsb: ");
    if (node["use"]) *use = reader_.boolean(node["use"], "estimator.adsb.use");
    if (node["reject_z"]) {
      options->reject_z = reader_.positive(node["reject_z"], "estimator.adsb.reject_z");
    }
    if (node["sigma_horizontal_m"]) {
      options->sigma_horizontal_m =
          reader_.non_negative(node["sigma_horizontal_m"], "estimator.adsb.sigma_horizontal_m");
    }
    if (node["sigma_vertical_m"]) {
      options->sigma_vertical_m =
          reader_.positive(node["sigma_vertical_m"], "estimator.adsb.sigma_vertical_m");
    }
  }

  void plausibility(const YAML::Node& node, PlausibilityLimits* limits) const {
    if (!node.IsMap()) reader_.fail(node, "estimator.plausibility must be a mapping");
    reader_.check_keys(node,
                       {"range_offset_m", "range_gain", "azimuth_offset_rad",
                        "elevation_offset_rad", "time_offset_s"},
                       "estimator.plausibility: ");
    const std::pair<const char*, double*> keys[] = {
        {"range_offset_m", &limits->range_offset_m},
        {"range_gain", &limits->range_gain},
        {"azimuth_offset_rad", &limits->azimuth_offset_rad},
        {"elevation_offset_rad", &limits->elevation_offset_rad},
        {"time_offset_s", &limits->time_offset_s},
    };
    for (const auto& [key, value] : keys) {
      if (node[key])
        *value = reader_.positive(node[key], std::string("estimator.plausibility.") + key);
    }
    if (const auto checked = check_limits(*limits); !checked) reader_.fail(node, checked.error());
  }

  // The participant profile must be in the profiles file: refused here, at
  // its line, not later by the bus without the configuration's name. A file
  // that is not XML is left to the bus, which says why.
  void check_participant_profile(const YAML::Node& root, const ServiceConfig& config) const {
    bus::BusOptions options;
    options.qos_file = config.qos_file;
    const std::string qos_file = bus::qos_file_of(options);
    tinyxml2::XMLDocument profiles;
    if (profiles.LoadFile(qos_file.c_str()) != tinyxml2::XML_SUCCESS) return;
    if (names_participant(profiles.FirstChildElement(), config.participant_profile)) return;
    reader_.fail(root["participant_profile"] ? root["participant_profile"] : root["qos_file"],
                 "participant_profile: no participant profile '" + config.participant_profile +
                     "' in " + qos_file);
  }

  static bool names_participant(const tinyxml2::XMLElement* element, const std::string& name) {
    for (; element != nullptr; element = element->NextSiblingElement()) {
      const char* profile_name = element->Attribute("profile_name");
      if (std::string_view(element->Name()) == "participant" && profile_name != nullptr &&
          name == profile_name) {
        return true;
      }
      if (names_participant(element->FirstChildElement(), name)) return true;
    }
    return false;
  }

  const io::YamlReader& reader_;
};

}  // namespace

bool is_log_level(const std::string& level) {
  static const std::set<std::string> kLevels = {"trace", "debug",    "info", "warn",
                                                "error", "critical", "off"};
  return kLevels.contains(level);
}

Result<ServiceConfig> read_service_config(const std::string& path) {
  std::error_code error;
  if (!fs::is_regular_file(path, error)) {
    return Result<ServiceConfig>::failure(path + ": no such file");
  }
  return io::read_yaml_file<ServiceConfig>(
      path, [](const io::YamlReader& reader, const YAML::Node& root) {
        return ConfigParser(reader).parse(root);
      });
}

}  // namespace radbias::service
