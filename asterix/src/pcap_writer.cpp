#include "radbias/asterix/pcap_writer.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "pcap_library.h"
#include "radbias/asterix/adsb_reports.h"
#include "radbias/asterix/encoder.h"
#include "radbias/asterix/plots.h"
#include "radbias/asterix/time_of_day.h"

namespace radbias::asterix {

struct PcapWriter::Handles {
  pcap_t* pcap = nullptr;
  pcap_dumper_t* dumper = nullptr;
  std::uint16_t ip_id = 0;
};

namespace {

constexpr std::size_t kMaxUdpPayload = 65507;

void put16(std::vector<std::uint8_t>& f, std::size_t at, std::uint32_t v) {
  f[at] = static_cast<std::uint8_t>(v >> 8);
  f[at + 1] = static_cast<std::uint8_t>(v);
}

std::uint16_t ipv4_checksum(const std::uint8_t* header, std::size_t n) {
  std::uint32_t sum = 0;
  for (std::size_t i = 0; i + 1 < n; i += 2)
    sum += static_cast<std::uint32_t>(header[i] << 8 | header[i + 1]);
  while (sum >> 16) sum = (sum & 0xFFFF) + (sum >> 16);
  return static_cast<std::uint16_t>(~sum);
}

}  // namespace

PcapWriter::PcapWriter(std::unique_ptr<Handles> handles) : handles_(std::move(handles)) {}

PcapWriter::~PcapWriter() { close(); }

Result<std::unique_ptr<PcapWriter>> PcapWriter::open(const std::string& path) {
  using R = Result<std::unique_ptr<PcapWriter>>;
  auto handles = std::make_unique<Handles>();
  handles->pcap =
      libpcap::pcap_open_dead_with_tstamp_precision(DLT_EN10MB, 65535, PCAP_TSTAMP_PRECISION_MICRO);
  if (handles->pcap == nullptr) return R::failure("pcap_open_dead failed");
  handles->dumper = libpcap::pcap_dump_open(handles->pcap, path.c_str());
  if (handles->dumper == nullptr) {
    std::string message = libpcap::pcap_geterr(handles->pcap);
    libpcap::pcap_close(handles->pcap);
    return R::failure(message);
  }
  return std::unique_ptr<PcapWriter>(new PcapWriter(std::move(handles)));
}

Result<bool> PcapWriter::write_datagram(std::span<const std::uint8_t> payload, double time_utc_s,
                                        const UdpFlow& flow) {
  if (!handles_ || handles_->dumper == nullptr) return Result<bool>::failure("pcap writer closed");
  if (payload.size() > kMaxUdpPayload) return Result<bool>::failure("datagram above 65507 octets");
  if (!std::isfinite(time_utc_s) || time_utc_s < 0.0 || time_utc_s > 4e9) {
    return Result<bool>::failure("packet time outside the pcap range");
  }
  const std::size_t ip_length = 20 + 8 + payload.size();
  std::vector<std::uint8_t> f(14 + ip_length, 0);
  // Ethernet: the group's multicast MAC (01:00:5e + low 23 bits), a local source.
  const auto& g = flow.group_ip;
  const std::uint8_t dst[6] = {0x01, 0x00, 0x5E, static_cast<std::uint8_t>(g[1] & 0x7F),
                               g[2], g[3]};
  const std::uint8_t src[6] = {
      0x02, 0x00, flow.source_ip[0], flow.source_ip[1], flow.source_ip[2], flow.source_ip[3]};
  std::copy(dst, dst + 6, f.begin());
  std::copy(src, src + 6, f.begin() + 6);
  put16(f, 12, 0x0800);
  // IPv4, no options, don't fragment, TTL 16, UDP.
  std::uint8_t* ip = f.data() + 14;
  ip[0] = 0x45;
  put16(f, 14 + 2, static_cast<std::uint32_t>(ip_length));
  put16(f, 14 + 4, handles_->ip_id++);
  put16(f, 14 + 6, 0x4000);
  ip[8] = 16;
  ip[9] = 17;
  std::copy(flow.source_ip.begin(), flow.source_ip.end(), ip + 12);
  std::copy(g.begin(), g.end(), ip + 16);
  put16(f, 14 + 10, ipv4_checksum(ip, 20));
  // UDP, checksum 0 (none, allowed over IPv4).
  put16(f, 34, flow.source_port);
  put16(f, 36, flow.group_port);
  put16(f, 38, static_cast<std::uint32_t>(8 + payload.size()));
  std::copy(payload.begin(), payload.end(), f.begin() + 42);

  pcap_pkthdr header{};
  const double seconds = std::floor(time_utc_s);
  header.ts.tv_sec = static_cast<time_t>(seconds);
  header.ts.tv_usec =
      static_cast<suseconds_t>(std::min(999999.0, std::round((time_utc_s - seconds) * 1e6)));
  header.caplen = static_cast<bpf_u_int32>(f.size());
  header.len = header.caplen;
  libpcap::pcap_dump(reinterpret_cast<u_char*>(handles_->dumper), &header, f.data());
  return true;
}

Result<bool> PcapWriter::close() {
  if (!handles_) return true;
  bool ok = true;
  if (handles_->dumper != nullptr) {
    ok = libpcap::pcap_dump_flush(handles_->dumper) == 0;
    libpcap::pcap_dump_close(handles_->dumper);
  }
  if (handles_->pcap != nullptr) libpcap::pcap_close(handles_->pcap);
  handles_.reset();
  return ok ? Result<bool>(true) : Result<bool>::failure("write error");
}

Result<bool> write_plots_pcap(const std::string& path, const std::vector<Plot>& plots,
                              const std::vector<Cat034Message>& service_messages,
                              const PlotPcapOptions& options) {
  return write_asterix_pcap(path, plots, service_messages, {}, options);
}

Result<bool> write_asterix_pcap(const std::string& path, const std::vector<Plot>& plots,
                                const std::vector<Cat034Message>& service_messages,
                                const std::vector<AdsbReport>& adsb_reports,
                                const PlotPcapOptions& options) {
  auto writer = PcapWriter::open(path);
  if (!writer) return Result<bool>::failure(writer.error());
  // Datagrams are built first, then written in time order.
  struct Datagram {
    double time_s;
    std::vector<std::uint8_t> payload;
    const UdpFlow* flow;
  };
  std::vector<Datagram> datagrams;
  // Per source (a radar, a ground station), an open group of records since
  // its first report's time; `sources` hold the records of one category.
  struct Open {
    double first_s = 0, last_s = 0;
    std::vector<std::vector<std::uint8_t>> records;
    std::size_t octets = 0;
  };
  struct Sources {
    std::uint8_t category;
    const UdpFlow* flow;
    std::vector<std::pair<std::uint16_t, Open>> open;
  };
  auto flush = [&](const Sources& sources, Open& o) {
    if (o.records.empty()) return;
    Datagram d{o.last_s, {}, sources.flow};
    append_data_blocks(sources.category, o.records, d.payload, options.max_datagram_octets);
    datagrams.push_back(std::move(d));
    o = Open{};
  };
  auto add = [&](Sources& sources, std::uint16_t source, double time_s,
                 std::vector<std::uint8_t> record) {
    auto it = std::find_if(sources.open.begin(), sources.open.end(),
                           [&](const auto& e) { return e.first == source; });
    if (it == sources.open.end()) {
      sources.open.emplace_back(source, Open{});
      it = sources.open.end() - 1;
    }
    Open& o = it->second;
    if (!o.records.empty() && (time_s - o.first_s > options.datagram_span_s ||
                               o.octets + record.size() + 3 > options.max_datagram_octets)) {
      flush(sources, o);
    }
    if (o.records.empty()) o.first_s = time_s;
    o.last_s = time_s;
    o.octets += record.size();
    o.records.push_back(std::move(record));
  };
  auto in_time_order = [](const auto& items) {
    std::vector<const std::remove_reference_t<decltype(items[0])>*> order;
    order.reserve(items.size());
    for (const auto& item : items) order.push_back(&item);
    std::stable_sort(order.begin(), order.end(),
                     [](const auto* a, const auto* b) { return a->time_s < b->time_s; });
    return order;
  };

  Sources radars{48, &options.flow, {}};
  for (const Plot* p : in_time_order(plots)) {
    add(radars, p->radar_id, p->time_s, encode_cat048_record(report_from_plot(*p)));
  }
  for (auto& [id, o] : radars.open) flush(radars, o);
  Sources stations{21, &options.adsb_flow, {}};
  for (const AdsbReport* a : in_time_order(adsb_reports)) {
    add(stations, a->source_id, a->time_s, encode_cat021_record(report_from_adsb(*a)));
  }
  for (auto& [id, o] : stations.open) flush(stations, o);
  for (const Cat034Message& m : service_messages) {
    Cat034Message copy = m;
    if (!copy.time_of_day_s && std::isfinite(m.time_utc_s))
      copy.time_of_day_s = time_of_day_from_utc(m.time_utc_s);
    const std::vector<std::vector<std::uint8_t>> records{encode_cat034_record(copy)};
    Datagram d{m.time_utc_s, {}, &options.flow};
    append_data_blocks(34, records, d.payload);
    datagrams.push_back(std::move(d));
  }
  std::stable_sort(datagrams.begin(), datagrams.end(),
                   [](const Datagram& a, const Datagram& b) { return a.time_s < b.time_s; });
  for (const Datagram& d : datagrams) {
    const auto written = (*writer)->write_datagram(d.payload, d.time_s, *d.flow);
    if (!written) return Result<bool>::failure(path + ": " + written.error());
  }
  const auto closed = (*writer)->close();
  if (!closed) return Result<bool>::failure(path + ": " + closed.error());
  return true;
}

}  // namespace radbias::asterix
