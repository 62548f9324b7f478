// The simulator (simulator.h): targets on geodesic legs joined by coordinated
// turns, radars whose beams rotate clockwise, plots biased per method.md
// section 2 and made noisy with a random stream that is the same on every
// platform.
//
// Preconditions (read_scenario_yaml checks them): scan_period_s > 0,
// speed_mps > 0, bank_rad in (0, pi/2), at least two waypoints (a radar or
// target without them makes no plots), unique radar and target ids (pairs
// with equal ids would share a random stream), and legs long enough for the
// turns at their ends (otherwise the turns are tightened, see FlightPath).
#include "radbias/simulator.h"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <tuple>
#include <utility>
#include <variant>
#include <vector>

namespace radbias {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// The beam search stops refining a plot time once the step is below this.
constexpr double kBeamTimeTolerance_s = 1e-9;
// The fixed-point iteration contracts by (target azimuth rate) / (beam rate)
// per step; only a target within some tens of metres horizontally of the site
// comes close to 1, and such a crossing is dropped rather than guessed.
constexpr int kMaxBeamIterations = 100;

// Standard gravity (m/s^2): a coordinated turn at bank angle phi and speed v
// has the rate omega = g tan(phi) / v and the radius v^2 / (g tan(phi)).
constexpr double kGravity_mps2 = 9.80665;
// Below this heading change (rad) a waypoint is flown straight through.
constexpr double kMinTurn_rad = 1e-9;

// A target's path as segments flown one after another at constant speed and
// altitude: geodesic legs between waypoints, joined at each interior waypoint
// by a coordinated turn, an arc tangent to both legs that shortens each of
// them by the turn's tangent distance R tan(|dpsi| / 2) (a fly-by waypoint:
// the target passes inside the waypoint, it does not overfly it).
//
// The arc is built on the tangent plane (ENU) of its centre, where it is a
// circle of radius R = v^2 / (g tan(bank)) to within R^2 / earth radius^2
// (1e-5 at R = 14 km). Its ends are placed exactly on the geodesic tangent
// points: radius and bearing from the centre are interpolated linearly in
// arc length between the ends' values, so the position is continuous where a
// leg meets the arc, and the speed is constant to the same 1e-5.
class FlightPath {
 public:
  explicit FlightPath(const SimulatedTarget& target)
      : altitude_m_(target.altitude_m),
        speed_mps_(target.speed_mps),
        start_time_s_(target.start_time_s) {
    const bool valid = target.waypoints.size() >= 2 && std::isfinite(target.speed_mps) &&
                       target.speed_mps > 0.0 && target.bank_rad > 0.0 &&
                       target.bank_rad < kPi / 2.0;
    if (!valid) return;
    build(target);
  }

  bool has_legs() const { return !segments_.empty(); }
  double start_time_s() const { return start_time_s_; }
  double arrival_time_s() const { return arrival_time_s_; }
  bool is_flying(double time_s) const {
    return has_legs() && time_s >= start_time_s_ && time_s <= arrival_time_s_;
  }

  // ECEF position (m) at time_s. Before the start and after the arrival the
  // first and last legs are extended: the beam search iterates on times just
  // outside the flight before it learns that a crossing falls outside it.
  // Requires has_legs().
  Eigen::Vector3d position_ecef(double time_s) const {
    // speed_mps is ground speed along the ellipsoid; at altitude h the ECEF
    // speed is larger by about h / (earth radius), 0.1 % at 6 km.
    const double distance_m = (time_s - start_time_s_) * speed_mps_;
    // The last segment that starts at or before distance_m (the first if none).
    auto after = std::upper_bound(
        segments_.begin() + 1, segments_.end(), distance_m,
        [](double d, const Segment& segment) { return d < segment.start_distance_m; });
    const Segment& segment = *(after - 1);
    const double along_m = distance_m - segment.start_distance_m;
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
    if (const Leg* leg = std::get_if<Leg>(&segment.shape)) {
      leg->line.Position(leg->line_start_m + along_m, latitude_deg, longitude_deg);
    } else {
      const Turn& turn = std::get<Turn>(segment.shape);
      const double f = along_m / segment.length_m;
      const double radius_m = turn.radius_start_m + f * (turn.radius_end_m - turn.radius_start_m);
      const double bearing_rad = turn.bearing_start_rad + f * turn.sweep_rad;
      const double up_m = turn.up_start_m + f * (turn.up_end_m - turn.up_start_m);
      const GeodeticPoint point = ecef_to_geodetic(turn.centre.ecef_from_enu(
          {radius_m * std::sin(bearing_rad), radius_m * std::cos(bearing_rad), up_m}));
      latitude_deg = rad_to_deg(point.latitude_rad);
      longitude_deg = rad_to_deg(point.longitude_rad);
    }
    return geodetic_to_ecef({deg_to_rad(latitude_deg), deg_to_rad(longitude_deg), altitude_m_});
  }

