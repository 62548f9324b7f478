// A combined radar's PSR and SSR / Mode S channels as two sensors of the
// estimator (docs/architecture.md, "PSR and SSR channels"). A radar whose
// site says `channels: separate` becomes two sensors with its id, its site
// and its noise, one per channel, each with its own biases; a plot of it
// goes to its PSR channel when the primary radar alone detected it, to its
// SSR channel otherwise (SSR, Mode S and combined detections). Every other
// radar is one sensor, as it always was.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "radbias/measurement.h"

namespace radbias {

// The sensors of these radars, in their order: a radar with separate
// channels as its SSR channel then its PSR channel, any other as it is. A
// radar that is a channel already (channel not kWhole) stays as it is.
std::vector<Radar> channel_sensors(const std::vector<Radar>& radars);

// The channel a plot of a radar with separate channels belongs to: kPsr for a
// PSR-only detection, kSsr for SSR, Mode S and combined ones; empty for an
// unknown detection, which cannot be assigned.
std::optional<Channel> channel_of(Detection detection);

// A sensor's name in messages: "radar 12", "radar 12 psr".
std::string sensor_name(std::uint16_t radar_id, Channel channel);

// The index of each plot's sensor in a list of sensors (channel_sensors).
class SensorIndex {
 public:
  explicit SensorIndex(const std::vector<Radar>& sensors);

  // The sensor of the plot, or empty when its radar is not in the list or
  // its radar's channels are separate and its detection is unknown.
  std::optional<int> of(const Plot& plot) const;
  // Why of(plot) is empty, for a message.
  std::string why_not(const Plot& plot) const;

 private:
  static std::uint32_t key(std::uint16_t radar_id, Channel channel) {
    return static_cast<std::uint32_t>(radar_id) | (static_cast<std::uint32_t>(channel) << 16);
  }
  std::unordered_map<std::uint32_t, int> index_;
};

}  // namespace radbias
