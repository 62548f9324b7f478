#include "radbias/io/snapshot.h"

#include <fcntl.h>
#include <unistd.h>

#include <bit>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "radbias/io/field_codec.h"
#include "radbias/online_state.h"

namespace radbias::io {

// The payload's field list: the wall time, the epoch, the service's part,
// then the estimator's state. In namespace io, where argument-dependent
// lookup finds it for ServiceSnapshot.
template <class V, FieldsOf<ServiceSnapshot> T>
void fields(V& v, T& s) {
  v("written_wall_ns", s.written_wall_ns);
  v("the epoch", s.epoch_ns);
  v("service_state", s.service_state);
  v("estimator", s.estimator);
}

namespace {

constexpr char kMagic[8] = {'R', 'B', 'S', 'N', 'A', 'P', '\r', '\n'};

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (const char c : bytes) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ULL;
  }
  return hash;
}

std::string system_error(const std::string& what) { return what + ": " + std::strerror(errno); }

bool write_all(int fd, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    done += static_cast<std::size_t>(n);
  }
  return true;
}

}  // namespace

std::string encode_snapshot(const ServiceSnapshot& snapshot, std::uint32_t version) {
  std::string bytes(kSnapshotHeaderBytes, '\0');
  bytes.reserve(kSnapshotHeaderBytes + 1024 + snapshot.service_state.size() +
                snapshot.estimator.observations.size() * smallest_bytes<Observation>() +
                (snapshot.estimator.window_plots.size() + snapshot.estimator.recent_plots.size()) *
                    smallest_bytes<Plot>());
  FieldWriter payload(&bytes, version);
  payload("", snapshot);
  const std::string_view body = std::string_view(bytes).substr(kSnapshotHeaderBytes);
  std::string header;
  FieldWriter h(&header);
  for (const char c : kMagic) h("", static_cast<std::uint8_t>(c));
  h("", version);
  h("", std::uint32_t{0});
  h("", static_cast<std::uint64_t>(body.size()));
  h("", fnv1a64(body));
  bytes.replace(0, kSnapshotHeaderBytes, header);
  return bytes;
}

Result<ServiceSnapshot> decode_snapshot(std::string_view bytes) {
  using R = Result<ServiceSnapshot>;
  if (bytes.size() < kSnapshotHeaderBytes) {
    return R::failure("not a snapshot: " + std::to_string(bytes.size()) +
                      " bytes, shorter than the " + std::to_string(kSnapshotHeaderBytes) +
                      "-byte header");
  }
  if (std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0) {
    return R::failure("not a snapshot: the file does not start with RBSNAP");
  }
  FieldReader header(bytes.substr(sizeof kMagic, kSnapshotHeaderBytes - sizeof kMagic));
  std::uint32_t version = 0;
  std::uint32_t reserved = 0;
  std::uint64_t length = 0;
  std::uint64_t checksum = 0;
  header("version", version);
  header("reserved", reserved);
  header("length", length);
  header("checksum", checksum);
  if (version < kOldestSnapshotVersion || version > kSnapshotVersion) {
    return R::failure("snapshot format version " + std::to_string(version) + ", this build reads " +
                      std::to_string(kOldestSnapshotVersion) + " to " +
                      std::to_string(kSnapshotVersion));
  }
  if (reserved != 0) return R::failure("corrupt snapshot: reserved header bytes are not zero");
  const std::string_view body = bytes.substr(kSnapshotHeaderBytes);
  if (length != body.size()) {
    return R::failure("truncated or corrupt snapshot: the header announces " +
                      std::to_string(length) + " bytes of payload, the file holds " +
                      std::to_string(body.size()));
  }
  if (fnv1a64(body) != checksum) {
    return R::failure("corrupt snapshot: the payload's checksum does not match the header's");
  }
  try {
    return decode_fields<ServiceSnapshot>(body, version);
  } catch (const BadSnapshot& bad) {
    return R::failure("corrupt snapshot: " + bad.message);
  }
}

Result<bool> write_snapshot_file(const std::string& path, const std::string& bytes) {
  using R = Result<bool>;
  const std::string tmp = path + ".tmp";
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) return R::failure(system_error(tmp));
  const bool written = write_all(fd, bytes) && ::fsync(fd) == 0;
  const std::string write_error = written ? "" : system_error(tmp);
  if (::close(fd) != 0 && written) return R::failure(system_error(tmp));
  if (!written) {
    ::unlink(tmp.c_str());
    return R::failure(write_error);
  }
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string error = system_error("rename " + tmp + " -> " + path);
    ::unlink(tmp.c_str());
    return R::failure(error);
  }
  // The rename is durable once the directory entry is.
  std::string dir = std::filesystem::path(path).parent_path().string();
  if (dir.empty()) dir = ".";
  const int dir_fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd < 0) return R::failure(system_error(dir));
  const bool synced = ::fsync(dir_fd) == 0;
  const std::string sync_error = synced ? "" : system_error(dir);
  ::close(dir_fd);
  if (!synced) return R::failure(sync_error);
  return true;
}

Result<ServiceSnapshot> read_snapshot_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Result<ServiceSnapshot>::failure(path + ": cannot open");
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return Result<ServiceSnapshot>::failure(path + ": read error");
  auto decoded = decode_snapshot(bytes);
  if (!decoded) return Result<ServiceSnapshot>::failure(path + ": " + decoded.error());
  return decoded;
}

}  // namespace radbias::io
