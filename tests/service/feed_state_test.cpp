// The service's part of the snapshot file (service/src/feed_state.h): the
// feed counters round-trip exactly, optionals included, and damaged bytes
// are refused with a message.
#include "feed_state.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace radbias::service {
namespace {

std::vector<FeedSnapshot> sample_feeds() {
  FeedSnapshot one;
  one.radar_id = 1;
  one.plots = 1700;
  one.gaps = 2;
  one.missing = 5;
  one.repeats = 1;
  one.last_sequence = 1706;
  one.last_plot_time_ns = 399'000'000'000;
  one.writer_changes = 3;
  FeedSnapshot two;
  two.radar_id = 2;
  return {one, two};
}

TEST(FeedState, ARoundTripIsExact) {
  const std::string bytes = encode_feeds(sample_feeds());
  const auto read = decode_feeds(bytes);
  ASSERT_TRUE(read.ok()) << read.error();
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[0].radar_id, 1);
  EXPECT_EQ((*read)[0].last_sequence, 1706u);
  EXPECT_EQ((*read)[0].last_plot_time_ns, 399'000'000'000);
  EXPECT_EQ((*read)[0].writer_changes, 3u);
  EXPECT_FALSE((*read)[1].last_sequence.has_value());
  EXPECT_EQ(encode_feeds(*read), bytes);
  EXPECT_TRUE(decode_feeds(encode_feeds({})).ok());
}

TEST(FeedState, DamagedBytesAreRefusedWithAMessage) {
  const std::string bytes = encode_feeds(sample_feeds());
  for (std::size_t size = 0; size < bytes.size(); ++size) {
    const auto read = decode_feeds(bytes.substr(0, size));
    ASSERT_FALSE(read.ok()) << "cut at byte " << size << " was accepted";
    EXPECT_NE(read.error().find("service's part"), std::string::npos) << read.error();
  }
  std::string flag = bytes;
  flag[4 + 2 + 4 * 8] = 7;  // the first feed's sequence flag
  const auto read = decode_feeds(flag);
  ASSERT_FALSE(read.ok());
  EXPECT_NE(read.error().find("sequence flag"), std::string::npos) << read.error();
  EXPECT_FALSE(decode_feeds(bytes + "x").ok());
}

}  // namespace
}  // namespace radbias::service
