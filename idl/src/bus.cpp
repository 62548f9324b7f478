#include "radbias/idl/bus.h"

#include <fastdds/rtps/attributes/ServerAttributes.h>

#include <cstdlib>
#include <fastdds/dds/core/status/PublicationMatchedStatus.hpp>
#include <fastdds/dds/core/status/SubscriptionMatchedStatus.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>

#include "radbias/idl/radbias_typesPubSubTypes.h"

namespace radbias::bus {
namespace {

namespace dds = eprosima::fastdds::dds;

// Fast DDS keeps loaded profiles per process and refuses a second load of
// the same names; several Bus objects in one process (tests) share one load.
Result<bool> load_profiles_once(const std::string& path) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  const std::lock_guard<std::mutex> lock(mutex);
  std::error_code error;
  const std::string canonical = std::filesystem::weakly_canonical(path, error).string();
  if (loaded.contains(canonical)) return true;
  if (!std::filesystem::is_regular_file(canonical, error)) {
    return Result<bool>::failure(path + ": no such QoS profiles file");
  }
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(canonical) !=
      ReturnCode_t::RETCODE_OK) {
    return Result<bool>::failure(path + ": not a valid Fast DDS profiles file");
  }
  loaded.insert(canonical);
  return true;
}

const char* kTopicStems[kTopicCount] = {
    "sites", "plots",     "biases",   "status",          "plot_batches",
    "adsb",  "v2_biases", "v2_sites", "v2_plot_batches", "v2_channel_biases"};

