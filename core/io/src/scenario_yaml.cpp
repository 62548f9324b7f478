// Scenario files (scenario_yaml.h); the schema is documented in
// scenarios/README.md.
#include "radbias/io/scenario_yaml.h"

#include <yaml-cpp/yaml.h>

#include <GeographicLib/Geodesic.hpp>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "radbias/geodesy.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/io/yaml_reader.h"

namespace radbias::io {
namespace {

// Every helper takes `context`, the object a message is about ("target 101: ",
// "radar 1: bias: ", or "" at the top level).
class ScenarioParser {
 public:
  explicit ScenarioParser(const YamlReader& reader) : reader_(reader) {}

  Scenario parse(const YAML::Node& root) const {
    if (!root.IsMap())
      reader_.fail(root, "expected a mapping with name, duration_s, radars, targets");
    // A typo in an optional key (start_tme_s) would otherwise silently take
    // the default.
    reader_.check_keys(
        root,
        {"name", "duration_s", "seed", "altitude_offset_m", "adsb_station", "radars", "targets"},
        "");
    Scenario scenario;
    scenario.name = text(root, "name", "");
    scenario.duration_s = number(root, "duration_s", "");
    if (!(scenario.duration_s > 0.0)) reader_.fail(root["duration_s"], "duration_s must be > 0");
    // Beyond this, the simulator's scan counts (long long) could overflow.
    if (scenario.duration_s > kMaxScenarioDuration_s) {
      reader_.fail(root["duration_s"], "duration_s must be at most " +
                                           fixed(kMaxScenarioDuration_s, 0) + " (about 32 years)");
    }
    if (root["seed"]) scenario.seed = reader_.unsigned_integer(root["seed"], "seed");
    // Every target's Mode C offset unless the target gives its own.
    double altitude_offset_m = 0.0;
    if (root["altitude_offset_m"]) {
      altitude_offset_m = altitude_offset(root, "");
    }

    if (root["adsb_station"]) scenario.adsb_source_id = adsb_station(root["adsb_station"]);

    std::set<std::uint16_t> radar_ids;
    for (const YAML::Node& node : sequence(root, "radars", "")) {
      scenario.radars.push_back(radar(node));
      const std::uint16_t id = scenario.radars.back().radar.id;
      if (!radar_ids.insert(id).second)
        reader_.fail(node, "radar " + std::to_string(id) + ": duplicate id");
    }
    std::set<std::uint32_t> target_ids;
    for (const YAML::Node& node : sequence(root, "targets", "")) {
      scenario.targets.push_back(target(node, altitude_offset_m));
      const std::uint32_t id = scenario.targets.back().id;
      if (!target_ids.insert(id).second) {
        reader_.fail(node, "target " + std::to_string(id) + ": duplicate id");
      }
    }
    std::set<std::uint32_t> addresses;
    for (std::size_t i = 0; i < scenario.targets.size(); ++i) {
      const SimulatedTarget& target = scenario.targets[i];
      if (!target.adsb) continue;
      // Two aircraft on one address are one aircraft to every ADS-B user.
      if (!addresses.insert(target.adsb->address).second) {
        const YAML::Node adsb = root["targets"][i]["adsb"];
        reader_.fail(adsb["address"] ? adsb["address"] : adsb,
                     "target " + std::to_string(target.id) + ": adsb: address " +
                         std::to_string(target.adsb->address) + " is another target's too");
      }
    }
    const double adsb_bound = scenario_adsb_report_bound(scenario);
    if (!(adsb_bound <= kMaxScenarioPlots)) {
      reader_.fail(root,
                   "the scenario could make up to " + fixed(adsb_bound, 0) +
                       " ADS-B reports, more than the " + fixed(kMaxScenarioPlots, 0) +
                       " that fit in memory: lengthen adsb interval_s or shorten the flights");
    }
    const double plot_bound = scenario_plot_bound(scenario);
    if (!(plot_bound <= kMaxScenarioPlots)) {
      reader_.fail(root,
                   "the scenario could make up to " + fixed(plot_bound, 0) +
                       " plots (twice the scans of each radar over each target's flight), more " +
                       "than the " + fixed(kMaxScenarioPlots, 0) +
                       " that fit in memory: shorten duration_s or the flights, or lengthen " +
                       "scan_period_s");
    }
    return scenario;
  }

