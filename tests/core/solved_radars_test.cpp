#include "radbias/solved_radars.h"

#include <gtest/gtest.h>

#include <vector>

namespace radbias {
namespace {

TEST(SolvedRadars, ARadarLeavesWhenItsCountWithTheOthersIsShortAndTakesItsPairsAlong) {
  // Radar 2 has 150 with radar 1 only; radar 1 has 400 with radar 0. With
  // a threshold of 300, 2 leaves; nobody else needed it.
  const std::vector<std::vector<int>> pairs = {{0, 400, 0}, {400, 0, 150}, {0, 150, 0}};
  EXPECT_EQ(radars_with_enough(pairs, 300), (std::vector<bool>{true, true, false}));
  // With 500, radar 0 (400) leaves; radar 1 is left with radar 2's 150,
  // and radar 2 then with none.
  EXPECT_EQ(radars_with_enough(pairs, 500), (std::vector<bool>{false, false, false}));
}

TEST(SolvedRadars, BelowTwoFullRadarsTheSolveIsProvisionalOverWhoeverHasAny) {
  const std::vector<std::vector<int>> pairs = {{0, 40, 0}, {40, 0, 5}, {0, 5, 0}};
  const SolvedRadars few = choose_solved_radars(pairs, 300);
  EXPECT_EQ(few.full, (std::vector<bool>{false, false, false}));
  EXPECT_EQ(few.solved, (std::vector<bool>{true, true, true}));
  const SolvedRadars enough = choose_solved_radars(pairs, 30);
  EXPECT_EQ(enough.full, (std::vector<bool>{true, true, false}));
  EXPECT_EQ(enough.solved, enough.full);
  const SolvedRadars none = choose_solved_radars({{0, 0}, {0, 0}}, 1);
  EXPECT_EQ(none.solved, (std::vector<bool>{false, false}));
}

}  // namespace
}  // namespace radbias