 private:
  // The flown part of a leg: its geodesic from line_start_m on.
  struct Leg {
    GeographicLib::GeodesicLine line;  // from its first waypoint to its second
    double line_start_m;               // where the previous turn left the line
  };
  // A turn in the ENU frame of its centre (height 0): the position at
  // fraction f of the arc has bearing bearing_start + f sweep from the centre
  // (clockwise from the frame's north), horizontal distance and up linear in f.
  struct Turn {
    SiteFrame centre;
    double radius_start_m;
    double radius_end_m;
    double bearing_start_rad;
    double sweep_rad;  // > 0 for a right (clockwise) turn
    double up_start_m;
    double up_end_m;
  };
  struct Segment {
    std::variant<Leg, Turn> shape;
    double start_distance_m;  // along-path distance at the segment's start
    double length_m;
  };

  // The geodesic of one leg and what the turns at its two ends take of it.
  struct LegGeometry {
    GeographicLib::GeodesicLine line;
    double length_m = 0.0;
    double start_azimuth_deg = 0.0;  // at its first waypoint
    double end_azimuth_deg = 0.0;    // at its second waypoint
  };

  void build(const SimulatedTarget& target) {
    const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
    std::vector<LegGeometry> legs;
    for (std::size_t i = 0; i + 1 < target.waypoints.size(); ++i) {
      const Waypoint& from = target.waypoints[i];
      const Waypoint& to = target.waypoints[i + 1];
      LegGeometry leg{wgs84.InverseLine(rad_to_deg(from.latitude_rad),
                                        rad_to_deg(from.longitude_rad), rad_to_deg(to.latitude_rad),
                                        rad_to_deg(to.longitude_rad))};
      leg.length_m = leg.line.Distance();
      leg.start_azimuth_deg = leg.line.Azimuth();
      double latitude_deg = 0.0;
      double longitude_deg = 0.0;
      leg.line.Position(leg.length_m, latitude_deg, longitude_deg, leg.end_azimuth_deg);
      legs.push_back(leg);
    }

    // Turn k joins leg k and leg k + 1 at waypoint k + 1: its signed heading
    // change and tangent distance at the configured bank.
    const std::size_t turns = legs.size() - 1;
    const double radius_m = speed_mps_ * speed_mps_ / (kGravity_mps2 * std::tan(target.bank_rad));
    std::vector<double> change_rad(turns);
    std::vector<double> tangent_m(turns);
    for (std::size_t k = 0; k < turns; ++k) {
      change_rad[k] =
          wrap_difference(deg_to_rad(legs[k + 1].start_azimuth_deg - legs[k].end_azimuth_deg));
      tangent_m[k] = std::abs(change_rad[k]) < kMinTurn_rad
                         ? 0.0
                         : radius_m * std::tan(std::abs(change_rad[k]) / 2.0);
    }
    // read_scenario_yaml rejects waypoints too close for their turns; a
    // scenario built in code that has them gets tighter turns (a steeper bank)
    // that fit: each turn shrinks by the worst ratio of its two legs, so that
    // no leg is consumed beyond its length.
    std::vector<double> scale(turns, 1.0);
    for (std::size_t leg = 0; leg < legs.size(); ++leg) {
      const double taken_m =
          (leg > 0 ? tangent_m[leg - 1] : 0.0) + (leg < turns ? tangent_m[leg] : 0.0);
      if (taken_m <= legs[leg].length_m) continue;
      const double ratio = legs[leg].length_m / taken_m;
      if (leg > 0) scale[leg - 1] = std::min(scale[leg - 1], ratio);
      if (leg < turns) scale[leg] = std::min(scale[leg], ratio);
    }
    for (std::size_t k = 0; k < turns; ++k) tangent_m[k] *= scale[k];

    double distance_m = 0.0;
    for (std::size_t i = 0; i < legs.size(); ++i) {
      const double begin_m = i > 0 ? tangent_m[i - 1] : 0.0;
      const double end_m = legs[i].length_m - (i < turns ? tangent_m[i] : 0.0);
      segments_.push_back({Leg{legs[i].line, begin_m}, distance_m, end_m - begin_m});
      distance_m += end_m - begin_m;
      if (i < turns && tangent_m[i] > 0.0) {
        Segment turn = make_turn(legs[i], end_m, legs[i + 1], tangent_m[i], change_rad[i]);
        turn.start_distance_m = distance_m;
        distance_m += turn.length_m;
        segments_.push_back(std::move(turn));
      }
    }
    arrival_time_s_ = start_time_s_ + distance_m / speed_mps_;
  }