 private:
  // A finite number, map[key]; the message names it "CONTEXTKEY".
  double number(const YAML::Node& map, const std::string& key, const std::string& context) const {
    return reader_.number(reader_.required(map, key, context), context + key);
  }

  std::int64_t bounded_integer(const YAML::Node& map, const std::string& key,
                               const std::string& context, std::int64_t min, std::int64_t max,
                               bool hexadecimal = false) const {
    return reader_.integer(reader_.required(map, key, context), context + key, min, max,
                           hexadecimal);
  }

  std::string text(const YAML::Node& map, const std::string& key,
                   const std::string& context) const {
    const YAML::Node value = reader_.required(map, key, context);
    std::string text = reader_.text(value, context + key);
    if (text.empty()) reader_.fail(value, context + key + " must be a non-empty string");
    return text;
  }

  YAML::Node sequence(const YAML::Node& map, const std::string& key,
                      const std::string& context) const {
    const YAML::Node value = reader_.required(map, key, context);
    if (!value.IsSequence() || value.size() == 0) {
      reader_.fail(value, context + key + " must be a non-empty list");
    }
    return value;
  }

  SimulatedRadar radar(const YAML::Node& node) const {
    // Identity, site, noise and scan period: the same keys and checks as a
    // sites file, and the simulator's own keys below; any other is an error.
    Result<Radar> parsed = parse_radar(node, reader_.path(),
                                       {"scan_phase_s", "max_range_m", "min_elevation_deg", "bias",
                                        "drift_per_hour", "psr_bias", "detections"});
    if (!parsed) throw YamlError{parsed.error()};
    SimulatedRadar radar;
    radar.radar = std::move(parsed).value();
    const std::string context = "radar " + std::to_string(radar.radar.id) + ": ";

    // A faster antenna is no rotating radar, and the simulator counts scans
    // in long long: with the duration limit the count stays below 1e12.
    if (radar.radar.scan_period_s < kMinScenarioScanPeriod_s) {
      reader_.fail(node["scan_period_s"], context + "scan_period_s must be at least " +
                                              fixed(kMinScenarioScanPeriod_s, 3) +
                                              " s in a scenario");
    }
    // The phase is only defined modulo the period: one representation.
    radar.scan_phase_s = number(node, "scan_phase_s", context);
    if (!(radar.scan_phase_s >= 0.0 && radar.scan_phase_s < radar.radar.scan_period_s)) {
      reader_.fail(node["scan_phase_s"], context + "scan_phase_s must be in [0, scan_period_s)");
    }
    radar.max_range_m = number(node, "max_range_m", context);
    if (!(radar.max_range_m > 0.0))
      reader_.fail(node["max_range_m"], context + "max_range_m must be > 0");
    const double min_elevation_deg = number(node, "min_elevation_deg", context);
    if (std::abs(min_elevation_deg) > 90.0) {
      reader_.fail(node["min_elevation_deg"], context + "min_elevation_deg must be in [-90, 90]");
    }
    radar.min_elevation_rad = deg_to_rad(min_elevation_deg);

    radar.bias = true_bias(reader_.required(node, "bias", context), context + "bias: ", true);
    // A radar with separate channels: its PSR channel's own bias (its time
    // offset is the radar's clock, given in `bias`) and its detections.
    if (radar.radar.separate_channels) {
      radar.psr_bias =
          true_bias(reader_.required(node, "psr_bias", context), context + "psr_bias: ", false);
      if (node["detections"]) detection_shares(node["detections"], context, &radar);
    } else {
      for (const char* key : {"psr_bias", "detections"}) {
        if (node[key]) {
          reader_.fail(node[key], context + key + " needs channels: separate");
        }
      }
    }
    // Optional: a linear drift of the true bias per hour (the soak runs).
    // Checked for finiteness only; a drifted range gain that reaches -1 over
    // a long scenario is the scenario's own choice.
    if (node["drift_per_hour"]) {
      const YAML::Node drift = node["drift_per_hour"];
      const std::string drift_context = context + "drift_per_hour: ";
      if (!drift.IsMap()) reader_.fail(drift, drift_context + "expected a mapping");
      reader_.check_keys(drift,
                         {"range_offset_m", "range_gain", "azimuth_offset_rad",
                          "elevation_offset_rad", "time_offset_s"},
                         drift_context);
      RadarBias& d = radar.drift_per_hour;
      if (drift["range_offset_m"]) {
        d.range_offset_m = number(drift, "range_offset_m", drift_context);
      }
      if (drift["range_gain"]) d.range_gain = number(drift, "range_gain", drift_context);
      if (drift["azimuth_offset_rad"]) {
        d.azimuth_offset_rad = number(drift, "azimuth_offset_rad", drift_context);
      }
      if (drift["elevation_offset_rad"]) {
        d.elevation_offset_rad = number(drift, "elevation_offset_rad", drift_context);
      }
      if (drift["time_offset_s"]) d.time_offset_s = number(drift, "time_offset_s", drift_context);
    }
    return radar;
  }

