#include "radbias/asterix/sensor_status.h"

#include <cmath>

#include "radbias/asterix/plots.h"

namespace radbias::asterix {
namespace {

constexpr double kDegPerRad = 180.0 / M_PI;

}  // namespace

void set_channel_biases(SensorChannel channel, const RadarBias& bias, bool elevation_estimated,
                        Cat063Message& message) {
  const RangeGainBias range{bias.range_gain, bias.range_offset_m / kMetresPerNauticalMile};
  const double azimuth_deg = bias.azimuth_offset_rad * kDegPerRad;
  if (channel == SensorChannel::kSsrModeS) {
    message.ssr_range = range;
    message.ssr_azimuth_bias_deg = azimuth_deg;
  } else {
    message.psr_range = range;
    message.psr_azimuth_bias_deg = azimuth_deg;
  }
  if (elevation_estimated) message.psr_elevation_bias_deg = bias.elevation_offset_rad * kDegPerRad;
}

Cat063Message sensor_status_message(const SensorStatusHeader& header, const SensorBiases& biases,
                                    SensorChannel channel) {
  Cat063Message m;
  m.source = header.tracker;
  m.service_id = header.service_id;
  m.time_of_day_s = header.time_of_day_s;
  m.sensor = DataSource{static_cast<std::uint8_t>(biases.radar_id >> 8),
                        static_cast<std::uint8_t>(biases.radar_id & 0xFF)};
  SensorStatus status;
  status.connection = static_cast<std::uint8_t>(biases.connection);
  m.status = status;
  if (biases.time_offset_estimated) m.time_stamping_bias_ms = biases.bias.time_offset_s * 1e3;
  set_channel_biases(channel, biases.bias, biases.elevation_estimated, m);
  return m;
}

std::optional<SensorBiases> sensor_biases_from_message(const Cat063Message& m) {
  if (!m.sensor) return std::nullopt;
  const std::optional<RangeGainBias>& range = m.ssr_range ? m.ssr_range : m.psr_range;
  const std::optional<double>& azimuth_deg =
      m.ssr_azimuth_bias_deg ? m.ssr_azimuth_bias_deg : m.psr_azimuth_bias_deg;
  if (!range && !azimuth_deg && !m.psr_elevation_bias_deg && !m.time_stamping_bias_ms) {
    return std::nullopt;
  }
  SensorBiases b;
  b.radar_id = m.sensor->radar_id();
  if (m.status) b.connection = static_cast<SensorConnection>(m.status->connection & 3);
  if (range) {
    b.bias.range_gain = range->gain;
    b.bias.range_offset_m = range->bias_nm * kMetresPerNauticalMile;
  }
  if (azimuth_deg) b.bias.azimuth_offset_rad = *azimuth_deg / kDegPerRad;
  if (m.psr_elevation_bias_deg) {
    b.elevation_estimated = true;
    b.bias.elevation_offset_rad = *m.psr_elevation_bias_deg / kDegPerRad;
  }
  if (m.time_stamping_bias_ms) {
    b.time_offset_estimated = true;
    b.bias.time_offset_s = *m.time_stamping_bias_ms * 1e-3;
  }
  return b;
}

}  // namespace radbias::asterix
