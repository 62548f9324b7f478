// From a radar's bias estimate to the CAT063 sensor status message that
// carries it to a tracker, and back (to read a tracker's own reports), as
// plots.h does for CAT048 and plots. SI units on the estimate's side
// (radbias/measurement.h's RadarBias), the standard's on the message's.
#pragma once

#include <cstdint>
#include <optional>

#include "radbias/asterix/records.h"
#include "radbias/measurement.h"

namespace radbias::asterix {

// The sensor channel whose items a bias goes into: I063/080-081 for SSR /
// Mode S, I063/090-091 for PSR. Elevation, of which CAT063 has only the
// PSR's (I063/092), goes there from either channel.
enum class SensorChannel { kSsrModeS, kPsr };

// A radar's biases as a tracker needs them, SI: bias.range_offset_m (m),
// bias.range_gain (unitless), bias.azimuth_offset_rad,
// bias.elevation_offset_rad (rad), bias.time_offset_s (s, reported minus
// true time); the elevation and the time offset only where estimated.
struct SensorBiases {
  std::uint16_t radar_id = 0;  // SAC << 8 | SIC
  SensorConnection connection = SensorConnection::kOperational;
  RadarBias bias;
  bool elevation_estimated = false;
  bool time_offset_estimated = false;
};

// Who sends the message and when: I063/010, I063/015, I063/030.
struct SensorStatusHeader {
  DataSource tracker;
  std::uint8_t service_id = 1;
  double time_of_day_s = 0.0;  // s since midnight UTC
};

// Writes `bias` into the items of `channel`: range gain and offset (m to NM)
// into 080 (090), azimuth (rad to degrees) into 081 (091), and the
// elevation, when estimated, into 092. The place of a PSR channel's biases
// beside the SSR's, once a radar has both.
void set_channel_biases(SensorChannel channel, const RadarBias& bias, bool elevation_estimated,
                        Cat063Message& message);

// The message for one radar: 010, 015, 030 from the header; 050 = the
// radar (SAC = radar_id >> 8, SIC = radar_id & 0xFF); 060 = the connection
// (first octet, every NOGO bit 0); 070 = time_offset_s in ms when
// estimated; the biases on `channel` (set_channel_biases). Values are
// rounded to the items' LSBs on encoding (encode_cat063_record).
Cat063Message sensor_status_message(const SensorStatusHeader& header, const SensorBiases& biases,
                                    SensorChannel channel = SensorChannel::kSsrModeS);

// The inverse: a message's biases in SI, from its SSR / Mode S items
// (080, 081), else its PSR items (090, 091); 092 as the elevation, 070 as
// the time offset; the connection from 060 (operational without it). Empty
// without I063/050 or without any bias item.
std::optional<SensorBiases> sensor_biases_from_message(const Cat063Message& message);

}  // namespace radbias::asterix