  // A true bias mapping (`bias`, `psr_bias`); time_offset_s only where
  // `with_time` (a radar's clock is one, whatever its channels).
  RadarBias true_bias(const YAML::Node& bias, const std::string& bias_context,
                      bool with_time) const {
    RadarBias out;
    if (!bias.IsMap()) reader_.fail(bias, bias_context + "expected a mapping");
    std::set<std::string> keys = {"range_offset_m", "range_gain", "azimuth_offset_rad",
                                  "elevation_offset_rad"};
    if (with_time) keys.insert("time_offset_s");
    reader_.check_keys(bias, keys, bias_context);
    out.range_offset_m = number(bias, "range_offset_m", bias_context);
    out.range_gain = number(bias, "range_gain", bias_context);
    // 1 + drg scales every measured range; it must stay positive.
    if (!(out.range_gain > -1.0)) {
      reader_.fail(bias["range_gain"], bias_context + "range_gain must be > -1");
    }
    out.azimuth_offset_rad = number(bias, "azimuth_offset_rad", bias_context);
    if (std::abs(out.azimuth_offset_rad) >= kPi) {
      reader_.fail(bias["azimuth_offset_rad"],
                   bias_context + "azimuth_offset_rad must be in (-pi, pi)");
    }
    if (bias["elevation_offset_rad"]) {
      out.elevation_offset_rad = number(bias, "elevation_offset_rad", bias_context);
      if (std::abs(out.elevation_offset_rad) >= kPi / 2.0) {
        reader_.fail(bias["elevation_offset_rad"],
                     bias_context + "elevation_offset_rad must be in (-pi/2, pi/2)");
      }
    }
    // Optional: the radar's clock error, seconds (reported minus true time).
    // Beyond a minute it is a wrong clock, not an offset to estimate.
    if (bias["time_offset_s"]) {
      out.time_offset_s = number(bias, "time_offset_s", bias_context);
      if (std::abs(out.time_offset_s) > 60.0) {
        reader_.fail(bias["time_offset_s"], bias_context + "time_offset_s must be within +-60 s");
      }
    }
    return out;
  }

  // `detections: {psr_only: F, ssr_only: F}`: shares in [0, 1] whose sum is
  // at most 1 (the rest are combined detections).
  void detection_shares(const YAML::Node& node, const std::string& context,
                        SimulatedRadar* radar) const {
    const std::string shares_context = context + "detections: ";
    if (!node.IsMap()) reader_.fail(node, shares_context + "expected a mapping");
    reader_.check_keys(node, {"psr_only", "ssr_only"}, shares_context);
    const auto share = [&](const char* key, double* value) {
      if (!node[key]) return;
      *value = number(node, key, shares_context);
      if (!(*value >= 0.0 && *value <= 1.0)) {
        reader_.fail(node[key], shares_context + key + " must be in [0, 1]");
      }
    };
    share("psr_only", &radar->psr_only_share);
    share("ssr_only", &radar->ssr_only_share);
    if (radar->psr_only_share + radar->ssr_only_share > 1.0) {
      reader_.fail(node, shares_context + "psr_only + ssr_only must be at most 1");
    }
  }