  // The arc from `in` at in_end_m to `out` at tangent_m (its tangent points),
  // turning by change_rad.
  static Segment make_turn(const LegGeometry& in, double in_end_m, const LegGeometry& out,
                           double tangent_m, double change_rad) {
    double in_latitude_deg = 0.0;
    double in_longitude_deg = 0.0;
    double in_azimuth_deg = 0.0;
    in.line.Position(in_end_m, in_latitude_deg, in_longitude_deg, in_azimuth_deg);
    double out_latitude_deg = 0.0;
    double out_longitude_deg = 0.0;
    out.line.Position(tangent_m, out_latitude_deg, out_longitude_deg);
    // The centre lies one radius abeam of the entry point, on the side of the
    // turn: to the right (heading + 90 deg) of a clockwise turn.
    const double radius_m = tangent_m / std::tan(std::abs(change_rad) / 2.0);
    double centre_latitude_deg = 0.0;
    double centre_longitude_deg = 0.0;
    GeographicLib::Geodesic::WGS84().Direct(in_latitude_deg, in_longitude_deg,
                                            in_azimuth_deg + (change_rad > 0.0 ? 90.0 : -90.0),
                                            radius_m, centre_latitude_deg, centre_longitude_deg);
    const SiteFrame centre(
        {deg_to_rad(centre_latitude_deg), deg_to_rad(centre_longitude_deg), 0.0});
    const Eigen::Vector3d entry_m = centre.enu_from_ecef(
        geodetic_to_ecef({deg_to_rad(in_latitude_deg), deg_to_rad(in_longitude_deg), 0.0}));
    const Eigen::Vector3d exit_m = centre.enu_from_ecef(
        geodetic_to_ecef({deg_to_rad(out_latitude_deg), deg_to_rad(out_longitude_deg), 0.0}));
    Turn turn{centre,
              entry_m.head<2>().norm(),
              exit_m.head<2>().norm(),
              std::atan2(entry_m.x(), entry_m.y()),
              0.0,
              entry_m.z(),
              exit_m.z()};
    // The bearing from the centre turns by the heading change (both below pi).
    turn.sweep_rad = wrap_difference(std::atan2(exit_m.x(), exit_m.y()) - turn.bearing_start_rad);
    const double length_m =
        0.5 * (turn.radius_start_m + turn.radius_end_m) * std::abs(turn.sweep_rad);
    return {turn, 0.0, length_m};
  }

