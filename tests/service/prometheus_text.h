// What the tests of /metrics share: a free TCP port, and the samples of a
// Prometheus text exposition.
#pragma once

#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <optional>
#include <sstream>
#include <string>

namespace radbias::service_test {

// A TCP port nobody listens on now (the kernel's choice for port 0).
inline int free_port() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  address.sin_port = 0;
  socklen_t length = sizeof(address);
  const bool bound = bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) == 0 &&
                     getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  close(fd);
  if (!bound) return 0;  // no port: the caller's server fails to start and says so
  return ntohs(address.sin_port);
}

// The samples of an exposition: "name{labels}" -> value; and its TYPE lines.
struct Parsed {
  std::map<std::string, double> samples;
  std::map<std::string, std::string> types;
};

inline Parsed parse(const std::string& text) {
  Parsed parsed;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("# TYPE ", 0) == 0) {
      std::istringstream words(line.substr(7));
      std::string name, type;
      words >> name >> type;
      parsed.types[name] = type;
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    const std::size_t space = line.rfind(' ');
    const std::string value = line.substr(space + 1);
    parsed.samples[line.substr(0, space)] = value == "+Inf"  ? INFINITY
                                            : value == "NaN" ? NAN
                                                             : std::stod(value);
  }
  return parsed;
}

inline std::optional<double> sample(const Parsed& p, const std::string& key) {
  const auto it = p.samples.find(key);
  if (it == p.samples.end()) return std::nullopt;
  return it->second;
}

}  // namespace radbias::service_test
