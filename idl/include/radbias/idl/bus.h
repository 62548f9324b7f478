// The DDS entities every radbias program shares: a DomainParticipant joined
// with the QoS profiles of deploy/radbias-qos.xml and the four topics of
// interfaces.md section 1. Readers and writers are created from the
// profiles, so the QoS lives in one place, the XML file. radbias/plot_batches
// (the plots of radbias/plots, many to a sample), radbias/adsb (ADS-B
// reports, keyed by aircraft address), radbias/v2/biases (the biases with
// the radars' time offsets) and the channels' topics (radbias/v2/sites,
// radbias/v2/plot_batches, radbias/v2/channel_biases: interfaces.md section
// 6) extend the contract's four.
#pragma once

#include <algorithm>
#include <cstdint>
#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "radbias/result.h"

namespace radbias::bus {

enum class Topic {
  kSites,
  kPlots,
  kBiases,
  kStatus,
  kPlotBatches,
  kAdsb,
  kBiasesV2,
  kSitesV2,
  kPlotBatchesV2,
  kChannelBiases,
};
inline constexpr int kTopicCount = 10;

// "radbias/sites", "radbias/plots", "radbias/biases", "radbias/status",
// "radbias/plot_batches", "radbias/adsb", "radbias/v2/biases",
// "radbias/v2/sites", "radbias/v2/plot_batches", "radbias/v2/channel_biases".
const char* topic_name(Topic topic);
// The profile names of deploy/radbias-qos.xml: radbias_<topic>_writer and
// radbias_<topic>_reader, the topic's name after radbias/ with '/' as '_'
// (radbias_v2_biases_writer).
std::string writer_profile(Topic topic);
std::string reader_profile(Topic topic);
// The profiles of a hot standby's topics, EXCLUSIVE ownership:
// radbias_<topic>_exclusive_writer and radbias_<topic>_exclusive_reader
// (radbias/biases, radbias/v2/biases and radbias/v2/channel_biases have them).
std::string exclusive_writer_profile(Topic topic);
std::string exclusive_reader_profile(Topic topic);

// The files of DDS Security (builtin PKI-DH authentication, Access-Permissions
// access control, AES-GCM-GMAC crypto; deploy/security/README.md). All six or
// none: with none the participant is unsecured and cannot talk to a secured
// domain, whose governance refuses unauthenticated participants.
struct SecurityFiles {
  std::string identity_ca;           // PEM certificate of the CA of every identity
  std::string identity_certificate;  // this participant's certificate, issued by it
  std::string private_key;           // the certificate's PEM private key
  std::string permissions_ca;        // PEM certificate of the CA that signs the documents
  std::string governance;            // the domain's governance, S/MIME-signed
  std::string permissions;           // this identity's permissions, S/MIME-signed
  bool enabled() const;              // any of them set
};

// The files of `identity` in a directory written by
// deploy/security/make-credentials.sh: DIR/identity-ca.pem,
// DIR/IDENTITY/cert.pem, DIR/IDENTITY/key.pem, DIR/permissions-ca.pem,
// DIR/governance.p7s, DIR/IDENTITY/permissions.p7s.
SecurityFiles security_files_in(const std::string& dir, const std::string& identity);

// Unless none is set: every file set, and each a readable regular file. The
// message names the first one that is not.
Result<bool> check_security_files(const SecurityFiles& files);

// The highest DDS domain id: Fast DDS's port mapping (7400 + 250 * domain
// + ...) leaves the 16-bit port range beyond it.
inline constexpr int kMaxDomainId = 232;

struct BusOptions {
  int domain_id = 0;  // 0..kMaxDomainId
  // The profiles file. Empty: $RADBIAS_QOS_FILE if set, else the nearest
  // share/radbias/radbias-qos.xml at or above the running executable's
  // directory: <prefix>/share/radbias for an installed program, and
  // <build>/share/radbias (a link the build makes to the source tree's
  // deploy/radbias-qos.xml) for a program of a build tree. No path is
  // compiled in.
  std::string qos_file;
  // radbias_participant: the default transports (shared memory on one host,
  // UDPv4 between hosts). radbias_participant_loopback: UDPv4 on 127.0.0.1
  // only, for tests and a single machine.
  std::string participant_profile = "radbias_participant";
  std::string participant_name;  // shown by DDS tools; empty keeps the profile's
  SecurityFiles security;        // none set: unsecured
  // Fast DDS discovery servers, "ADDRESS:PORT" each, for networks without
  // multicast: the participant is then a discovery CLIENT of them instead of
  // discovering by multicast. The Nth entry is the server started with
  // `fastdds discovery -i N` (Fast DDS's own convention, as in its
  // ROS_DISCOVERY_SERVER variable); an empty entry skips an id. Empty: the
  // profile's discovery. deploy/discovery/README.md.
  std::vector<std::string> discovery_servers;
};

// The discovery-server list as Fast DDS takes it, or why an entry is not
// ADDRESS:PORT (an IPv4 address or a host name, a port 1..65535).
Result<std::string> discovery_server_list(const std::vector<std::string>& servers);

// The profiles file BusOptions would load. When none is found above the
// executable: <executable's directory>/../share/radbias/radbias-qos.xml,
// where an installed program expects it (the error then names it).
std::string qos_file_of(const BusOptions& options);

// The directory of the running executable (/proc/self/exe); empty when it
// cannot be read.
std::filesystem::path executable_directory();

// share/radbias/NAME (a file or a directory) in the nearest directory above
// the executable's that has one: <prefix>/share/radbias installed,
// <build>/share/radbias in a build tree. None found: <executable's
// directory>/../share/radbias/NAME, where an installed program expects it.
// How qos_file_of finds the profiles and the service its live view's files.
std::filesystem::path share_path(const std::filesystem::path& name);

class Bus {
 public:
  // Loads the profiles (once per process and file) and joins the domain.
  // Fails with a message naming the file or the profile.
  static Result<std::unique_ptr<Bus>> join(const BusOptions& options);
  ~Bus();
  Bus(const Bus&) = delete;
  Bus& operator=(const Bus&) = delete;