// The participant properties that turn on Fast DDS's builtin security
// plugins (Fast DDS manual, "Security"). Paths become absolute file://
// URIs (the only scheme Fast DDS 2.9 takes; it would resolve a relative path
// against whatever the working directory is).
void add_security_properties(const SecurityFiles& files, dds::DomainParticipantQos* qos) {
  auto uri = [](const std::string& path) {
    std::error_code ignored;
    return "file://" + std::filesystem::absolute(path, ignored).lexically_normal().string();
  };
  const std::string auth = "dds.sec.auth.builtin.PKI-DH.";
  const std::string access = "dds.sec.access.builtin.Access-Permissions.";
  const std::pair<std::string, std::string> properties[] = {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {auth + "identity_ca", uri(files.identity_ca)},
      {auth + "identity_certificate", uri(files.identity_certificate)},
      {auth + "private_key", uri(files.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {access + "permissions_ca", uri(files.permissions_ca)},
      {access + "governance", uri(files.governance)},
      {access + "permissions", uri(files.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
  for (const auto& [name, value] : properties) {
    qos->properties().properties().emplace_back(name, value);
  }
}

}  // namespace

bool SecurityFiles::enabled() const {
  return !identity_ca.empty() || !identity_certificate.empty() || !private_key.empty() ||
         !permissions_ca.empty() || !governance.empty() || !permissions.empty();
}

SecurityFiles security_files_in(const std::string& dir, const std::string& identity) {
  const std::filesystem::path root(dir);
  SecurityFiles files;
  files.identity_ca = (root / "identity-ca.pem").string();
  files.identity_certificate = (root / identity / "cert.pem").string();
  files.private_key = (root / identity / "key.pem").string();
  files.permissions_ca = (root / "permissions-ca.pem").string();
  files.governance = (root / "governance.p7s").string();
  files.permissions = (root / identity / "permissions.p7s").string();
  return files;
}

Result<bool> check_security_files(const SecurityFiles& files) {
  if (!files.enabled()) return true;
  const std::pair<const char*, const std::string*> named[] = {
      {"identity_ca", &files.identity_ca}, {"identity_certificate", &files.identity_certificate},
      {"private_key", &files.private_key}, {"permissions_ca", &files.permissions_ca},
      {"governance", &files.governance},   {"permissions", &files.permissions},
  };
  for (const auto& [name, path] : named) {
    if (path->empty()) {
      return Result<bool>::failure(std::string("security: ") + name +
                                   " is not set (all six files or none)");
    }
    std::error_code error;
    if (!std::filesystem::is_regular_file(*path, error)) {
      return Result<bool>::failure(std::string("security: ") + name + " " + *path +
                                   ": no such file");
    }
    if (!std::ifstream(*path).good()) {
      return Result<bool>::failure(std::string("security: ") + name + " " + *path +
                                   ": cannot be read");
    }
  }
  return true;
}

const char* topic_name(Topic topic) {
  switch (topic) {
    case Topic::kSites:
      return "radbias/sites";
    case Topic::kPlots:
      return "radbias/plots";
    case Topic::kBiases:
      return "radbias/biases";
    case Topic::kStatus:
      return "radbias/status";
    case Topic::kPlotBatches:
      return "radbias/plot_batches";
    case Topic::kAdsb:
      return "radbias/adsb";
    case Topic::kBiasesV2:
      return "radbias/v2/biases";
    case Topic::kSitesV2:
      return "radbias/v2/sites";
    case Topic::kPlotBatchesV2:
      return "radbias/v2/plot_batches";
    case Topic::kChannelBiases:
      return "radbias/v2/channel_biases";
  }
  return "";
}

std::string writer_profile(Topic topic) {
  return std::string("radbias_") + kTopicStems[static_cast<int>(topic)] + "_writer";
}

std::string reader_profile(Topic topic) {
  return std::string("radbias_") + kTopicStems[static_cast<int>(topic)] + "_reader";
}

std::string exclusive_writer_profile(Topic topic) {
  return std::string("radbias_") + kTopicStems[static_cast<int>(topic)] + "_exclusive_writer";
}

std::string exclusive_reader_profile(Topic topic) {
  return std::string("radbias_") + kTopicStems[static_cast<int>(topic)] + "_exclusive_reader";
}

std::filesystem::path executable_directory() {
  std::error_code error;
  const std::filesystem::path executable = std::filesystem::read_symlink("/proc/self/exe", error);
  if (error) return {};
  return executable.parent_path();
}

std::filesystem::path share_path(const std::filesystem::path& name) {
  std::filesystem::path relative = std::filesystem::path("share") / "radbias" / name;
  const std::filesystem::path directory = executable_directory();
  if (directory.empty()) return relative;
  std::error_code error;
  for (std::filesystem::path d = directory;; d = d.parent_path()) {
    if (std::filesystem::exists(d / relative, error)) return d / relative;
    if (d == d.parent_path()) break;
  }
  return directory.parent_path() / relative;
}

std::string qos_file_of(const BusOptions& options) {
  if (!options.qos_file.empty()) return options.qos_file;
  if (const char* env = std::getenv("RADBIAS_QOS_FILE"); env != nullptr && *env != '\0') {
    return env;
  }
  return share_path("radbias-qos.xml").string();
}

Result<std::string> discovery_server_list(const std::vector<std::string>& servers) {
  std::string list;
  for (std::size_t i = 0; i < servers.size(); ++i) {
    const std::string& entry = servers[i];
    if (i > 0) list += ';';
    if (entry.empty()) continue;  // no server of this id
    const auto bad = [&](const std::string& why) {
      return Result<std::string>::failure("discovery server '" + entry + "': " + why +
                                          " (expected ADDRESS:PORT, e.g. 10.0.0.1:11811)");
    };
    const std::size_t colon = entry.rfind(':');
    if (colon == std::string::npos || colon == 0) return bad("no address and port");
    if (entry.find_first_of("; \t") != std::string::npos) return bad("a separator in it");
    const std::string port = entry.substr(colon + 1);
    if (port.empty() || port.size() > 5 ||
        port.find_first_not_of("0123456789") != std::string::npos || std::stoi(port) < 1 ||
        std::stoi(port) > 65535) {
      return bad("port '" + port + "' is not 1..65535");
    }
    list += entry;
  }
  return list;
}

Result<std::unique_ptr<Bus>> Bus::join(const BusOptions& options) {
  using Failure = Result<std::unique_ptr<Bus>>;
  if (options.domain_id < 0 || options.domain_id > kMaxDomainId) {
    return Failure::failure("domain id " + std::to_string(options.domain_id) + " is outside 0.." +
                            std::to_string(kMaxDomainId));
  }
  const std::string qos_file = qos_file_of(options);
  if (auto loaded = load_profiles_once(qos_file); !loaded) return Failure::failure(loaded.error());

  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos qos;
  if (factory->get_participant_qos_from_profile(options.participant_profile, qos) !=
      ReturnCode_t::RETCODE_OK) {
    return Failure::failure(qos_file + ": no participant profile '" + options.participant_profile +
                            "'");
  }
  if (!options.participant_name.empty()) qos.name(options.participant_name);
  if (!options.discovery_servers.empty()) {
    const Result<std::string> list = discovery_server_list(options.discovery_servers);
    if (!list) return Failure::failure(list.error());
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    eprosima::fastdds::rtps::RemoteServerList_t servers;
    // Fast DDS's own reading: the Nth entry gets the GUID prefix of
    // `fastdds discovery -i N`, and a name is resolved here.
    if (!eprosima::fastdds::rtps::load_environment_server_info(*list, servers) || servers.empty()) {
      return Failure::failure("discovery servers '" + *list +
                              "': Fast DDS cannot read them (does every name resolve?)");
    }
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    discovery.m_DiscoveryServers = servers;
  }
  const SecurityFiles& security = options.security;
  if (security.enabled()) {
    if (auto checked = check_security_files(security); !checked) {
      return Failure::failure(checked.error());
    }
    add_security_properties(security, &qos);
  }

  std::unique_ptr<Bus> bus(new Bus());
  bus->domain_id_ = options.domain_id;
  bus->security_ = security;
  bus->participant_ = factory->create_participant(options.domain_id, qos);
  if (bus->participant_ == nullptr && security.enabled()) {
    // The plugins check everything locally before the participant exists,
    // and Fast DDS 2.9 reports most of their refusals only as an
    // "initialization error": say what they check.
    const std::string domain = std::to_string(options.domain_id);
    return Failure::failure(
        "cannot join DDS domain " + domain + " secured: the security plugins refused this " +
        "participant's material. Is " + security.identity_certificate + " issued by " +
        security.identity_ca + ", valid now, and " + security.private_key + " its key? Are " +
        security.governance + " and " + security.permissions + " signed by " +
        security.permissions_ca + ", with a rule for domain " + domain +
        " and a grant, valid now, for the certificate's subject?");
  }
  if (bus->participant_ == nullptr) {
    return Failure::failure("cannot join DDS domain " + std::to_string(options.domain_id) +
                            " with profile '" + options.participant_profile + "'");
  }
  bus->publisher_ = bus->participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  bus->subscriber_ = bus->participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (bus->publisher_ == nullptr || bus->subscriber_ == nullptr) {
    return Failure::failure("cannot create a publisher and a subscriber");
  }

  dds::TypeSupport types[] = {
      dds::TypeSupport(new RadarSitePubSubType()),
      dds::TypeSupport(new RadarPlotPubSubType()),
      dds::TypeSupport(new BiasEstimatePubSubType()),
      dds::TypeSupport(new EstimatorStatusPubSubType()),
      dds::TypeSupport(new RadarPlotBatchPubSubType()),
      dds::TypeSupport(new AdsbTargetReportPubSubType()),
      dds::TypeSupport(new v2::BiasEstimatePubSubType()),
      dds::TypeSupport(new v2::RadarSitePubSubType()),
      dds::TypeSupport(new v2::RadarPlotBatchPubSubType()),
      dds::TypeSupport(new v2::ChannelBiasEstimatePubSubType()),
  };
  for (int i = 0; i < kTopicCount; ++i) {
    const auto which = static_cast<Topic>(i);
    if (types[i].register_type(bus->participant_) != ReturnCode_t::RETCODE_OK) {
      return Failure::failure("cannot register type " + types[i].get_type_name());
    }
    bus->topics_[i] = bus->participant_->create_topic(topic_name(which), types[i].get_type_name(),
                                                      dds::TOPIC_QOS_DEFAULT);
    if (bus->topics_[i] == nullptr) {
      return Failure::failure(std::string("cannot create topic ") + topic_name(which));
    }
  }
  return bus;
}

Bus::~Bus() {
  if (participant_ == nullptr) return;
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::Topic* Bus::topic(Topic which) const { return topics_[static_cast<int>(which)]; }

std::string Bus::refused(const char* what, Topic which) const {
  return std::string("access denied: the permissions ") + security_.permissions +
         " do not allow this identity to " + what + " " + topic_name(which) + " on domain " +
         std::to_string(domain_id_);
}

Result<dds::DataWriter*> Bus::create_writer(Topic which, dds::DataWriterListener* listener,
                                            const dds::StatusMask& mask) {
  const std::string profile = writer_profile(which);
  dds::DataWriter* writer =
      publisher_->create_datawriter_with_profile(topic(which), profile, listener, mask);
  dds::DataWriterQos profile_qos;
  if (writer == nullptr && secured() &&
      publisher_->get_datawriter_qos_from_profile(profile, profile_qos) ==
          ReturnCode_t::RETCODE_OK) {
    return Result<dds::DataWriter*>::failure(refused("publish", which));
  }
  if (writer == nullptr) {
    return Result<dds::DataWriter*>::failure("cannot create a writer of " +
                                             std::string(topic_name(which)) + " with profile '" +
                                             profile + "' (is it in the QoS file?)");
  }
  return writer;
}

Result<dds::DataReader*> Bus::create_reader(Topic which, dds::DataReaderListener* listener,
                                            const dds::StatusMask& mask) {
  return reader_of_profile(which, reader_profile(which), listener, mask);
}

Result<dds::DataReader*> Bus::reader_of_profile(Topic which, const std::string& profile,
                                                dds::DataReaderListener* listener,
                                                const dds::StatusMask& mask) {
  dds::DataReader* reader =
      subscriber_->create_datareader_with_profile(topic(which), profile, listener, mask);
  dds::DataReaderQos profile_qos;
  if (reader == nullptr && secured() &&
      subscriber_->get_datareader_qos_from_profile(profile, profile_qos) ==
          ReturnCode_t::RETCODE_OK) {
    return Result<dds::DataReader*>::failure(refused("subscribe", which));
  }
  if (reader == nullptr) {
    return Result<dds::DataReader*>::failure("cannot create a reader of " +
                                             std::string(topic_name(which)) + " with profile '" +
                                             profile + "' (is it in the QoS file?)");
  }
  return reader;
}

Result<dds::DataWriter*> Bus::create_exclusive_writer(Topic which, std::uint32_t strength) {
  const std::string profile = exclusive_writer_profile(which);
  dds::DataWriterQos qos;
  if (publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    return Result<dds::DataWriter*>::failure("no writer profile '" + profile +
                                             "' in the QoS file (a hot standby needs it)");
  }
  if (qos.ownership().kind != dds::EXCLUSIVE_OWNERSHIP_QOS) {
    return Result<dds::DataWriter*>::failure("the writer profile '" + profile +
                                             "' does not set EXCLUSIVE ownership");
  }
  qos.ownership_strength().value = strength;
  dds::DataWriter* writer = publisher_->create_datawriter(topic(which), qos);
  if (writer == nullptr && secured()) {
    return Result<dds::DataWriter*>::failure(refused("publish", which));
  }
  if (writer == nullptr) {
    return Result<dds::DataWriter*>::failure("cannot create an exclusive writer of " +
                                             std::string(topic_name(which)) + " with profile '" +
                                             profile + "'");
  }
  return writer;
}

Result<dds::DataReader*> Bus::create_exclusive_reader(Topic which,
                                                      dds::DataReaderListener* listener,
                                                      const dds::StatusMask& mask) {
  return reader_of_profile(which, exclusive_reader_profile(which), listener, mask);
}

int matched_readers(dds::DataWriter* writer) {
  dds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return status.current_count;
}

int matched_writers(dds::DataReader* reader) {
  dds::SubscriptionMatchedStatus status;
  reader->get_subscription_matched_status(status);
  return status.current_count;
}

Result<bool> set_ownership_strength(dds::DataWriter* writer, std::uint32_t strength) {
  dds::DataWriterQos qos;
  if (const ReturnCode_t got = writer->get_qos(qos); got != ReturnCode_t::RETCODE_OK) {
    return Result<bool>::failure("cannot read the QoS of the writer of " +
                                 writer->get_topic()->get_name() + " (return code " +
                                 std::to_string(got()) + ")");
  }
  if (qos.ownership_strength().value == strength) return true;
  qos.ownership_strength().value = strength;
  if (const ReturnCode_t set = writer->set_qos(qos); set != ReturnCode_t::RETCODE_OK) {
    return Result<bool>::failure("the writer of " + writer->get_topic()->get_name() +
                                 " refused ownership strength " + std::to_string(strength) +
                                 " (return code " + std::to_string(set()) + ")");
  }
  return true;
}

}  // namespace radbias::bus