  std::vector<Segment> segments_;
  double altitude_m_;
  double speed_mps_;
  double start_time_s_;
  double arrival_time_s_ = 0.0;
};

// The times in [begin_s, end_s) at which the beam of a radar points at the
// target's true azimuth.
//
// With the beam at 2 pi frac((t - phase) / T) and the target's azimuth A(t)
// unwrapped along the flight (continuous, not reset at north), the beam
// passes the target where f(t) = (t - phase) / T - A(t) / (2 pi) is an integer
// m. f increases as long as the target's azimuth rate is below the beam's, so
// each m is one crossing: one plot per relative revolution, none lost or
// doubled when the target's azimuth wraps at north (a beam revolution counted
// from north may then hold zero or two crossings, which is what a real radar
// sees). Each crossing solves t = phase + (m + A(t) / (2 pi)) T by fixed-point
// iteration from the azimuth of the previous crossing.
std::vector<double> beam_crossing_times(const RadarModel& model, const SimulatedRadar& radar,
                                        const FlightPath& path, double begin_s, double end_s) {
  std::vector<double> times_s;
  const double period_s = radar.radar.scan_period_s;
  const double phase_s = radar.scan_phase_s;
  if (!(period_s > 0.0) || !std::isfinite(period_s) || !std::isfinite(phase_s) ||
      !(begin_s < end_s)) {
    return times_s;
  }
  auto azimuth_rad = [&](double time_s) {
    return model.measure(path.position_ecef(time_s)).azimuth_rad;
  };
  // The unwrapped azimuth at the last solved time; each step of the target
  // between crossings (one scan) turns its azimuth by far less than pi.
  double unwrapped_rad = azimuth_rad(begin_s);
  // The first m with a crossing at or after begin_s: f is increasing.
  const double first = std::ceil((begin_s - phase_s) / period_s - unwrapped_rad / kTwoPi);
  // A target circling the site changes the count by one per circle; the cap
  // only keeps a pathological path from looping for ever.
  const double crossings = 2.0 * (end_s - begin_s) / period_s + 16.0;
  // Scan counts beyond 2^53 are no longer whole numbers in a double (and
  // beyond 2^63 not a long long): times and phases the scenario reader
  // refuses (scenarios/README.md); such a radar of a Scenario built in code
  // sees nothing rather than overflowing.
  if (!(std::abs(first) < 0x1p53) || !(crossings < 0x1p53)) return times_s;
  auto m = static_cast<long long>(first);
  const auto max_crossings = static_cast<long long>(crossings);
  for (long long count = 0; count < max_crossings; ++count, ++m) {
    const double guess_s = phase_s + (static_cast<double>(m) + unwrapped_rad / kTwoPi) * period_s;
    double time_s = guess_s;
    double at_time_rad = unwrapped_rad;
    bool converged = false;
    for (int iteration = 0; iteration < kMaxBeamIterations && !converged; ++iteration) {
      at_time_rad = unwrapped_rad + wrap_difference(azimuth_rad(time_s) - unwrapped_rad);
      const double next_s = phase_s + (static_cast<double>(m) + at_time_rad / kTwoPi) * period_s;
      converged = std::abs(next_s - time_s) < kBeamTimeTolerance_s;
      time_s = next_s;
    }
    if ((converged ? time_s : guess_s) >= end_s) break;
    if (converged && time_s >= begin_s) times_s.push_back(time_s);
    unwrapped_rad = at_time_rad;
  }
  return times_s;
}

// splitmix64 (Steele, Lea, Flood 2014): a bijective 64-bit mixer, used to
// derive well-separated seeds from (seed, radar id, target id).
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

// Standard normal numbers that are the same on every platform: mt19937_64 is
// specified exactly by the standard, while std::normal_distribution and
// std::uniform_real_distribution are not. Marsaglia's polar method needs only
// sqrt (exact in IEEE arithmetic) and log.
class GaussianStream {
 public:
  explicit GaussianStream(std::uint64_t seed) : engine_(seed) {}

  double next() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u = 0.0;
    double v = 0.0;
    double s = 0.0;
    do {
      u = 2.0 * uniform() - 1.0;
      v = 2.0 * uniform() - 1.0;
      s = u * u + v * v;
    } while (s >= 1.0 || s == 0.0);
    const double factor = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * factor;
    has_spare_ = true;
    return u * factor;
  }

  // Uniform in [0, 1) from the top 53 bits: every double is exact.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

// One stream per (radar, target) pair, so that adding, removing or changing a
// radar or target leaves the noise of every other pair exactly as it was.
std::uint64_t stream_seed(std::uint64_t seed, std::uint16_t radar_id, std::uint32_t target_id) {
  const std::uint64_t pair = (static_cast<std::uint64_t>(radar_id) << 32) | target_id;
  return splitmix64(splitmix64(seed) ^ pair);
}

// One stream per ADS-B equipped target: bit 48 set, above every (radar,
// target) pair (radar ids take bits 32-47), so no radar's stream is shared.
std::uint64_t adsb_stream_seed(std::uint64_t seed, std::uint32_t target_id) {
  constexpr std::uint64_t kAdsbStream = std::uint64_t{1} << 48;
  return splitmix64(splitmix64(seed) ^ (kAdsbStream | target_id));
}

// One stream of detection draws per (radar, target) pair of a radar with
// separate channels: bit 49 set, apart from the noise and ADS-B streams.
std::uint64_t detection_stream_seed(std::uint64_t seed, std::uint16_t radar_id,
                                    std::uint32_t target_id) {
  constexpr std::uint64_t kDetectionStream = std::uint64_t{1} << 49;
  const std::uint64_t pair = (static_cast<std::uint64_t>(radar_id) << 32) | target_id;
  return splitmix64(splitmix64(seed) ^ (kDetectionStream | pair));
}

// EPU (the 95 % radius of a circular 2D Gaussian) over the sigma of each
// axis: sqrt(-2 ln 0.05).
constexpr double kEpuPerSigma = 2.448;
// Half the time step of the velocity's central difference, seconds: the
// chord of a turn of 14 km radius over it is the arc's to 1e-10.
constexpr double kVelocityHalfStep_s = 0.05;
// The integrity category every simulated transponder announces.
constexpr int kSimulatedNic = 8;

}  // namespace

