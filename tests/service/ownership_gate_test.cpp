// When a hot-standby member takes its configured ownership strength
// (service/src/ownership_gate.h): from made-up estimates.
#include "ownership_gate.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace radbias {
namespace {

using service::OwnershipGate;

struct Radar {
  std::uint16_t id;
  BiasStatus status;
  bool has_solution;
  int observations_held;
};

OnlineEstimate estimate_of(const std::vector<Radar>& radars) {
  OnlineEstimate estimate;
  for (const Radar& r : radars) {
    RadarEstimateState state;
    state.radar_id = r.id;
    state.status = r.status;
    state.has_solution = r.has_solution;
    state.observations_held = r.observations_held;
    estimate.radars.push_back(state);
  }
  return estimate;
}

constexpr BiasStatus kConverging = BiasStatus::kConverging;
constexpr BiasStatus kValid = BiasStatus::kValid;
constexpr BiasStatus kUnobservable = BiasStatus::kUnobservable;
constexpr BiasStatus kStale = BiasStatus::kStale;

TEST(OwnershipGate, OpensOnceEveryRadarEstimatedIsValidAndNeverCloses) {
  OwnershipGate gate(/*accepted_solves_at_start=*/0);
  EXPECT_FALSE(gate.open());
  // Nothing solved yet: no radar is VALID, none is held back either.
  EXPECT_FALSE(
      gate.update(estimate_of({{1, kConverging, false, 0}, {2, kConverging, false, 0}}), 0));
  EXPECT_FALSE(
      gate.update(estimate_of({{1, kConverging, false, 0}, {2, kConverging, false, 0}}), 1));
  // A solution that is not VALID yet (no jackknife covariance) holds it shut.
  EXPECT_FALSE(gate.update(estimate_of({{1, kValid, true, 900}, {2, kConverging, true, 900}}), 2));
  // So do observations without a solution yet, and an unobservable radar.
  EXPECT_FALSE(gate.update(estimate_of({{1, kValid, true, 900}, {2, kConverging, false, 120}}), 3));
  EXPECT_FALSE(
      gate.update(estimate_of({{1, kValid, true, 900}, {2, kUnobservable, true, 900}}), 4));
  EXPECT_FALSE(gate.open());
  EXPECT_TRUE(gate.update(estimate_of({{1, kValid, true, 900}, {2, kValid, true, 900}}), 5));
  EXPECT_TRUE(gate.open());
  // Open for the rest of the run: STALE, a radar converging again, nothing.
  EXPECT_TRUE(gate.update(estimate_of({{1, kStale, true, 900}, {2, kStale, true, 900}}), 6));
  EXPECT_TRUE(gate.update(estimate_of({{1, kConverging, false, 10}}), 7));
}

TEST(OwnershipGate, ARadarWithNothingToEstimateDoesNotHoldItBack) {
  OwnershipGate gate(0);
  // Radar 3 is known but silent since the start (or seen by no other radar):
  // no solution, no observations.
  EXPECT_TRUE(gate.update(
      estimate_of({{1, kValid, true, 900}, {2, kValid, true, 900}, {3, kConverging, false, 0}}),
      1));
}

TEST(OwnershipGate, StaleCountsOnlyAfterValidInThisRun) {
  OwnershipGate gate(0);
  // Radar 2 stopped before it was VALID in this run: its partner's estimate
  // of it may be better.
  EXPECT_FALSE(gate.update(estimate_of({{1, kValid, true, 900}, {2, kStale, true, 200}}), 1));
  OwnershipGate other(0);
  EXPECT_FALSE(other.update(estimate_of({{1, kValid, true, 900}, {2, kConverging, true, 900}}), 1));
  EXPECT_FALSE(other.update(estimate_of({{1, kStale, true, 900}, {2, kConverging, true, 950}}), 2));
  // Radar 1 was VALID in this run, then went STALE: it does not hold back.
  EXPECT_TRUE(other.update(estimate_of({{1, kStale, true, 900}, {2, kValid, true, 1000}}), 3));
  // Every radar STALE is not VALID: a feed that went silent opens nothing.
  OwnershipGate silent(0);
  EXPECT_FALSE(silent.update(estimate_of({{1, kStale, true, 900}, {2, kStale, true, 900}}), 1));
}

TEST(OwnershipGate, ARestoredValidEstimateWaitsForASolveOfThisRun) {
  // A snapshot with 40 accepted solves, VALID everywhere: not this run's.
  OwnershipGate gate(/*accepted_solves_at_start=*/40);
  const OnlineEstimate restored = estimate_of({{1, kValid, true, 900}, {2, kValid, true, 900}});
  EXPECT_FALSE(gate.update(restored, 40));
  EXPECT_TRUE(gate.update(restored, 41));
}

TEST(OwnershipGate, AcceptedSolvesLeaveTheRejectedOnesOut) {
  OnlineEstimate estimate;
  estimate.solves = 12;
  OnlineCounters counters;
  counters.solves_rejected[0] = 2;
  counters.solves_rejected[kSolveRejectionCount - 1] = 3;
  EXPECT_EQ(service::accepted_solves(estimate, counters), 7);
}

}  // namespace
}  // namespace radbias