  // A writer (reader) of the topic with its profile. The listener, if any,
  // gets only the statuses of `mask`; it must outlive the entity.
  Result<eprosima::fastdds::dds::DataWriter*> create_writer(
      Topic which, eprosima::fastdds::dds::DataWriterListener* listener = nullptr,
      const eprosima::fastdds::dds::StatusMask& mask = eprosima::fastdds::dds::StatusMask::none());
  Result<eprosima::fastdds::dds::DataReader*> create_reader(
      Topic which, eprosima::fastdds::dds::DataReaderListener* listener = nullptr,
      const eprosima::fastdds::dds::StatusMask& mask =
          eprosima::fastdds::dds::StatusMask::data_available());
  // A writer with the topic's exclusive profile at ownership `strength`: of
  // the live writers of an instance, its readers take the strongest's samples
  // only. And a reader that follows the strongest live writer.
  Result<eprosima::fastdds::dds::DataWriter*> create_exclusive_writer(Topic which,
                                                                      std::uint32_t strength);
  Result<eprosima::fastdds::dds::DataReader*> create_exclusive_reader(
      Topic which, eprosima::fastdds::dds::DataReaderListener* listener = nullptr,
      const eprosima::fastdds::dds::StatusMask& mask =
          eprosima::fastdds::dds::StatusMask::data_available());

  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  int domain_id() const { return domain_id_; }
  bool secured() const { return !security_.permissions.empty(); }

 private:
  Bus() = default;
  eprosima::fastdds::dds::Topic* topic(Topic which) const;
  Result<eprosima::fastdds::dds::DataReader*> reader_of_profile(
      Topic which, const std::string& profile, eprosima::fastdds::dds::DataReaderListener* listener,
      const eprosima::fastdds::dds::StatusMask& mask);
  // Why an entity of a profile that exists was not created.
  std::string refused(const char* what, Topic which) const;

  int domain_id_ = 0;
  SecurityFiles security_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  eprosima::fastdds::dds::Topic* topics_[kTopicCount] = {};
};

// Takes every available sample of `reader` and hands each valid one to
// sink(T&&) in the order its writer wrote it. Fast DDS takes a keyed topic
// instance by instance (all of radar 1's queued plots, then radar 2's), which
// would scramble the time order of one writer's interleaved radars; this puts
// each writer's samples back in its sequence order and interleaves writers by
// their source timestamps. Returns the number handed over.
template <typename T, typename Sink>
int take_in_writer_order(eprosima::fastdds::dds::DataReader* reader, Sink&& sink) {
  struct Taken {
    T sample;
    eprosima::fastrtps::rtps::GUID_t writer;
    eprosima::fastrtps::rtps::SequenceNumber_t sequence;
    std::int64_t order_ns = 0;  // see below
  };
  std::vector<Taken> taken;
  T sample;
  eprosima::fastdds::dds::SampleInfo info;
  while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;  // a disposed instance carries no sample
    taken.push_back({std::move(sample), info.sample_identity.writer_guid(),
                     info.sample_identity.sequence_number(), info.source_timestamp.to_ns()});
  }
  std::sort(taken.begin(), taken.end(), [](const Taken& a, const Taken& b) {
    return a.writer != b.writer ? a.writer < b.writer : a.sequence < b.sequence;
  });
  // A running maximum of the source timestamp along each writer's sequence:
  // a key that never decreases within a writer, even if its clock steps back.
  for (std::size_t i = 1; i < taken.size(); ++i) {
    if (taken[i].writer == taken[i - 1].writer) {
      taken[i].order_ns = std::max(taken[i].order_ns, taken[i - 1].order_ns);
    }
  }
  std::stable_sort(taken.begin(), taken.end(),
                   [](const Taken& a, const Taken& b) { return a.order_ns < b.order_ns; });
  for (Taken& t : taken) {
    // A sink that takes the writer too learns who sent each sample.
    if constexpr (std::is_invocable_v<Sink, T&&, const eprosima::fastrtps::rtps::GUID_t&>) {
      sink(std::move(t.sample), t.writer);
    } else {
      sink(std::move(t.sample));
    }
  }
  return static_cast<int>(taken.size());
}

// Current matched count of a writer's subscriptions (a reader's publications).
int matched_readers(eprosima::fastdds::dds::DataWriter* writer);
int matched_writers(eprosima::fastdds::dds::DataReader* reader);

// Changes an exclusive writer's ownership strength at run time (a hot
// standby that has become VALID). The strength is changeable QoS: Fast DDS
// announces the writer again with it, and every matched reader arbitrates
// the writer's later samples by the new strength (Cyclone DDS's readers
// too). Fails, naming the return code, when the writer refuses it.
Result<bool> set_ownership_strength(eprosima::fastdds::dds::DataWriter* writer,
                                    std::uint32_t strength);

}  // namespace radbias::bus
