// Fuzzes the plot-to-observation path of the service: OnlineEstimator
// (core/include/radbias/online_estimator.h) with its validation, reorder
// buffer, synchroniser, window and solves. The input is decoded into options,
// two to four radar sites and a sequence of operations: plots of a few
// straight-flying targets as those radars would measure them (so that tracks
// form and solves run), each possibly spoiled (NaN, infinities, huge,
// negative, out-of-range values, unknown radars and targets, times out of
// order or far ahead, exact repeats), ADS-B reports of the same targets
// (one estimator in four runs ml, which takes them; spoiled as the plots
// are, with NACp and NIC anywhere in or beyond 0-11), site changes and
// silent-feed flushes.
// After every operation the counters and the published estimate must be
// consistent; a violation traps, which libFuzzer records as a crash.
#include <fuzzer/FuzzedDataProvider.h>

#include <Eigen/Core>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "radbias/geodesy.h"
#include "radbias/measurement.h"
#include "radbias/online_estimator.h"

namespace radbias {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

void check(bool condition) {
  if (!condition) __builtin_trap();
}

// Values at and beyond the edges of every check.
double special_value(FuzzedDataProvider& in) {
  static const double kSpecial[] = {kNaN,
                                    kInf,
                                    -kInf,
                                    -0.0,
                                    0.0,
                                    -1.0,
                                    std::numeric_limits<double>::max(),
                                    std::numeric_limits<double>::lowest(),
                                    std::numeric_limits<double>::denorm_min(),
                                    std::numeric_limits<double>::epsilon(),
                                    1e300,
                                    -1e300,
                                    kPi / 2.0,
                                    std::nextafter(kPi / 2.0, 4.0),
                                    -kPi / 2.0,
                                    2.0 * kPi,
                                    std::nextafter(2.0 * kPi, 0.0),
                                    1e9,
                                    4e9};
  if (in.ConsumeBool()) return in.PickValueInArray(kSpecial);
  return in.ConsumeFloatingPoint<double>();
}

struct Target {
  Eigen::Vector3d start_ecef_m;
  Eigen::Vector3d velocity_ecef_mps;
};

void check_counters(const OnlineCounters& c) {
  std::int64_t rejected = 0;
  for (const std::int64_t count : c.rejected) {
    check(count >= 0);
    rejected += count;
  }
  std::int64_t adsb_rejected = 0;
  for (const std::int64_t count : c.adsb_rejected) {
    check(count >= 0);
    adsb_rejected += count;
  }
  check(c.adsb_received == c.adsb_accepted + adsb_rejected);
  check(c.adsb_rejected_total() == adsb_rejected);
  check(c.plots_received == c.plots_accepted + rejected);
  check(c.plots_rejected() == rejected);
  check(c.plots_paired >= 0 && c.plots_paired <= c.plots_accepted);
  check(c.observations_formed >= 0 && c.observations_evicted >= 0);
}

bool finite(const RadarBias& b) {
  return std::isfinite(b.range_offset_m) && std::isfinite(b.range_gain) &&
         std::isfinite(b.azimuth_offset_rad) && std::isfinite(b.elevation_offset_rad);
}

// A standard deviation is a number >= 0 or +inf ("no information"), never NaN.
bool honest_std(double value) { return value >= 0.0; }

void check_estimate(const OnlineEstimator& estimator) {
  const OnlineEstimate& e = estimator.estimate();
  check(e.radars.size() == estimator.radars().size());
  check(e.observations_used >= 0 && e.observations_pruned >= 0 && e.clusters >= 0);
  check(estimator.observations_held() >= 0);
  check(estimator.adsb_held() >= 0 && estimator.adsb_held() <= estimator.counters().adsb_accepted);
  check(e.adsb_used >= 0);
  for (std::size_t i = 0; i < e.radars.size(); ++i) {
    const RadarEstimateState& r = e.radars[i];
    check(r.radar_id == estimator.radars()[i].id);
    check(honest_std(r.std.range_offset_m) && honest_std(r.std.range_gain) &&
          honest_std(r.std.azimuth_offset_rad) && honest_std(r.std.elevation_offset_rad));
    check(r.observations_used >= 0 && r.observations_pruned >= 0 && r.observations_held >= 0);
    if (r.status == BiasStatus::kValid) {
      check(r.has_solution && finite(r.bias) && finite(r.std));
      check(r.observations_used > 0);
      check(std::isfinite(e.deg));
    }
  }
}

}  // namespace
}  // namespace radbias

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace radbias;
  FuzzedDataProvider in(data, size);

  OnlineEstimatorOptions options;
  // wls: the synchroniser's paths, and prune; ml, one run in four: its
  // window, which also holds ADS-B.
  const bool ml = in.ConsumeIntegralInRange(0, 3) == 0;
  options.estimator.method = ml ? EstimationMethod::kMl : EstimationMethod::kWls;
  options.min_observations = in.ConsumeIntegralInRange(1, 40);
  options.solve_every_observations = in.ConsumeIntegralInRange(1, 8);
  options.solve_period_s = in.PickValueInArray({0.0, 1.0, 10.0});
  options.stale_after_s = in.PickValueInArray({5.0, 30.0});
  options.reorder_window_s = in.PickValueInArray({0.0, 0.5, 2.0});
  options.window_s = in.PickValueInArray({0.0, 20.0, 120.0});
  options.max_observations = in.PickValueInArray({0, 30, 200});
  options.estimator.estimate_elevation = in.ConsumeBool();
  options.estimator.prune = !ml && in.ConsumeBool();
  options.require_cluster_covariance = in.ConsumeBool();
  options.estimator.wls.cluster_bucket_s = in.PickValueInArray({0.0, 10.0});
  if (!check_options(options)) return 0;
  OnlineEstimator estimator(options);

  // Radars 40 to 80 km apart on an east-west line, 2 s scans.
  const int radar_count = in.ConsumeIntegralInRange(2, 4);
  std::vector<Radar> radars;
  for (int i = 0; i < radar_count; ++i) {
    Radar radar;
    radar.id = static_cast<std::uint16_t>(i + 1);
    radar.site = {deg_to_rad(45.0), deg_to_rad(16.0 + 0.6 * i), 100.0};
    radar.noise = {100.0, 0.0087, 0.0087};
    radar.scan_period_s = 2.0 + 0.5 * i;
    if (in.ConsumeIntegralInRange(0, 15) == 0) {
      // A spoiled site: set_radar must refuse it or take it, not crash.
      double* fields[] = {&radar.site.latitude_rad,       &radar.site.longitude_rad,
                          &radar.site.height_m,           &radar.noise.sigma_range_m,
                          &radar.noise.sigma_azimuth_rad, &radar.scan_period_s};
      *fields[in.ConsumeIntegralInRange(0, 5)] = special_value(in);
    }
    if (estimator.set_radar(radar).ok()) radars.push_back(radar);
  }
  std::vector<RadarModel> models;
  for (const Radar& radar : radars) models.emplace_back(radar);
  if (models.empty()) return 0;

  // Targets at 6 km flying at 150 to 300 m/s over the middle of the radars.
  const SiteFrame centre({deg_to_rad(45.3), deg_to_rad(16.5), 6000.0});
  std::vector<Target> targets(in.ConsumeIntegralInRange(1, 3));
  for (Target& target : targets) {
    const double east_m = in.ConsumeIntegralInRange(-60, 60) * 1000.0;
    const double north_m = in.ConsumeIntegralInRange(-60, 60) * 1000.0;
    const double heading_rad = in.ConsumeIntegralInRange(0, 359) * kPi / 180.0;
    const double speed_mps = in.ConsumeIntegralInRange(150, 300);
    target.start_ecef_m = centre.ecef_from_enu({east_m, north_m, 0.0});
    target.velocity_ecef_mps =
        centre.enu_to_ecef() *
        Eigen::Vector3d(speed_mps * std::sin(heading_rad), speed_mps * std::cos(heading_rad), 0.0);
  }

  const double epoch_s = in.PickValueInArray({0.0, 1.7e9});  // zero or Unix time
  double time_s = epoch_s;
  std::optional<Plot> previous;
  check_estimate(estimator);
  // Enough for tracks, several solves, window and cap evictions; more only
  // slows each execution (every solve re-solves what is held).
  constexpr int kMaxOperations = 400;
  for (int count = 0; count < kMaxOperations && in.remaining_bytes() > 0; ++count) {
    const std::uint8_t operation = in.ConsumeIntegral<std::uint8_t>();
    if (operation == 0) {
      estimator.flush_silent();
    } else if (operation >= 3 && operation < 12) {
      // An ADS-B report of a target, up to a few seconds from the plots'
      // clock; from operation 9 up one field spoiled.
      const std::size_t target_index =
          in.ConsumeIntegralInRange<std::size_t>(0, targets.size() - 1);
      const Target& target = targets[target_index];
      AdsbReport report;
      report.time_s = time_s + in.ConsumeIntegralInRange(-60, 60) * 0.05;
      report.address = static_cast<std::uint32_t>(101 + target_index);
      report.source_id = 0x1901;
      report.position = ecef_to_geodetic(target.start_ecef_m +
                                         target.velocity_ecef_mps * (report.time_s - epoch_s));
      report.nacp = in.ConsumeIntegralInRange(-1, 12);
      report.nic = in.ConsumeIntegralInRange(-1, 12);
      report.pressure_altitude_m = report.position.height_m - 40.0;
      switch (operation >= 9 ? in.ConsumeIntegralInRange(0, 5) : 6) {
        case 0:
          report.time_s = special_value(in);
          break;
        case 1:
          report.position.latitude_rad = special_value(in);
          break;
        case 2:
          report.position.longitude_rad = special_value(in);
          break;
        case 3:
          report.position.height_m = special_value(in);
          break;
        case 4:
          report.address = in.ConsumeIntegral<std::uint32_t>();
          break;
        case 5:
          report.east_mps = special_value(in);
          report.up_mps = special_value(in);
          break;
        default:
          break;
      }
      const double latest_plausible_s = in.ConsumeBool() ? kInf : time_s + 60.0;
      const OnlineCounters before = estimator.counters();
      const std::optional<AdsbRejection> rejection = estimator.add_adsb(report, latest_plausible_s);
      const OnlineCounters& after = estimator.counters();
      check(after.adsb_received == before.adsb_received + 1);
      check(after.plots_received == before.plots_received);
      if (rejection) {
        const int reason = static_cast<int>(*rejection);
        check(reason >= 0 && reason < kAdsbRejectionCount);
        check(after.adsb_rejected[reason] == before.adsb_rejected[reason] + 1);
        check(after.adsb_accepted == before.adsb_accepted);
        check(ml || *rejection == AdsbRejection::kMethodWls);
      } else {
        check(ml);
        check(after.adsb_accepted == before.adsb_accepted + 1);
      }
    } else if (operation == 1) {
      // A republished site: the same one (no change) or moved (a reset).
      Radar radar = radars[in.ConsumeIntegralInRange<std::size_t>(0, radars.size() - 1)];
      if (in.ConsumeBool()) radar.site.height_m += in.ConsumeIntegralInRange(-100, 100);
      if (in.ConsumeBool()) radar.name = "renamed";
      (void)estimator.set_radar(radar);
    } else {
      Plot plot;
      if (operation == 2 && previous) {
        plot = *previous;  // an exact repeat
      } else {
        // Mostly forward in time, by up to a scan; sometimes backwards.
        const int step = in.ConsumeIntegralInRange(-8, 40);
        time_s += step * 0.05;
        const std::size_t radar_index =
            in.ConsumeIntegralInRange<std::size_t>(0, radars.size() - 1);
        const std::size_t target_index =
            in.ConsumeIntegralInRange<std::size_t>(0, targets.size() - 1);
        const Target& target = targets[target_index];
        const Eigen::Vector3d position =
            target.start_ecef_m + target.velocity_ecef_mps * (time_s - epoch_s);
        plot.time_s = time_s;
        plot.radar_id = radars[radar_index].id;
        plot.target_id = static_cast<std::uint32_t>(101 + target_index);
        plot.measurement = models[radar_index].measure(position);
        // Operations from 200 up spoil one field of the plot.
        switch (operation >= 200 ? operation % 8 : 8) {
          case 0:
            plot.time_s = special_value(in);
            break;
          case 1:
            plot.measurement.range_m = special_value(in);
            break;
          case 2:
            plot.measurement.elevation_rad = special_value(in);
            break;
          case 3:
            plot.measurement.azimuth_rad = special_value(in);
            break;
          case 4:
            plot.radar_id = in.ConsumeIntegral<std::uint16_t>();
            break;
          case 5:
            plot.target_id = in.ConsumeBool() ? 0 : in.ConsumeIntegral<std::uint32_t>();
            break;
          case 6:
            plot.time_s += in.ConsumeIntegralInRange(-100000, 100000) * 0.01;
            break;
          default:
            break;
        }
      }
      // The caller's latest plausible time: none, or a little after the
      // newest time so far, so that far-ahead plots are refused.
      const double latest_plausible_s = in.ConsumeBool() ? kInf : time_s + 60.0;
      const OnlineCounters before = estimator.counters();
      const std::optional<PlotRejection> rejection = estimator.add_plot(plot, latest_plausible_s);
      const OnlineCounters& after = estimator.counters();
      check(after.plots_received == before.plots_received + 1);
      if (rejection) {
        const int reason = static_cast<int>(*rejection);
        check(reason >= 0 && reason < kPlotRejectionCount);
        check(after.rejected[reason] == before.rejected[reason] + 1);
        check(after.plots_accepted == before.plots_accepted);
      } else {
        check(after.plots_accepted == before.plots_accepted + 1);
        previous = plot;
      }
    }
    check_counters(estimator.counters());
    check_estimate(estimator);
  }
  estimator.flush_silent();
  check_counters(estimator.counters());
  check_estimate(estimator);
  return 0;
}
