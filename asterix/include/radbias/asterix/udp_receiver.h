// Live ASTERIX: UDP datagrams of IPv4 multicast groups (or unicast ports), as
// a radar network sends them. The receiver joins each GROUP:PORT of its
// endpoints (on a given interface or the system's choice; from one source
// only when the endpoint names one) and hands over one datagram at a time,
// of whichever socket has one, waiting at most a timeout so that its caller
// can stop. The sender sends datagrams to a group (out of a given interface)
// or a unicast address.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radbias/result.h"

namespace radbias::asterix {

// GROUP:PORT[@IFACE][/from=SOURCE]: an IPv4 multicast group (or a unicast
// address to bind to), a UDP port, optionally the interface to join on, by
// name ("lo", "eth0") or by its IPv4 address, and optionally the one sender
// whose datagrams are taken (source-specific multicast: the group joined
// for that source only, IP_ADD_SOURCE_MEMBERSHIP; unicast: datagrams of
// other senders dropped and counted).
struct UdpEndpoint {
  std::string group;  // dotted IPv4
  std::uint16_t port = 0;
  std::string interface_name;  // empty: the kernel's choice (the default route's)
  std::string source;          // dotted IPv4; empty: any sender
};

// Parses "239.1.48.1:8600", "239.1.48.1:8600@lo" or
// "239.1.48.1:8600@eth0/from=10.1.1.5"; failure says what is wrong.
Result<UdpEndpoint> parse_udp_endpoint(const std::string& text);

// The endpoint as parse_udp_endpoint reads it back ("239.1.48.1:8600@lo").
std::string to_string(const UdpEndpoint& endpoint);

struct ReceivedDatagram {
  std::vector<std::uint8_t> payload;
  double arrival_utc_s = 0.0;      // system clock at reception: the date of live times of day
  std::size_t endpoint_index = 0;  // which of the receiver's endpoints it came in on
};

class UdpMulticastReceiver {
 public:
  // One socket per endpoint, each bound to its group and port (SO_REUSEADDR,
  // so that several sockets, of this process or others, share a group and
  // port: the same group on two interfaces, the redundant networks) and
  // joined on its interface, for its source only where it names one; each
  // gets only the datagrams of what it joined (IP_MULTICAST_ALL off). Fails
  // with the endpoint and the system's reason; an endpoint given twice is a
  // failure (every datagram would come twice).
  static Result<std::unique_ptr<UdpMulticastReceiver>> open(
      const std::vector<UdpEndpoint>& endpoints);
  static Result<std::unique_ptr<UdpMulticastReceiver>> open(const UdpEndpoint& endpoint) {
    return open(std::vector<UdpEndpoint>{endpoint});
  }
  ~UdpMulticastReceiver();
  UdpMulticastReceiver(const UdpMulticastReceiver&) = delete;
  UdpMulticastReceiver& operator=(const UdpMulticastReceiver&) = delete;

  // The next datagram of any endpoint, or empty after `timeout_ms` without
  // one (0: do not wait). One thread polls every socket (poll(2)) and holds
  // the first datagram of each; the one that arrived first (the kernel's
  // time stamp, SO_TIMESTAMPNS) is returned, so that the datagrams of many
  // groups come out in their order of arrival however far the caller falls
  // behind (taking turns instead would let a sparse group's datagrams run
  // ahead of a busy one's). A datagram from a sender other than its
  // endpoint's source is dropped and counted (from_other_source), not
  // returned. A failure is a socket error (not a timeout, not an interrupt).
  Result<std::optional<ReceivedDatagram>> receive(int timeout_ms);

  const std::vector<UdpEndpoint>& endpoints() const { return endpoints_; }
  const UdpEndpoint& endpoint() const { return endpoints_.front(); }
  // Of endpoint i (in the order given): datagrams returned, and datagrams
  // dropped because another sender than its source sent them. Safe to read
  // from another thread than the one receiving.
  std::uint64_t received(std::size_t i) const { return received_[i].load(); }
  std::uint64_t from_other_source(std::size_t i) const { return from_other_source_[i].load(); }

 private:
  explicit UdpMulticastReceiver(std::vector<UdpEndpoint> endpoints);
  std::vector<UdpEndpoint> endpoints_;
  std::vector<int> socket_fds_;
  std::vector<std::uint32_t> sources_;  // network order, 0: any
  Result<bool> read_head(std::size_t i);
  std::vector<ReceivedDatagram> heads_;  // per socket, its next datagram where held_
  std::vector<bool> held_;
  std::vector<std::atomic<std::uint64_t>> received_;
  std::vector<std::atomic<std::uint64_t>> from_other_source_;
};

// Sends datagrams to ADDRESS:PORT: an IPv4 multicast group (out of the
// interface of @IFACE, by name or address, else the kernel's choice; TTL 1
// unless set, looped back to the sending host's own receivers) or a unicast
// address. An endpoint with a source (/from=) is refused: it applies to
// receiving only.
class UdpSender {
 public:
  // Fails with the system's reason (an unknown interface, no socket).
  static Result<std::unique_ptr<UdpSender>> open(const UdpEndpoint& endpoint,
                                                 int multicast_ttl = 1);
  ~UdpSender();
  UdpSender(const UdpSender&) = delete;
  UdpSender& operator=(const UdpSender&) = delete;

  // One datagram (at most 65507 octets); a failure is the system's reason.
  Result<bool> send(std::span<const std::uint8_t> payload);

  const UdpEndpoint& endpoint() const { return endpoint_; }

 private:
  UdpSender(int socket_fd, UdpEndpoint endpoint);
  int socket_fd_ = -1;
  UdpEndpoint endpoint_;
};

}  // namespace radbias::asterix
