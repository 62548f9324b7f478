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

namespace radbias::io {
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

class Writer {
 public:
  explicit Writer(std::string* out) : out_(out) {}
  void u8(std::uint8_t v) { out_->push_back(static_cast<char>(v)); }
  void boolean(bool v) { u8(v ? 1 : 0); }
  void u16(std::uint16_t v) { little(v, 2); }
  void u32(std::uint32_t v) { little(v, 4); }
  void i32(int v) { little(static_cast<std::uint32_t>(v), 4); }
  void u64(std::uint64_t v) { little(v, 8); }
  void i64(std::int64_t v) { little(static_cast<std::uint64_t>(v), 8); }
  void f64(double v) { little(std::bit_cast<std::uint64_t>(v), 8); }
  void text(const std::string& s) {
    u32(static_cast<std::uint32_t>(s.size()));
    out_->append(s);
  }

 private:
  void little(std::uint64_t v, int bytes) {
    char buffer[8];
    for (int i = 0; i < bytes; ++i) buffer[i] = static_cast<char>((v >> (8 * i)) & 0xff);
    out_->append(buffer, static_cast<std::size_t>(bytes));
  }
  std::string* out_;
};

// The first problem found while decoding; it unwinds to decode_snapshot, the
// one place that turns it into a Result, and never leaves this file.
struct BadSnapshot {
  std::string message;
};

class Reader {
 public:
  explicit Reader(std::string_view bytes) : bytes_(bytes) {}
  std::uint8_t u8() { return static_cast<std::uint8_t>(little(1)); }
  bool boolean(const char* what) {
    const std::uint8_t v = u8();
    if (v > 1) throw BadSnapshot{std::string(what) + " is neither 0 nor 1"};
    return v == 1;
  }
  std::uint16_t u16() { return static_cast<std::uint16_t>(little(2)); }
  std::uint32_t u32() { return static_cast<std::uint32_t>(little(4)); }
  int i32() { return static_cast<int>(static_cast<std::int32_t>(little(4))); }
  std::uint64_t u64() { return little(8); }
  std::int64_t i64() { return static_cast<std::int64_t>(little(8)); }
  double f64() { return std::bit_cast<double>(little(8)); }
  std::string text() {
    const std::size_t size = count(1);
    std::string s(bytes_.substr(position_, size));
    position_ += size;
    return s;
  }
  // A count of items of at least `item_bytes` each: more than the bytes left
  // could hold is a corrupt count, refused before anything is allocated.
  std::size_t count(std::size_t item_bytes) {
    const std::uint64_t n = little(4);
    if (n * item_bytes > bytes_.size() - position_) throw BadSnapshot{"a count runs past the end"};
    return static_cast<std::size_t>(n);
  }
  bool at_end() const { return position_ == bytes_.size(); }

