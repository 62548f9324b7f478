// When the online estimator (online_estimator.h) solves: when the released
// measurement time crosses a multiple of period_s (seconds from the caller's
// epoch; 0 = never on time), and when a plot formed observations that bring
// those formed since the last scheduled solve to every_observations (0 =
// never on count). Measurement time only, so the same plots give the same
// solves however fast they arrive.
#pragma once

namespace radbias {

class SolveSchedule {
 public:
  SolveSchedule(double period_s, int every_observations)
      : period_s_(period_s), every_observations_(every_observations) {}

  // Observations formed (wls) or plots held (ml) since the last scheduled solve.
  void count(int formed) { observations_since_solve_ += formed; }

  // After one accepted plot and the releases it caused: whether a scheduled
  // solve is due (the count then starts again). first_release: this plot
  // caused the first release ever, which starts the period without a solve;
  // formed_now: its releases formed observations.
  bool due(bool released_any, double released_s, bool first_release, bool formed_now);

  double next_solve_s() const { return next_solve_s_; }
  int observations_since_solve() const { return observations_since_solve_; }
  // Puts back what next_solve_s() and observations_since_solve() read.
  void restore(double next_solve_s, int observations_since_solve) {
    next_solve_s_ = next_solve_s;
    observations_since_solve_ = observations_since_solve;
  }

 private:
  double period_s_;
  int every_observations_;
  double next_solve_s_ = 0.0;
  int observations_since_solve_ = 0;
};

}  // namespace radbias
