#include "radbias/channels.h"

namespace radbias {

std::string to_string(Channel channel) {
  switch (channel) {
    case Channel::kWhole:
      return "whole";
    case Channel::kSsr:
      return "ssr";
    case Channel::kPsr:
      return "psr";
  }
  return "unknown";
}

std::string to_string(Detection detection) {
  switch (detection) {
    case Detection::kUnknown:
      return "unknown";
    case Detection::kPsr:
      return "psr";
    case Detection::kSsr:
      return "ssr";
    case Detection::kCombined:
      return "combined";
  }
  return "unknown";
}

std::vector<Radar> channel_sensors(const std::vector<Radar>& radars) {
  std::vector<Radar> sensors;
  sensors.reserve(radars.size());
  for (const Radar& radar : radars) {
    if (!radar.separate_channels || radar.channel != Channel::kWhole) {
      sensors.push_back(radar);
      continue;
    }
    for (const Channel channel : {Channel::kSsr, Channel::kPsr}) {
      Radar sensor = radar;
      sensor.channel = channel;
      sensors.push_back(std::move(sensor));
    }
  }
  return sensors;
}

std::optional<Channel> channel_of(Detection detection) {
  switch (detection) {
    case Detection::kPsr:
      return Channel::kPsr;
    case Detection::kSsr:
    case Detection::kCombined:
      return Channel::kSsr;
    case Detection::kUnknown:
      break;
  }
  return std::nullopt;
}

std::string sensor_name(std::uint16_t radar_id, Channel channel) {
  std::string name = "radar ";
  name += std::to_string(radar_id);
  if (channel != Channel::kWhole) {
    name += ' ';
    name += to_string(channel);
  }
  return name;
}

SensorIndex::SensorIndex(const std::vector<Radar>& sensors) {
  for (std::size_t i = 0; i < sensors.size(); ++i) {
    index_.emplace(key(sensors[i].id, sensors[i].channel), static_cast<int>(i));
  }
}

std::optional<int> SensorIndex::of(const Plot& plot) const {
  if (const auto whole = index_.find(key(plot.radar_id, Channel::kWhole)); whole != index_.end()) {
    return whole->second;
  }
  const std::optional<Channel> channel = channel_of(plot.detection);
  if (!channel) return std::nullopt;
  const auto it = index_.find(key(plot.radar_id, *channel));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

std::string SensorIndex::why_not(const Plot& plot) const {
  if (index_.contains(key(plot.radar_id, Channel::kSsr)) ||
      index_.contains(key(plot.radar_id, Channel::kPsr))) {
    return "plot of radar " + std::to_string(plot.radar_id) +
           " (channels separate) has no detection type: its channel is unknown";
  }
  return "plot of unknown radar " + std::to_string(plot.radar_id);
}

}  // namespace radbias
