// A simulator of asynchronous rotating radars observing targets on waypoint
// paths. It exists to test the method: its truth is known exactly.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "radbias/adsb.h"
#include "radbias/geodesy.h"
#include "radbias/measurement.h"

namespace radbias {

// A radar of a scenario: what the estimator knows (radar) plus what only the
// simulator knows (its true bias, antenna phase and coverage).
struct SimulatedRadar {
  Radar radar;
  // True systematic error at time 0; its time_offset_s is the radar's clock
  // error (a plot at true time t is stamped t + dt).
  RadarBias bias;
  // Linear drift of the true bias, per hour of scenario time (each component):
  // the bias at time t is bias + drift_per_hour * t / 3600 (bias_at).
  // time_offset_s drifts too: a clock running fast by 1e-6 is 0.0036 s/h.
  RadarBias drift_per_hour;
  // With radar.separate_channels: the true bias of the PSR channel (`bias`
  // is then the SSR / Mode S channel's), drifting by drift_per_hour as
  // `bias` does; its time offset is the radar's (one clock for both).
  RadarBias psr_bias;
  // With radar.separate_channels: the share of the plots the primary radar
  // alone detects (PSR channel) and the secondary alone (SSR channel); the
  // rest are combined detections (SSR channel).
  double psr_only_share = 0.3;
  double ssr_only_share = 0.2;
  double scan_phase_s = 0.0;       // time at which the beam points north, seconds
  double max_range_m = 0.0;        // no plot beyond this true slant range
  double min_elevation_rad = 0.0;  // no plot below this true elevation
};

// A point of a flight path on the WGS-84 ellipsoid.
struct Waypoint {
  double latitude_rad = 0.0;
  double longitude_rad = 0.0;
};

// A target's ADS-B transponder: it broadcasts its GNSS position every
// interval_s, with the noise its NACp announces, plus fault_enu_m when the
// GNSS or the transponder is faulty (or spoofed).
struct SimulatedAdsb {
  int nacp = 8;                    // 1..11: horizontal noise per axis nacp_epu_m(nacp) / 2.448
  double interval_s = 1.0;         // position update period, seconds, > 0
  double sigma_vertical_m = 15.0;  // noise of the geometric height, metres
  // 24-bit ICAO address, 1..2^24-1; 0 means the target's id (which must
  // then fit in 24 bits).
  std::uint32_t address = 0;
  // A constant position error (east, north, up, metres) in the ENU frame of
  // the true position: zero for a sound transponder.
  Eigen::Vector3d fault_enu_m = Eigen::Vector3d::Zero();
};

// A target flying geodesic legs between waypoints at constant speed and
// altitude, from start_time_s until it reaches its last waypoint. At each
// interior waypoint it flies a coordinated turn (fly-by: an arc tangent to
// both legs) at the rate g tan(bank_rad) / speed_mps.
struct SimulatedTarget {
  std::uint32_t id = 0;
  double speed_mps = 0.0;
  double altitude_m = 0.0;  // height above the ellipsoid
  // What its Mode C reports minus its height above the ellipsoid (geoid,
  // non-standard atmosphere), metres: seen by the 2D radars, which take
  // their plots' heights from Mode C.
  double altitude_offset_m = 0.0;
  double start_time_s = 0.0;
  double bank_rad = deg_to_rad(25.0);  // bank angle of the turns, in (0, pi/3]
  std::vector<Waypoint> waypoints;     // at least two
  std::optional<SimulatedAdsb> adsb;   // empty: not ADS-B equipped
};

// The ADS-B ground station of a scenario that gives none: SAC 0, SIC 250.
inline constexpr std::uint16_t kDefaultAdsbSourceId = 250;

struct Scenario {
  std::string name;
  double duration_s = 0.0;  // plots in [0, duration_s)
  std::uint64_t seed = 1;   // default seed; a command-line seed overrides it
  std::vector<SimulatedRadar> radars;
  std::vector<SimulatedTarget> targets;
  // The ground station that receives every ADS-B report (SAC << 8 | SIC).
  std::uint16_t adsb_source_id = kDefaultAdsbSourceId;
};

// A simulated plot with the true (unbiased, noise-free) measurement beside it.
// A 2D radar's plot has no elevation (NaN) and the target's Mode C height,
// offset by altitude_offset_m, with noise sigma_altitude_m, as altitude_m.
struct SimulatedPlot {
  Plot plot;    // what the radar reports: biased and noisy, stamped by its clock
  Polar truth;  // the true (r, e, a) at the true time (plot.time_s less the time offset)
};

// The true bias of a simulated radar at time t (seconds of scenario time);
// of its PSR channel's (psr_bias) with Channel::kPsr.
RadarBias bias_at(const SimulatedRadar& radar, double time_s, Channel channel = Channel::kWhole);

// The position of a target (ECEF, metres) at time t, or false if it is not
// flying at t.
bool target_position_ecef(const SimulatedTarget& target, double time_s, Eigen::Vector3d* ecef_m);

// All plots of a scenario, sorted by time (ties by radar id, then target id).
// A radar with separate channels draws each plot's detection from its
// shares (a stream of its own per radar and target, so the noise draws are
// those of the same radar undivided) and biases it with its channel's bias;
// the plots of any other radar have Detection::kUnknown.
// A radar plots a target when its beam, rotating clockwise with the scan
// period from north at scan_phase_s, passes the target's azimuth, provided the
// target is within coverage. The result depends only on the scenario and seed.
std::vector<SimulatedPlot> simulate(const Scenario& scenario, std::uint64_t seed);

// The ADS-B reports of a scenario's equipped targets, sorted by time (ties by
// address). Each target reports every adsb->interval_s while it is flying in
// [0, duration_s), the first at start_time_s plus a phase in [0, interval_s)
// drawn from its stream. A report's time is the true (GNSS) time, with no
// radar clock; its position is the true one plus Gaussian noise in the ENU
// frame of the true position (east and north nacp_epu_m(nacp) / 2.448 each,
// EPU being the 95 % radius of a circular Gaussian; up sigma_vertical_m)
// plus fault_enu_m. Velocity is the true one; pressure altitude is the
// target's height plus altitude_offset_m (its Mode C); nic is 8. The random
// stream of each target is its own and shared with no radar's, so the plots
// of simulate() do not depend on ADS-B.
std::vector<AdsbReport> simulate_adsb(const Scenario& scenario, std::uint64_t seed);

// The radars of a scenario as the estimator sees them.
std::vector<Radar> scenario_radars(const Scenario& scenario);

// The true biases at time 0 of the sensors of a scenario, in the order of
// channel_sensors(scenario_radars(scenario)) (channels.h): a radar with
// separate channels as its SSR (`bias`) then its PSR channel (`psr_bias`).
std::vector<RadarBias> sensor_biases(const Scenario& scenario);

}  // namespace radbias
