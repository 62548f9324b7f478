// Writing ASTERIX datagrams as a pcap capture (libpcap, Ethernet/IPv4/UDP
// frames to a multicast group), as a radar network's recording would look;
// what radbias decode and read_asterix_plots read back.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/asterix/records.h"
#include "radbias/measurement.h"
#include "radbias/result.h"

namespace radbias::asterix {

// The addresses of the frames written.
struct UdpFlow {
  std::array<std::uint8_t, 4> source_ip{10, 0, 0, 1};
  std::array<std::uint8_t, 4> group_ip{239, 1, 48, 1};  // IPv4 multicast destination
  std::uint16_t source_port = 8600;
  std::uint16_t group_port = 8600;
};

class PcapWriter {
 public:
  // Creates (truncates) `path` as a microsecond pcap of Ethernet frames.
  static Result<std::unique_ptr<PcapWriter>> open(const std::string& path);
  ~PcapWriter();
  PcapWriter(const PcapWriter&) = delete;
  PcapWriter& operator=(const PcapWriter&) = delete;

  // One frame carrying `payload` (at most 65507 octets) stamped `time_utc_s`.
  Result<bool> write_datagram(std::span<const std::uint8_t> payload, double time_utc_s,
                              const UdpFlow& flow = {});
  // Flushes and closes; the destructor does it too, without a report.
  Result<bool> close();

 private:
  struct Handles;
  explicit PcapWriter(std::unique_ptr<Handles> handles);
  std::unique_ptr<Handles> handles_;
};

struct PlotPcapOptions {
  UdpFlow flow;
  // CAT021 goes to a group of its own, as ADS-B ground stations send it.
  UdpFlow adsb_flow{{10, 0, 0, 2}, {239, 1, 21, 1}, 8600, 8600};
  // Consecutive plots (in time order) of one radar (ADS-B reports of one
  // ground station) at most this far apart share a datagram (one data
  // block); each datagram leaves at its last report's time.
  double datagram_span_s = 0.05;
  std::size_t max_datagram_octets = 1400;
};

// Writes plots (any order; written in time order, stable) as CAT048 reports
// (report_from_plot) and `service_messages` (e.g. north_marker(), with
// time_utc_s set) as CAT034, each in its own datagrams, merged by time.
Result<bool> write_plots_pcap(const std::string& path, const std::vector<Plot>& plots,
                              const std::vector<Cat034Message>& service_messages = {},
                              const PlotPcapOptions& options = {});

// The same, with ADS-B reports (any order) as CAT021 (report_from_adsb),
// grouped per ground station (source_id = SAC << 8 | SIC) as plots are per
// radar, on options.adsb_flow; all datagrams merged by time.
Result<bool> write_asterix_pcap(const std::string& path, const std::vector<Plot>& plots,
                                const std::vector<Cat034Message>& service_messages,
                                const std::vector<AdsbReport>& adsb_reports,
                                const PlotPcapOptions& options = {});

}  // namespace radbias::asterix
