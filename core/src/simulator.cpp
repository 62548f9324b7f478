// The simulator (simulator.h): targets on geodesic legs, radars whose beams
// rotate clockwise, plots biased per method.md section 2 and made noisy with a
// random stream that is the same on every platform.
//
// Preconditions (read_scenario_yaml checks them): scan_period_s > 0,
// speed_mps > 0, at least two waypoints (a radar or target without them makes
// no plots), and unique radar and target ids (pairs with equal ids would share
// a random stream).
#include "radbias/simulator.h"

#include <GeographicLib/Geodesic.hpp>
#include <GeographicLib/GeodesicLine.hpp>
#include <algorithm>
#include <cmath>
#include <random>
#include <tuple>

namespace radbias {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// The beam search stops refining a plot time once the step is below this.
constexpr double kBeamTimeTolerance_s = 1e-9;
// The fixed-point iteration contracts by (target azimuth rate) / (beam rate)
// per step; only a target within some tens of metres horizontally of the site
// comes close to 1, and such a crossing is dropped rather than guessed.
constexpr int kMaxBeamIterations = 100;

// An angle difference wrapped to [-pi, pi).
double wrap_difference(double angle_rad) { return wrap_azimuth(angle_rad + kPi) - kPi; }

// A target's path as segments flown one after another at constant speed and
// altitude. Today every segment is a geodesic leg between two waypoints; a turn
// at a waypoint will become a further kind of segment (an arc that shortens the
// legs it joins), looked up by along-path distance like the legs are.
class FlightPath {
 public:
  explicit FlightPath(const SimulatedTarget& target)
      : altitude_m_(target.altitude_m),
        speed_mps_(target.speed_mps),
        start_time_s_(target.start_time_s) {
    const bool valid =
        target.waypoints.size() >= 2 && std::isfinite(target.speed_mps) && target.speed_mps > 0.0;
    if (!valid) return;
    const GeographicLib::Geodesic& wgs84 = GeographicLib::Geodesic::WGS84();
    double distance_m = 0.0;
    for (std::size_t i = 0; i + 1 < target.waypoints.size(); ++i) {
      const Waypoint& from = target.waypoints[i];
      const Waypoint& to = target.waypoints[i + 1];
      Leg leg{wgs84.InverseLine(rad_to_deg(from.latitude_rad), rad_to_deg(from.longitude_rad),
                                rad_to_deg(to.latitude_rad), rad_to_deg(to.longitude_rad)),
              distance_m};
      distance_m += leg.line.Distance();
      legs_.push_back(leg);
    }
    arrival_time_s_ = start_time_s_ + distance_m / speed_mps_;
  }

  bool has_legs() const { return !legs_.empty(); }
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
    // speed_mps is ground speed along the ellipsoid geodesic; at altitude h the
    // ECEF speed is larger by about h / (earth radius), 0.1 % at 6 km.
    const double distance_m = (time_s - start_time_s_) * speed_mps_;
    // The last leg that starts at or before distance_m (the first if none).
    auto after =
        std::upper_bound(legs_.begin() + 1, legs_.end(), distance_m,
                         [](double d, const Leg& leg) { return d < leg.start_distance_m; });
    const Leg& leg = *(after - 1);
    double latitude_deg = 0.0;
    double longitude_deg = 0.0;
    leg.line.Position(distance_m - leg.start_distance_m, latitude_deg, longitude_deg);
    return geodetic_to_ecef({deg_to_rad(latitude_deg), deg_to_rad(longitude_deg), altitude_m_});
  }

 private:
  struct Leg {
    GeographicLib::GeodesicLine line;  // from its first waypoint to its second
    double start_distance_m;           // along-path distance at the leg's start
  };
  std::vector<Leg> legs_;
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
  auto m =
      static_cast<long long>(std::ceil((begin_s - phase_s) / period_s - unwrapped_rad / kTwoPi));
  // A target circling the site changes the count by one per circle; the cap
  // only keeps a pathological path from looping for ever.
  const auto max_crossings = static_cast<long long>(2.0 * (end_s - begin_s) / period_s) + 16;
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

 private:
  // Uniform in [0, 1) from the top 53 bits: every double is exact.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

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
      for (double time_s : beam_crossing_times(model, radar, path, begin_s, end_s)) {
        const Polar truth = model.measure(path.position_ecef(time_s));
        if (truth.range_m > radar.max_range_m || truth.elevation_rad < radar.min_elevation_rad) {
          continue;
        }
        SimulatedPlot simulated;
        simulated.truth = truth;
        simulated.plot.time_s = time_s;
        simulated.plot.radar_id = radar.radar.id;
        simulated.plot.target_id = target.id;
        // Draws in the order range, elevation, azimuth, three per plot.
        Polar measured = apply_bias(truth, radar.bias);
        measured.range_m += noise.sigma_range_m * gaussian.next();
        measured.elevation_rad += noise.sigma_elevation_rad * gaussian.next();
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

std::vector<Radar> scenario_radars(const Scenario& scenario) {
  std::vector<Radar> radars;
  radars.reserve(scenario.radars.size());
  for (const SimulatedRadar& radar : scenario.radars) radars.push_back(radar.radar);
  return radars;
}

}  // namespace radbias
