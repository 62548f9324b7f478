// Live ASTERIX: UDP datagrams of an IPv4 multicast group, as a radar
// network sends them. The receiver joins GROUP:PORT (on a given interface or
// the system's choice) and hands over one datagram at a time, waiting at
// most a timeout so that its caller can stop. The sender sends datagrams to
// a group (out of a given interface) or a unicast address.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "radbias/result.h"

namespace radbias::asterix {

// GROUP:PORT[@IFACE]: an IPv4 multicast group (or a unicast address to bind
// to), a UDP port, and optionally the interface to join on, by name ("lo",
// "eth0") or by its IPv4 address.
struct UdpEndpoint {
  std::string group;  // dotted IPv4
  std::uint16_t port = 0;
  std::string interface_name;  // empty: the kernel's choice (the default route's)
};

// Parses "239.1.48.1:8600" or "239.1.48.1:8600@lo"; failure says what is wrong.
Result<UdpEndpoint> parse_udp_endpoint(const std::string& text);

struct ReceivedDatagram {
  std::vector<std::uint8_t> payload;
  double arrival_utc_s = 0.0;  // system clock at reception: the date of live times of day
};

class UdpMulticastReceiver {
 public:
  // Binds the port (SO_REUSEADDR, so several receivers can share a group)
  // and joins the group. Fails with the system's reason.
  static Result<std::unique_ptr<UdpMulticastReceiver>> open(const UdpEndpoint& endpoint);
  ~UdpMulticastReceiver();
  UdpMulticastReceiver(const UdpMulticastReceiver&) = delete;
  UdpMulticastReceiver& operator=(const UdpMulticastReceiver&) = delete;

  // The next datagram, or empty after `timeout_ms` without one (0: do not
  // wait). A failure is a socket error (not a timeout, not an interrupt).
  Result<std::optional<ReceivedDatagram>> receive(int timeout_ms);

  const UdpEndpoint& endpoint() const { return endpoint_; }

 private:
  UdpMulticastReceiver(int socket_fd, UdpEndpoint endpoint);
  int socket_fd_ = -1;
  UdpEndpoint endpoint_;
};

// Sends datagrams to ADDRESS:PORT: an IPv4 multicast group (out of the
// interface of @IFACE, by name or address, else the kernel's choice; TTL 1
// unless set, looped back to the sending host's own receivers) or a unicast
// address.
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