bool target_position_ecef(const SimulatedTarget& target, double time_s, Eigen::Vector3d* ecef_m) {
  const FlightPath path(target);
  if (!path.is_flying(time_s)) return false;
  if (ecef_m != nullptr) *ecef_m = path.position_ecef(time_s);
  return true;
}

std::vector<SimulatedPlot> simulate(const Scenario& scenario, std::uint64_t seed) {
  std::vector<FlightPath> paths;
  paths.reserve(scenario.targets.size());
  for (const SimulatedTarget& target : scenario.targets) paths.emplace_back(target);

  std::vector<SimulatedPlot> plots;
  for (const SimulatedRadar& radar : scenario.radars) {
    const RadarModel model(radar.radar);
    const RadarNoise& noise = radar.radar.noise;
    for (std::size_t k = 0; k < scenario.targets.size(); ++k) {
      const SimulatedTarget& target = scenario.targets[k];
      const FlightPath& path = paths[k];
      if (!path.has_legs()) continue;
      // Flying and inside [0, duration); the arrival instant itself has measure 0.
      const double begin_s = std::max(0.0, path.start_time_s());
      const double end_s = std::min(scenario.duration_s, path.arrival_time_s());
      GaussianStream gaussian(stream_seed(seed, radar.radar.id, target.id));
      GaussianStream detections(detection_stream_seed(seed, radar.radar.id, target.id));
      for (double time_s : beam_crossing_times(model, radar, path, begin_s, end_s)) {
        const Polar truth = model.measure(path.position_ecef(time_s));
        if (truth.range_m > radar.max_range_m || truth.elevation_rad < radar.min_elevation_rad) {
          continue;
        }
        SimulatedPlot simulated;
        simulated.truth = truth;
        // Stamped by the radar's clock: true time plus its time offset.
        simulated.plot.time_s = time_s + bias_at(radar, time_s).time_offset_s;
        simulated.plot.radar_id = radar.radar.id;
        simulated.plot.target_id = target.id;
        Channel channel = Channel::kWhole;
        if (radar.radar.separate_channels) {
          const double draw = detections.uniform();
          simulated.plot.detection = draw < radar.psr_only_share ? Detection::kPsr
                                     : draw < radar.psr_only_share + radar.ssr_only_share
                                         ? Detection::kSsr
                                         : Detection::kCombined;
          channel = simulated.plot.detection == Detection::kPsr ? Channel::kPsr : Channel::kSsr;
        }
        // Draws in the order range, elevation (a 2D radar: altitude),
        // azimuth, three per plot.
        Polar measured = apply_bias(truth, bias_at(radar, time_s, channel));
        measured.range_m += noise.sigma_range_m * gaussian.next();
        if (radar.radar.is_2d()) {
          measured.elevation_rad = std::numeric_limits<double>::quiet_NaN();
          measured.altitude_m = truth.altitude_m + target.altitude_offset_m +
                                noise.sigma_altitude_m * gaussian.next();
        } else {
          measured.elevation_rad += noise.sigma_elevation_rad * gaussian.next();
        }
        measured.azimuth_rad =
            wrap_azimuth(measured.azimuth_rad + noise.sigma_azimuth_rad * gaussian.next());
        simulated.plot.measurement = measured;
        plots.push_back(simulated);
      }
    }
  }
  std::sort(plots.begin(), plots.end(), [](const SimulatedPlot& a, const SimulatedPlot& b) {
    return std::tie(a.plot.time_s, a.plot.radar_id, a.plot.target_id) <
           std::tie(b.plot.time_s, b.plot.radar_id, b.plot.target_id);
  });
  return plots;
}

