// ASTERIX times are seconds since midnight UTC (I048/140, I034/030); the date
// is not on the wire and comes from a reference: the pcap packet time, a
// file's modification time, or live the system clock.
#pragma once

namespace radbias::asterix {

inline constexpr double kSecondsPerDay = 86400.0;

// The UTC time (seconds since the Unix epoch) whose time of day is
// `time_of_day_s` and which lies within +-12 h of `reference_utc_s`: a report
// stamped 23:59:59 that arrives at 00:00:01 belongs to the day before. Leap
// seconds are ignored, as in Unix time.
double utc_from_time_of_day(double time_of_day_s, double reference_utc_s);

// Seconds since midnight UTC of a UTC epoch time, in [0, 86400).
double time_of_day_from_utc(double utc_s);

}  // namespace radbias::asterix
