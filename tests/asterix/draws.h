// A deterministic spread of values for the encoder tests against tshark (a
// linear congruential generator): the same seed, the same values on every
// machine.
#pragma once

#include <cmath>
#include <cstdint>

namespace radbias::testing {

class Draws {
 public:
  explicit Draws(std::uint64_t seed) : state_(seed) {}
  // Uniform in [lo, hi).
  double uniform(double lo, double hi) {
    state_ = state_ * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * static_cast<double>(state_ >> 11) / 9007199254740992.0;
  }
  // Uniform in lo..hi, both included.
  int integer(int lo, int hi) { return static_cast<int>(std::floor(uniform(lo, hi + 1 - 1e-9))); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }

 private:
  std::uint64_t state_;
};

}  // namespace radbias::testing
