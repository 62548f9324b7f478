#include "radbias/asterix/udp_receiver.h"

#include <arpa/inet.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

namespace radbias::asterix {
namespace {

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

// The interface of a multicast request: none (the kernel's choice) when
// `name` is empty, else by its IPv4 address or its name (eth0).
Result<ip_mreqn> interface_request(const std::string& name) {
  ip_mreqn request{};
  if (name.empty()) return request;
  in_addr interface_address{};
  if (inet_pton(AF_INET, name.c_str(), &interface_address) == 1) {
    request.imr_address = interface_address;
    return request;
  }
  const unsigned index = if_nametoindex(name.c_str());
  if (index == 0) return Result<ip_mreqn>::failure(system_error("interface '" + name + "'"));
  request.imr_ifindex = static_cast<int>(index);
  return request;
}

}  // namespace

Result<UdpEndpoint> parse_udp_endpoint(const std::string& text) {
  using R = Result<UdpEndpoint>;
  UdpEndpoint endpoint;
  std::string rest = text;
  const auto at = rest.find('@');
  if (at != std::string::npos) {
    endpoint.interface_name = rest.substr(at + 1);
    rest = rest.substr(0, at);
    if (endpoint.interface_name.empty())
      return R::failure("'" + text + "': empty interface after @");
  }
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) return R::failure("'" + text + "': expected GROUP:PORT[@IFACE]");
  endpoint.group = rest.substr(0, colon);
  in_addr address{};
  if (inet_pton(AF_INET, endpoint.group.c_str(), &address) != 1) {
    return R::failure("'" + text + "': '" + endpoint.group + "' is not an IPv4 address");
  }
  const std::string port = rest.substr(colon + 1);
  char* end = nullptr;
  errno = 0;
  const long value = port.empty() ? 0 : std::strtol(port.c_str(), &end, 10);
  if (port.empty() || errno != 0 || *end != '\0' || value < 1 || value > 65535) {
    return R::failure("'" + text + "': port '" + port + "' is not in 1..65535");
  }
  endpoint.port = static_cast<std::uint16_t>(value);
  return endpoint;
}

UdpMulticastReceiver::UdpMulticastReceiver(int socket_fd, UdpEndpoint endpoint)
    : socket_fd_(socket_fd), endpoint_(std::move(endpoint)) {}

UdpMulticastReceiver::~UdpMulticastReceiver() {
  if (socket_fd_ >= 0) ::close(socket_fd_);
}

Result<std::unique_ptr<UdpMulticastReceiver>> UdpMulticastReceiver::open(
    const UdpEndpoint& endpoint) {
  using R = Result<std::unique_ptr<UdpMulticastReceiver>>;
  in_addr group{};
  if (inet_pton(AF_INET, endpoint.group.c_str(), &group) != 1) {
    return R::failure("'" + endpoint.group + "' is not an IPv4 address");
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return R::failure(system_error("socket"));
  // Owned from here on: the destructor closes it on every failure below.
  std::unique_ptr<UdpMulticastReceiver> receiver(new UdpMulticastReceiver(fd, endpoint));
  const int one = 1;
  if (::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) {
    return R::failure(system_error("SO_REUSEADDR"));
  }
  // A generous buffer: a radar network's bursts (a scan's reports at once)
  // must not be dropped while the caller decodes. The kernel caps it.
  const int buffer_bytes = 4 << 20;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  const bool multicast = IN_MULTICAST(ntohl(group.s_addr));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(endpoint.port);
  // Bound to the group itself, the socket gets that group's datagrams only,
  // not those of other groups on the same port.
  local.sin_addr = group;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    return R::failure(system_error("bind " + endpoint.group + ":" + std::to_string(endpoint.port)));
  }
  if (multicast) {
    auto request = interface_request(endpoint.interface_name);
    if (!request) return R::failure(request.error());
    request->imr_multiaddr = group;
    if (::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &*request, sizeof *request) != 0) {
      return R::failure(
          system_error("joining " + endpoint.group +
                       (endpoint.interface_name.empty() ? "" : " on " + endpoint.interface_name)));
    }
  }
  return receiver;
}

Result<std::optional<ReceivedDatagram>> UdpMulticastReceiver::receive(int timeout_ms) {
  using R = Result<std::optional<ReceivedDatagram>>;
  pollfd wait{socket_fd_, POLLIN, 0};
  const int ready = ::poll(&wait, 1, timeout_ms < 0 ? 0 : timeout_ms);
  if (ready < 0) {
    if (errno == EINTR) return std::optional<ReceivedDatagram>{};
    return R::failure(system_error("poll"));
  }
  if (ready == 0) return std::optional<ReceivedDatagram>{};
  ReceivedDatagram datagram;
  datagram.payload.resize(65536);
  const ssize_t n =
      ::recv(socket_fd_, datagram.payload.data(), datagram.payload.size(), MSG_DONTWAIT);
  if (n < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)
      return std::optional<ReceivedDatagram>{};
    return R::failure(system_error("recv"));
  }
  datagram.payload.resize(static_cast<std::size_t>(n));
  datagram.arrival_utc_s =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  return std::optional<ReceivedDatagram>(std::move(datagram));
}

UdpSender::UdpSender(int socket_fd, UdpEndpoint endpoint)
    : socket_fd_(socket_fd), endpoint_(std::move(endpoint)) {}

UdpSender::~UdpSender() {
  if (socket_fd_ >= 0) ::close(socket_fd_);
}

Result<std::unique_ptr<UdpSender>> UdpSender::open(const UdpEndpoint& endpoint, int multicast_ttl) {
  using R = Result<std::unique_ptr<UdpSender>>;
  in_addr to{};
  if (inet_pton(AF_INET, endpoint.group.c_str(), &to) != 1) {
    return R::failure("'" + endpoint.group + "' is not an IPv4 address");
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return R::failure(system_error("socket"));
  std::unique_ptr<UdpSender> sender(new UdpSender(fd, endpoint));
  if (IN_MULTICAST(ntohl(to.s_addr))) {
    if (!endpoint.interface_name.empty()) {
      const auto request = interface_request(endpoint.interface_name);
      if (!request) return R::failure(request.error());
      if (::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_IF, &*request, sizeof *request) != 0) {
        return R::failure(system_error("sending out of " + endpoint.interface_name));
      }
    }
    const int ttl = multicast_ttl;
    if (::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl) != 0) {
      return R::failure(system_error("IP_MULTICAST_TTL"));
    }
    const unsigned char loop = 1;
    ::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
  }
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_port = htons(endpoint.port);
  address.sin_addr = to;
  // Connected: send() needs no address, and the kernel picks the route once.
  if (::connect(fd, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    return R::failure(
        system_error("connect " + endpoint.group + ":" + std::to_string(endpoint.port)));
  }
  return sender;
}

Result<bool> UdpSender::send(std::span<const std::uint8_t> payload) {
  ssize_t n = ::send(socket_fd_, payload.data(), payload.size(), MSG_NOSIGNAL);
  // A unicast peer that was not listening answered an earlier datagram with
  // ICMP port unreachable, reported (once) on this send, which it stopped:
  // not a failure of this one, sent again.
  if (n < 0 && errno == ECONNREFUSED) {
    n = ::send(socket_fd_, payload.data(), payload.size(), MSG_NOSIGNAL);
    if (n < 0 && errno == ECONNREFUSED) return true;
  }
  if (n < 0) {
    return Result<bool>::failure(
        system_error("send to " + endpoint_.group + ":" + std::to_string(endpoint_.port)));
  }
  return true;
}

}  // namespace radbias::asterix
