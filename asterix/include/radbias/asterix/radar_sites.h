// Radar sites from what the radars send: the 3D position of I034/120 and
// the antenna rotation period of I034/041, checked against (or added to)
// the sites of a sites file (docs/interfaces.md section 2; "Radar positions
// from CAT034").
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "radbias/asterix/records.h"
#include "radbias/measurement.h"

namespace radbias::asterix {

// The noise a radar gets whose site comes from I034/120 alone: CAT034
// carries no accuracy, so these are a typical en-route Mode S radar's (and
// a warning says they are defaults). 2D: ASTERIX carries no elevation.
inline constexpr double kDefaultSigmaRangeM = 70.0;
inline constexpr double kDefaultSigmaAzimuthRad = 0.0012;  // 0.07 deg
inline constexpr double kDefaultScanPeriodS = 4.0;         // without an I034/041
// A sites-file position further than this from I034/120 is warned about.
inline constexpr double kDefaultSiteMismatchM = 50.0;

// What a radar says of itself in CAT034: the last I034/120 and I034/041 of
// its messages (I034/010 = the radar).
struct ReportedSite {
  std::uint16_t radar_id = 0;
  SourcePosition position;
  std::optional<double> rotation_period_s;
};

// The radars that sent I034/120, by radar id, from `messages` in order.
std::map<std::uint16_t, ReportedSite> reported_sites(const std::vector<Cat034Message>& messages);

// Folds one message into `sites` (the live form of reported_sites): true if
// it carried a position of a radar not yet in `sites`, or a different one.
bool update_reported_site(const Cat034Message& message,
                          std::map<std::uint16_t, ReportedSite>& sites);

// A 2D radar at the reported position with the default noise above; its
// scan period the reported rotation period (kDefaultScanPeriodS without one).
Radar radar_from_reported_site(const ReportedSite& site);

// The distance (m, straight line through ECEF) from a sites-file position
// to a reported one.
double site_distance_m(const GeodeticPoint& site, const SourcePosition& reported);

// The sites of `radars` completed from `reported`: a radar of `needed` (the
// radars with plots) missing from `radars` that reported a position gets
// radar_from_reported_site; a radar of `radars` whose reported position is
// more than mismatch_m away keeps its own. Each of these is said in a
// warning, naming the radar and, for a mismatch, both positions.
struct CompletedSites {
  std::vector<Radar> radars;  // `radars`, then the added ones by id
  std::vector<std::uint16_t> added;
  std::vector<std::string> warnings;
};
CompletedSites complete_sites(const std::vector<Radar>& radars,
                              const std::map<std::uint16_t, ReportedSite>& reported,
                              const std::set<std::uint16_t>& needed, double mismatch_m);

// The warning for a radar added from I034/120, and for a mismatch: what
// complete_sites says, for a caller that meets them one at a time (the
// gateway, live).
std::string added_site_warning(const ReportedSite& site);
std::string mismatch_warning(const Radar& radar, const ReportedSite& site, double distance_m,
                             double mismatch_m);

}  // namespace radbias::asterix
