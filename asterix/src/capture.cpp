#include "radbias/asterix/capture.h"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <memory>
#include <unordered_set>

#include "pcap_library.h"

namespace radbias::asterix {
namespace {

std::uint16_t be16(std::span<const std::uint8_t> b, std::size_t at) {
  return static_cast<std::uint16_t>(b[at] << 8 | b[at + 1]);
}

constexpr std::uint16_t kEtherTypeIpv4 = 0x0800;
constexpr std::uint16_t kEtherTypeVlan = 0x8100;
constexpr std::uint16_t kEtherTypeQinQ = 0x88A8;

std::optional<std::span<const std::uint8_t>> ipv4_udp_payload(std::span<const std::uint8_t> ip,
                                                              CaptureCounters& counters) {
  if (ip.empty()) {
    ++counters.truncated_frames;
    return std::nullopt;
  }
  if ((ip[0] >> 4) != 4) {
    ++counters.not_ipv4;
    return std::nullopt;
  }
  const std::size_t header = static_cast<std::size_t>(ip[0] & 0x0F) * 4;
  if (ip.size() < 20 || header < 20 || header > ip.size()) {
    ++counters.truncated_frames;
    return std::nullopt;
  }
  const std::size_t total = be16(ip, 2);
  // A frame may be padded beyond the IP packet (Ethernet minimum size), never shorter.
  if (total < header || total > ip.size()) {
    ++counters.truncated_frames;
    return std::nullopt;
  }
  const std::uint16_t fragment = be16(ip, 6);
  if ((fragment & 0x2000) != 0 || (fragment & 0x1FFF) != 0) {
    ++counters.ip_fragments;
    return std::nullopt;
  }
  if (ip[9] != 17) {
    ++counters.not_udp;
    return std::nullopt;
  }
  const auto udp = ip.subspan(header, total - header);
  if (udp.size() < 8) {
    ++counters.truncated_frames;
    return std::nullopt;
  }
  const std::size_t udp_length = be16(udp, 4);
  if (udp_length < 8 || udp_length > udp.size()) {
    ++counters.truncated_frames;
    return std::nullopt;
  }
  return udp.subspan(8, udp_length - 8);
}

std::optional<std::span<const std::uint8_t>> after_ethertype(std::uint16_t ethertype,
                                                             std::span<const std::uint8_t> rest,
                                                             CaptureCounters& counters) {
  if (ethertype != kEtherTypeIpv4) {
    ++counters.not_ipv4;
    return std::nullopt;
  }
  return ipv4_udp_payload(rest, counters);
}

}  // namespace

CaptureCounters& CaptureCounters::operator+=(const CaptureCounters& o) {
  packets += o.packets;
  datagrams += o.datagrams;
  not_ipv4 += o.not_ipv4;
  not_udp += o.not_udp;
  ip_fragments += o.ip_fragments;
  truncated_frames += o.truncated_frames;
  return *this;
}

std::optional<std::span<const std::uint8_t>> udp_payload(int link_type,
                                                         std::span<const std::uint8_t> frame,
                                                         CaptureCounters& counters) {
  switch (link_type) {
    case kLinkEthernet: {
      std::size_t at = 12;
      // 802.1Q / 802.1ad tags, each 4 octets before the real ethertype.
      for (;;) {
        if (frame.size() < at + 2) {
          ++counters.truncated_frames;
          return std::nullopt;
        }
        const std::uint16_t type = be16(frame, at);
        if (type != kEtherTypeVlan && type != kEtherTypeQinQ) {
          return after_ethertype(type, frame.subspan(at + 2), counters);
        }
        at += 4;
      }
    }
    case kLinkLinuxSll:
      if (frame.size() < 16) {
        ++counters.truncated_frames;
        return std::nullopt;
      }
      return after_ethertype(be16(frame, 14), frame.subspan(16), counters);
    case kLinkLinuxSll2:
      if (frame.size() < 20) {
        ++counters.truncated_frames;
        return std::nullopt;
      }
      return after_ethertype(be16(frame, 0), frame.subspan(20), counters);
    case kLinkRaw:
    case 14:  // DLT_RAW on OpenBSD
    case kLinkRawIpv4:
      return ipv4_udp_payload(frame, counters);
    default:
      ++counters.not_ipv4;
      return std::nullopt;
  }
}

namespace {

using PcapHandle = std::unique_ptr<pcap_t, decltype(&libpcap::pcap_close)>;

// A capture libpcap opens, of a link type udp_payload handles.
Result<PcapHandle> open_capture(const std::string& path) {
  std::array<char, PCAP_ERRBUF_SIZE> error{};
  PcapHandle pcap(libpcap::pcap_open_offline_with_tstamp_precision(
                      path.c_str(), PCAP_TSTAMP_PRECISION_NANO, error.data()),
                  &libpcap::pcap_close);
  if (!pcap) return Result<PcapHandle>::failure(error.data());
  const int link_type = libpcap::pcap_datalink(pcap.get());
  switch (link_type) {
    case kLinkEthernet:
    case kLinkRaw:
    case 14:
    case kLinkRawIpv4:
    case kLinkLinuxSll:
    case kLinkLinuxSll2:
      return pcap;
    default: {
      const char* name = libpcap::pcap_datalink_val_to_name(link_type);
      return Result<PcapHandle>::failure("unsupported link type " + std::to_string(link_type) +
                                         " (" + (name != nullptr ? name : "unknown") + ")");
    }
  }
}

}  // namespace

Result<bool> check_pcap(const std::string& path) {
  auto opened = open_capture(path);
  if (!opened) return Result<bool>::failure(opened.error());
  pcap_pkthdr* header = nullptr;
  const std::uint8_t* data = nullptr;
  const int status = libpcap::pcap_next_ex(opened->get(), &header, &data);
  if (status == 1) return true;
  if (status == PCAP_ERROR_BREAK) return Result<bool>::failure("no packet in the capture");
  return Result<bool>::failure(std::string("damaged at its first packet: ") +
                               libpcap::pcap_geterr(opened->get()));
}

Result<bool> read_pcap_datagrams(const std::string& path, const DatagramSink& on_datagram,
                                 CaptureCounters& counters, std::string* truncated) {
  auto opened = open_capture(path);
  if (!opened) return Result<bool>::failure(opened.error());
  PcapHandle pcap = std::move(opened.value());
  const int link_type = libpcap::pcap_datalink(pcap.get());
  // The byte offset where the last whole record ended (libpcap reads the
  // file a record at a time): where a damaged record begins.
  std::FILE* file = libpcap::pcap_file(pcap.get());
  long whole_until = file != nullptr ? std::ftell(file) : -1;
  for (;;) {
    pcap_pkthdr* header = nullptr;
    const std::uint8_t* data = nullptr;
    const int status = libpcap::pcap_next_ex(pcap.get(), &header, &data);
    if (status == PCAP_ERROR_BREAK) break;  // end of file
    if (status != 1) {
      if (truncated != nullptr) {
        *truncated = (whole_until >= 0 ? "damaged at byte " + std::to_string(whole_until)
                                       : std::string("damaged")) +
                     " (after " + std::to_string(counters.packets) +
                     " whole packets): " + libpcap::pcap_geterr(pcap.get());
      }
      break;
    }
    if (file != nullptr) whole_until = std::ftell(file);
    ++counters.packets;
    const double time_s = static_cast<double>(header->ts.tv_sec) +
                          static_cast<double>(header->ts.tv_usec) * 1e-9;  // nanoseconds: opened so
    const auto payload = udp_payload(link_type, {data, header->caplen}, counters);
    if (!payload) continue;
    ++counters.datagrams;
    on_datagram(*payload, time_s);
  }
  return true;
}

const char* to_string(InputFormat format) {
  switch (format) {
    case InputFormat::kPcap:
      return "pcap";
    case InputFormat::kPcapng:
      return "pcapng";
    case InputFormat::kRawAsterix:
      return "raw ASTERIX";
  }
  return "?";
}

namespace {

Result<std::vector<std::uint8_t>> read_prefix(const std::string& path, std::size_t max_bytes) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<std::vector<std::uint8_t>>::failure(std::strerror(errno));
  std::vector<std::uint8_t> bytes(max_bytes);
  in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(max_bytes));
  if (in.bad()) return Result<std::vector<std::uint8_t>>::failure("read error");
  bytes.resize(static_cast<std::size_t>(in.gcount()));
  return bytes;
}

}  // namespace

