// ASTERIX from files: pcap and pcapng captures (through libpcap) of UDP
// datagrams, and raw streams of concatenated data blocks; and the one call
// the tools use, read_asterix_plots (plots and ADS-B reports).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/decoder.h"
#include "radbias/asterix/plots.h"
#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias::asterix {

// What the capture reader saw of the packets, by outcome; each packet
// increments `packets` and then either `datagrams` or one reason.
struct CaptureCounters {
  std::uint64_t packets = 0;
  std::uint64_t datagrams = 0;         // UDP payloads handed to the decoder
  std::uint64_t not_ipv4 = 0;          // another ethertype / protocol family (ARP, IPv6, ...)
  std::uint64_t not_udp = 0;           // IPv4 but not UDP (IGMP, TCP, ...)
  std::uint64_t ip_fragments = 0;      // IPv4 fragments (not reassembled)
  std::uint64_t truncated_frames = 0;  // headers or lengths beyond the captured bytes
  CaptureCounters& operator+=(const CaptureCounters& other);
};

// libpcap link types handled (DLT_* values of pcap/dlt.h).
inline constexpr int kLinkEthernet = 1;     // DLT_EN10MB, 802.1Q tags included
inline constexpr int kLinkRaw = 12;         // DLT_RAW (LINKTYPE_RAW 101 reads as this)
inline constexpr int kLinkRawIpv4 = 228;    // DLT_IPV4
inline constexpr int kLinkLinuxSll = 113;   // DLT_LINUX_SLL
inline constexpr int kLinkLinuxSll2 = 276;  // DLT_LINUX_SLL2

// The UDP payload of one captured frame of link type `link_type` (IPv4
// only), or empty with the reason counted. Reads only inside `frame`.
std::optional<std::span<const std::uint8_t>> udp_payload(int link_type,
                                                         std::span<const std::uint8_t> frame,
                                                         CaptureCounters& counters);

// Calls on_datagram(payload, packet_time_utc_s) for each UDP datagram of a
// pcap or pcapng file, in file order. Fails on a file libpcap cannot open or
// an unsupported link type; a damaged packet record ends the read with what
// was read so far and says so in *truncated (if given): "damaged at byte N
// (after K whole packets): libpcap's reason", N the offset in the file
// where the last whole record ends.
using DatagramSink = std::function<void(std::span<const std::uint8_t>, double packet_time_utc_s)>;
Result<bool> read_pcap_datagrams(const std::string& path, const DatagramSink& on_datagram,
                                 CaptureCounters& counters, std::string* truncated = nullptr);

// Whether read_pcap_datagrams would read a packet of the file: libpcap opens
// it, its link type is handled, its first packet record is whole. Fails with
// the reason ("no packet in the capture", ...); reads one record only.
Result<bool> check_pcap(const std::string& path);

enum class InputFormat { kPcap, kPcapng, kRawAsterix };
const char* to_string(InputFormat format);

// The format of a file by its content: the pcap magics (a1b2c3d4, d4c3b2a1,
// a1b23c4d, 4d3cb2a1), the pcapng section header (0a0d0d0a), else raw
// ASTERIX if the first block (CAT048, CAT034, CAT021 or CAT063) parses; a failure
// says why neither.
Result<InputFormat> detect_format(const std::string& path);

// True if detect_format recognises the file (the CLI's choice between the
// plots CSV and ASTERIX).
bool looks_like_asterix(const std::string& path);

struct AsterixReadOptions {
  // The day of the times of day. pcap/pcapng: each packet's own time if
  // empty; raw streams: the file's modification time if empty.
  std::optional<double> reference_utc_s;
  // Radar networks often send every datagram twice, over redundant LANs
  // (the shared capture does: 232.1.x.x and 232.2.x.x). A plot equal to an
  // earlier one in radar, time, target, range, azimuth and altitude is
  // dropped and counted, unless this is set; so is an ADS-B report equal
  // to an earlier one in ground station, time, address and position.
  bool keep_duplicates = false;
  // The editions of the records where the data cannot tell (decoder.h).
  DecodeOptions decode;
};

// What read_asterix_plots read and made, with every counter.
struct AsterixPlots {
  InputFormat format = InputFormat::kRawAsterix;
  std::vector<Plot> plots;  // sorted by time_s (stable: file order within a time)
  std::vector<Cat034Message> service_messages;  // in file order
  std::vector<Cat063Message> sensor_status;     // CAT063, in file order
  // The CAT021 reports (adsb_from_report), sorted by time_s (stable: file
  // order within a time), without duplicates.
  std::vector<AdsbReport> adsb_reports;
  CaptureCounters capture;  // zero for a raw stream
  DecodeCounters decode;
  PlotCounters plot;
  AdsbCounters adsb;
  std::uint64_t duplicate_plots = 0;         // dropped (AsterixReadOptions::keep_duplicates)
  std::uint64_t duplicate_adsb_reports = 0;  // likewise
  // When a damaged packet record ended the read early (the packets before
  // it are kept), where and why (read_pcap_datagrams); empty otherwise.
  std::string capture_damage;
};

// Reads a pcap, pcapng or raw ASTERIX file into plots and ADS-B reports
// (without duplicates). Fails ("reason", the caller adds the path) on a
// file that cannot be read or is not ASTERIX.
Result<AsterixPlots> read_asterix_plots(const std::string& path,
                                        const AsterixReadOptions& options = {});

}  // namespace radbias::asterix
