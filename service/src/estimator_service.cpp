#include "estimator_service.h"

#include <cmath>
#include <limits>
#include <utility>

namespace radbias::service {
namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

// How long the service thread sleeps when nothing arrives: the resolution of
// the wall-clock checks (feed silence, status period, stop).
constexpr std::chrono::milliseconds kIdleWait(100);

std::int64_t wall_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

template <typename T>
void EstimatorService::HandOver<T>::on_data_available(dds::DataReader* reader) {
  bus::take_in_writer_order<T>(reader, [this](T&& sample) {
    ++*taken_;
    if (!queue_->push(std::move(sample))) ++*dropped_;
  });
}

Result<std::unique_ptr<EstimatorService>> EstimatorService::start(
    const ServiceConfig& config, std::shared_ptr<spdlog::logger> log) {
  using Failure = Result<std::unique_ptr<EstimatorService>>;
  std::unique_ptr<EstimatorService> service(new EstimatorService(config, std::move(log)));
  for (const Radar& radar : config.radars) {
    const auto added = service->estimator_.set_radar(radar);
    if (!added) return Failure::failure("configured " + added.error());
  }

  bus::BusOptions options;
  options.domain_id = config.domain_id;
  options.qos_file = config.qos_file;
  options.participant_profile = config.participant_profile;
  options.participant_name = "radbias-service " + config.estimator_id;
  auto joined = bus::Bus::join(options);
  if (!joined) return Failure::failure(joined.error());
  service->bus_ = std::move(joined.value());

  auto bias_writer = service->bus_->create_writer(bus::Topic::kBiases);
  if (!bias_writer) return Failure::failure(bias_writer.error());
  service->bias_writer_ = *bias_writer;
  auto status_writer = service->bus_->create_writer(bus::Topic::kStatus);
  if (!status_writer) return Failure::failure(status_writer.error());
  service->status_writer_ = *status_writer;
  // Readers last: samples may arrive as soon as they exist.
  auto site_reader = service->bus_->create_reader(bus::Topic::kSites, &service->site_listener_);
  if (!site_reader) return Failure::failure(site_reader.error());
  auto plot_reader = service->bus_->create_reader(bus::Topic::kPlots, &service->plot_listener_);
  if (!plot_reader) return Failure::failure(plot_reader.error());

  service->log_->info(
      "estimator '{}' joined DDS domain {} (profile {}, QoS {}); {} configured radar(s), sites "
      "from radbias/sites {}",
      config.estimator_id, config.domain_id, config.participant_profile, bus::qos_file_of(options),
      config.radars.size(), config.learn_sites ? "on" : "off");
  service->thread_ = std::thread([raw = service.get()] { raw->run(); });
  return service;
}

EstimatorService::EstimatorService(const ServiceConfig& config, std::shared_ptr<spdlog::logger> log)
    : config_(config),
      log_(std::move(log)),
      estimator_(config.estimator),
      queue_(config.max_queued_samples),
      site_listener_(&queue_, &sites_taken_, &sites_dropped_),
      plot_listener_(&queue_, &plots_taken_, &plots_dropped_) {}

EstimatorService::~EstimatorService() {
  stop();
  bus_.reset();  // readers stop calling the listeners before these go
}

void EstimatorService::stop() {
  stopping_ = true;
  queue_.close();
  if (thread_.joinable()) thread_.join();
}

void EstimatorService::run() {
  last_plot_wall_ = Clock::now();
  last_status_wall_ = Clock::now() - std::chrono::hours(1);  // a first status at once
  publish_estimate();
  while (!stopping_) {
    const std::vector<Sample> batch = queue_.pop_all(kIdleWait);
    bool plots_arrived = false;
    for (const Sample& sample : batch) {
      if (const auto* site = std::get_if<RadarSite>(&sample)) {
        handle_site(*site);
      } else {
        handle_plot(std::get<RadarPlot>(sample));
        plots_arrived = true;
      }
    }
    const Clock::time_point now = Clock::now();
    if (plots_arrived) last_plot_wall_ = now;
    // The measurement clock stops with the feed; only a wall clock can tell
    // that the feed itself has gone silent.
    if (!estimator_.estimate().feed_silent &&
        seconds_between(last_plot_wall_, now) > config_.feed_silence_s) {
      if (estimator_.counters().plots_received == 0) {
        log_->warn("no plot in the first {:.1f} s: every radar is STALE until plots arrive",
                   config_.feed_silence_s);
      } else {
        log_->warn(
            "no plot for {:.1f} s: solving on everything held; every radar is STALE until "
            "plots arrive again",
            config_.feed_silence_s);
      }
      estimator_.flush_silent();
    }
    const bool changed = estimator_.estimate().sequence != published_sequence_;
    if (changed) publish_estimate();
    if (changed || seconds_between(last_status_wall_, now) >= config_.status_period_s) {
      publish_status();
      last_status_wall_ = now;
    }
  }
  log_->info("service thread stopped");
}

void EstimatorService::handle_site(const RadarSite& wire_site) {
  const Radar radar = wire::radar_from_site(wire_site);
  for (const Radar& configured : config_.radars) {
    if (configured.id != radar.id) continue;
    if (!same_radar_model(configured, radar) && !site_conflict_logged_[radar.id]) {
      log_->warn("radar {}: radbias/sites differs from the configuration; the configuration wins",
                 radar.id);
      site_conflict_logged_[radar.id] = true;
    }
    return;
  }
  if (!config_.learn_sites) {
    log_->debug("radar {}: site on radbias/sites ignored (sites.learn_from_dds is false)",
                radar.id);
    return;
  }
  const auto change = estimator_.set_radar(radar);
  if (!change) {
    log_->warn("radbias/sites: site refused: {}", change.error());
    return;
  }
  switch (*change) {
    case OnlineEstimator::RadarChange::kAdded:
      log_->info("radar {} ({}) learned from radbias/sites: {:.6f} {:.6f} {:.1f} m, scan {} s",
                 radar.id, radar.name, wire_site.latitude_deg(), wire_site.longitude_deg(),
                 radar.site.height_m, radar.scan_period_s);
      break;
    case OnlineEstimator::RadarChange::kReplaced:
      log_->warn("radar {}: new site on radbias/sites; its observations start over", radar.id);
      break;
    case OnlineEstimator::RadarChange::kUnchanged:
      break;
  }
}

void EstimatorService::handle_plot(const RadarPlot& wire_plot) {
  Feed& feed = feeds_[wire_plot.radar_id()];
  ++feed.plots;
  const std::uint64_t sequence = wire_plot.sequence_number();
  if (feed.last_sequence) {
    if (sequence > *feed.last_sequence + 1) {
      ++feed.gaps;
      feed.missing += sequence - *feed.last_sequence - 1;
    } else if (sequence <= *feed.last_sequence) {
      ++feed.repeats;  // a repeat, or a gateway that restarted its count
    }
  }
  feed.last_sequence = sequence;
  feed.last_plot_time_ns = std::max(feed.last_plot_time_ns, wire_plot.time_ns());

  if (!epoch_) {
    epoch_ = wire::MeasurementEpoch::day_of(wire_plot.time_ns());
    log_->info("measurement epoch {} ns (midnight UTC before the first plot)", epoch_->epoch_ns());
  }
  const std::optional<PlotRejection> rejected =
      estimator_.add_plot(wire::plot_from_wire(wire_plot, *epoch_));
  if (rejected && estimator_.counters().rejected[static_cast<int>(*rejected)] == 1) {
    log_->warn("radar {}: plot rejected ({}); further ones are counted in radbias/status",
               wire_plot.radar_id(), to_string(*rejected));
  }
}

void EstimatorService::publish_estimate() {
  const OnlineEstimate& estimate = estimator_.estimate();
  published_sequence_ = estimate.sequence;
  if (estimate.solves != published_solves_) {
    published_solves_ = estimate.solves;
    last_estimate_wall_ns_ = wall_now_ns();
  }
  const wire::MeasurementEpoch epoch = epoch_.value_or(wire::MeasurementEpoch());
  for (const RadarEstimateState& radar : estimate.radars) {
    BiasEstimate sample = wire::estimate_to_wire(radar, estimate, epoch);
    if (!bias_writer_->write(&sample)) {
      log_->warn("radar {}: could not write its BiasEstimate", radar.radar_id);
    }
  }
  log_estimate();
}

void EstimatorService::log_estimate() {
  const OnlineEstimate& estimate = estimator_.estimate();
  for (const RadarEstimateState& radar : estimate.radars) {
    const auto logged = logged_status_.try_emplace(radar.radar_id, BiasStatus::kConverging);
    BiasStatus& previous = logged.first->second;
    const bool transition = logged.second || previous != radar.status;
    previous = radar.status;
    const auto level = transition ? spdlog::level::info : spdlog::level::debug;
    log_->log(level,
              "radar {} {}: drb {:.1f} +- {:.1f} m, drg {:.4f} +- {:.4f} %, da {:.3f} +- {:.3f} "
              "mrad; {} observations, Deg({}) {:.3g}, {} clusters{}{}",
              radar.radar_id, to_string(radar.status), radar.bias.range_offset_m,
              radar.std.range_offset_m, 100.0 * radar.bias.range_gain, 100.0 * radar.std.range_gain,
              1e3 * radar.bias.azimuth_offset_rad, 1e3 * radar.std.azimuth_offset_rad,
              radar.observations_used, to_string(estimate.deg_kind), estimate.deg,
              estimate.clusters, estimate.message.empty() ? "" : "; ", estimate.message);
  }
}

void EstimatorService::publish_status() {
  const OnlineEstimate& estimate = estimator_.estimate();
  const OnlineCounters& counters = estimator_.counters();
  const wire::MeasurementEpoch epoch = epoch_.value_or(wire::MeasurementEpoch());
  EstimatorStatus status;
  status.estimator_id(config_.estimator_id);
  status.time_ns(wall_now_ns());
  status.epoch_ns(epoch_ ? epoch.epoch_ns() : 0);
  const std::int64_t dropped = plots_dropped_.load();
  status.plots_received(static_cast<std::uint64_t>(plots_taken_.load()));
  status.plots_rejected(static_cast<std::uint64_t>(counters.plots_rejected() + dropped));
  for (int i = 0; i < kPlotRejectionCount; ++i) {
    RejectionCount count;
    count.reason(to_string(static_cast<PlotRejection>(i)));
    count.count(static_cast<std::uint64_t>(counters.rejected[i]));
    status.rejections().push_back(count);
  }
  RejectionCount queue_full;
  queue_full.reason("queue full");
  queue_full.count(static_cast<std::uint64_t>(dropped));
  status.rejections().push_back(queue_full);
  constexpr std::size_t kMaxFeeds = 1024;  // sequence<RadarFeed, 1024>
  for (const auto& [radar_id, feed] : feeds_) {
    if (status.radars().size() == kMaxFeeds) break;
    RadarFeed entry;
    entry.radar_id(radar_id);
    entry.plots_received(feed.plots);
    entry.sequence_gaps(feed.gaps);
    entry.plots_missing(feed.missing);
    entry.sequence_repeats(feed.repeats);
    entry.last_plot_time_ns(feed.last_plot_time_ns);
    status.radars().push_back(entry);
  }
  status.observations_formed(static_cast<std::uint64_t>(counters.observations_formed));
  status.observations_held(static_cast<std::uint32_t>(estimator_.observations_held()));
  status.estimates_computed(static_cast<std::uint32_t>(estimate.solves));
  // The newest observation of any radar in the last solution (-inf: none).
  double newest_s = -std::numeric_limits<double>::infinity();
  for (const RadarEstimateState& radar : estimate.radars) {
    if (radar.newest_observation_time_s > newest_s) newest_s = radar.newest_observation_time_s;
  }
  status.last_estimate_time_ns(std::isfinite(newest_s) ? epoch.time_ns(newest_s) : 0);
  status.last_estimate_wall_ns(last_estimate_wall_ns_);
  status.observability(estimate.deg);
  status.deg_kind(to_string(estimate.deg_kind));
  status.feed_silent(estimate.feed_silent);
  status.message(estimate.message.substr(0, 256));
  if (!status_writer_->write(&status)) log_->warn("could not write EstimatorStatus");
}

}  // namespace radbias::service
