// Which radars a solve of the online estimator (online_estimator.h) takes:
// a radar without enough observations in common with the others would make
// every other radar's system singular or weak, so it waits (CONVERGING).
#pragma once

#include <vector>

namespace radbias {

// The radars whose observations with each other number at least `threshold`
// each: radars are removed until every remaining one has enough with the
// remaining others. pair_count is n x n (wls: observations of radars i and
// j; ml: plots of i in segments that j also plots).
std::vector<bool> radars_with_enough(const std::vector<std::vector<int>>& pair_count,
                                     int threshold);

struct SolvedRadars {
  // Per radar: among at least two radars with min_observations each (a
  // radar can leave CONVERGING).
  std::vector<bool> full;
  // Per radar: solved now. The full set when it has two radars or more;
  // otherwise a provisional solution over every radar with any observation
  // in common.
  std::vector<bool> solved;
};
SolvedRadars choose_solved_radars(const std::vector<std::vector<int>>& pair_count,
                                  int min_observations);

}  // namespace radbias