 private:
  std::uint64_t little(int bytes) {
    if (bytes_.size() - position_ < static_cast<std::size_t>(bytes)) {
      throw BadSnapshot{"the payload ends in the middle of a field"};
    }
    std::uint64_t v = 0;
    for (int i = 0; i < bytes; ++i) {
      v |= static_cast<std::uint64_t>(static_cast<unsigned char>(bytes_[position_ + i])) << (8 * i);
    }
    position_ += static_cast<std::size_t>(bytes);
    return v;
  }
  std::string_view bytes_;
  std::size_t position_ = 0;
};

constexpr std::size_t kObservationBytes = 4 + 4 + 4 + 4 + 8 * (1 + 3 + 12 + 12 + 9 + 3);
constexpr std::size_t kPlotBytes = 8 + 2 + 4 + 8 * 4;

// Rejection counts by name: a reason added (or moved) later does not shift
// the others; a reason this build no longer has is dropped, one it added
// starts at 0.
void read_rejections(Reader& r, std::array<std::int64_t, kPlotRejectionCount>* counts) {
  const std::size_t reasons = r.count(4 + 8);
  for (std::size_t k = 0; k < reasons; ++k) {
    const std::string name = r.text();
    const std::int64_t n = r.i64();
    for (int i = 0; i < kPlotRejectionCount; ++i) {
      if (to_string(static_cast<PlotRejection>(i)) == name) (*counts)[i] = n;
    }
  }
}

void write_bias(Writer& w, const RadarBias& b) {
  w.f64(b.range_offset_m);
  w.f64(b.range_gain);
  w.f64(b.azimuth_offset_rad);
  w.f64(b.elevation_offset_rad);
}

RadarBias read_bias(Reader& r) {
  RadarBias b;
  b.range_offset_m = r.f64();
  b.range_gain = r.f64();
  b.azimuth_offset_rad = r.f64();
  b.elevation_offset_rad = r.f64();
  return b;
}

template <typename Enum>
Enum read_enum(Reader& r, int last, const char* what) {
  const std::uint8_t v = r.u8();
  if (v > last) throw BadSnapshot{std::string(what) + " " + std::to_string(v) + " is unknown"};
  return static_cast<Enum>(v);
}

template <typename Matrix>
void write_matrix(Writer& w, const Matrix& m) {
  for (int i = 0; i < m.rows(); ++i) {
    for (int j = 0; j < m.cols(); ++j) w.f64(m(i, j));
  }
}

template <typename Matrix>
void read_matrix(Reader& r, Matrix* m) {
  for (int i = 0; i < m->rows(); ++i) {
    for (int j = 0; j < m->cols(); ++j) (*m)(i, j) = r.f64();
  }
}

void write_payload(Writer& w, const ServiceSnapshot& s) {
  w.i64(s.written_wall_ns);
  w.boolean(s.epoch_ns.has_value());
  w.i64(s.epoch_ns.value_or(0));
  w.u32(static_cast<std::uint32_t>(s.feeds.size()));
  for (const FeedSnapshot& f : s.feeds) {
    w.u16(f.radar_id);
    w.u64(f.plots);
    w.u64(f.gaps);
    w.u64(f.missing);
    w.u64(f.repeats);
    w.boolean(f.last_sequence.has_value());
    w.u64(f.last_sequence.value_or(0));
    w.i64(f.last_plot_time_ns);
    w.u64(f.writer_changes);
  }

  const OnlineEstimator::State& e = s.estimator;
  w.u32(static_cast<std::uint32_t>(e.radars.size()));
  for (const Radar& radar : e.radars) {
    w.u16(radar.id);
    w.text(radar.name);
    w.f64(radar.site.latitude_rad);
    w.f64(radar.site.longitude_rad);
    w.f64(radar.site.height_m);
    w.f64(radar.noise.sigma_range_m);
    w.f64(radar.noise.sigma_elevation_rad);
    w.f64(radar.noise.sigma_azimuth_rad);
    w.f64(radar.noise.sigma_altitude_m);
    w.f64(radar.scan_period_s);
  }
  for (std::size_t i = 0; i < e.radars.size(); ++i) {
    w.f64(i < e.last_heard_s.size() ? e.last_heard_s[i] : 0.0);
    w.boolean(i < e.full_set.size() && e.full_set[i]);
  }
  w.boolean(e.clock_started);
  w.f64(e.clock_s);
  w.boolean(e.released_any);
  w.f64(e.released_s);
  w.f64(e.next_solve_s);
  w.i32(e.observations_since_solve);
  w.boolean(e.observations_changed);
  w.boolean(e.silent);

  const OnlineEstimate& est = e.estimate;
  w.i32(est.sequence);
  w.i32(est.solves);
  w.f64(est.clock_s);
  w.u8(static_cast<std::uint8_t>(est.deg_kind));
  w.f64(est.deg);
  w.u8(static_cast<std::uint8_t>(est.covariance_kind));
  w.i32(est.clusters);
  w.i32(est.observations_used);
  w.i32(est.observations_pruned);
  w.boolean(est.feed_silent);
  w.text(est.message);
  w.u32(static_cast<std::uint32_t>(est.radars.size()));
  for (const RadarEstimateState& r : est.radars) {
    w.u16(r.radar_id);
    w.u8(static_cast<std::uint8_t>(r.status));
    w.boolean(r.has_solution);
    write_bias(w, r.bias);
    write_bias(w, r.std);
    w.i32(r.observations_used);
    w.i32(r.observations_pruned);
    w.i32(r.observations_held);
    w.f64(r.newest_observation_time_s);
    w.f64(r.last_heard_time_s);
  }

  // Rejections by name (read_rejections).
  const OnlineCounters& c = e.counters;
  w.i64(c.plots_received);
  w.i64(c.plots_accepted);
  w.u32(static_cast<std::uint32_t>(c.rejected.size()));
  for (std::size_t i = 0; i < c.rejected.size(); ++i) {
    w.text(to_string(static_cast<PlotRejection>(i)));
    w.i64(c.rejected[i]);
  }
  w.i64(c.plots_paired);
  w.i64(c.unknown_target);
  w.i64(c.out_of_order);
  w.i64(c.no_height);
  w.i64(c.observations_formed);
  w.i64(c.observations_evicted);
  w.i64(c.resets);
  w.i64(c.tracks_forgotten);
  w.u32(static_cast<std::uint32_t>(c.rejected_by_radar.size()));
  for (const auto& [radar_id, counts] : c.rejected_by_radar) {
    w.u16(radar_id);
    w.u32(static_cast<std::uint32_t>(counts.size()));
    for (std::size_t i = 0; i < counts.size(); ++i) {
      w.text(to_string(static_cast<PlotRejection>(i)));
      w.i64(counts[i]);
    }
  }

  w.u32(static_cast<std::uint32_t>(e.observations.size()));
  for (const Observation& o : e.observations) {
    w.i32(o.radar_a);
    w.i32(o.radar_b);
    w.u32(o.target_id);
    w.i32(o.plot_index);
    w.f64(o.time_s);
    write_matrix(w, o.z_m);
    write_matrix(w, o.h_a);
    write_matrix(w, o.h_b);
    write_matrix(w, o.weight);
    write_matrix(w, o.altitude_column);
  }
  for (const auto* plots : {&e.recent_plots, &e.buffered_plots, &e.window_plots}) {
    w.u32(static_cast<std::uint32_t>(plots->size()));
    for (const Plot& plot : *plots) {
      w.f64(plot.time_s);
      w.u16(plot.radar_id);
      w.u32(plot.target_id);
      w.f64(plot.measurement.range_m);
      w.f64(plot.measurement.elevation_rad);
      w.f64(plot.measurement.azimuth_rad);
      w.f64(plot.measurement.altitude_m);
    }
  }
}

ServiceSnapshot read_payload(Reader& r) {
  ServiceSnapshot s;
  s.written_wall_ns = r.i64();
  const bool has_epoch = r.boolean("the epoch flag");
  const std::int64_t epoch_ns = r.i64();
  if (has_epoch) s.epoch_ns = epoch_ns;
  s.feeds.resize(r.count(2 + 8 * 4 + 1 + 8 + 8 + 8));
  for (FeedSnapshot& f : s.feeds) {
    f.radar_id = r.u16();
    f.plots = r.u64();
    f.gaps = r.u64();
    f.missing = r.u64();
    f.repeats = r.u64();
    const bool has_last = r.boolean("a feed's sequence flag");
    const std::uint64_t last = r.u64();
    if (has_last) f.last_sequence = last;
    f.last_plot_time_ns = r.i64();
    f.writer_changes = r.u64();
  }

  OnlineEstimator::State& e = s.estimator;
  e.radars.resize(r.count(2 + 4 + 8 * 8));
  for (Radar& radar : e.radars) {
    radar.id = r.u16();
    radar.name = r.text();
    radar.site.latitude_rad = r.f64();
    radar.site.longitude_rad = r.f64();
    radar.site.height_m = r.f64();
    radar.noise.sigma_range_m = r.f64();
    radar.noise.sigma_elevation_rad = r.f64();
    radar.noise.sigma_azimuth_rad = r.f64();
    radar.noise.sigma_altitude_m = r.f64();
    radar.scan_period_s = r.f64();
  }
  for (std::size_t i = 0; i < e.radars.size(); ++i) {
    e.last_heard_s.push_back(r.f64());
    e.full_set.push_back(r.boolean("a radar's full-set flag"));
  }
  e.clock_started = r.boolean("the clock flag");
  e.clock_s = r.f64();
  e.released_any = r.boolean("the released flag");
  e.released_s = r.f64();
  e.next_solve_s = r.f64();
  e.observations_since_solve = r.i32();
  e.observations_changed = r.boolean("the changed flag");
  e.silent = r.boolean("the silent flag");

  OnlineEstimate& est = e.estimate;
  est.sequence = r.i32();
  est.solves = r.i32();
  est.clock_s = r.f64();
  est.deg_kind = read_enum<DegKind>(r, static_cast<int>(DegKind::kScaled), "Deg kind");
  est.deg = r.f64();
  est.covariance_kind = read_enum<CovarianceKind>(
      r, static_cast<int>(CovarianceKind::kInverseFisher), "covariance kind");
  est.clusters = r.i32();
  est.observations_used = r.i32();
  est.observations_pruned = r.i32();
  est.feed_silent = r.boolean("the feed-silent flag");
  est.message = r.text();
  est.radars.resize(r.count(2 + 1 + 1 + 8 * 8 + 4 * 3 + 8 * 2));
  for (RadarEstimateState& state : est.radars) {
    state.radar_id = r.u16();
    state.status = read_enum<BiasStatus>(r, static_cast<int>(BiasStatus::kStale), "status");
    state.has_solution = r.boolean("a has-solution flag");
    state.bias = read_bias(r);
    state.std = read_bias(r);
    state.observations_used = r.i32();
    state.observations_pruned = r.i32();
    state.observations_held = r.i32();
    state.newest_observation_time_s = r.f64();
    state.last_heard_time_s = r.f64();
  }

  OnlineCounters& c = e.counters;
  c.plots_received = r.i64();
  c.plots_accepted = r.i64();
  read_rejections(r, &c.rejected);
  c.plots_paired = r.i64();
  c.unknown_target = r.i64();
  c.out_of_order = r.i64();
  c.no_height = r.i64();
  c.observations_formed = r.i64();
  c.observations_evicted = r.i64();
  c.resets = r.i64();
  c.tracks_forgotten = r.i64();
  const std::size_t radars_rejected = r.count(2 + 4);
  for (std::size_t k = 0; k < radars_rejected; ++k) {
    const std::uint16_t radar_id = r.u16();
    read_rejections(r, &c.rejected_by_radar[radar_id]);
  }

  e.observations.resize(r.count(kObservationBytes));
  for (Observation& o : e.observations) {
    o.radar_a = r.i32();
    o.radar_b = r.i32();
    o.target_id = r.u32();
    o.plot_index = r.i32();
    o.time_s = r.f64();
    read_matrix(r, &o.z_m);
    read_matrix(r, &o.h_a);
    read_matrix(r, &o.h_b);
    read_matrix(r, &o.weight);
    read_matrix(r, &o.altitude_column);
  }
  for (auto* plots : {&e.recent_plots, &e.buffered_plots, &e.window_plots}) {
    plots->resize(r.count(kPlotBytes));
    for (Plot& plot : *plots) {
      plot.time_s = r.f64();
      plot.radar_id = r.u16();
      plot.target_id = r.u32();
      plot.measurement.range_m = r.f64();
      plot.measurement.elevation_rad = r.f64();
      plot.measurement.azimuth_rad = r.f64();
      plot.measurement.altitude_m = r.f64();
    }
  }
  if (!r.at_end()) throw BadSnapshot{"bytes left after the last field"};
  return s;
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

std::string encode_snapshot(const ServiceSnapshot& snapshot) {
  std::string bytes(kSnapshotHeaderBytes, '\0');
  bytes.reserve(kSnapshotHeaderBytes + 1024 +
                snapshot.estimator.observations.size() * kObservationBytes);
  Writer payload(&bytes);
  write_payload(payload, snapshot);
  const std::string_view body = std::string_view(bytes).substr(kSnapshotHeaderBytes);
  std::string header;
  Writer h(&header);
  for (const char c : kMagic) h.u8(static_cast<std::uint8_t>(c));
  h.u32(kSnapshotVersion);
  h.u32(0);
  h.u64(body.size());
  h.u64(fnv1a64(body));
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
  Reader header(bytes.substr(sizeof kMagic, kSnapshotHeaderBytes - sizeof kMagic));
  const std::uint32_t version = header.u32();
  const std::uint32_t reserved = header.u32();
  const std::uint64_t length = header.u64();
  const std::uint64_t checksum = header.u64();
  if (version != kSnapshotVersion) {
    return R::failure("snapshot format version " + std::to_string(version) + ", this build reads " +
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
    Reader reader(body);
    return read_payload(reader);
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
