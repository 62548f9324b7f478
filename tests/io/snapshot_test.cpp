// The snapshot file of radbias-service (core/io/include/radbias/io/snapshot.h):
// exact round trip, and every damaged file refused with a message.
#include "radbias/io/snapshot.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "radbias/io/field_codec.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/online_state.h"

namespace radbias::io {
namespace {

namespace fs = std::filesystem;

// A snapshot of a real estimator part-way through the paper sample, with a
// service part of bytes the file carries without reading them (a NUL among
// them).
ServiceSnapshot sample_snapshot() {
  auto radars = read_sites_yaml("samples/paper-two-radar/sites.yaml");
  EXPECT_TRUE(radars.ok()) << radars.error();
  auto plots = read_plots_csv("samples/paper-two-radar/plots.csv", *radars);
  EXPECT_TRUE(plots.ok()) << plots.error();
  OnlineEstimatorOptions options;
  options.estimator.method = EstimationMethod::kWls;  // a window of observations
  options.estimator.deg_kind = DegKind::kScaled;
  options.solve_period_s = 30.0;
  OnlineEstimator estimator(options);
  for (const Radar& radar : *radars) EXPECT_TRUE(estimator.set_radar(radar).ok());
  for (const Plot& plot : *plots) {
    if (plot.time_s < 400.0) estimator.add_plot(plot);
  }
  Plot bad = plots->front();
  bad.measurement.range_m = -1.0;
  estimator.add_plot(bad);  // one rejection counted
  ServiceSnapshot snapshot;
  snapshot.written_wall_ns = 1'714'564'800'123'456'789;
  snapshot.epoch_ns = 1'714'521'600'000'000'000;
  snapshot.service_state = std::string("the service's\0part", 18);
  snapshot.estimator = estimator.export_state();
  return snapshot;
}

class ScratchFile {
 public:
  ScratchFile() {
    std::string pattern = (fs::temp_directory_path() / "radbias_snapshot_XXXXXX").string();
    dir_ = mkdtemp(pattern.data());
  }
  ~ScratchFile() {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name = "state.snapshot") const {
    return (dir_ / name).string();
  }

 private:
  fs::path dir_;
};

TEST(Snapshot, ARoundTripIsExact) {
  const ServiceSnapshot written = sample_snapshot();
  ASSERT_GT(written.estimator.observations.size(), 1000u);
  ASSERT_EQ(written.estimator.counters.rejected[static_cast<int>(PlotRejection::kNegativeRange)],
            1);
  const std::string bytes = encode_snapshot(written);
  const auto read = decode_snapshot(bytes);
  ASSERT_TRUE(read.ok()) << read.error();
  // Exact: the same bytes again, so every field came back bit for bit.
  EXPECT_EQ(encode_snapshot(*read), bytes);
  EXPECT_EQ(read->written_wall_ns, written.written_wall_ns);
  EXPECT_EQ(read->epoch_ns, written.epoch_ns);
  EXPECT_EQ(read->service_state, written.service_state);
  const auto& a = read->estimator;
  const auto& b = written.estimator;
  ASSERT_EQ(a.observations.size(), b.observations.size());
  EXPECT_EQ(a.observations.back().h_b, b.observations.back().h_b);
  EXPECT_EQ(a.observations.front().weight, b.observations.front().weight);
  EXPECT_EQ(a.counters.rejected, b.counters.rejected);
  EXPECT_EQ(a.estimate.radars[1].bias.azimuth_offset_rad,
            b.estimate.radars[1].bias.azimuth_offset_rad);
  EXPECT_EQ(a.radars[0].name, b.radars[0].name);
  ASSERT_FALSE(b.recent_plots.empty());
  ASSERT_FALSE(b.buffered_plots.empty());
  EXPECT_EQ(a.recent_plots.size(), b.recent_plots.size());
  EXPECT_EQ(a.buffered_plots.back().measurement.azimuth_rad,
            b.buffered_plots.back().measurement.azimuth_rad);
  // And it restores.
  OnlineEstimatorOptions wls;
  wls.estimator.method = EstimationMethod::kWls;
  OnlineEstimator restored(wls);
  EXPECT_TRUE(restored.restore(a).ok());

  // An empty state (a service that has heard nothing) round-trips too.
  const std::string empty = encode_snapshot(ServiceSnapshot{});
  const auto read_empty = decode_snapshot(empty);
  ASSERT_TRUE(read_empty.ok()) << read_empty.error();
  EXPECT_FALSE(read_empty->epoch_ns.has_value());
}

TEST(Snapshot, EveryTruncationIsRefused) {
  ServiceSnapshot small = sample_snapshot();
  small.estimator.observations.resize(3);  // keeps the loop short; every field kind is in
  const std::string bytes = encode_snapshot(small);
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    const auto read = decode_snapshot(std::string_view(bytes).substr(0, size));
    ASSERT_FALSE(read.ok()) << "a snapshot cut at byte " << size << " of " << bytes.size()
                            << " was accepted";
    ASSERT_FALSE(read.error().empty());
  }
  const auto cut = decode_snapshot(std::string_view(bytes).substr(0, bytes.size() - 1));
  EXPECT_NE(cut.error().find("truncated"), std::string::npos) << cut.error();
}

TEST(Snapshot, EveryFlippedByteIsRefused) {
  ServiceSnapshot small = sample_snapshot();
  small.estimator.observations.resize(3);
  const std::string bytes = encode_snapshot(small);
  for (std::size_t k = 0; k < bytes.size(); ++k) {
    std::string damaged = bytes;
    damaged[k] = static_cast<char>(damaged[k] ^ 0x10);
    ASSERT_FALSE(decode_snapshot(damaged).ok()) << "byte " << k << " flipped was accepted";
  }
  std::string payload_flip = bytes;
  payload_flip[kSnapshotHeaderBytes + 5] ^= 0x01;
  EXPECT_NE(decode_snapshot(payload_flip).error().find("checksum"), std::string::npos);
}

TEST(Snapshot, AnotherVersionOrAForeignFileIsRefusedByName) {
  const std::string bytes = encode_snapshot(ServiceSnapshot{});
  std::string future = bytes;
  future[8] = static_cast<char>(kSnapshotVersion + 1);  // a later version
  const auto read = decode_snapshot(future);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find("version " + std::to_string(kSnapshotVersion + 1)), std::string::npos)
      << read.error();
  const auto text = decode_snapshot("estimator_id: radbias\ndomain_id: 0\n........");
  ASSERT_FALSE(text.ok());
  EXPECT_NE(text.error().find("RBSNAP"), std::string::npos) << text.error();
}