std::vector<AdsbReport> simulate_adsb(const Scenario& scenario, std::uint64_t seed) {
  std::vector<AdsbReport> reports;
  for (const SimulatedTarget& target : scenario.targets) {
    if (!target.adsb) continue;
    const SimulatedAdsb& adsb = *target.adsb;
    const FlightPath path(target);
    if (!path.has_legs() || !(adsb.interval_s > 0.0) || !std::isfinite(adsb.interval_s)) continue;
    GaussianStream random(adsb_stream_seed(seed, target.id));
    // Report k is at first_s + k interval_s, counted from the start of the
    // flight so that the run's start does not move the phase.
    const double first_s = path.start_time_s() + adsb.interval_s * random.uniform();
    const double begin_s = std::max(0.0, path.start_time_s());
    const double end_s = std::min(scenario.duration_s, path.arrival_time_s());
    // Report counts beyond 2^53 are not whole numbers in a double; the
    // scenario reader refuses such intervals.
    const double skipped = std::ceil(std::max(0.0, (begin_s - first_s) / adsb.interval_s));
    if (!(skipped < 0x1p53)) continue;
    const double sigma_horizontal_m = nacp_epu_m(adsb.nacp) / kEpuPerSigma;
    const std::uint32_t address = adsb.address != 0 ? adsb.address : (target.id & 0xFFFFFFu);
    for (double k = skipped;; k += 1.0) {
      const double time_s = first_s + k * adsb.interval_s;
      if (time_s >= end_s) break;
      if (time_s < begin_s) continue;
      const Eigen::Vector3d true_ecef_m = path.position_ecef(time_s);
      const SiteFrame frame(ecef_to_geodetic(true_ecef_m));
      // Draws in the order east, north, up, three per report.
      Eigen::Vector3d error_enu_m;
      error_enu_m.x() = sigma_horizontal_m * random.next();
      error_enu_m.y() = sigma_horizontal_m * random.next();
      error_enu_m.z() = adsb.sigma_vertical_m * random.next();
      const Eigen::Vector3d velocity_enu_mps = frame.enu_to_ecef().transpose() *
                                               (path.position_ecef(time_s + kVelocityHalfStep_s) -
                                                path.position_ecef(time_s - kVelocityHalfStep_s)) /
                                               (2.0 * kVelocityHalfStep_s);

      AdsbReport report;
      report.time_s = time_s;
      report.address = address;
      report.source_id = scenario.adsb_source_id;
      report.position = ecef_to_geodetic(frame.ecef_from_enu(error_enu_m + adsb.fault_enu_m));
      report.pressure_altitude_m = target.altitude_m + target.altitude_offset_m;
      report.nacp = adsb.nacp;
      report.nic = kSimulatedNic;
      report.east_mps = velocity_enu_mps.x();
      report.north_mps = velocity_enu_mps.y();
      report.up_mps = velocity_enu_mps.z();
      reports.push_back(report);
    }
  }
  std::sort(reports.begin(), reports.end(), [](const AdsbReport& a, const AdsbReport& b) {
    return std::tie(a.time_s, a.address) < std::tie(b.time_s, b.address);
  });
  return reports;
}

RadarBias bias_at(const SimulatedRadar& radar, double time_s, Channel channel) {
  const double hours = time_s / 3600.0;
  RadarBias b = radar.bias;
  if (channel == Channel::kPsr) {
    b = radar.psr_bias;
    b.time_offset_s = radar.bias.time_offset_s;
  }
  const RadarBias& d = radar.drift_per_hour;
  return {b.range_offset_m + d.range_offset_m * hours, b.range_gain + d.range_gain * hours,
          b.azimuth_offset_rad + d.azimuth_offset_rad * hours,
          b.elevation_offset_rad + d.elevation_offset_rad * hours,
          b.time_offset_s + d.time_offset_s * hours};
}

std::vector<Radar> scenario_radars(const Scenario& scenario) {
  std::vector<Radar> radars;
  radars.reserve(scenario.radars.size());
  for (const SimulatedRadar& radar : scenario.radars) radars.push_back(radar.radar);
  return radars;
}

std::vector<RadarBias> sensor_biases(const Scenario& scenario) {
  std::vector<RadarBias> biases;
  for (const SimulatedRadar& radar : scenario.radars) {
    biases.push_back(radar.bias);
    if (radar.radar.separate_channels) biases.push_back(bias_at(radar, 0.0, Channel::kPsr));
  }
  return biases;
}

}  // namespace radbias
