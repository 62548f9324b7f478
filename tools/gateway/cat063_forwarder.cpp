#include "cat063_forwarder.h"

#include <cmath>
#include <sstream>

#include "radbias/asterix/encoder.h"
#include "radbias/idl/wire.h"
#include "radbias/io/wall_clock.h"

namespace radbias::tools {

namespace dds = eprosima::fastdds::dds;
using asterix::SensorConnection;

bool Cat063Pacing::offer(std::uint16_t radar_id, SensorConnection connection,
                         Clock::time_point now) {
  const auto found = radars_.find(radar_id);
  if (found == radars_.end() || found->second.connection != connection ||
      now - found->second.last_sent >= interval_) {
    return true;
  }
  found->second.pending = true;
  return false;
}

std::vector<std::uint16_t> Cat063Pacing::due(Clock::time_point now) const {
  std::vector<std::uint16_t> radars;
  for (const auto& [id, radar] : radars_) {
    const Clock::duration quiet = now - radar.last_sent;
    if ((radar.pending && quiet >= interval_) ||
        (refresh_ > Clock::duration::zero() && quiet >= refresh_)) {
      radars.push_back(id);
    }
  }
  return radars;
}

void Cat063Pacing::sent(std::uint16_t radar_id, SensorConnection connection,
                        Clock::time_point now) {
  radars_[radar_id] = Radar{connection, now, false};
}

SensorConnection connection_of(EstimateStatus status) {
  switch (status) {
    case EstimateStatus::VALID:
      return SensorConnection::kOperational;
    case EstimateStatus::UNOBSERVABLE:
    case EstimateStatus::STALE:
      return SensorConnection::kDegraded;
    case EstimateStatus::CONVERGING:
    default:
      return SensorConnection::kInitialization;
  }
}

namespace {

template <typename Estimate>
asterix::SensorBiases common_biases(const Estimate& e) {
  asterix::SensorBiases b;
  b.radar_id = e.radar_id();
  b.connection = connection_of(e.status());
  b.bias.range_offset_m = e.range_offset_m();
  b.bias.range_gain = e.range_gain();
  b.bias.azimuth_offset_rad = e.azimuth_offset_rad();
  b.bias.elevation_offset_rad = e.elevation_offset_rad();
  b.elevation_estimated = e.elevation_offset_rad() != 0.0 || e.std_elevation_offset_rad() != 0.0;
  return b;
}

}  // namespace

asterix::SensorBiases sensor_biases_of(const BiasEstimate& estimate) {
  return common_biases(estimate);
}

namespace {

template <typename Estimate>
asterix::SensorBiases timed_biases(const Estimate& estimate) {
  asterix::SensorBiases b = common_biases(estimate);
  b.time_offset_estimated = estimate.time_reference().size() > 0;
  if (b.time_offset_estimated) b.bias.time_offset_s = estimate.time_offset_s();
  return b;
}

int rank(SensorConnection connection) {
  switch (connection) {
    case SensorConnection::kOperational:
      return 0;
    case SensorConnection::kInitialization:
      return 1;
    case SensorConnection::kDegraded:
      return 2;
    case SensorConnection::kNotConnected:
      return 3;
  }
  return 3;
}

}  // namespace

asterix::SensorBiases sensor_biases_of(const v2::BiasEstimate& estimate) {
  return timed_biases(estimate);
}

asterix::SensorBiases sensor_biases_of(const v2::ChannelBiasEstimate& estimate) {
  return timed_biases(estimate);
}

SensorConnection worse_connection(SensorConnection a, SensorConnection b) {
  return rank(a) >= rank(b) ? a : b;
}

Cat063Forwarder::Cat063Forwarder(Cat063Settings settings)
    : settings_(std::move(settings)), pacing_(settings_.interval_s, settings_.refresh_s) {}

Result<std::unique_ptr<Cat063Forwarder>> Cat063Forwarder::open(const Cat063Settings& settings) {
  using R = Result<std::unique_ptr<Cat063Forwarder>>;
  std::unique_ptr<Cat063Forwarder> forwarder(new Cat063Forwarder(settings));
  for (const std::string& text : settings.out) {
    auto endpoint = asterix::parse_udp_endpoint(text);
    if (!endpoint) return R::failure("--cat063-out " + text + ": " + endpoint.error());
    auto sender = asterix::UdpSender::open(*endpoint);
    if (!sender) return R::failure("--cat063-out " + text + ": " + sender.error());
    forwarder->senders_.push_back(std::move(sender.value()));
  }
  return forwarder;
}

Cat063Forwarder::~Cat063Forwarder() {
  stop_ = true;
  if (pacer_.joinable()) pacer_.join();
}

Result<bool> Cat063Forwarder::attach(bus::Bus& bus) {
  const auto reader = [&](bus::Topic topic) {
    return settings_.exclusive ? bus.create_exclusive_reader(topic, this)
                               : bus.create_reader(topic, this);
  };
  auto v1 = reader(bus::Topic::kBiases);
  auto v2 = reader(bus::Topic::kBiasesV2);
  if (!v1 && !v2) return Result<bool>::failure(v1.error() + "; " + v2.error());
  auto channels = reader(bus::Topic::kChannelBiases);
  if (v1) v1_reader_ = *v1;
  if (v2) v2_reader_ = *v2;
  if (channels) channel_reader_ = *channels;
  if (!v1 || !v2 || !channels) {
    std::lock_guard lock(mutex_);
    counters_.unread_topic = !v1 ? v1.error() : !v2 ? v2.error() : channels.error();
  }
  pacer_ = std::thread([this] { pace(); });
  return true;
}

void Cat063Forwarder::on_data_available(dds::DataReader* reader) {
  std::lock_guard lock(mutex_);
  // By the topic's name, not the pointers attach() keeps: a reader may be
  // called before create_reader has returned it.
  const std::string topic = reader->get_topicdescription()->get_name();
  if (topic == bus::topic_name(bus::Topic::kBiasesV2)) {
    bus::take_in_writer_order<v2::BiasEstimate>(
        reader, [this](v2::BiasEstimate&& e) { offer(sensor_biases_of(e), true); });
  } else if (topic == bus::topic_name(bus::Topic::kChannelBiases)) {
    bus::take_in_writer_order<v2::ChannelBiasEstimate>(
        reader, [this](v2::ChannelBiasEstimate&& e) { offer_channel(e); });
  } else {
    bus::take_in_writer_order<BiasEstimate>(
        reader, [this](BiasEstimate&& e) { offer(sensor_biases_of(e), false); });
  }
}

void Cat063Forwarder::offer(const asterix::SensorBiases& biases, bool from_v2) {
  ++counters_.estimates;
  // The service writes both topics sample for sample; once a radar is seen
  // on radbias/v2/biases, its radbias/biases samples say nothing more.
  if (from_v2) {
    has_v2_[biases.radar_id] = true;
  } else if (has_v2_.contains(biases.radar_id)) {
    return;
  }
  latest_[biases.radar_id] = biases;
  if (pacing_.offer(biases.radar_id, connection_of_radar(biases.radar_id),
                    Cat063Pacing::Clock::now())) {
    send(biases.radar_id);
  }
}

void Cat063Forwarder::offer_channel(const v2::ChannelBiasEstimate& estimate) {
  const std::optional<Channel> channel = wire::channel_from_wire(estimate.channel());
  if (!channel) {
    ++counters_.estimates;
    return;  // no channel of this release
  }
  const asterix::SensorBiases biases = sensor_biases_of(estimate);
  if (*channel == Channel::kSsr) {
    // The radar's estimate of radbias/v2/biases, sample for sample.
    offer(biases, true);
    return;
  }
  ++counters_.estimates;
  psr_[biases.radar_id] = biases;
  // Sent with the SSR channel, in one record: not before it is known.
  if (!latest_.contains(biases.radar_id)) return;
  if (pacing_.offer(biases.radar_id, connection_of_radar(biases.radar_id),
                    Cat063Pacing::Clock::now())) {
    send(biases.radar_id);
  }
}

SensorConnection Cat063Forwarder::connection_of_radar(std::uint16_t radar_id) const {
  const SensorConnection ssr = latest_.at(radar_id).connection;
  const auto psr = psr_.find(radar_id);
  return psr == psr_.end() ? ssr : worse_connection(ssr, psr->second.connection);
}

void Cat063Forwarder::send(std::uint16_t radar_id) {
  asterix::SensorBiases biases = latest_.at(radar_id);
  biases.connection = connection_of_radar(radar_id);
  const std::int64_t now_ns = io::wall_now_ns();
  constexpr std::int64_t kDayNs = 86'400'000'000'000;
  asterix::SensorStatusHeader header;
  header.tracker = settings_.own;
  header.service_id = settings_.service_id;
  header.time_of_day_s = static_cast<double>(now_ns % kDayNs) * 1e-9;
  // The radar's biases (a separate radar's SSR channel) go out as SSR /
  // Mode S (I063/080, 081); a separate radar's PSR channel as PSR (I063/090,
  // 091, and 092 where its elevation is estimated) in the same record.
  asterix::Cat063Message message =
      asterix::sensor_status_message(header, biases, asterix::SensorChannel::kSsrModeS);
  if (const auto psr = psr_.find(radar_id); psr != psr_.end()) {
    asterix::set_channel_biases(asterix::SensorChannel::kPsr, psr->second.bias,
                                psr->second.elevation_estimated, message);
  }
  const std::vector<std::vector<std::uint8_t>> records{asterix::encode_cat063_record(message)};
  std::vector<std::uint8_t> datagram;
  asterix::append_data_blocks(63, records, datagram);
  for (const auto& sender : senders_) {
    if (auto sent = sender->send(datagram); sent) {
      ++counters_.messages;
    } else {
      ++counters_.send_failures;
      counters_.last_failure = sent.error();
    }
  }
  pacing_.sent(radar_id, biases.connection, Cat063Pacing::Clock::now());
}

void Cat063Forwarder::pace() {
  while (!stop_) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std::lock_guard lock(mutex_);
    for (std::uint16_t radar_id : pacing_.due(Cat063Pacing::Clock::now())) send(radar_id);
  }
}

Cat063Counters Cat063Forwarder::counters() const {
  std::lock_guard lock(mutex_);
  return counters_;
}

std::string Cat063Forwarder::describe() const {
  const Cat063Counters c = counters();
  std::ostringstream text;
  text << "CAT063: " << c.estimates << " estimates taken, " << c.messages << " records sent to "
       << senders_.size() << " destination(s)";
  if (!c.unread_topic.empty()) text << " (" << c.unread_topic << ")";
  if (c.send_failures > 0) {
    text << ", " << c.send_failures << " sends failed (last: " << c.last_failure << ")";
  }
  return text.str();
}

}  // namespace radbias::tools
