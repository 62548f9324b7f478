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
    ip_mreqn request{};
    request.imr_multiaddr = group;
    if (!endpoint.interface_name.empty()) {
      in_addr interface_address{};
      if (inet_pton(AF_INET, endpoint.interface_name.c_str(), &interface_address) == 1) {
        request.imr_address = interface_address;
      } else {
        const unsigned index = if_nametoindex(endpoint.interface_name.c_str());
        if (index == 0)
          return R::failure(system_error("interface '" + endpoint.interface_name + "'"));
        request.imr_ifindex = static_cast<int>(index);
      }
    }
    if (::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &request, sizeof request) != 0) {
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

}  // namespace radbias::asterix
