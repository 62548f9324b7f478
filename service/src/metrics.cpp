#include "metrics.h"

#include <sys/socket.h>

#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string_view>
#include <system_error>

#include "radbias/idl/wire.h"
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias::service {
namespace {

std::int64_t steady_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

// A sample value as Prometheus writes it: shortest round trip, +Inf, NaN.
std::string number(double value) {
  if (std::isnan(value)) return "NaN";
  if (std::isinf(value)) return value > 0 ? "+Inf" : "-Inf";
  char text[32];
  std::snprintf(text, sizeof(text), "%.17g", value);
  return text;
}

// Label values escape backslash, double quote and newline.
std::string escaped(std::string_view value) {
  std::string out;
  for (const char c : value) {
    if (c == '\\' || c == '"') out += '\\';
    out += c == '\n' ? 'n' : c;
  }
  return out;
}

class Exposition {
 public:
  // One metric family: its HELP and TYPE lines, once.
  void family(const std::string& name, const char* type, const char* help) {
    text_ += "# HELP " + name + " " + help + "\n# TYPE " + name + " " + type + "\n";
  }
  void sample(const std::string& name, const std::string& labels, double value) {
    text_ += name + (labels.empty() ? "" : "{" + labels + "}") + " " + number(value) + "\n";
  }
  std::string take() { return std::move(text_); }

 private:
  std::string text_;
};

// What the live view's files may be: their extension's type. Any other
// request is no file of the page.
const std::map<std::string, std::string> kWebContentTypes = {
    {".html", "text/html; charset=utf-8"},
    {".js", "text/javascript; charset=utf-8"},
    {".css", "text/css; charset=utf-8"},
    {".svg", "image/svg+xml"},
    {".png", "image/png"},
};

// A file of the live view, read at each request: the page can be changed
// without a restart, and a missing one is a 404 that says where it was
// looked for.
void serve_web_file(const std::filesystem::path& web_dir, const std::string& name,
                    httplib::Response& response) {
  const std::filesystem::path path = web_dir / name;
  std::ifstream in(path, std::ios::binary);
  if (web_dir.empty() || !in) {
    response.status = 404;
    response.set_content("the live view has no " + path.string() +
                             " (service/README.md, \"Live view\"); /metrics and /api/state "
                             "are served\n",
                         "text/plain");
    return;
  }
  std::string body((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  response.set_header("Cache-Control", "no-cache");
  response.set_content(body, kWebContentTypes.at(path.extension().string()));
}

std::string radar_label(std::uint16_t radar_id) {
  return "radar=\"" + std::to_string(radar_id) + "\"";
}

// A sensor's labels: its radar's, and channel="ssr" or "psr" for a channel
// of a radar whose channels are separate (a whole radar's are as before).
std::string sensor_label(const RadarEstimateState& radar) {
  if (radar.channel == Channel::kWhole) return radar_label(radar.radar_id);
  return radar_label(radar.radar_id) + ",channel=\"" + to_string(radar.channel) + "\"";
}

}  // namespace

std::string render_metrics(const EstimatorStatus& status, const OnlineEstimate& estimate,
                           const MetricsExtras& extras) {
  Exposition out;
  // Feeds, per radar as the service received them.
  struct FeedCounter {
    const char* name;
    const char* help;
    std::uint64_t (RadarFeed::*value)() const;
  };
  const FeedCounter feed_counters[] = {
      {"radbias_plots_received_total", "Plots received, by radar.", &RadarFeed::plots_received},
      {"radbias_sequence_gaps_total", "Times a radar's sequence_number jumped forward.",
       &RadarFeed::sequence_gaps},
      {"radbias_plots_missing_total", "Plots missing: the sum of the sequence jumps.",
       &RadarFeed::plots_missing},
      {"radbias_sequence_repeats_total", "Plots whose sequence_number was not above the last.",
       &RadarFeed::sequence_repeats},
      {"radbias_writer_changes_total", "Times a radar's plots came from a new writer.",
       &RadarFeed::writer_changes},
  };
  for (const FeedCounter& counter : feed_counters) {
    out.family(counter.name, "counter", counter.help);
    for (const RadarFeed& feed : status.radars()) {
      out.sample(counter.name, radar_label(feed.radar_id()),
                 static_cast<double>((feed.*counter.value)()));
    }
  }
  out.family("radbias_plots_rejected_total", "counter",
             "Plots the service did not use, by radar and reason.");
  for (const RadarFeed& feed : status.radars()) {
    for (const RejectionCount& r : feed.rejections()) {
      out.sample(
          "radbias_plots_rejected_total",
          radar_label(feed.radar_id()) + ",reason=\"" + escaped(r.reason().to_string()) + "\"",
          static_cast<double>(r.count()));
    }
  }
  out.family("radbias_service_plots_rejected_total", "counter",
             "Plots the service did not use, by reason, whatever their radar (queue full "
             "included).");
  for (const RejectionCount& r : status.rejections()) {
    if (is_solve_rejection(r.reason().to_string())) continue;
    out.sample("radbias_service_plots_rejected_total",
               "reason=\"" + escaped(r.reason().to_string()) + "\"",
               static_cast<double>(r.count()));
  }
  out.family("radbias_solves_rejected_total", "counter",
             "Solves whose solution was not taken (the last accepted estimate stood), by reason.");
  for (const RejectionCount& r : status.rejections()) {
    const std::string reason = r.reason().to_string();
    if (!is_solve_rejection(reason)) continue;
    out.sample("radbias_solves_rejected_total",
               "reason=\"" + escaped(reason.substr(kSolveRejectionPrefix.size())) + "\"",
               static_cast<double>(r.count()));
  }
  out.family("radbias_service_plots_received_total", "counter",
             "Plots handed over by DDS, every radar.");
  out.sample("radbias_service_plots_received_total", "",
             static_cast<double>(status.plots_received()));
  out.family("radbias_sites_rejected_total", "counter", "radbias/sites samples refused.");
  out.sample("radbias_sites_rejected_total", "", static_cast<double>(status.sites_rejected()));

  // The estimator.
  out.family("radbias_queue_depth", "gauge",
             "Plots handed over by DDS, not yet processed (a batch counts its plots).");
  out.sample("radbias_queue_depth", "", static_cast<double>(extras.queue_depth));
  out.family("radbias_observations_formed_total", "counter", "Observations formed.");
  out.sample("radbias_observations_formed_total", "",
             static_cast<double>(status.observations_formed()));
  out.family("radbias_observations_held", "gauge", "Observations in the estimation window.");
  out.sample("radbias_observations_held", "", static_cast<double>(status.observations_held()));
  out.family("radbias_estimates_computed_total", "counter", "Solutions attempted.");
  out.sample("radbias_estimates_computed_total", "",
             static_cast<double>(status.estimates_computed()));
  out.family("radbias_observability", "gauge", "Deg of the last solution (0 without one).");
  out.sample("radbias_observability", "kind=\"" + escaped(status.deg_kind().to_string()) + "\"",
             status.observability());
  out.family("radbias_feed_silent", "gauge", "1 while no plot arrived for feed_silence_s.");
  out.sample("radbias_feed_silent", "", status.feed_silent() ? 1.0 : 0.0);
  if (extras.last_solve_s) {
    out.family("radbias_last_solve_duration_seconds", "gauge",
               "Wall time of the service loop's batch in which the last solve ran.");
    out.sample("radbias_last_solve_duration_seconds", "", *extras.last_solve_s);
  }
  if (extras.snapshot_age_s) {
    out.family("radbias_snapshot_age_seconds", "gauge", "Seconds since the last snapshot.");
    out.sample("radbias_snapshot_age_seconds", "", *extras.snapshot_age_s);
  }
  if (extras.ownership_strength) {
    out.family("radbias_ownership_strength", "gauge",
               "Ownership strength of the bias writers now (hot standby): 0 until every radar "
               "estimated is VALID, then ownership_strength.");
    out.sample("radbias_ownership_strength", "", static_cast<double>(*extras.ownership_strength));
  }

  if (extras.adsb) {
    const AdsbExtras& adsb = *extras.adsb;
    out.family("radbias_adsb_received_total", "counter",
               "ADS-B reports handed over by DDS (radbias/adsb).");
    out.sample("radbias_adsb_received_total", "", static_cast<double>(adsb.received));
    out.family("radbias_adsb_accepted_total", "counter", "ADS-B reports held by the window.");
    out.sample("radbias_adsb_accepted_total", "", static_cast<double>(adsb.accepted));
    out.family("radbias_adsb_rejected_total", "counter",
               "ADS-B reports not held, by reason (queue full included).");
    for (const auto& [reason, count] : adsb.rejected) {
      out.sample("radbias_adsb_rejected_total", "reason=\"" + escaped(reason) + "\"",
                 static_cast<double>(count));
    }
    out.family("radbias_adsb_held", "gauge", "ADS-B reports in the estimation window.");
    out.sample("radbias_adsb_held", "", static_cast<double>(adsb.held));
    out.family("radbias_adsb_used", "gauge",
               "ADS-B reports in the likelihood of the accepted solution.");
    out.sample("radbias_adsb_used", "", static_cast<double>(adsb.used));
    out.family("radbias_adsb_addresses_rejected", "gauge",
               "Aircraft whose ADS-B the radars contradict, left out.");
    out.sample("radbias_adsb_addresses_rejected", "",
               static_cast<double>(adsb.addresses_rejected.size()));
    out.family("radbias_adsb_address_rejected", "gauge",
               "1 for each aircraft (24-bit address, decimal) whose ADS-B is left out.");
    for (const std::uint32_t address : adsb.addresses_rejected) {
      out.sample("radbias_adsb_address_rejected", "address=\"" + std::to_string(address) + "\"",
                 1.0);
    }
  }

  // Each radar's estimate, as radbias/v2/biases carries it, without what is
  // not estimated: the elevation offset unless the estimator solves for it
  // (and of a radar whose solution leaves it out: a 2D radar, standard
  // deviation 0), the time offset unless it solves for time offsets.
  enum class Shown { kAlways, kElevation, kTime };
  struct BiasGauge {
    const char* name;
    const char* help;
    double RadarBias::*field;
    Shown shown;
  };
  const BiasGauge gauges[] = {
      {"radbias_range_offset_meters", "Range offset drb.", &RadarBias::range_offset_m,
       Shown::kAlways},
      {"radbias_range_gain_ratio", "Range gain drg (0.005 = 0.5 %).", &RadarBias::range_gain,
       Shown::kAlways},
      {"radbias_azimuth_offset_radians", "Azimuth offset da.", &RadarBias::azimuth_offset_rad,
       Shown::kAlways},
      {"radbias_elevation_offset_radians", "Elevation offset de (where estimated).",
       &RadarBias::elevation_offset_rad, Shown::kElevation},
      {"radbias_time_offset_seconds", "Time offset dt, reported minus true time (where estimated).",
       &RadarBias::time_offset_s, Shown::kTime},
  };
  const bool timed = !estimate.time_reference.empty();
  for (const BiasGauge& gauge : gauges) {
    if (gauge.shown == Shown::kElevation && !extras.estimate_elevation) continue;
    if (gauge.shown == Shown::kTime && !timed) continue;
    const auto shown = [&gauge](const RadarEstimateState& radar) {
      return gauge.shown != Shown::kElevation ||
             !(radar.has_solution && radar.std.elevation_offset_rad == 0.0);
    };
    // radbias_range_offset_meters -> radbias_range_offset_sigma_meters
    std::string sigma = gauge.name;
    sigma.insert(sigma.rfind('_'), "_sigma");
    out.family(gauge.name, "gauge", gauge.help);
    for (const RadarEstimateState& radar : estimate.radars) {
      if (!shown(radar)) continue;
      out.sample(gauge.name, sensor_label(radar),
                 radar.has_solution ? radar.bias.*gauge.field : 0.0);
    }
    out.family(sigma, "gauge", "Standard deviation of the above (+Inf: no solution).");
    for (const RadarEstimateState& radar : estimate.radars) {
      if (!shown(radar)) continue;
      out.sample(
          sigma, sensor_label(radar),
          radar.has_solution ? radar.std.*gauge.field : std::numeric_limits<double>::infinity());
    }
  }
  out.family("radbias_observations_used", "gauge", "Observations of the radar in its solution.");
  for (const RadarEstimateState& radar : estimate.radars) {
    out.sample("radbias_observations_used", sensor_label(radar),
               static_cast<double>(radar.observations_used));
  }
  out.family(
      "radbias_radar_status", "gauge",
      "1 for the radar's status (CONVERGING, VALID, UNOBSERVABLE, STALE), 0 for the others.");
  for (const RadarEstimateState& radar : estimate.radars) {
    for (const BiasStatus s : {BiasStatus::kConverging, BiasStatus::kValid,
                               BiasStatus::kUnobservable, BiasStatus::kStale}) {
      out.sample(
          "radbias_radar_status",
          sensor_label(radar) + ",status=\"" + wire::status_name(wire::status_to_wire(s)) + "\"",
          radar.status == s ? 1.0 : 0.0);
    }
  }
  return out.take();
}

MetricsEndpoint::MetricsEndpoint(double stall_s, LiveViewOptions live,
                                 std::filesystem::path web_dir)
    : stall_s_(stall_s),
      web_dir_(std::move(web_dir)),
      server_(std::make_unique<httplib::Server>()),
      live_(live) {}

Result<std::unique_ptr<MetricsEndpoint>> MetricsEndpoint::start(int port, double stall_s,
                                                                LiveViewOptions live,
                                                                std::filesystem::path web_dir) {
  using Failure = Result<std::unique_ptr<MetricsEndpoint>>;
  std::unique_ptr<MetricsEndpoint> endpoint(new MetricsEndpoint(stall_s, live, std::move(web_dir)));
  MetricsEndpoint* raw = endpoint.get();
  endpoint->beat();
  endpoint->server_->Get("/metrics", [raw](const httplib::Request&, httplib::Response& response) {
    const std::lock_guard<std::mutex> lock(raw->mutex_);
    response.set_content(raw->text_, "text/plain; version=0.0.4; charset=utf-8");
  });
  endpoint->server_->Get("/healthz", [raw](const httplib::Request&, httplib::Response& response) {
    const double since_s = static_cast<double>(steady_now_ns() - raw->last_beat_ns_.load()) * 1e-9;
    if (since_s <= raw->stall_s_) {
      response.set_content("ok\n", "text/plain");
    } else {
      response.status = 503;
      response.set_content("the service loop has not run for " + number(since_s) + " s\n",
                           "text/plain");
    }
  });
  endpoint->server_->Get(
      "/api/state", [raw](const httplib::Request& request, httplib::Response& response) {
        std::uint64_t since = 0;
        if (request.has_param("since")) {
          const std::string text = request.get_param_value("since");
          const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), since);
          if (error != std::errc() || end != text.data() + text.size()) {
            response.status = 400;
            response.set_content("since must be a point index (a non-negative integer)\n",
                                 "text/plain");
            return;
          }
        }
        nlohmann::json state;
        {
          const std::lock_guard<std::mutex> lock(raw->mutex_);
          state = raw->live_.state(since);
        }
        // Written outside the lock: the service loop does not wait for it.
        response.set_header("Cache-Control", "no-store");
        response.set_content(state.dump(), "application/json");
      });
  endpoint->server_->Get("/", [raw](const httplib::Request&, httplib::Response& response) {
    serve_web_file(raw->web_dir_, "index.html", response);
  });
  // A name without a slash or a leading dot: nothing outside web_dir.
  endpoint->server_->Get(R"(/([A-Za-z0-9_-]+\.(html|js|css|svg|png)))",
                         [raw](const httplib::Request& request, httplib::Response& response) {
                           serve_web_file(raw->web_dir_, request.matches[1], response);
                         });
  // SO_REUSEADDR only: a restart may take the port out of TIME_WAIT, but
  // cpp-httplib's default SO_REUSEPORT would let a second service bind the
  // same port without a word.
  endpoint->server_->set_socket_options([](int socket) {
    int yes = 1;
    setsockopt(socket, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  if (!endpoint->server_->bind_to_port("0.0.0.0", port)) {
    return Failure::failure("http: cannot listen on port " + std::to_string(port) +
                            " (in use, or not allowed)");
  }
  auto ended = std::make_shared<std::atomic<bool>>(false);
  endpoint->thread_ = std::thread([raw, ended] {
    raw->server_->listen_after_bind();
    *ended = true;
  });
  // Serving before returning: a stop() that came before the accept loop ran
  // would be lost, and the loop would never end.
  while (!endpoint->server_->is_running() && !*ended) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  if (*ended) return Failure::failure("http: port " + std::to_string(port) + " stopped serving");
  return endpoint;
}

MetricsEndpoint::~MetricsEndpoint() {
  server_->stop();
  if (thread_.joinable()) thread_.join();
}

void MetricsEndpoint::publish(std::string text) {
  const std::lock_guard<std::mutex> lock(mutex_);
  text_ = std::move(text);
}

void MetricsEndpoint::publish_live(const EstimatorStatus& status, const OnlineEstimate& estimate,
                                   const MetricsExtras& extras, std::int64_t clock_time_ns,
                                   std::int64_t wall_ns) {
  const std::lock_guard<std::mutex> lock(mutex_);
  live_.update(status, estimate, extras, clock_time_ns, wall_ns);
}

void MetricsEndpoint::beat() { last_beat_ns_ = steady_now_ns(); }

}  // namespace radbias::service
