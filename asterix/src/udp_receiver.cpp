#include "radbias/asterix/udp_receiver.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <utility>

namespace radbias::asterix {
namespace {

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

constexpr double kNoArrival = -1.0;  // a datagram without the kernel's time stamp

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

// The IPv4 address of an interface given by address or name (empty: any),
// as IP_ADD_SOURCE_MEMBERSHIP names the interface.
Result<in_addr> interface_address(const std::string& name) {
  in_addr address{};
  address.s_addr = htonl(INADDR_ANY);
  if (name.empty() || inet_pton(AF_INET, name.c_str(), &address) == 1) return address;
  ifaddrs* interfaces = nullptr;
  if (::getifaddrs(&interfaces) != 0) return Result<in_addr>::failure(system_error("getifaddrs"));
  bool found = false;
  bool named = false;
  for (const ifaddrs* i = interfaces; i != nullptr; i = i->ifa_next) {
    if (i->ifa_name == nullptr || name != i->ifa_name) continue;
    named = true;
    if (i->ifa_addr == nullptr || i->ifa_addr->sa_family != AF_INET) continue;
    address = reinterpret_cast<const sockaddr_in*>(i->ifa_addr)->sin_addr;
    found = true;
    break;
  }
  ::freeifaddrs(interfaces);
  if (!found) {
    return Result<in_addr>::failure("interface '" + name +
                                    "': " + (named ? "has no IPv4 address" : "No such device"));
  }
  return address;
}

bool same(const UdpEndpoint& a, const UdpEndpoint& b) {
  return a.group == b.group && a.port == b.port && a.interface_name == b.interface_name &&
         a.source == b.source;
}

}  // namespace

Result<UdpEndpoint> parse_udp_endpoint(const std::string& text) {
  using R = Result<UdpEndpoint>;
  UdpEndpoint endpoint;
  std::string rest = text;
  const auto slash = rest.find('/');
  if (slash != std::string::npos) {
    const std::string filter = rest.substr(slash + 1);
    rest = rest.substr(0, slash);
    if (filter.rfind("from=", 0) != 0) {
      return R::failure("'" + text + "': expected /from=SOURCE after the endpoint (got '/" +
                        filter + "')");
    }
    endpoint.source = filter.substr(5);
    in_addr source{};
    if (inet_pton(AF_INET, endpoint.source.c_str(), &source) != 1) {
      return R::failure("'" + text + "': source '" + endpoint.source + "' is not an IPv4 address");
    }
  }
  const auto at = rest.find('@');
  if (at != std::string::npos) {
    endpoint.interface_name = rest.substr(at + 1);
    rest = rest.substr(0, at);
    if (endpoint.interface_name.empty())
      return R::failure("'" + text + "': empty interface after @");
  }
  const auto colon = rest.rfind(':');
  if (colon == std::string::npos) {
    return R::failure("'" + text + "': expected GROUP:PORT[@IFACE][/from=SOURCE]");
  }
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

std::string to_string(const UdpEndpoint& endpoint) {
  std::string text = endpoint.group + ":" + std::to_string(endpoint.port);
  if (!endpoint.interface_name.empty()) text += "@" + endpoint.interface_name;
  if (!endpoint.source.empty()) text += "/from=" + endpoint.source;
  return text;
}

UdpMulticastReceiver::UdpMulticastReceiver(std::vector<UdpEndpoint> endpoints)
    : endpoints_(std::move(endpoints)),
      heads_(endpoints_.size()),
      held_(endpoints_.size(), false),
      received_(endpoints_.size()),
      from_other_source_(endpoints_.size()) {}

UdpMulticastReceiver::~UdpMulticastReceiver() {
  for (const int fd : socket_fds_) ::close(fd);
}

namespace {

// One endpoint's socket, bound and joined; the descriptor is closed on failure.
Result<int> open_socket(const UdpEndpoint& endpoint) {
  using R = Result<int>;
  in_addr group{};
  if (inet_pton(AF_INET, endpoint.group.c_str(), &group) != 1) {
    return R::failure("'" + endpoint.group + "' is not an IPv4 address");
  }
  in_addr source{};
  if (!endpoint.source.empty() && inet_pton(AF_INET, endpoint.source.c_str(), &source) != 1) {
    return R::failure("source '" + endpoint.source + "' is not an IPv4 address");
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return R::failure(system_error("socket"));
  const auto failed = [fd](const std::string& message) {
    ::close(fd);
    return R::failure(message);
  };
  const int one = 1;
  if (::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) {
    return failed(system_error("SO_REUSEADDR"));
  }
  // A generous buffer: a radar network's bursts (a scan's reports at once)
  // must not be dropped while the caller decodes. The kernel caps it.
  const int buffer_bytes = 4 << 20;
  ::setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  // Each datagram stamped by the kernel on arrival: the receiver merges its
  // sockets by these, and dates the datagram with it.
  if (::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMPNS, &one, sizeof one) != 0) {
    return failed(system_error("SO_TIMESTAMPNS"));
  }
  const bool multicast = IN_MULTICAST(ntohl(group.s_addr));
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_port = htons(endpoint.port);
  // Bound to the group itself, the socket gets that group's datagrams only,
  // not those of other groups on the same port.
  local.sin_addr = group;
  if (::bind(fd, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    return failed(system_error("bind " + endpoint.group + ":" + std::to_string(endpoint.port)));
  }
  if (!multicast) return fd;
  // Only the memberships of this socket reach it, not every group the host
  // joined (Linux's default): a socket joined on eth0 does not see the
  // same group's datagrams of eth1, nor a source-filtered socket those of
  // another process's unfiltered membership.
  const int zero = 0;
  if (::setsockopt(fd, IPPROTO_IP, IP_MULTICAST_ALL, &zero, sizeof zero) != 0) {
    return failed(system_error("IP_MULTICAST_ALL"));
  }
  const std::string joining =
      "joining " + endpoint.group + (endpoint.source.empty() ? "" : " from " + endpoint.source) +
      (endpoint.interface_name.empty() ? "" : " on " + endpoint.interface_name);
  if (endpoint.source.empty()) {
    auto request = interface_request(endpoint.interface_name);
    if (!request) return failed(request.error());
    request->imr_multiaddr = group;
    if (::setsockopt(fd, IPPROTO_IP, IP_ADD_MEMBERSHIP, &*request, sizeof *request) != 0) {
      return failed(system_error(joining));
    }
    return fd;
  }
  const auto interface = interface_address(endpoint.interface_name);
  if (!interface) return failed(interface.error());
  ip_mreq_source request{};
  request.imr_multiaddr = group;
  request.imr_interface = *interface;
  request.imr_sourceaddr = source;
  if (::setsockopt(fd, IPPROTO_IP, IP_ADD_SOURCE_MEMBERSHIP, &request, sizeof request) != 0) {
    return failed(system_error(joining));
  }
  return fd;
}

}  // namespace

Result<std::unique_ptr<UdpMulticastReceiver>> UdpMulticastReceiver::open(
    const std::vector<UdpEndpoint>& endpoints) {
  using R = Result<std::unique_ptr<UdpMulticastReceiver>>;
  if (endpoints.empty()) return R::failure("no endpoint to receive from");
  for (std::size_t i = 0; i < endpoints.size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if (same(endpoints[i], endpoints[j])) {
        return R::failure(to_string(endpoints[i]) + ": given twice");
      }
    }
  }
  // Owned from here on: the destructor closes what is open on a failure below.
  std::unique_ptr<UdpMulticastReceiver> receiver(new UdpMulticastReceiver(endpoints));
  for (const UdpEndpoint& endpoint : endpoints) {
    auto fd = open_socket(endpoint);
    if (!fd) return R::failure(to_string(endpoint) + ": " + fd.error());
    receiver->socket_fds_.push_back(*fd);
    in_addr source{};
    if (!endpoint.source.empty()) inet_pton(AF_INET, endpoint.source.c_str(), &source);
    receiver->sources_.push_back(source.s_addr);
  }
  return receiver;
}

// The next datagram of socket i into heads_[i], stamped with the kernel's
// time of arrival; false when none is waiting (or it came from another
// source than the endpoint's: dropped, counted).
Result<bool> UdpMulticastReceiver::read_head(std::size_t i) {
  ReceivedDatagram& datagram = heads_[i];
  datagram.payload.resize(65536);
  sockaddr_in from{};
  iovec buffer{datagram.payload.data(), datagram.payload.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr message{};
  message.msg_name = &from;
  message.msg_namelen = sizeof from;
  message.msg_iov = &buffer;
  message.msg_iovlen = 1;
  message.msg_control = control;
  message.msg_controllen = sizeof control;
  const ssize_t got = ::recvmsg(socket_fds_[i], &message, MSG_DONTWAIT);
  if (got < 0) {
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR) return false;
    return Result<bool>::failure(to_string(endpoints_[i]) + ": " + system_error("recv"));
  }
  if (sources_[i] != 0 && from.sin_addr.s_addr != sources_[i]) {
    ++from_other_source_[i];
    return false;
  }
  datagram.payload.resize(static_cast<std::size_t>(got));
  datagram.arrival_utc_s = kNoArrival;
  for (cmsghdr* c = CMSG_FIRSTHDR(&message); c != nullptr; c = CMSG_NXTHDR(&message, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec stamp{};
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      datagram.arrival_utc_s =
          static_cast<double>(stamp.tv_sec) + static_cast<double>(stamp.tv_nsec) * 1e-9;
    }
  }
  if (datagram.arrival_utc_s == kNoArrival) {
    datagram.arrival_utc_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  }
  datagram.endpoint_index = i;
  held_[i] = true;
  return true;
}

Result<std::optional<ReceivedDatagram>> UdpMulticastReceiver::receive(int timeout_ms) {
  using R = Result<std::optional<ReceivedDatagram>>;
  const std::size_t n = socket_fds_.size();
  std::vector<pollfd> waits;
  std::vector<std::size_t> waiting;  // the sockets polled: those without a head
  const auto until =
      std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms < 0 ? 0 : timeout_ms);
  for (;;) {
    waits.clear();
    waiting.clear();
    bool any_held = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (held_[i]) {
        any_held = true;
      } else {
        waits.push_back(pollfd{socket_fds_[i], POLLIN, 0});
        waiting.push_back(i);
      }
    }
    const auto left_ms = std::chrono::duration_cast<std::chrono::milliseconds>(
                             until - std::chrono::steady_clock::now())
                             .count();
    // With a head held, only a look at the other sockets (no wait): what
    // arrives from now on arrives after every head.
    const int wait_ms = any_held || left_ms < 0 ? 0 : static_cast<int>(left_ms);
    const int ready = waits.empty() ? 0 : ::poll(waits.data(), waits.size(), wait_ms);
    if (ready < 0 && errno != EINTR) return R::failure(system_error("poll"));
    for (std::size_t k = 0; ready > 0 && k < waits.size(); ++k) {
      if (waits[k].revents == 0) continue;
      if (auto read = read_head(waiting[k]); !read) return R::failure(read.error());
    }
    // The datagram that arrived first of the heads: the sockets' datagrams
    // merged in their order of arrival, whatever the number of groups.
    std::size_t first = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (held_[i] && (first == n || heads_[i].arrival_utc_s < heads_[first].arrival_utc_s)) {
        first = i;
      }
    }
    if (first < n) {
      held_[first] = false;
      ++received_[first];
      return std::optional<ReceivedDatagram>(std::move(heads_[first]));
    }
    if (ready < 0 || std::chrono::steady_clock::now() >= until) {
      return std::optional<ReceivedDatagram>{};
    }
  }
}

UdpSender::UdpSender(int socket_fd, UdpEndpoint endpoint)
    : socket_fd_(socket_fd), endpoint_(std::move(endpoint)) {}

UdpSender::~UdpSender() {
  if (socket_fd_ >= 0) ::close(socket_fd_);
}

Result<std::unique_ptr<UdpSender>> UdpSender::open(const UdpEndpoint& endpoint, int multicast_ttl) {
  using R = Result<std::unique_ptr<UdpSender>>;
  if (!endpoint.source.empty()) {
    return R::failure(to_string(endpoint) + ": a source (/from=) filters what is received; a " +
                      "destination takes none");
  }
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
