// A sender of UDP multicast through the loopback interface (IP_MULTICAST_IF
// 127.0.0.1, IP_MULTICAST_LOOP): what a radar network looks like to a
// receiver that joined the group on "lo" (asterix/README.md), from
// 127.0.0.1 or, bound to it, another address of 127/8 (a second radar or
// network: loopback has them all). Shared by the receiver's tests and the
// gateway's end-to-end test.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <span>
#include <string>

namespace radbias::testing {

class LoopbackSender {
 public:
  // source: the address datagrams come from ("127.0.0.2"); empty: the kernel's.
  explicit LoopbackSender(const std::string& source = "") {
    fd_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    in_addr loopback{};
    loopback.s_addr = htonl(INADDR_LOOPBACK);
    ok_ =
        fd_ >= 0 && ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &loopback, sizeof loopback) == 0;
    if (ok_ && !source.empty()) {
      sockaddr_in from{};
      from.sin_family = AF_INET;
      ok_ = inet_pton(AF_INET, source.c_str(), &from.sin_addr) == 1 &&
            ::bind(fd_, reinterpret_cast<sockaddr*>(&from), sizeof from) == 0;
    }
    const unsigned char loop = 1;
    ok_ = ok_ && ::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop) == 0;
  }
  ~LoopbackSender() {
    if (fd_ >= 0) ::close(fd_);
  }
  LoopbackSender(const LoopbackSender&) = delete;
  LoopbackSender& operator=(const LoopbackSender&) = delete;

  bool ok() const { return ok_; }
  bool send(const std::string& group, std::uint16_t port, std::span<const std::uint8_t> bytes) {
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_port = htons(port);
    inet_pton(AF_INET, group.c_str(), &to.sin_addr);
    return ::sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<sockaddr*>(&to),
                    sizeof to) == static_cast<ssize_t>(bytes.size());
  }

 private:
  int fd_ = -1;
  bool ok_ = false;
};

}  // namespace radbias::testing
