#include "radbias/asterix/radar_sites.h"

#include <cmath>
#include <cstdio>

#include "radbias/geodesy.h"

namespace radbias::asterix {
namespace {

std::string radar_name(std::uint16_t id) {
  return "radar " + std::to_string(id) + " (SAC " + std::to_string(id >> 8) + " SIC " +
         std::to_string(id & 0xFF) + ")";
}

std::string position_text(double latitude_deg, double longitude_deg, double height_m) {
  char text[96];
  std::snprintf(text, sizeof text, "%.7f, %.7f, %.1f m", latitude_deg, longitude_deg, height_m);
  return text;
}

}  // namespace

bool update_reported_site(const Cat034Message& message,
                          std::map<std::uint16_t, ReportedSite>& sites) {
  if (!message.source) return false;
  const std::uint16_t id = message.source->radar_id();
  auto found = sites.find(id);
  if (message.antenna_rotation_period_s && *message.antenna_rotation_period_s > 0.0 &&
      found != sites.end()) {
    found->second.rotation_period_s = message.antenna_rotation_period_s;
  }
  if (!message.position) return false;
  if (found == sites.end()) {
    ReportedSite site{id, *message.position, std::nullopt};
    if (message.antenna_rotation_period_s && *message.antenna_rotation_period_s > 0.0) {
      site.rotation_period_s = message.antenna_rotation_period_s;
    }
    sites.emplace(id, site);
    return true;
  }
  const SourcePosition& old = found->second.position;
  const bool changed = old.height_m != message.position->height_m ||
                       old.latitude_deg != message.position->latitude_deg ||
                       old.longitude_deg != message.position->longitude_deg;
  found->second.position = *message.position;
  return changed;
}

std::map<std::uint16_t, ReportedSite> reported_sites(const std::vector<Cat034Message>& messages) {
  std::map<std::uint16_t, ReportedSite> sites;
  // Rotation periods seen before a radar's first position count too.
  std::map<std::uint16_t, double> periods;
  for (const Cat034Message& m : messages) {
    if (m.source && m.antenna_rotation_period_s && *m.antenna_rotation_period_s > 0.0) {
      periods[m.source->radar_id()] = *m.antenna_rotation_period_s;
    }
    update_reported_site(m, sites);
  }
  for (auto& [id, site] : sites) {
    if (const auto period = periods.find(id); period != periods.end()) {
      site.rotation_period_s = period->second;
    }
  }
  return sites;
}

Radar radar_from_reported_site(const ReportedSite& site) {
  Radar radar;
  radar.id = site.radar_id;
  radar.name = "I034/120";
  radar.site = {deg_to_rad(site.position.latitude_deg), deg_to_rad(site.position.longitude_deg),
                site.position.height_m};
  radar.noise.sigma_range_m = kDefaultSigmaRangeM;
  radar.noise.sigma_azimuth_rad = kDefaultSigmaAzimuthRad;
  radar.noise.sigma_elevation_rad = std::nan("");
  radar.scan_period_s = site.rotation_period_s.value_or(kDefaultScanPeriodS);
  return radar;
}

double site_distance_m(const GeodeticPoint& site, const SourcePosition& reported) {
  const GeodeticPoint other{deg_to_rad(reported.latitude_deg), deg_to_rad(reported.longitude_deg),
                            reported.height_m};
  return (geodetic_to_ecef(site) - geodetic_to_ecef(other)).norm();
}

std::string added_site_warning(const ReportedSite& site) {
  const Radar radar = radar_from_reported_site(site);
  char noise[160];
  std::snprintf(noise, sizeof noise,
                "default sigmas (range %g m, azimuth %g rad, 2D), scan period %g s%s",
                radar.noise.sigma_range_m, radar.noise.sigma_azimuth_rad, radar.scan_period_s,
                site.rotation_period_s ? " (I034/041)" : " (default)");
  return radar_name(site.radar_id) +
         " is not in the sites file: its site is taken from I034/120 (" +
         position_text(site.position.latitude_deg, site.position.longitude_deg,
                       site.position.height_m) +
         ") with " + noise;
}

std::string mismatch_warning(const Radar& radar, const ReportedSite& site, double distance_m,
                             double mismatch_m) {
  char distance[64];
  std::snprintf(distance, sizeof distance, "%.1f m (more than %g m)", distance_m, mismatch_m);
  return radar_name(radar.id) + ": the sites file's position (" +
         position_text(rad_to_deg(radar.site.latitude_rad), rad_to_deg(radar.site.longitude_rad),
                       radar.site.height_m) +
         ") is " + distance + " from I034/120's (" +
         position_text(site.position.latitude_deg, site.position.longitude_deg,
                       site.position.height_m) +
         "); the sites file's is used";
}

CompletedSites complete_sites(const std::vector<Radar>& radars,
                              const std::map<std::uint16_t, ReportedSite>& reported,
                              const std::set<std::uint16_t>& needed, double mismatch_m) {
  CompletedSites out;
  out.radars = radars;
  std::set<std::uint16_t> known;
  for (const Radar& radar : radars) {
    known.insert(radar.id);
    const auto site = reported.find(radar.id);
    if (site == reported.end()) continue;
    const double distance_m = site_distance_m(radar.site, site->second.position);
    if (distance_m > mismatch_m) {
      out.warnings.push_back(mismatch_warning(radar, site->second, distance_m, mismatch_m));
    }
  }
  for (std::uint16_t id : needed) {
    if (known.contains(id)) continue;
    const auto site = reported.find(id);
    if (site == reported.end()) continue;
    out.radars.push_back(radar_from_reported_site(site->second));
    out.added.push_back(id);
    out.warnings.push_back(added_site_warning(site->second));
  }
  return out;
}

}  // namespace radbias::asterix
