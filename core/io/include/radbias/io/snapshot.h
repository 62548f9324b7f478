// radbias-service's snapshot file: what a restarted service needs to go on
// where it stopped (service/README.md, "Restart without loss").
//
// Layout, little-endian throughout:
//   bytes  0..7   magic "RBSNAP\r\n" (the CR LF catches text-mode mangling)
//   bytes  8..11  format version (uint32, kSnapshotVersion)
//   bytes 12..15  zero
//   bytes 16..23  payload length in bytes (uint64)
//   bytes 24..31  FNV-1a 64 of the payload (uint64)
//   bytes 32..    the payload, in the encoding of field_codec.h: the wall
//                 time, the epoch, the service's own part (bytes this
//                 library does not read), then the estimator's State through
//                 its field list (core/internal/radbias/online_state.h)
// A file whose length, magic, version or checksum does not match is refused
// whole: a snapshot is either exactly what was written or nothing.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radbias/online_estimator.h"
#include "radbias/result.h"

namespace radbias::io {

// 2: 2D radars, Mode C altitude; 3: the ml window's plots; 4: the payload
// follows the field lists (per-radar lists counted, the time offsets of the
// estimate kept), the service's part opaque; 5: the ml window's ADS-B, its
// rejected addresses, the ADS-B counters and the estimate's time reference;
// 6: the channels (a radar's separate_channels, a sensor's channel, a plot's
// detection, an estimate's channel). A file of version 5 reads as one of 6
// without channels (field_codec.h, `since`); an older one is refused by its
// version, as any other.
inline constexpr std::uint32_t kSnapshotVersion = 6;
inline constexpr std::uint32_t kOldestSnapshotVersion = 5;
inline constexpr std::size_t kSnapshotHeaderBytes = 32;

struct ServiceSnapshot {
  std::int64_t written_wall_ns = 0;      // UTC wall clock when the state was taken
  std::optional<std::int64_t> epoch_ns;  // the measurement epoch, once a plot came
  // The service's own part, encoded and read by the service (its feed
  // counters: service/src/feed_state.h); carried as it is.
  std::string service_state;
  OnlineEstimator::State estimator;
};

// The file's bytes, header included. An older `version` (from
// kOldestSnapshotVersion) writes what a build of that version wrote, the
// fields added since left out: how the tests hold the reading of old files.
std::string encode_snapshot(const ServiceSnapshot& snapshot,
                            std::uint32_t version = kSnapshotVersion);
// Fails with a message saying what is wrong (short, bad magic, version,
// length, checksum, a field out of its domain).
Result<ServiceSnapshot> decode_snapshot(std::string_view bytes);

// Writes atomically: PATH.tmp, fsync, rename over PATH, fsync of the
// directory. A crash at any point leaves either the old or the new file.
Result<bool> write_snapshot_file(const std::string& path, const std::string& bytes);
// Reads and decodes PATH; the message starts with PATH.
Result<ServiceSnapshot> read_snapshot_file(const std::string& path);

}  // namespace radbias::io
