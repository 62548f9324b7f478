// The service's own part of the snapshot file: the count of each radar's
// feed as received (EstimatorStatus.radars). The file carries it as bytes
// it does not read (io::ServiceSnapshot::service_state); the service writes
// and reads them through this field list, in the file's encoding
// (core/io/include/radbias/io/field_codec.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "radbias/io/field_codec.h"
#include "radbias/online_state.h"
#include "radbias/result.h"

namespace radbias::service {

struct FeedSnapshot {
  std::uint16_t radar_id = 0;
  std::uint64_t plots = 0;
  std::uint64_t gaps = 0;
  std::uint64_t missing = 0;
  std::uint64_t repeats = 0;
  std::optional<std::uint64_t> last_sequence;
  std::int64_t last_plot_time_ns = 0;
  std::uint64_t writer_changes = 0;  // a gateway that came back as a new writer
};

template <class V, FieldsOf<FeedSnapshot> T>
void fields(V& v, T& f) {
  v("feed radar_id", f.radar_id);
  v("plots", f.plots);
  v("gaps", f.gaps);
  v("missing", f.missing);
  v("repeats", f.repeats);
  v("a feed's sequence", f.last_sequence);
  v("last_plot_time_ns", f.last_plot_time_ns);
  v("writer_changes", f.writer_changes);
}

inline std::string encode_feeds(const std::vector<FeedSnapshot>& feeds) {
  return io::encode_fields(feeds);
}

// Fails, saying what is wrong, if the bytes are not a list of feeds.
inline Result<std::vector<FeedSnapshot>> decode_feeds(std::string_view bytes) {
  try {
    return io::decode_fields<std::vector<FeedSnapshot>>(bytes);
  } catch (const io::BadSnapshot& bad) {
    return Result<std::vector<FeedSnapshot>>::failure("corrupt snapshot: the service's part: " +
                                                      bad.message);
  }
}

}  // namespace radbias::service
