// Conversion between the DDS types of idl/radbias_types.idl and the core
// types, the measurement epoch, and the plot correction that subscribers use.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "radbias/adsb.h"
#include "radbias/idl/radbias_types.h"
#include "radbias/measurement.h"
#include "radbias/online_estimator.h"
#include "radbias/result.h"

namespace radbias::wire {

// Wire times are int64 UTC nanoseconds since the Unix epoch; the core runs on
// double seconds. A double holds 1.7e18 ns only to 256 ns, so core seconds
// count from an epoch of the service's: midnight UTC of the day of the first
// plot it receives. A day's worth of seconds, and a few years beyond, keep
// sub-microsecond precision; and since the epoch is a whole day, the
// estimator's time grid (solve period, cluster buckets) is the same for every
// service that starts on that day, whichever plot it saw first.
class MeasurementEpoch {
 public:
  static constexpr std::int64_t kDayNs = 86'400'000'000'000;

  MeasurementEpoch() = default;
  // Midnight UTC at or before time_ns.
  static MeasurementEpoch day_of(std::int64_t time_ns);

  std::int64_t epoch_ns() const { return epoch_ns_; }
  // (time_ns - epoch) in seconds; exact integer difference, then one rounding.
  double seconds_since(std::int64_t time_ns) const;
  // epoch + seconds, rounded to the nanosecond. NaN or out of range gives 0.
  std::int64_t time_ns(double seconds) const;

 private:
  explicit MeasurementEpoch(std::int64_t epoch_ns) : epoch_ns_(epoch_ns) {}
  std::int64_t epoch_ns_ = 0;
};

// Seconds of a file (any epoch) to wire nanoseconds, and back. Fails for a
// non-finite time or one beyond int64 nanoseconds (year 2262).
Result<std::int64_t> file_seconds_to_ns(double time_s);

Radar radar_from_site(const RadarSite& site);
RadarSite site_from_radar(const Radar& radar);
// The same on radbias/v2/sites, with the radar's separate_channels.
Radar radar_from_site(const v2::RadarSite& site);
v2::RadarSite site_v2_from_radar(const Radar& radar);

// A plot's detection type on the wire (v2::RadarPlot::detection): 0
// unknown, 1 PSR only, 2 SSR / Mode S only, 3 combined, the values of the
// core's Detection. Any other octet is unknown.
std::uint8_t detection_to_wire(Detection detection);
Detection detection_from_wire(std::uint8_t detection);

// The core plot of a wire plot (sequence number and altitude stay behind).
Plot plot_from_wire(const RadarPlot& plot, const MeasurementEpoch& epoch);
// A wire plot of a core plot measured at time_ns; altitude NaN (none).
RadarPlot plot_to_wire(const Plot& plot, std::uint64_t sequence_number, std::int64_t time_ns);
// The same on radbias/v2/plot_batches, with the plot's detection; and the
// v1 plot of a v2 one (the detection stays behind).
Plot plot_from_wire(const v2::RadarPlot& plot, const MeasurementEpoch& epoch);
v2::RadarPlot plot_to_wire_v2(const Plot& plot, std::uint64_t sequence_number,
                              std::int64_t time_ns);
RadarPlot plot_v1_of(const v2::RadarPlot& plot);

// An ADS-B report on the wire (radbias/adsb) measured at time_ns: degrees
// for the core's radians, the same NaN and -1 unknowns; and back, its time
// in seconds since `epoch`.
AdsbTargetReport adsb_to_wire(const AdsbReport& report, std::int64_t time_ns);
AdsbReport adsb_from_wire(const AdsbTargetReport& wire, const MeasurementEpoch& epoch);

EstimateStatus status_to_wire(BiasStatus status);
std::string status_name(EstimateStatus status);  // "CONVERGING", ...

// The BiasEstimate of one radar of an estimate; time_ns is the newest
// observation used (0 without one).
BiasEstimate estimate_to_wire(const RadarEstimateState& radar, const OnlineEstimate& estimate,
                              const MeasurementEpoch& epoch);

// The same with the radar's time offset (radbias/v2/biases): time_offset_s
// and its sigma as estimated and time_reference as the estimate states it;
// 0, 0 and "" where time offsets are not estimated, and a sigma of +inf
// where they are but the radar has no solution.
v2::BiasEstimate estimate_to_wire_v2(const RadarEstimateState& radar,
                                     const OnlineEstimate& estimate, const MeasurementEpoch& epoch);

// The estimate of one channel of a radar whose channels are separate
// (radbias/v2/channel_biases): the fields of estimate_to_wire_v2 and the
// channel, 1 for kSsr and 2 for kPsr (the radar's state must be a channel's).
v2::ChannelBiasEstimate channel_estimate_to_wire(const RadarEstimateState& radar,
                                                 const OnlineEstimate& estimate,
                                                 const MeasurementEpoch& epoch);
// The channel of a ChannelBiasEstimate's octet: kSsr (1), kPsr (2), else empty.
std::optional<Channel> channel_from_wire(std::uint8_t channel);

// The biases a BiasEstimate carries, SI (the v2 one with time_offset_s).
RadarBias bias_of(const BiasEstimate& estimate);
RadarBias bias_of(const v2::BiasEstimate& estimate);
RadarBias bias_of(const v2::ChannelBiasEstimate& estimate);

// Applies an estimate to a plot of its radar (interfaces.md section 1):
//   r = (r_meas - range_offset_m) / (1 + range_gain)
//   a = a_meas - azimuth_offset_rad (wrapped to [0, 2 pi))
//   e = e_meas - elevation_offset_rad (NaN stays NaN: a 2D radar)
// A VALID estimate is applied. A STALE one carries the last numbers the
// service had, whatever their status was then; it is applied only with
// accept_stale. CONVERGING and UNOBSERVABLE ones fail, as do an estimate of
// another radar and non-finite biases. Every other field is copied.
Result<RadarPlot> correct_plot(const RadarPlot& plot, const BiasEstimate& estimate,
                               bool accept_stale = false);
// The same with a radbias/v2/biases estimate, which also corrects the time:
//   time_ns = time_ns_meas - round(time_offset_s * 1e9)
// (a time offset that does not fit int64 nanoseconds fails like a
// non-finite bias). Its rules for status, radar and finiteness are the above.
Result<RadarPlot> correct_plot(const RadarPlot& plot, const v2::BiasEstimate& estimate,
                               bool accept_stale = false);

}  // namespace radbias::wire
