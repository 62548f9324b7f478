#include "gateway_config.h"

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "../common/asterix_counters.h"
#include "../common/plot_batcher.h"
#include "radbias/io/yaml_reader.h"

namespace radbias::tools {
namespace {

// A string, or a list of strings (udp: one group or several).
std::vector<std::string> strings(const io::YamlReader& reader, const YAML::Node& node,
                                 const std::string& what) {
  std::vector<std::string> values;
  if (!node.IsSequence()) {
    values.push_back(reader.text(node, what));
    return values;
  }
  for (const YAML::Node& entry : node) values.push_back(reader.text(entry, what + "'s entry"));
  return values;
}

bool read(const io::YamlReader& reader, const YAML::Node& root, GatewayArgs* args) {
  if (!root.IsMap()) {
    reader.fail(root, "expected a mapping of settings (got " + io::YamlReader::kind_of(root) + ")");
  }
  reader.check_keys(root,
                    {"udp",
                     "copy_window_s",
                     "cat021_edition",
                     "pcap",
                     "rate",
                     "sites",
                     "domain_id",
                     "qos_file",
                     "participant_profile",
                     "security",
                     "batch",
                     "batch_span_s",
                     "wait_readers",
                     "wait_timeout_s",
                     "linger_s",
                     "stats_interval_s",
                     "discovery_servers",
                     "cat063_out",
                     "site_mismatch_m",
                     "cat063_sac",
                     "cat063_sic",
                     "cat063_service_id",
                     "cat063_exclusive",
                     "cat063_refresh_s"},
                    "");
  const std::filesystem::path dir = std::filesystem::path(reader.path()).parent_path();
  const auto path = [&](const YAML::Node& node, const std::string& what) {
    const std::string text = reader.text(node, what);
    const std::filesystem::path given(text);
    return given.is_absolute() || text.empty() ? text : (dir / given).string();
  };
  if (root["udp"]) args->udp = strings(reader, root["udp"], "udp");
  if (root["copy_window_s"]) {
    args->copy_window_s = reader.positive(root["copy_window_s"], "copy_window_s");
  }
  if (root["cat021_edition"]) {
    args->cat021_edition = reader.text(root["cat021_edition"], "cat021_edition");
    if (const std::string error = cat021_edition_error(args->cat021_edition); !error.empty()) {
      reader.fail(root["cat021_edition"], "cat021_edition: " + error);
    }
  }
  if (root["pcap"]) args->pcap_path = path(root["pcap"], "pcap");
  if (root["rate"]) args->rate_text = reader.text(root["rate"], "rate");
  if (root["sites"]) args->sites_path = path(root["sites"], "sites");
  if (root["domain_id"]) {
    args->bus.domain_id =
        static_cast<int>(reader.integer(root["domain_id"], "domain_id", 0, bus::kMaxDomainId));
  }
  if (root["qos_file"]) args->bus.qos_file = path(root["qos_file"], "qos_file");
  if (root["participant_profile"]) {
    args->bus.participant_profile = reader.text(root["participant_profile"], "participant_profile");
  }
  if (const YAML::Node servers = root["discovery_servers"]) {
    if (!servers.IsSequence() || servers.size() == 0) {
      reader.fail(servers,
                  "discovery_servers must be a list of ADDRESS:PORT, e.g. [10.0.0.1:11811]");
    }
    args->bus.discovery_servers.clear();
    for (const YAML::Node& server : servers) {
      args->bus.discovery_servers.push_back(reader.text(server, "discovery_servers' entry"));
      if (const auto list = bus::discovery_server_list({args->bus.discovery_servers.back()});
          !list) {
        reader.fail(server, list.error());
      }
    }
  }
  if (const YAML::Node security = root["security"]) {
    if (!security.IsMap()) reader.fail(security, "security must be a mapping {dir, identity}");
    reader.check_keys(security, {"dir", "identity"}, "security: ");
    const std::string identity =
        reader.text(reader.required(security, "identity", "security: "), "security.identity");
    if (identity.empty()) reader.fail(security["identity"], "security.identity must not be empty");
    args->bus.security = bus::security_files_in(
        path(reader.required(security, "dir", "security: "), "security.dir"), identity);
  }
  if (root["batch"]) {
    args->batch = static_cast<int>(reader.integer(root["batch"], "batch", 0, kMaxBatchPlots));
  }
  if (root["batch_span_s"])
    args->batch_span_s = reader.positive(root["batch_span_s"], "batch_span_s");
  if (root["wait_readers"]) {
    args->wait_readers =
        static_cast<int>(reader.integer(root["wait_readers"], "wait_readers", 0, 1'000'000));
  }
  if (root["wait_timeout_s"]) {
    args->wait_timeout_s = reader.positive(root["wait_timeout_s"], "wait_timeout_s");
  }
  if (root["linger_s"]) args->linger_s = reader.non_negative(root["linger_s"], "linger_s");
  if (root["site_mismatch_m"]) {
    args->site_mismatch_m = reader.non_negative(root["site_mismatch_m"], "site_mismatch_m");
  }
  if (root["cat063_out"]) args->cat063_out = strings(reader, root["cat063_out"], "cat063_out");
  if (root["cat063_sac"]) {
    args->cat063_sac = static_cast<int>(reader.integer(root["cat063_sac"], "cat063_sac", 0, 255));
  }
  if (root["cat063_sic"]) {
    args->cat063_sic = static_cast<int>(reader.integer(root["cat063_sic"], "cat063_sic", 0, 255));
  }
  if (root["cat063_service_id"]) {
    args->cat063_service_id =
        static_cast<int>(reader.integer(root["cat063_service_id"], "cat063_service_id", 0, 255));
  }
  if (root["cat063_exclusive"]) {
    args->cat063_exclusive = reader.boolean(root["cat063_exclusive"], "cat063_exclusive");
  }
  if (root["cat063_refresh_s"]) {
    args->cat063_refresh_s = reader.non_negative(root["cat063_refresh_s"], "cat063_refresh_s");
  }
  if (root["stats_interval_s"]) {
    args->stats_interval_s = reader.positive(root["stats_interval_s"], "stats_interval_s");
  }
  return true;
}

}  // namespace

Result<bool> read_gateway_config(const std::string& path, GatewayArgs* args) {
  return io::read_yaml_file<bool>(path,
                                  [args](const io::YamlReader& reader, const YAML::Node& root) {
                                    return read(reader, root, args);
                                  });
}

}  // namespace radbias::tools