  // A Mode C offset: tens of metres in practice; beyond a kilometre it is a
  // unit mistake.
  double altitude_offset(const YAML::Node& node, const std::string& context) const {
    const double offset_m = number(node, "altitude_offset_m", context);
    if (!(std::abs(offset_m) <= 1000.0)) {
      reader_.fail(node["altitude_offset_m"],
                   context + "altitude_offset_m must be in [-1000, 1000] m");
    }
    return offset_m;
  }

  SimulatedTarget target(const YAML::Node& node, double default_altitude_offset_m) const {
    if (!node.IsMap()) reader_.fail(node, "target: expected a mapping");
    reader_.check_keys(node,
                       {"id", "speed_mps", "altitude_m", "altitude_offset_m", "start_time_s",
                        "bank_deg", "waypoints", "adsb"},
                       "target: ");
    SimulatedTarget target;
    target.altitude_offset_m = default_altitude_offset_m;
    // 0 means unknown.
    target.id = static_cast<std::uint32_t>(
        bounded_integer(node, "id", "target: ", 1, std::numeric_limits<std::uint32_t>::max()));
    const std::string context = "target " + std::to_string(target.id) + ": ";

    target.speed_mps = number(node, "speed_mps", context);
    if (!(target.speed_mps > 0.0))
      reader_.fail(node["speed_mps"], context + "speed_mps must be > 0");
    target.altitude_m = number(node, "altitude_m", context);
    // Bounds that catch a height in feet or kilometres, not a rule of physics.
    if (target.altitude_m < -500.0 || target.altitude_m > 100000.0) {
      reader_.fail(node["altitude_m"], context + "altitude_m must be in [-500, 100000] m");
    }
    if (node["altitude_offset_m"]) target.altitude_offset_m = altitude_offset(node, context);
    if (node["start_time_s"]) target.start_time_s = number(node, "start_time_s", context);
    if (node["bank_deg"]) {
      const double bank_deg = number(node, "bank_deg", context);
      // Airliners turn at 25-30 deg; beyond 60 deg (2 g) is aerobatics.
      if (!(bank_deg > 0.0 && bank_deg <= 60.0)) {
        reader_.fail(node["bank_deg"], context + "bank_deg must be in (0, 60]");
      }
      target.bank_rad = deg_to_rad(bank_deg);
    }

    const YAML::Node waypoints = reader_.required(node, "waypoints", context);
    if (!waypoints.IsSequence() || waypoints.size() < 2) {
      reader_.fail(waypoints,
                   context + "waypoints must be a list of at least two [lat_deg, lon_deg]");
    }
    for (const YAML::Node& point : waypoints) {
      if (!point.IsSequence() || point.size() != 2) {
        reader_.fail(point, context + "a waypoint must be [lat_deg, lon_deg]");
      }
      const double latitude_deg = reader_.number(point[0], context + "waypoint lat_deg");
      const double longitude_deg = reader_.number(point[1], context + "waypoint lon_deg");
      if (std::abs(latitude_deg) > 90.0) {
        reader_.fail(point, context + "waypoint lat_deg must be in [-90, 90]");
      }
      if (longitude_deg < -180.0 || longitude_deg >= 360.0) {
        reader_.fail(point, context + "waypoint lon_deg must be in [-180, 360)");
      }
      const Waypoint waypoint{deg_to_rad(latitude_deg), deg_to_rad(longitude_deg)};
      // A leg of length zero has no direction.
      if (!target.waypoints.empty() &&
          target.waypoints.back().latitude_rad == waypoint.latitude_rad &&
          target.waypoints.back().longitude_rad == waypoint.longitude_rad) {
        reader_.fail(point, context + "a waypoint repeats the one before it");
      }
      target.waypoints.push_back(waypoint);
    }
    check_turns_fit(target, waypoints, context);
    if (node["adsb"]) target.adsb = adsb(node["adsb"], target.id, context);
    return target;
  }

