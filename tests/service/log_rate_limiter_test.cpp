// The rate limit of radbias-service's rejection warnings
// (service/src/log_rate_limiter.h), on explicit time points: no sleeping.
#include "log_rate_limiter.h"

#include <gtest/gtest.h>

#include <chrono>
#include <optional>

namespace radbias::service {
namespace {

using Clock = LogRateLimiter::Clock;
using std::chrono::milliseconds;

TEST(ServiceLogRateLimiter, OneLinePerKeyPerIntervalCountingTheSuppressed) {
  LogRateLimiter limiter(10.0);
  const Clock::time_point t0{};
  const LogRateLimiter::Key key{7, 3};
  // The first event of a key is logged at once, with nothing suppressed.
  EXPECT_EQ(limiter.admit(key, t0), std::optional<std::uint64_t>(0));
  // 1000 more within the interval: none logged.
  for (int k = 1; k <= 1000; ++k) {
    EXPECT_FALSE(limiter.admit(key, t0 + milliseconds(k)).has_value()) << k;
  }
  EXPECT_FALSE(limiter.admit(key, t0 + milliseconds(9999)).has_value());
  // The interval is over: one line standing for the 1001 suppressed.
  EXPECT_EQ(limiter.admit(key, t0 + milliseconds(10000)), std::optional<std::uint64_t>(1001));
  EXPECT_FALSE(limiter.admit(key, t0 + milliseconds(10001)).has_value());
  // After a long quiet spell the next one is logged, having suppressed one.
  EXPECT_EQ(limiter.admit(key, t0 + std::chrono::hours(1)), std::optional<std::uint64_t>(1));
}

TEST(ServiceLogRateLimiter, KeysAreIndependentAndBounded) {
  LogRateLimiter limiter(10.0);
  const Clock::time_point t0{};
  EXPECT_TRUE(limiter.admit({7, 3}, t0).has_value());
  EXPECT_TRUE(limiter.admit({7, 4}, t0).has_value());  // same radar, other reason
  EXPECT_TRUE(limiter.admit({8, 3}, t0).has_value());  // other radar, same reason
  EXPECT_FALSE(limiter.admit({7, 3}, t0 + milliseconds(1)).has_value());
  // One entry per key, however many events.
  for (int k = 0; k < 10000; ++k) limiter.admit({7, 3}, t0 + milliseconds(k));
  EXPECT_EQ(limiter.keys(), 3u);
}

TEST(ServiceLogRateLimiter, AZeroIntervalLogsEveryEvent) {
  LogRateLimiter limiter(0.0);
  const Clock::time_point t0{};
  for (int k = 0; k < 5; ++k) EXPECT_EQ(limiter.admit({1, 0}, t0), std::optional<std::uint64_t>(0));
}

}  // namespace
}  // namespace radbias::service
