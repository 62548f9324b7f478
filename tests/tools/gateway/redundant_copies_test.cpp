// The gateway's filter of redundant copies (tools/gateway/redundant_copies.h):
// a datagram equal octet for octet to one taken within the window is a
// copy; one that differs in an octet, or comes after the window, is not;
// the memory held is bounded.
#include "redundant_copies.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace radbias::tools {
namespace {

std::vector<std::uint8_t> datagram(int n) {
  // A CAT048 block header and a few varying octets.
  return {48, 0, 8, static_cast<std::uint8_t>(n), static_cast<std::uint8_t>(n >> 8), 1, 2, 3};
}

TEST(RedundantCopies, TheSecondCopyWithinTheWindowIsACopy) {
  RedundantCopies copies(2.0);
  EXPECT_FALSE(copies.is_copy(datagram(1), 10.0));
  EXPECT_FALSE(copies.is_copy(datagram(2), 10.1));
  EXPECT_TRUE(copies.is_copy(datagram(1), 10.2));
  EXPECT_TRUE(copies.is_copy(datagram(2), 11.9));
  // A third network's copy is a copy too.
  EXPECT_TRUE(copies.is_copy(datagram(1), 11.5));
  EXPECT_EQ(copies.copies(), 3u);
  EXPECT_EQ(copies.held(), 2u);
}

TEST(RedundantCopies, AnOctetThatDiffersOrTheWindowPassedIsNotACopy) {
  RedundantCopies copies(2.0);
  EXPECT_FALSE(copies.is_copy(datagram(1), 0.0));
  std::vector<std::uint8_t> changed = datagram(1);
  changed.back() ^= 1;
  EXPECT_FALSE(copies.is_copy(changed, 0.5));
  std::vector<std::uint8_t> longer = datagram(1);
  longer.push_back(0);
  EXPECT_FALSE(copies.is_copy(longer, 0.6));
  // 2.5 s after the first: forgotten, taken again as an original ...
  EXPECT_FALSE(copies.is_copy(datagram(1), 2.5));
  // ... whose own copy is then one.
  EXPECT_TRUE(copies.is_copy(datagram(1), 2.6));
  EXPECT_EQ(copies.copies(), 1u);
}

TEST(RedundantCopies, MemoryIsBoundedByTheWindowAndTheLimit) {
  RedundantCopies copies(1.0, 100);
  for (int n = 0; n < 1000; ++n) {
    ASSERT_FALSE(copies.is_copy(datagram(n), n * 0.001));
    ASSERT_LE(copies.held(), 100u);
  }
  EXPECT_EQ(copies.forgotten_early(), 900u);
  // The newest 100 are held: their copies are copies, older ones are not.
  EXPECT_TRUE(copies.is_copy(datagram(999), 1.0));
  EXPECT_TRUE(copies.is_copy(datagram(900), 1.0));
  EXPECT_FALSE(copies.is_copy(datagram(899), 1.0));
  // The window empties the memory of a quiet feed.
  EXPECT_FALSE(copies.is_copy(datagram(5000), 10.0));
  EXPECT_EQ(copies.held(), 1u);
}

TEST(RedundantCopies, ManyOriginalsAndTheirCopiesInterleaved) {
  // Two networks, the second late by a few datagrams: every copy found.
  RedundantCopies copies(2.0);
  int originals = 0;
  for (int n = 0; n < 5000; ++n) {
    if (!copies.is_copy(datagram(n), n * 1e-4)) ++originals;
    if (n >= 3 && !copies.is_copy(datagram(n - 3), n * 1e-4)) ++originals;
  }
  EXPECT_EQ(originals, 5000);
  EXPECT_EQ(copies.copies(), 4997u);
}

}  // namespace
}  // namespace radbias::tools
