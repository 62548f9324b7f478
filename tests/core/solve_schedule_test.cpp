#include "radbias/solve_schedule.h"

#include <gtest/gtest.h>

namespace radbias {
namespace {

TEST(SolveSchedule, OnAPeriodTheFirstReleaseStartsTheClockAndEachCrossingSolves) {
  SolveSchedule schedule(10.0, 0);
  EXPECT_FALSE(schedule.due(false, 0.0, false, false));  // nothing released yet
  EXPECT_FALSE(schedule.due(true, 3.0, true, true));     // first release: the period starts
  EXPECT_EQ(schedule.next_solve_s(), 10.0);
  EXPECT_FALSE(schedule.due(true, 9.9, false, true));
  EXPECT_TRUE(schedule.due(true, 10.0, false, false));  // crossed 10 s
  EXPECT_EQ(schedule.next_solve_s(), 20.0);
  EXPECT_TRUE(schedule.due(true, 47.0, false, false));  // a gap skips the missed multiples
  EXPECT_EQ(schedule.next_solve_s(), 50.0);
}

TEST(SolveSchedule, OnACountOnlyAPlotThatFormedObservationsSolves) {
  SolveSchedule schedule(0.0, 3);
  schedule.count(2);
  EXPECT_FALSE(schedule.due(true, 1.0, true, true));
  schedule.count(1);
  EXPECT_FALSE(schedule.due(true, 2.0, false, false));  // the count is reached, but not by it
  EXPECT_EQ(schedule.observations_since_solve(), 3);
  schedule.count(1);
  EXPECT_TRUE(schedule.due(true, 3.0, false, true));
  EXPECT_EQ(schedule.observations_since_solve(), 0);  // starts again
}

TEST(SolveSchedule, ASolveOnThePeriodRestartsTheCount) {
  SolveSchedule schedule(10.0, 100);
  EXPECT_FALSE(schedule.due(true, 0.0, true, false));
  schedule.count(60);
  EXPECT_TRUE(schedule.due(true, 10.0, false, true));
  EXPECT_EQ(schedule.observations_since_solve(), 0);
  SolveSchedule restored(10.0, 100);
  restored.restore(schedule.next_solve_s(), 7);
  EXPECT_EQ(restored.next_solve_s(), 20.0);
  EXPECT_EQ(restored.observations_since_solve(), 7);
}

}  // namespace
}  // namespace radbias
