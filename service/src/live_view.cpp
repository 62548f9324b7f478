#include "live_view.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>

#include "metrics.h"
#include "radbias/idl/wire.h"
#include "radbias/io/json_number.h"

namespace radbias::service {
namespace {

using nlohmann::json;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
const RadarBias kNoBias{kNan, kNan, kNan, kNan, kNan};

using io::number_or_null;

std::string status_text(BiasStatus status) {
  return wire::status_name(wire::status_to_wire(status));
}

json rejections_of(const std::vector<RejectionCount>& rejections) {
  json out = json::object();
  for (const RejectionCount& r : rejections) out[r.reason().to_string()] = r.count();
  return out;
}

// A 2D radar's solution leaves the elevation offset out: its standard
// deviation is then 0 (online_estimator.h, RadarEstimateState::std).
bool shows_elevation(const LiveViewOptions& options, const RadarEstimateState& radar) {
  return options.estimate_elevation &&
         !(radar.has_solution && radar.std.elevation_offset_rad == 0.0);
}

// The components of a solution under the names of the estimate JSON
// (docs/interfaces.md): value and std_ value; elevation and time offset only
// where estimated.
void put_bias(const RadarBias& bias, const RadarBias& std, bool elevation, bool timed, json* out) {
  (*out)["range_offset_m"] = number_or_null(bias.range_offset_m);
  (*out)["std_range_offset_m"] = number_or_null(std.range_offset_m);
  (*out)["range_gain"] = number_or_null(bias.range_gain);
  (*out)["std_range_gain"] = number_or_null(std.range_gain);
  (*out)["azimuth_offset_rad"] = number_or_null(bias.azimuth_offset_rad);
  (*out)["std_azimuth_offset_rad"] = number_or_null(std.azimuth_offset_rad);
  if (elevation) {
    (*out)["elevation_offset_rad"] = number_or_null(bias.elevation_offset_rad);
    (*out)["std_elevation_offset_rad"] = number_or_null(std.elevation_offset_rad);
  }
  if (timed) {
    (*out)["time_offset_s"] = number_or_null(bias.time_offset_s);
    (*out)["std_time_offset_s"] = number_or_null(std.time_offset_s);
  }
}

json feed_of(const RadarFeed& feed) {
  return {{"plots_received", feed.plots_received()},
          {"rejections", rejections_of(feed.rejections())},
          {"sequence_gaps", feed.sequence_gaps()},
          {"plots_missing", feed.plots_missing()},
          {"sequence_repeats", feed.sequence_repeats()},
          {"writer_changes", feed.writer_changes()},
          {"last_plot_time_ns", feed.last_plot_time_ns()}};
}

std::uint32_t sensor_key(std::uint16_t radar_id, Channel channel) {
  return radar_id | (static_cast<std::uint32_t>(channel) << 16);
}

bool same_solution(const LivePoint& point, const RadarEstimateState& radar) {
  const auto same = [](const RadarBias& a, const RadarBias& b) {
    return a.range_offset_m == b.range_offset_m && a.range_gain == b.range_gain &&
           a.azimuth_offset_rad == b.azimuth_offset_rad &&
           a.elevation_offset_rad == b.elevation_offset_rad && a.time_offset_s == b.time_offset_s;
  };
  return point.status == radar.status && same(point.bias, radar.bias) && same(point.std, radar.std);
}

}  // namespace

void LiveView::update(const EstimatorStatus& status, const OnlineEstimate& estimate,
                      const MetricsExtras& extras, std::int64_t clock_time_ns,
                      std::int64_t wall_ns) {
  const bool timed = !estimate.time_reference.empty();
  std::map<std::uint16_t, const RadarFeed*> feeds;
  for (const RadarFeed& feed : status.radars()) feeds[feed.radar_id()] = &feed;

  json radars = json::array();
  std::set<std::uint16_t> known;
  for (const RadarEstimateState& radar : estimate.radars) {
    known.insert(radar.radar_id);
    const bool elevation = shows_elevation(options_, radar);
    json entry = {{"radar_id", radar.radar_id},
                  {"known", true},
                  {"status", status_text(radar.status)},
                  {"has_solution", radar.has_solution}};
    // A channel of a radar whose channels are separate: an entry each.
    if (radar.channel != Channel::kWhole) entry["channel"] = to_string(radar.channel);
    // Without a solution the values are null, not the zero of RadarEstimateState.
    put_bias(radar.has_solution ? radar.bias : kNoBias, radar.has_solution ? radar.std : kNoBias,
             elevation, timed, &entry);
    entry["observations_used"] = radar.observations_used;
    entry["observations_pruned"] = radar.observations_pruned;
    entry["observations_held"] = radar.observations_held;
    const auto feed = feeds.find(radar.radar_id);
    entry["feed"] = feed == feeds.end() ? json(nullptr) : feed_of(*feed->second);
    radars.push_back(std::move(entry));

    if (!radar.has_solution) continue;
    std::deque<LivePoint>& points = history_[sensor_key(radar.radar_id, radar.channel)];
    if (!points.empty() && same_solution(points.back(), radar)) continue;
    LivePoint point;
    point.index = ++last_index_;
    point.time_ns = clock_time_ns;
    point.wall_ns = wall_ns;
    point.status = radar.status;
    point.bias = radar.bias;
    point.std = radar.std;
    point.has_elevation = elevation;
    point.has_time_offset = timed;
    points.push_back(point);
    while (points.size() > options_.history_points) points.pop_front();
  }
  // Plots of radars the estimator does not know: their feed (the reason
  // "unknown radar" among its rejections) and no estimate.
  for (const auto& [radar_id, feed] : feeds) {
    if (known.contains(radar_id)) continue;
    radars.push_back({{"radar_id", radar_id},
                      {"known", false},
                      {"status", nullptr},
                      {"has_solution", false},
                      {"feed", feed_of(*feed)}});
  }

  json adsb = nullptr;
  if (extras.adsb) {
    json rejections = json::object();
    for (const auto& [reason, count] : extras.adsb->rejected) rejections[reason] = count;
    adsb = {{"received", extras.adsb->received},
            {"accepted", extras.adsb->accepted},
            {"rejections", std::move(rejections)},
            {"held", extras.adsb->held},
            {"used", extras.adsb->used},
            {"addresses_rejected", extras.adsb->addresses_rejected}};
  }
  current_ = {
      {"estimator_id", status.estimator_id().to_string()},
      {"time_ns", status.time_ns()},
      {"clock_time_ns", clock_time_ns},
      {"deg", estimate.deg},
      {"deg_kind", status.deg_kind().to_string()},
      {"feed_silent", status.feed_silent()},
      {"message", status.message().to_string()},
      {"time_reference", timed ? json(estimate.time_reference) : json(nullptr)},
      {"estimate_elevation", options_.estimate_elevation},
      {"feed",
       {{"plots_received", status.plots_received()},
        {"plots_rejected", status.plots_rejected()},
        {"rejections", rejections_of(status.rejections())},
        {"observations_formed", status.observations_formed()},
        {"observations_held", status.observations_held()},
        {"estimates_computed", status.estimates_computed()},
        {"queue_depth", extras.queue_depth},
        {"sites_rejected", status.sites_rejected()},
        {"last_estimate_wall_ns", status.last_estimate_wall_ns()}}},
      {"adsb", std::move(adsb)},
      {"history_points", options_.history_points},
      {"radars", std::move(radars)},
  };
}

json LiveView::state(std::uint64_t since) const {
  json out = current_;
  out["last_index"] = last_index_;
  out["started_ns"] = started_ns_;
  if (!out.contains("radars")) out["radars"] = json::array();  // before the first update
  for (json& radar : out["radars"]) {
    json points = json::array();
    Channel channel = Channel::kWhole;
    if (radar.contains("channel")) {
      channel = radar.at("channel") == "psr" ? Channel::kPsr : Channel::kSsr;
    }
    const auto held = history_.find(sensor_key(radar.at("radar_id").get<std::uint16_t>(), channel));
    if (held != history_.end()) {
      const auto first =
          std::upper_bound(held->second.begin(), held->second.end(), since,
                           [](std::uint64_t index, const LivePoint& p) { return index < p.index; });
      for (auto p = first; p != held->second.end(); ++p) {
        json point = {{"index", p->index},
                      {"time_ns", p->time_ns},
                      {"wall_ns", p->wall_ns},
                      {"status", status_text(p->status)}};
        put_bias(p->bias, p->std, p->has_elevation, p->has_time_offset, &point);
        points.push_back(std::move(point));
      }
    }
    radar["history"] = std::move(points);
  }
  return out;
}

std::size_t LiveView::points_held(std::uint16_t radar_id, Channel channel) const {
  const auto held = history_.find(sensor_key(radar_id, channel));
  return held == history_.end() ? 0 : held->second.size();
}

}  // namespace radbias::service
