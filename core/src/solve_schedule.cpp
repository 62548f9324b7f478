#include "radbias/solve_schedule.h"

#include <cmath>

namespace radbias {

bool SolveSchedule::due(bool released_any, double released_s, bool first_release, bool formed_now) {
  bool due = false;
  if (released_any && period_s_ > 0.0) {
    if (first_release) {
      next_solve_s_ = (std::floor(released_s / period_s_) + 1.0) * period_s_;
    } else if (released_s >= next_solve_s_) {
      due = true;
      next_solve_s_ = (std::floor(released_s / period_s_) + 1.0) * period_s_;
    }
  }
  if (every_observations_ > 0 && formed_now && observations_since_solve_ >= every_observations_) {
    due = true;
  }
  if (due) observations_since_solve_ = 0;
  return due;
}

}  // namespace radbias