// A file of format 3 (before the field lists) is refused by its version, as
// any other: the service moves it aside and starts afresh (restart_test).
// Format 5 still reads (online_channels_test).
TEST(Snapshot, AnOlderFormatIsRefusedByItsVersion) {
  std::string older = encode_snapshot(ServiceSnapshot{});
  older[8] = 3;
  const auto read = decode_snapshot(older);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(
      read.error().find("version 3, this build reads " + std::to_string(kOldestSnapshotVersion) +
                        " to " + std::to_string(kSnapshotVersion)),
      std::string::npos)
      << read.error();
}

// The field lists give the bytes: a plot is its time, radar id, target id and
// four doubles; an observation its four integers, its time and its matrices
// (z 3, h_a and h_b 3 x 5, Q 3 x 3, the altitude column 3).
TEST(Snapshot, TheFieldListsGiveTheSizes) {
  EXPECT_EQ(smallest_bytes<Plot>(), 8u + 2 + 4 + 4 * 8);
  EXPECT_EQ(smallest_bytes<Observation>(), 4u * 4 + 8 * (1 + 3 + 15 + 15 + 9 + 3));
  // An ADS-B measurement of the ml window: its time, address, ECEF position
  // and 3 x 3 weight.
  EXPECT_EQ(smallest_bytes<AdsbMeasurement>(), 8u + 4 + 8 * (3 + 9));
  const ServiceSnapshot small = sample_snapshot();
  const std::size_t plots = small.estimator.recent_plots.size() +
                            small.estimator.buffered_plots.size() +
                            small.estimator.window_plots.size();
  EXPECT_GT(encode_snapshot(small).size(),
            kSnapshotHeaderBytes +
                small.estimator.observations.size() * smallest_bytes<Observation>() +
                plots * smallest_bytes<Plot>());
}

// A checksum-valid payload whose fields are out of their domain: refused by
// the decoder, not handed to the estimator.
TEST(Snapshot, AConsistentChecksumOverNonsenseIsStillRefused) {
  std::string bytes = encode_snapshot(ServiceSnapshot{});
  bytes[kSnapshotHeaderBytes + 8] = 7;  // the epoch flag, after the 8-byte wall time
  // Recompute the checksum the way the writer does.
  std::uint64_t hash = 0xcbf29ce484222325ULL;
  for (std::size_t k = kSnapshotHeaderBytes; k < bytes.size(); ++k) {
    hash ^= static_cast<unsigned char>(bytes[k]);
    hash *= 0x100000001b3ULL;
  }
  for (int i = 0; i < 8; ++i) bytes[24 + i] = static_cast<char>((hash >> (8 * i)) & 0xff);
  const auto read = decode_snapshot(bytes);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find("epoch flag"), std::string::npos) << read.error();
}

TEST(Snapshot, TheFileIsReplacedAtomicallyAndReadBack) {
  ScratchFile scratch;
  const std::string path = scratch.path();
  const ServiceSnapshot first = sample_snapshot();
  ASSERT_TRUE(write_snapshot_file(path, encode_snapshot(first)).ok());
  ServiceSnapshot second = first;
  second.written_wall_ns += 10;
  ASSERT_TRUE(write_snapshot_file(path, encode_snapshot(second)).ok());
  EXPECT_FALSE(fs::exists(path + ".tmp"));  // renamed over the old file
  const auto read = read_snapshot_file(path);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(read->written_wall_ns, second.written_wall_ns);

  // A file cut short on disk is refused with the file's name in the message.
  fs::resize_file(path, fs::file_size(path) / 2);
  const auto cut = read_snapshot_file(path);
  ASSERT_FALSE(cut.ok());
  EXPECT_EQ(cut.error().rfind(path, 0), 0u) << cut.error();
  EXPECT_FALSE(read_snapshot_file(scratch.path("absent")).ok());
  // A directory that does not exist: a message, no file.
  EXPECT_FALSE(write_snapshot_file(scratch.path("no/such/dir/state"), "x").ok());
}

}  // namespace
}  // namespace radbias::io
