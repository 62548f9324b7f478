// The conversions between the wire and the core (idl/wire.h): epoch
// arithmetic, sites and plots both ways, and the correction subscribers apply.
#include "radbias/idl/wire.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "radbias/geodesy.h"

namespace radbias::wire {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// 2024-05-01T12:34:56.123456789Z
constexpr std::int64_t kMay2024Ns = 1'714'566'896'123'456'789;

TEST(MeasurementEpoch, IsMidnightUtcOfTheFirstPlotAndKeepsNanoseconds) {
  const MeasurementEpoch epoch = MeasurementEpoch::day_of(kMay2024Ns);
  EXPECT_EQ(epoch.epoch_ns(), 1'714'521'600'000'000'000);  // 2024-05-01T00:00:00Z
  EXPECT_EQ(epoch.epoch_ns() % MeasurementEpoch::kDayNs, 0);
  const double seconds = epoch.seconds_since(kMay2024Ns);
  EXPECT_NEAR(seconds, 45'296.123456789, 1e-9);
  // Round trip within a nanosecond, where a plain double of the epoch time
  // would be off by up to 128 ns.
  EXPECT_LE(std::llabs(epoch.time_ns(seconds) - kMay2024Ns), 1);
  EXPECT_GT(std::llabs(static_cast<std::int64_t>(static_cast<double>(kMay2024Ns)) - kMay2024Ns), 1);
  // A week later the precision is still far below a microsecond.
  const std::int64_t later_ns = kMay2024Ns + 7 * MeasurementEpoch::kDayNs + 1;
  EXPECT_LE(std::llabs(epoch.time_ns(epoch.seconds_since(later_ns)) - later_ns), 1);
}

TEST(MeasurementEpoch, NegativeTimesFloorToTheDayBefore) {
  EXPECT_EQ(MeasurementEpoch::day_of(-1).epoch_ns(), -MeasurementEpoch::kDayNs);
  EXPECT_EQ(MeasurementEpoch::day_of(0).epoch_ns(), 0);
  EXPECT_EQ(MeasurementEpoch::day_of(36'791'794).epoch_ns(), 0);  // a simulation's times
  EXPECT_EQ(MeasurementEpoch().time_ns(kNaN), 0);
}

TEST(FileSeconds, BecomeNanosecondsOrARefusal) {
  EXPECT_EQ(*file_seconds_to_ns(0.036791794), 36'791'794);
  EXPECT_EQ(*file_seconds_to_ns(-2.5), -2'500'000'000);
  EXPECT_FALSE(file_seconds_to_ns(kNaN).ok());
  EXPECT_FALSE(file_seconds_to_ns(1e10).ok());  // year 2286
}

Radar paper_radar() {
  Radar radar;
  radar.id = 0x0102;
  radar.name = "west";
  radar.site = {deg_to_rad(45.4), deg_to_rad(16.3), 123.5};
  radar.noise = {100.0, 0.0087, 0.0087};
  radar.scan_period_s = 4.0;
  return radar;
}

TEST(Sites, RoundTripThroughTheWire) {
  const Radar radar = paper_radar();
  const RadarSite site = site_from_radar(radar);
  EXPECT_EQ(site.radar_id(), 0x0102);
  EXPECT_NEAR(site.latitude_deg(), 45.4, 1e-12);
  EXPECT_EQ(site.scan_period_s(), 4.0);
  const Radar back = radar_from_site(site);
  EXPECT_EQ(back.name, "west");
  EXPECT_TRUE(same_radar_model(radar, back));
  EXPECT_NEAR(back.site.latitude_rad, radar.site.latitude_rad, 1e-15);
}

TEST(Plots, RoundTripThroughTheWireOnTheEpoch) {
  const MeasurementEpoch epoch = MeasurementEpoch::day_of(kMay2024Ns);
  Plot plot;
  plot.radar_id = 7;
  plot.target_id = 0x4840D6;
  plot.time_s = epoch.seconds_since(kMay2024Ns);
  plot.measurement = {123'456.5, 0.05, 6.0};
  const RadarPlot wire = plot_to_wire(plot, 42, kMay2024Ns);
  EXPECT_EQ(wire.sequence_number(), 42u);
  EXPECT_EQ(wire.time_ns(), kMay2024Ns);
  EXPECT_TRUE(std::isnan(wire.altitude_m()));
  const Plot back = plot_from_wire(wire, epoch);
  EXPECT_EQ(back.radar_id, 7);
  EXPECT_EQ(back.target_id, 0x4840D6u);
  EXPECT_EQ(back.time_s, plot.time_s);
  EXPECT_EQ(back.measurement.range_m, 123'456.5);
  EXPECT_EQ(back.measurement.azimuth_rad, 6.0);
}

BiasEstimate valid_estimate(std::uint16_t radar_id) {
  BiasEstimate e;
  e.radar_id(radar_id);
  e.range_offset_m(1000.0);
  e.range_gain(0.005);
  e.azimuth_offset_rad(0.0087);
  e.elevation_offset_rad(0.001);
  e.status(VALID);
  return e;
}

TEST(CorrectPlot, InvertsTheBiasModelOfInterfacesMd) {
  RadarPlot plot;
  plot.radar_id(1);
  plot.sequence_number(9);
  plot.range_m(100'500.0);
  plot.azimuth_rad(0.005);  // wraps below zero after the correction
  plot.elevation_rad(0.051);
  plot.altitude_m(6000.0);
  const auto corrected = correct_plot(plot, valid_estimate(1));
  ASSERT_TRUE(corrected.ok()) << corrected.error();
  EXPECT_NEAR(corrected->range_m(), (100'500.0 - 1000.0) / 1.005, 1e-9);
  EXPECT_NEAR(corrected->azimuth_rad(), 0.005 - 0.0087 + 2.0 * kPi, 1e-12);
  EXPECT_NEAR(corrected->elevation_rad(), 0.050, 1e-12);
  EXPECT_EQ(corrected->sequence_number(), 9u);
  EXPECT_EQ(corrected->altitude_m(), 6000.0);

  // Applying the model to a true measurement and correcting gives it back.
  const Polar truth{80'000.0, 0.07, 1.2};
  const Polar measured = apply_bias(truth, bias_of(valid_estimate(1)));
  plot.range_m(measured.range_m);
  plot.elevation_rad(measured.elevation_rad);
  plot.azimuth_rad(measured.azimuth_rad);
  const auto recovered = correct_plot(plot, valid_estimate(1));
  EXPECT_NEAR(recovered->range_m(), truth.range_m, 1e-8);
  EXPECT_NEAR(recovered->elevation_rad(), truth.elevation_rad, 1e-14);
  EXPECT_NEAR(recovered->azimuth_rad(), truth.azimuth_rad, 1e-14);
}

TEST(CorrectPlot, KeepsAMissingElevationMissing) {
  RadarPlot plot;
  plot.radar_id(1);
  plot.range_m(50'000.0);
  plot.azimuth_rad(1.0);
  plot.elevation_rad(kNaN);
  const auto corrected = correct_plot(plot, valid_estimate(1));
  ASSERT_TRUE(corrected.ok());
  EXPECT_TRUE(std::isnan(corrected->elevation_rad()));
}

TEST(CorrectPlot, RefusesAnotherRadarAndEstimatesNotToApply) {
  RadarPlot plot;
  plot.radar_id(2);
  EXPECT_NE(correct_plot(plot, valid_estimate(1)).error().find("radar 1"), std::string::npos);
  plot.radar_id(1);
  BiasEstimate e = valid_estimate(1);
  e.status(CONVERGING);
  EXPECT_NE(correct_plot(plot, e).error().find("CONVERGING"), std::string::npos);
  e.status(UNOBSERVABLE);
  EXPECT_FALSE(correct_plot(plot, e).ok());
  e.status(STALE);
  EXPECT_FALSE(correct_plot(plot, e).ok());
  EXPECT_TRUE(correct_plot(plot, e, /*accept_stale=*/true).ok());
  e.status(VALID);
  e.range_offset_m(std::numeric_limits<double>::infinity());
  EXPECT_FALSE(correct_plot(plot, e).ok());
}

TEST(Estimates, CarryTheStatusInTheWireOrder) {
  EXPECT_EQ(status_to_wire(BiasStatus::kConverging), CONVERGING);
  EXPECT_EQ(status_to_wire(BiasStatus::kValid), VALID);
  EXPECT_EQ(status_to_wire(BiasStatus::kUnobservable), UNOBSERVABLE);
  EXPECT_EQ(status_to_wire(BiasStatus::kStale), STALE);
  EXPECT_EQ(static_cast<int>(STALE), 3);  // interfaces.md: in this order

  OnlineEstimate estimate;
  estimate.deg = 0.004;
  RadarEstimateState radar;
  radar.radar_id = 5;
  radar.status = BiasStatus::kValid;
  radar.has_solution = true;
  radar.bias = {990.0, 0.0049, 0.0088, 0.0};
  radar.std = {30.0, 0.0003, 0.0002, 0.0};
  radar.observations_used = 1200;
  radar.newest_observation_time_s = 45'296.123456789;
  const BiasEstimate wire = estimate_to_wire(radar, estimate, MeasurementEpoch::day_of(kMay2024Ns));
  EXPECT_EQ(wire.radar_id(), 5);
  EXPECT_EQ(wire.status(), VALID);
  EXPECT_LE(std::llabs(wire.time_ns() - kMay2024Ns), 1);
  EXPECT_EQ(wire.observability(), 0.004);
  EXPECT_EQ(wire.observations_used(), 1200u);
  EXPECT_EQ(wire.std_range_offset_m(), 30.0);

  radar.newest_observation_time_s = kNaN;  // no solution yet
  radar.has_solution = false;
  const BiasEstimate none = estimate_to_wire(radar, estimate, MeasurementEpoch());
  EXPECT_EQ(none.time_ns(), 0);
  EXPECT_EQ(none.observability(), 0.0);
}

// radbias/v2/biases: every field of radbias/biases as estimate_to_wire
// writes it, then the time offset, its sigma and what it is against.
TEST(EstimatesV2, CarryTheV1FieldsAndTheTimeOffset) {
  OnlineEstimate estimate;
  estimate.deg = 0.004;
  estimate.time_reference = "mean";
  RadarEstimateState radar;
  radar.radar_id = 7;
  radar.status = BiasStatus::kValid;
  radar.has_solution = true;
  radar.bias = {990.0, 0.0049, 0.0088, 0.0011, 0.267};
  radar.std = {30.0, 0.0003, 0.0002, 0.0001, 0.004};
  radar.observations_used = 1200;
  radar.observations_pruned = 3;
  radar.newest_observation_time_s = 45'296.123456789;
  const MeasurementEpoch epoch = MeasurementEpoch::day_of(kMay2024Ns);
  const BiasEstimate v1 = estimate_to_wire(radar, estimate, epoch);
  const v2::BiasEstimate v2 = estimate_to_wire_v2(radar, estimate, epoch);
  EXPECT_EQ(v2.radar_id(), v1.radar_id());
  EXPECT_EQ(v2.time_ns(), v1.time_ns());
  EXPECT_EQ(v2.range_offset_m(), v1.range_offset_m());
  EXPECT_EQ(v2.range_gain(), v1.range_gain());
  EXPECT_EQ(v2.azimuth_offset_rad(), v1.azimuth_offset_rad());
  EXPECT_EQ(v2.elevation_offset_rad(), v1.elevation_offset_rad());
  EXPECT_EQ(v2.std_range_offset_m(), v1.std_range_offset_m());
  EXPECT_EQ(v2.std_range_gain(), v1.std_range_gain());
  EXPECT_EQ(v2.std_azimuth_offset_rad(), v1.std_azimuth_offset_rad());
  EXPECT_EQ(v2.std_elevation_offset_rad(), v1.std_elevation_offset_rad());
  EXPECT_EQ(v2.observability(), v1.observability());
  EXPECT_EQ(v2.observations_used(), v1.observations_used());
  EXPECT_EQ(v2.observations_pruned(), 3u);
  EXPECT_EQ(v2.status(), v1.status());
  EXPECT_EQ(v2.time_offset_s(), 0.267);
  EXPECT_EQ(v2.std_time_offset_s(), 0.004);
  EXPECT_EQ(v2.time_reference().to_string(), "mean");
  EXPECT_EQ(bias_of(v2).time_offset_s, 0.267);
  EXPECT_EQ(bias_of(v2).range_offset_m, 990.0);

  // Estimated, no solution yet: no information about the offset.
  radar.has_solution = false;
  const v2::BiasEstimate none = estimate_to_wire_v2(radar, estimate, epoch);
  EXPECT_EQ(none.time_offset_s(), 0.0);
  EXPECT_TRUE(std::isinf(none.std_time_offset_s()));
  // Not estimated: 0, 0 and no reference, whatever the state holds.
  radar.has_solution = true;
  estimate.time_reference.clear();
  const v2::BiasEstimate untimed = estimate_to_wire_v2(radar, estimate, epoch);
  EXPECT_EQ(untimed.time_offset_s(), 0.0);
  EXPECT_EQ(untimed.std_time_offset_s(), 0.0);
  EXPECT_EQ(untimed.time_reference().size(), 0u);
}

v2::BiasEstimate valid_estimate_v2(std::uint16_t radar_id, double time_offset_s) {
  const BiasEstimate v1 = valid_estimate(radar_id);
  v2::BiasEstimate e;
  e.radar_id(radar_id);
  e.range_offset_m(v1.range_offset_m());
  e.range_gain(v1.range_gain());
  e.azimuth_offset_rad(v1.azimuth_offset_rad());
  e.elevation_offset_rad(v1.elevation_offset_rad());
  e.status(VALID);
  e.time_offset_s(time_offset_s);
  e.time_reference("mean");
  return e;
}

TEST(CorrectPlotV2, CorrectsTheTimeAsWellAsTheMeasurement) {
  RadarPlot plot;
  plot.radar_id(1);
  plot.sequence_number(9);
  plot.time_ns(kMay2024Ns);
  plot.range_m(100'500.0);
  plot.azimuth_rad(1.0);
  plot.elevation_rad(0.051);
  // A clock 0.3 s late: the true time is 0.3 s before the stamp.
  const auto corrected = correct_plot(plot, valid_estimate_v2(1, 0.3));
  ASSERT_TRUE(corrected.ok()) << corrected.error();
  EXPECT_EQ(corrected->time_ns(), kMay2024Ns - 300'000'000);
  const auto spatial = correct_plot(plot, valid_estimate(1));
  ASSERT_TRUE(spatial.ok());
  EXPECT_EQ(spatial->time_ns(), kMay2024Ns);  // radbias/biases has no clock
  EXPECT_EQ(corrected->range_m(), spatial->range_m());
  EXPECT_EQ(corrected->azimuth_rad(), spatial->azimuth_rad());
  EXPECT_EQ(corrected->elevation_rad(), spatial->elevation_rad());
  EXPECT_EQ(corrected->sequence_number(), 9u);
  // An early clock, to the nanosecond.
  EXPECT_EQ(correct_plot(plot, valid_estimate_v2(1, -0.2000000004))->time_ns(),
            kMay2024Ns + 200'000'000);
  // The core's correction of the same plot is the same time.
  const double stamped_s = 45'000.0;
  RadarBias bias;
  bias.time_offset_s = 0.3;
  EXPECT_DOUBLE_EQ(correct_time(stamped_s, bias), stamped_s - 0.3);
}

TEST(CorrectPlotV2, RefusesWhatV1RefusesAndAnOffsetThatIsNoClockError) {
  RadarPlot plot;
  plot.radar_id(1);
  plot.time_ns(kMay2024Ns);
  EXPECT_NE(correct_plot(plot, valid_estimate_v2(2, 0.1)).error().find("radar 2"),
            std::string::npos);
  v2::BiasEstimate e = valid_estimate_v2(1, 0.1);
  e.status(CONVERGING);
  EXPECT_NE(correct_plot(plot, e).error().find("CONVERGING"), std::string::npos);
  e.status(STALE);
  EXPECT_FALSE(correct_plot(plot, e).ok());
  EXPECT_TRUE(correct_plot(plot, e, /*accept_stale=*/true).ok());
  e.status(VALID);
  e.time_offset_s(kNaN);
  EXPECT_NE(correct_plot(plot, e).error().find("time offset"), std::string::npos);
  e.time_offset_s(2.0 * 86'400.0);
  EXPECT_NE(correct_plot(plot, e).error().find("not a clock error"), std::string::npos);
  e.time_offset_s(0.1);
  e.range_gain(std::numeric_limits<double>::infinity());
  EXPECT_NE(correct_plot(plot, e).error().find("non-finite"), std::string::npos);
}

// The channels' types (interfaces.md section 6): a v2 site is the v1 site
// and separate_channels; a v2 plot the v1 plot and its detection (an octet
// of no detection type reads as unknown); a channel's estimate the v2
// estimate's fields and the channel, 1 SSR and 2 PSR.
TEST(Channels, SitesPlotsAndEstimatesCarryTheChannelsOnTheWire) {
  Radar radar = paper_radar();
  radar.separate_channels = true;
  const v2::RadarSite site = site_v2_from_radar(radar);
  const RadarSite v1 = site_from_radar(radar);
  EXPECT_EQ(site.radar_id(), v1.radar_id());
  EXPECT_EQ(site.latitude_deg(), v1.latitude_deg());
  EXPECT_EQ(site.scan_period_s(), v1.scan_period_s());
  EXPECT_TRUE(site.separate_channels());
  const Radar back = radar_from_site(site);
  EXPECT_TRUE(back.separate_channels);
  EXPECT_TRUE(same_radar_model(radar, back));
  EXPECT_FALSE(radar_from_site(v1).separate_channels);

  const MeasurementEpoch epoch = MeasurementEpoch::day_of(kMay2024Ns);
  Plot plot;
  plot.radar_id = 7;
  plot.target_id = 0x4840D6;
  plot.time_s = epoch.seconds_since(kMay2024Ns);
  plot.measurement = {123'456.5, 0.05, 6.0, 9000.0};
  for (const Detection detection :
       {Detection::kUnknown, Detection::kPsr, Detection::kSsr, Detection::kCombined}) {
    plot.detection = detection;
    const v2::RadarPlot wire = plot_to_wire_v2(plot, 42, kMay2024Ns);
    EXPECT_EQ(wire.detection(), static_cast<std::uint8_t>(detection));
    EXPECT_EQ(wire.sequence_number(), 42u);
    EXPECT_EQ(plot_v1_of(wire), plot_to_wire(plot, 42, kMay2024Ns));
    const Plot read = plot_from_wire(wire, epoch);
    EXPECT_EQ(read.detection, detection);
    EXPECT_EQ(read.time_s, plot.time_s);
    EXPECT_EQ(read.measurement.altitude_m, 9000.0);
  }
  EXPECT_EQ(detection_to_wire(Detection::kPsr), 1);
  EXPECT_EQ(detection_to_wire(Detection::kSsr), 2);
  EXPECT_EQ(detection_to_wire(Detection::kCombined), 3);
  EXPECT_EQ(detection_from_wire(4), Detection::kUnknown);
  EXPECT_EQ(detection_from_wire(255), Detection::kUnknown);

  OnlineEstimate estimate;
  estimate.deg = 0.004;
  estimate.time_reference = "mean";
  RadarEstimateState psr;
  psr.radar_id = 7;
  psr.channel = Channel::kPsr;
  psr.status = BiasStatus::kValid;
  psr.has_solution = true;
  psr.bias = {251.0, 0.001, 0.004, 0.0, 0.2};
  psr.std = {30.0, 0.0003, 0.0002, 0.0, 0.004};
  psr.observations_used = 900;
  psr.newest_observation_time_s = 45'296.5;
  const v2::BiasEstimate v2 = estimate_to_wire_v2(psr, estimate, epoch);
  const v2::ChannelBiasEstimate channel = channel_estimate_to_wire(psr, estimate, epoch);
  EXPECT_EQ(channel.radar_id(), 7);
  EXPECT_EQ(channel.channel(), 2);
  EXPECT_EQ(channel.time_ns(), v2.time_ns());
  EXPECT_EQ(channel.range_offset_m(), v2.range_offset_m());
  EXPECT_EQ(channel.range_gain(), v2.range_gain());
  EXPECT_EQ(channel.azimuth_offset_rad(), v2.azimuth_offset_rad());
  EXPECT_EQ(channel.elevation_offset_rad(), v2.elevation_offset_rad());
  EXPECT_EQ(channel.std_range_offset_m(), v2.std_range_offset_m());
  EXPECT_EQ(channel.std_range_gain(), v2.std_range_gain());
  EXPECT_EQ(channel.std_azimuth_offset_rad(), v2.std_azimuth_offset_rad());
  EXPECT_EQ(channel.std_elevation_offset_rad(), v2.std_elevation_offset_rad());
  EXPECT_EQ(channel.observability(), v2.observability());
  EXPECT_EQ(channel.observations_used(), v2.observations_used());
  EXPECT_EQ(channel.observations_pruned(), v2.observations_pruned());
  EXPECT_EQ(channel.status(), v2.status());
  EXPECT_EQ(channel.time_offset_s(), v2.time_offset_s());
  EXPECT_EQ(channel.std_time_offset_s(), v2.std_time_offset_s());
  EXPECT_EQ(channel.time_reference(), v2.time_reference());
  EXPECT_EQ(bias_of(channel).range_offset_m, 251.0);
  EXPECT_EQ(bias_of(channel).time_offset_s, 0.2);
  psr.channel = Channel::kSsr;
  EXPECT_EQ(channel_estimate_to_wire(psr, estimate, epoch).channel(), 1);
  EXPECT_EQ(channel_from_wire(1), Channel::kSsr);
  EXPECT_EQ(channel_from_wire(2), Channel::kPsr);
  EXPECT_FALSE(channel_from_wire(0));
  EXPECT_FALSE(channel_from_wire(3));
}

}  // namespace
}  // namespace radbias::wire
