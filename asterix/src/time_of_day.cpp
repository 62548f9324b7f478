#include "radbias/asterix/time_of_day.h"

#include <cmath>

namespace radbias::asterix {

double utc_from_time_of_day(double time_of_day_s, double reference_utc_s) {
  // The day k that puts k * 86400 + tod nearest the reference; ties (exactly
  // 12 h away) go to the later day.
  const double days = std::floor((reference_utc_s - time_of_day_s) / kSecondsPerDay + 0.5);
  return days * kSecondsPerDay + time_of_day_s;
}

double time_of_day_from_utc(double utc_s) {
  double tod = std::fmod(utc_s, kSecondsPerDay);
  if (tod < 0.0) tod += kSecondsPerDay;
  if (tod >= kSecondsPerDay) tod = 0.0;
  return tod;
}

}  // namespace radbias::asterix
