#include "radbias/solved_radars.h"

#include <algorithm>

namespace radbias {

std::vector<bool> radars_with_enough(const std::vector<std::vector<int>>& pair_count,
                                     int threshold) {
  const int n = static_cast<int>(pair_count.size());
  std::vector<bool> in(n, true);
  for (bool changed = true; changed;) {
    changed = false;
    for (int i = 0; i < n; ++i) {
      if (!in[i]) continue;
      int count = 0;
      for (int j = 0; j < n; ++j) {
        if (in[j]) count += pair_count[i][j];
      }
      if (count < threshold) {
        in[i] = false;
        changed = true;
      }
    }
  }
  return in;
}

SolvedRadars choose_solved_radars(const std::vector<std::vector<int>>& pair_count,
                                  int min_observations) {
  SolvedRadars radars;
  radars.full = radars_with_enough(pair_count, min_observations);
  radars.solved = radars.full;
  if (std::count(radars.full.begin(), radars.full.end(), true) < 2) {
    // Nobody has enough yet: a provisional solution over whoever has any.
    std::fill(radars.full.begin(), radars.full.end(), false);
    radars.solved = radars_with_enough(pair_count, 1);
  }
  return radars;
}

}  // namespace radbias
