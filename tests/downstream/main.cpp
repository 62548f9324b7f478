// estimate_sample SITES.yaml PLOTS.csv: the biases of a recording by the
// library alone (radbias::io reads, radbias::core estimates, ml as `radbias
// estimate` does by default), one line per radar in SI units:
//   radar ID range_offset_m R range_gain G azimuth_offset_rad A
// then the same plots through the service's estimator (online_estimator.h,
// whose parts are not installed), one line:
//   online plots_accepted N solves S
#include <cstdio>
#include <iostream>

#include "radbias/estimator.h"
#include "radbias/io/plots_csv.h"
#include "radbias/io/sites_yaml.h"
#include "radbias/online_estimator.h"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::cerr << "usage: estimate_sample SITES.yaml PLOTS.csv\n";
    return 2;
  }
  const auto radars = radbias::io::read_sites_yaml(argv[1]);
  if (!radars) {
    std::cerr << radars.error() << "\n";
    return 1;
  }
  const auto plots = radbias::io::read_plots_csv(argv[2], *radars);
  if (!plots) {
    std::cerr << plots.error() << "\n";
    return 1;
  }
  const radbias::EstimatorOptions options{};  // ml, as radbias estimate
  const auto estimate = radbias::estimate_biases(*radars, *plots, options);
  if (!estimate) {
    std::cerr << estimate.error() << "\n";
    return 1;
  }
  for (const radbias::RadarEstimate& radar : estimate->radars) {
    std::printf("radar %u range_offset_m %.6f range_gain %.9f azimuth_offset_rad %.9f\n",
                static_cast<unsigned>(radar.id), radar.bias.range_offset_m, radar.bias.range_gain,
                radar.bias.azimuth_offset_rad);
  }
  radbias::OnlineEstimator online(radbias::deployed_service_options());
  for (const radbias::Radar& radar : *radars) {
    if (!online.set_radar(radar)) return 1;
  }
  for (const radbias::Plot& plot : *plots) online.add_plot(plot);
  online.flush_silent();
  std::printf("online plots_accepted %lld solves %d\n",
              static_cast<long long>(online.counters().plots_accepted), online.estimate().solves);
  return online.estimate().solves > 0 ? 0 : 1;
}