  // The ground station of the scenario's ADS-B reports: {sac, sic}.
  std::uint16_t adsb_station(const YAML::Node& node) const {
    const std::string context = "adsb_station: ";
    if (!node.IsMap()) reader_.fail(node, context + "expected a mapping {sac, sic}");
    reader_.check_keys(node, {"sac", "sic"}, context);
    const std::int64_t sac = bounded_integer(node, "sac", context, 0, 255);
    const std::int64_t sic = bounded_integer(node, "sic", context, 0, 255);
    return static_cast<std::uint16_t>(sac << 8 | sic);
  }

  // A target's ADS-B transponder.
  SimulatedAdsb adsb(const YAML::Node& node, std::uint32_t target_id,
                     const std::string& target_context) const {
    const std::string context = target_context + "adsb: ";
    if (!node.IsMap()) reader_.fail(node, context + "expected a mapping with at least nacp");
    reader_.check_keys(node, {"nacp", "interval_s", "sigma_vertical_m", "address", "fault"},
                       context);
    SimulatedAdsb adsb;
    // NACp 0 announces no bound: such a report has no noise to weight it by.
    adsb.nacp = static_cast<int>(bounded_integer(node, "nacp", context, 1, 11));
    if (node["interval_s"]) {
      adsb.interval_s = number(node, "interval_s", context);
      if (!(adsb.interval_s > 0.0))
        reader_.fail(node["interval_s"], context + "interval_s must be > 0");
    }
    if (node["sigma_vertical_m"]) {
      adsb.sigma_vertical_m = number(node, "sigma_vertical_m", context);
      if (!(adsb.sigma_vertical_m >= 0.0)) {
        reader_.fail(node["sigma_vertical_m"], context + "sigma_vertical_m must be >= 0");
      }
    }
    constexpr std::int64_t kMaxAddress = (std::int64_t{1} << 24) - 1;
    if (node["address"]) {
      adsb.address = static_cast<std::uint32_t>(
          bounded_integer(node, "address", context, 1, kMaxAddress, true));
    } else if (target_id > kMaxAddress) {
      reader_.fail(node, context + "the target id " + std::to_string(target_id) +
                             " is no 24-bit ICAO address: give address (1.." +
                             std::to_string(kMaxAddress) + ")");
    } else {
      adsb.address = target_id;
    }
    if (node["fault"]) {
      const YAML::Node fault = node["fault"];
      const std::string fault_context = context + "fault: ";
      if (!fault.IsMap())
        reader_.fail(fault, fault_context + "expected a mapping {east_m, north_m, up_m}");
      reader_.check_keys(fault, {"east_m", "north_m", "up_m"}, fault_context);
      const char* const keys[3] = {"east_m", "north_m", "up_m"};
      for (int axis = 0; axis < 3; ++axis) {
        if (!fault[keys[axis]]) continue;
        const double error_m = number(fault, keys[axis], fault_context);
        // A GNSS position 1000 km off is a unit mistake, not a fault.
        if (!(std::abs(error_m) <= kMaxAdsbFault_m)) {
          reader_.fail(fault[keys[axis]], fault_context + keys[axis] + " must be within +-" +
                                              fixed(kMaxAdsbFault_m, 0) + " m");
        }
        adsb.fault_enu_m[axis] = error_m;
      }
    }
    return adsb;
  }

