// radbias-gateway's CAT063 output: the radars' corrections of radbias/biases
// (radbias/v2/biases where published: it carries the time offsets) sent to
// trackers as ASTERIX CAT063 sensor status messages over UDP
// (docs/interfaces.md section 5; tools/gateway/README.md, "CAT063 out"). A
// radar whose PSR and SSR channels are separate (radbias/v2/channel_biases)
// has its SSR channel in I063/080-081 and its PSR channel in I063/090-092 of
// the same record (docs/interfaces.md section 6).
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "radbias/asterix/sensor_status.h"
#include "radbias/asterix/udp_receiver.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_types.h"
#include "radbias/result.h"

namespace radbias::tools {

// When a radar's message goes out: at once on its first estimate and on
// every change of its connection status; otherwise at most once per
// interval, the newest estimate of the interval once it has passed. With a
// refresh period, a radar's last message also goes out again once nothing
// was sent of it for that long, so that a tracker that joins late, or lost a
// datagram, has every radar's corrections within the period even while the
// estimates stand still.
class Cat063Pacing {
 public:
  using Clock = std::chrono::steady_clock;
  // refresh_s 0: no refresh.
  explicit Cat063Pacing(double interval_s = 1.0, double refresh_s = 0.0)
      : interval_(duration_of(interval_s)), refresh_(duration_of(refresh_s)) {}

  // A new estimate of the radar at `now`: true if it goes out now (then
  // call sent()); else it is pending until due() names the radar.
  bool offer(std::uint16_t radar_id, asterix::SensorConnection connection, Clock::time_point now);
  // Radars whose pending estimate may go out at `now`, and those due a
  // refresh.
  std::vector<std::uint16_t> due(Clock::time_point now) const;
  void sent(std::uint16_t radar_id, asterix::SensorConnection connection, Clock::time_point now);

 private:
  struct Radar {
    asterix::SensorConnection connection = asterix::SensorConnection::kOperational;
    Clock::time_point last_sent;
    bool pending = false;
  };
  static Clock::duration duration_of(double s) {
    return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
  }
  Clock::duration interval_;
  Clock::duration refresh_;  // zero: none
  std::map<std::uint16_t, Radar> radars_;
};

// The connection a BiasEstimate's status means: VALID operational, STALE and
// UNOBSERVABLE degraded, CONVERGING initialization.
asterix::SensorConnection connection_of(EstimateStatus status);

// A sample's biases as the message carries them: the elevation where
// estimated (its value or its standard deviation not 0), the time offset
// where the v2 sample has a time_reference.
asterix::SensorBiases sensor_biases_of(const BiasEstimate& estimate);
asterix::SensorBiases sensor_biases_of(const v2::BiasEstimate& estimate);
asterix::SensorBiases sensor_biases_of(const v2::ChannelBiasEstimate& estimate);

// The connection of a record that carries two channels: the worse of theirs
// (operational only when both are; degraded when either is).
asterix::SensorConnection worse_connection(asterix::SensorConnection a,
                                           asterix::SensorConnection b);

struct Cat063Settings {
  std::vector<std::string> out;  // ADDRESS:PORT[@IFACE]
  asterix::DataSource own;       // I063/010: radbias's own SAC/SIC
  std::uint8_t service_id = 1;   // I063/015
  double interval_s = 1.0;       // Cat063Pacing
  double refresh_s = 10.0;       // Cat063Pacing; 0: none
  // The exclusive reader profiles: the estimates of a hot-standby pair
  // (service/README.md, "Hot standby"), which shared readers do not match.
  bool exclusive = false;
};

struct Cat063Counters {
  // Samples taken (radbias/biases, radbias/v2/biases, radbias/v2/channel_biases).
  std::uint64_t estimates = 0;
  std::uint64_t messages = 0;  // CAT063 records sent (to every destination)
  std::uint64_t send_failures = 0;
  std::string last_failure;
  std::string unread_topic;  // why one of the topics is not read, if so
};

class Cat063Forwarder : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // Opens a socket per destination (fails on an address that is not
  // ADDRESS:PORT[@IFACE] or an interface that does not exist); nothing is
  // read before attach().
  static Result<std::unique_ptr<Cat063Forwarder>> open(const Cat063Settings& settings);
  ~Cat063Forwarder() override;
  Cat063Forwarder(const Cat063Forwarder&) = delete;
  Cat063Forwarder& operator=(const Cat063Forwarder&) = delete;

  // Subscribes to radbias/biases, radbias/v2/biases and
  // radbias/v2/channel_biases (a secured gateway without the permission of
  // one of the first two does with the other, and without the third sends
  // no PSR channel) and starts
  // the thread that sends pending messages. The forwarder must outlive the
  // bus (its readers call it).
  Result<bool> attach(bus::Bus& bus);

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

  Cat063Counters counters() const;
  std::string describe() const;

 private:
  explicit Cat063Forwarder(Cat063Settings settings);
  // With mutex_ held.
  void offer(const asterix::SensorBiases& biases, bool from_v2);
  // A channel's estimate of radbias/v2/channel_biases.
  void offer_channel(const v2::ChannelBiasEstimate& estimate);
  // The record's connection: the radar's, or the worse of its two channels'.
  asterix::SensorConnection connection_of_radar(std::uint16_t radar_id) const;
  void send(std::uint16_t radar_id);
  void pace();

  Cat063Settings settings_;
  std::vector<std::unique_ptr<asterix::UdpSender>> senders_;
  mutable std::mutex mutex_;
  Cat063Pacing pacing_;
  std::map<std::uint16_t, asterix::SensorBiases> latest_;
  std::map<std::uint16_t, bool> has_v2_;  // radars seen on radbias/v2/biases
  // The PSR channels of radars whose channels are separate.
  std::map<std::uint16_t, asterix::SensorBiases> psr_;
  Cat063Counters counters_;
  eprosima::fastdds::dds::DataReader* v1_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* v2_reader_ = nullptr;
  eprosima::fastdds::dds::DataReader* channel_reader_ = nullptr;
  std::atomic<bool> stop_{false};
  std::thread pacer_;
};

}  // namespace radbias::tools