Result<InputFormat> detect_format(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return Result<InputFormat>::failure(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) return Result<InputFormat>::failure("is a directory");
  // A data block is at most 65535 octets; its first one decides a raw stream.
  const auto prefix = read_prefix(path, 65535);
  if (!prefix) return Result<InputFormat>::failure(prefix.error());
  const auto& b = *prefix;
  if (b.empty()) return Result<InputFormat>::failure("empty file");
  if (b.size() >= 4) {
    const std::uint32_t magic =
        static_cast<std::uint32_t>(b[0]) << 24 | b[1] << 16 | b[2] << 8 | b[3];
    if (magic == 0xA1B2C3D4 || magic == 0xD4C3B2A1 || magic == 0xA1B23C4D || magic == 0x4D3CB2A1) {
      return InputFormat::kPcap;
    }
    if (magic == 0x0A0D0D0A) return InputFormat::kPcapng;
  }
  if (starts_with_asterix_block(b)) return InputFormat::kRawAsterix;
  return Result<InputFormat>::failure(
      "not ASTERIX: neither a pcap/pcapng capture nor a stream starting with a CAT048, CAT034 or "
      "CAT021 data block");
}

bool looks_like_asterix(const std::string& path) { return detect_format(path).ok(); }

Result<AsterixPlots> read_asterix_plots(const std::string& path,
                                        const AsterixReadOptions& options) {
  const auto format = detect_format(path);
  if (!format) return Result<AsterixPlots>::failure(format.error());
  AsterixPlots result;
  result.format = *format;
  DecodedRecords records;
  if (*format == InputFormat::kRawAsterix) {
    std::ifstream in(path, std::ios::binary);
    if (!in) return Result<AsterixPlots>::failure(std::strerror(errno));
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    double reference_s = 0.0;
    if (options.reference_utc_s) {
      reference_s = *options.reference_utc_s;
    } else {
      struct stat st {};
      if (::stat(path.c_str(), &st) != 0)
        return Result<AsterixPlots>::failure(std::strerror(errno));
      reference_s =
          static_cast<double>(st.st_mtim.tv_sec) + static_cast<double>(st.st_mtim.tv_nsec) * 1e-9;
    }
    decode_blocks(bytes, reference_s, records, result.decode, options.decode);
  } else {
    std::string truncated;
    const auto read = read_pcap_datagrams(
        path,
        [&](std::span<const std::uint8_t> payload, double packet_time_s) {
          decode_blocks(payload, options.reference_utc_s.value_or(packet_time_s), records,
                        result.decode, options.decode);
        },
        result.capture, &truncated);
    if (!read) return Result<AsterixPlots>::failure(read.error());
    if (!truncated.empty() && result.capture.packets == 0) {
      return Result<AsterixPlots>::failure(truncated);
    }
    result.capture_damage = truncated;
  }
  result.plots.reserve(records.cat048.size());
  for (const Cat048Report& report : records.cat048) {
    if (auto plot = plot_from_report(report, result.plot)) result.plots.push_back(*plot);
  }
  std::stable_sort(result.plots.begin(), result.plots.end(),
                   [](const Plot& a, const Plot& b) { return a.time_s < b.time_s; });
  if (!options.keep_duplicates) {
    // Duplicates share the time: the plots seen at the current time, by
    // their other values (the altitude's NaN made one value), in a set
    // cleared when the time moves on, so that any input stays linear.
    auto key = [](const Plot& p) {
      const double altitude = std::isnan(p.measurement.altitude_m) ? 0.0 : p.measurement.altitude_m;
      const bool has_altitude = !std::isnan(p.measurement.altitude_m);
      std::string k(sizeof(std::uint16_t) + sizeof(std::uint32_t) + 3 * sizeof(double) + 1, '\0');
      char* at = k.data();
      auto put = [&at](const auto& v) {
        std::memcpy(at, &v, sizeof v);
        at += sizeof v;
      };
      put(p.radar_id);
      put(p.target_id);
      put(p.measurement.range_m);
      put(p.measurement.azimuth_rad);
      put(altitude);
      put(has_altitude);
      return k;
    };
    std::vector<Plot> unique;
    unique.reserve(result.plots.size());
    std::unordered_set<std::string> seen_at_time;
    for (const Plot& plot : result.plots) {
      if (!unique.empty() && unique.back().time_s != plot.time_s) seen_at_time.clear();
      if (seen_at_time.insert(key(plot)).second) {
        unique.push_back(plot);
      } else {
        ++result.duplicate_plots;
      }
    }
    result.plots = std::move(unique);
  }
  result.service_messages = std::move(records.cat034);
  result.sensor_status = std::move(records.cat063);

  result.adsb_reports.reserve(records.cat021.size());
  for (const Cat021Report& report : records.cat021) {
    if (auto adsb = adsb_from_report(report, result.adsb)) result.adsb_reports.push_back(*adsb);
  }
  std::stable_sort(result.adsb_reports.begin(), result.adsb_reports.end(),
                   [](const AdsbReport& a, const AdsbReport& b) { return a.time_s < b.time_s; });
  if (!options.keep_duplicates) {
    // As for plots: the reports seen at the current time, by ground station,
    // address and position (the rest of a repeated datagram repeats too).
    auto key = [](const AdsbReport& a) {
      std::string k(sizeof(std::uint16_t) + sizeof(std::uint32_t) + 2 * sizeof(double), '\0');
      char* at = k.data();
      auto put = [&at](const auto& v) {
        std::memcpy(at, &v, sizeof v);
        at += sizeof v;
      };
      put(a.source_id);
      put(a.address);
      put(a.position.latitude_rad);
      put(a.position.longitude_rad);
      return k;
    };
    std::vector<AdsbReport> unique;
    unique.reserve(result.adsb_reports.size());
    std::unordered_set<std::string> seen_at_time;
    for (const AdsbReport& report : result.adsb_reports) {
      if (!unique.empty() && unique.back().time_s != report.time_s) seen_at_time.clear();
      if (seen_at_time.insert(key(report)).second) {
        unique.push_back(report);
      } else {
        ++result.duplicate_adsb_reports;
      }
    }
    result.adsb_reports = std::move(unique);
  }
  return result;
}

}  // namespace radbias::asterix