  // Each interior waypoint is flown by as a coordinated turn that takes
  // R tan(|dpsi| / 2) of both legs it joins (R = v^2 / (g tan bank), dpsi the
  // heading change; the geometry of FlightPath in core/src/simulator.cpp).
  // Waypoints too close for their turns would make the simulator bank harder
  // than configured, so they are an error here.
  void check_turns_fit(const SimulatedTarget& target, const YAML::Node& waypoints,
                       const std::string& context) const {
    constexpr double kGravity_mps2 = 9.80665;
    const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
    const double radius_m =
        target.speed_mps * target.speed_mps / (kGravity_mps2 * std::tan(target.bank_rad));
    struct Leg {
      double length_m, start_azimuth_deg, end_azimuth_deg;
    };
    std::vector<Leg> legs;
    for (std::size_t i = 0; i + 1 < target.waypoints.size(); ++i) {
      const Waypoint& a = target.waypoints[i];
      const Waypoint& b = target.waypoints[i + 1];
      Leg leg{};
      wgs84.Inverse(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad),
                    rad_to_deg(b.latitude_rad), rad_to_deg(b.longitude_rad), leg.length_m,
                    leg.start_azimuth_deg, leg.end_azimuth_deg);
      legs.push_back(leg);
    }
    // tangent_m[i]: what the turn at waypoint i takes of each adjacent leg.
    std::vector<double> tangent_m(target.waypoints.size(), 0.0);
    std::vector<double> change_deg(target.waypoints.size(), 0.0);
    for (std::size_t i = 1; i + 1 < target.waypoints.size(); ++i) {
      change_deg[i] =
          std::remainder(legs[i].start_azimuth_deg - legs[i - 1].end_azimuth_deg, 360.0);
      if (std::abs(change_deg[i]) >= 170.0) {
        reader_.fail(waypoints[i], context + "the path reverses at waypoint " +
                                       std::to_string(i + 1) + " (heading change " +
                                       fixed(change_deg[i], 1) +
                                       " deg); a fly-by turn needs less than 170 deg");
      }
      tangent_m[i] = radius_m * std::tan(deg_to_rad(std::abs(change_deg[i])) / 2.0);
    }
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const double taken_m = tangent_m[i] + tangent_m[i + 1];
      if (taken_m <= legs[i].length_m) continue;
      reader_.fail(waypoints[i + 1], context + "waypoints " + std::to_string(i + 1) + " and " +
                                         std::to_string(i + 2) + " are " +
                                         fixed(legs[i].length_m / 1000.0, 1) +
                                         " km apart, but the turns at " + "their ends (radius " +
                                         fixed(radius_m / 1000.0, 1) + " km at bank " +
                                         fixed(rad_to_deg(target.bank_rad), 1) + " deg) take " +
                                         fixed(taken_m / 1000.0, 1) + " km of that leg");
    }
  }

  static std::string fixed(double value, int decimals) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
  }

  const YamlReader& reader_;
};

}  // namespace

double scenario_plot_bound(const Scenario& scenario) {
  const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
  double bound = 0.0;
  for (const SimulatedTarget& target : scenario.targets) {
    double path_m = 0.0;
    for (std::size_t i = 0; i + 1 < target.waypoints.size(); ++i) {
      const Waypoint& a = target.waypoints[i];
      const Waypoint& b = target.waypoints[i + 1];
      double leg_m = 0.0;
      wgs84.Inverse(rad_to_deg(a.latitude_rad), rad_to_deg(a.longitude_rad),
                    rad_to_deg(b.latitude_rad), rad_to_deg(b.longitude_rad), leg_m);
      path_m += leg_m;
    }
    const double begin_s = std::max(0.0, target.start_time_s);
    const double end_s =
        std::min(scenario.duration_s, target.start_time_s + path_m / target.speed_mps);
    const double flying_s = std::max(0.0, end_s - begin_s);
    for (const SimulatedRadar& radar : scenario.radars) {
      bound += 2.0 * flying_s / radar.radar.scan_period_s + 16.0;
    }
  }
  return bound;
}

double scenario_adsb_report_bound(const Scenario& scenario) {
  double bound = 0.0;
  for (const SimulatedTarget& target : scenario.targets) {
    if (!target.adsb) continue;
    // At most one report per interval over the run, however long the flight.
    bound += scenario.duration_s / target.adsb->interval_s + 1.0;
  }
  return bound;
}

Result<Scenario> read_scenario_yaml(const std::string& path) {
  return read_yaml_file<Scenario>(path, [](const YamlReader& reader, const YAML::Node& root) {
    return ScenarioParser(reader).parse(root);
  });
}

}  // namespace radbias::io
