// Reported standard deviations against the Cramer-Rao bound (radbias/bound.h)
// of the same plots: a check "within 3 sigma of the truth" alone passes for
// any sigma large enough, an infinite one included.
#pragma once

#include <gtest/gtest.h>

#include "radbias/measurement.h"

namespace radbias::testing {

// Each estimated component of `sigma` (range offset, range gain, azimuth
// offset, and the time offset if `time_offset`) within (low, high) times the
// bound's `bound`.
inline void expect_sigmas_near_bound(const RadarBias& sigma, const RadarBias& bound, double low,
                                     double high, bool time_offset) {
  auto expect = [&](double s, double b, const char* name) {
    EXPECT_GT(s, low * b) << name << ": sigma " << s << ", bound " << b << ", ratio " << s / b;
    EXPECT_LT(s, high * b) << name << ": sigma " << s << ", bound " << b << ", ratio " << s / b;
  };
  expect(sigma.range_offset_m, bound.range_offset_m, "range offset");
  expect(sigma.range_gain, bound.range_gain, "range gain");
  expect(sigma.azimuth_offset_rad, bound.azimuth_offset_rad, "azimuth offset");
  if (time_offset) expect(sigma.time_offset_s, bound.time_offset_s, "time offset");
}

}  // namespace radbias::testing
