// When radbias-gateway sends a radar's CAT063 record (Cat063Pacing): its
// first estimate and every change of status at once, otherwise at most
// once a second with the newest estimate, and the last one again after a
// refresh period without any; and how a BiasEstimate becomes
// the record's status and items (tools/gateway/cat063_forwarder.h).
#include <gtest/gtest.h>

#include <chrono>
#include <vector>

#include "cat063_forwarder.h"

namespace radbias::tools {
namespace {

using asterix::SensorConnection;
using Clock = Cat063Pacing::Clock;
using std::chrono::milliseconds;

TEST(Cat063Pacing, AtMostOnceASecondExceptOnAChangeOfStatus) {
  Cat063Pacing pacing(1.0);
  const Clock::time_point t0 = Clock::now();
  // The first estimate goes at once.
  ASSERT_TRUE(pacing.offer(1, SensorConnection::kOperational, t0));
  pacing.sent(1, SensorConnection::kOperational, t0);
  // Within the second: pending, not due until the second has passed.
  EXPECT_FALSE(pacing.offer(1, SensorConnection::kOperational, t0 + milliseconds(100)));
  EXPECT_FALSE(pacing.offer(1, SensorConnection::kOperational, t0 + milliseconds(400)));
  EXPECT_TRUE(pacing.due(t0 + milliseconds(999)).empty());
  EXPECT_EQ(pacing.due(t0 + milliseconds(1000)), std::vector<std::uint16_t>{1});
  pacing.sent(1, SensorConnection::kOperational, t0 + milliseconds(1000));
  EXPECT_TRUE(pacing.due(t0 + milliseconds(3000)).empty());  // nothing new: nothing again
  // A change of status goes at once, however soon.
  EXPECT_TRUE(pacing.offer(1, SensorConnection::kDegraded, t0 + milliseconds(1010)));
  pacing.sent(1, SensorConnection::kDegraded, t0 + milliseconds(1010));
  // Radars are paced apart.
  EXPECT_TRUE(pacing.offer(2, SensorConnection::kOperational, t0 + milliseconds(1020)));
  pacing.sent(2, SensorConnection::kOperational, t0 + milliseconds(1020));
  EXPECT_FALSE(pacing.offer(1, SensorConnection::kDegraded, t0 + milliseconds(1500)));
  EXPECT_FALSE(pacing.offer(2, SensorConnection::kOperational, t0 + milliseconds(1500)));
  EXPECT_EQ(pacing.due(t0 + milliseconds(2015)), std::vector<std::uint16_t>{1});
  EXPECT_EQ(pacing.due(t0 + milliseconds(2020)), (std::vector<std::uint16_t>{1, 2}));
  // After a quiet second an estimate goes at once.
  EXPECT_TRUE(pacing.offer(2, SensorConnection::kOperational, t0 + milliseconds(5000)));
}

TEST(Cat063Pacing, ARefreshSendsTheLastRecordAgainOnceARadarWasQuietThatLong) {
  Cat063Pacing pacing(1.0, 10.0);
  const Clock::time_point t0 = Clock::now();
  ASSERT_TRUE(pacing.offer(1, SensorConnection::kOperational, t0));
  pacing.sent(1, SensorConnection::kOperational, t0);
  ASSERT_TRUE(pacing.offer(2, SensorConnection::kDegraded, t0 + milliseconds(4000)));
  pacing.sent(2, SensorConnection::kDegraded, t0 + milliseconds(4000));
  // Nothing new: nothing before the refresh period, then each radar at its own.
  EXPECT_TRUE(pacing.due(t0 + milliseconds(9999)).empty());
  EXPECT_EQ(pacing.due(t0 + milliseconds(10000)), std::vector<std::uint16_t>{1});
  pacing.sent(1, SensorConnection::kOperational, t0 + milliseconds(10000));
  EXPECT_TRUE(pacing.due(t0 + milliseconds(13999)).empty());
  EXPECT_EQ(pacing.due(t0 + milliseconds(14000)), std::vector<std::uint16_t>{2});
  pacing.sent(2, SensorConnection::kDegraded, t0 + milliseconds(14000));
  // An estimate sent restarts its radar's period; a pending one still goes
  // after the pacing interval, not the refresh period.
  EXPECT_FALSE(pacing.offer(1, SensorConnection::kOperational, t0 + milliseconds(10500)));
  EXPECT_EQ(pacing.due(t0 + milliseconds(11000)), std::vector<std::uint16_t>{1});
  pacing.sent(1, SensorConnection::kOperational, t0 + milliseconds(11000));
  EXPECT_TRUE(pacing.due(t0 + milliseconds(20999)).empty());
  EXPECT_EQ(pacing.due(t0 + milliseconds(21000)), std::vector<std::uint16_t>{1});
  // Without a refresh period a quiet radar is never due.
  Cat063Pacing quiet(1.0, 0.0);
  quiet.sent(1, SensorConnection::kOperational, t0);
  EXPECT_TRUE(quiet.due(t0 + std::chrono::hours(24)).empty());
}

TEST(Cat063Biases, StatusElevationAndTimeOffsetOfAnEstimate) {
  EXPECT_EQ(connection_of(EstimateStatus::VALID), SensorConnection::kOperational);
  EXPECT_EQ(connection_of(EstimateStatus::STALE), SensorConnection::kDegraded);
  EXPECT_EQ(connection_of(EstimateStatus::UNOBSERVABLE), SensorConnection::kDegraded);
  EXPECT_EQ(connection_of(EstimateStatus::CONVERGING), SensorConnection::kInitialization);

  BiasEstimate e;
  e.radar_id(0x190C);
  e.range_offset_m(250.0);
  e.range_gain(-0.001);
  e.azimuth_offset_rad(0.002);
  e.status(EstimateStatus::VALID);
  asterix::SensorBiases b = sensor_biases_of(e);
  EXPECT_EQ(b.radar_id, 0x190C);
  EXPECT_EQ(b.bias.range_offset_m, 250.0);
  EXPECT_EQ(b.bias.range_gain, -0.001);
  EXPECT_EQ(b.bias.azimuth_offset_rad, 0.002);
  EXPECT_FALSE(b.elevation_estimated);  // 0 with standard deviation 0: a 2D radar's
  EXPECT_FALSE(b.time_offset_estimated);
  e.std_elevation_offset_rad(1e-4);
  EXPECT_TRUE(sensor_biases_of(e).elevation_estimated);

  v2::BiasEstimate v;
  v.radar_id(0x190C);
  v.time_offset_s(0.25);
  EXPECT_FALSE(sensor_biases_of(v).time_offset_estimated);  // no time_reference
  v.time_reference("6412");
  b = sensor_biases_of(v);
  EXPECT_TRUE(b.time_offset_estimated);
  EXPECT_EQ(b.bias.time_offset_s, 0.25);
}

// A record of two channels says the worse connection: operational only when
// both are; degraded when either is.
TEST(Cat063Biases, TwoChannelsSayTheWorseConnection) {
  const SensorConnection operational = SensorConnection::kOperational;
  const SensorConnection degraded = SensorConnection::kDegraded;
  const SensorConnection initialization = SensorConnection::kInitialization;
  EXPECT_EQ(worse_connection(operational, operational), operational);
  EXPECT_EQ(worse_connection(operational, initialization), initialization);
  EXPECT_EQ(worse_connection(initialization, operational), initialization);
  EXPECT_EQ(worse_connection(initialization, degraded), degraded);
  EXPECT_EQ(worse_connection(degraded, operational), degraded);
  v2::ChannelBiasEstimate psr;
  psr.radar_id(0x1902);
  psr.channel(2);
  psr.status(EstimateStatus::VALID);
  psr.range_offset_m(250.0);
  psr.azimuth_offset_rad(0.004);
  psr.time_offset_s(0.1);
  psr.time_reference("mean");
  const asterix::SensorBiases biases = sensor_biases_of(psr);
  EXPECT_EQ(biases.radar_id, 0x1902);
  EXPECT_EQ(biases.connection, operational);
  EXPECT_EQ(biases.bias.range_offset_m, 250.0);
  EXPECT_EQ(biases.bias.azimuth_offset_rad, 0.004);
  EXPECT_TRUE(biases.time_offset_estimated);
  EXPECT_FALSE(biases.elevation_estimated);
}

}  // namespace
}  // namespace radbias::tools
