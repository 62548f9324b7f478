#include "estimator_service.h"

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string_view>
#include <type_traits>
#include <utility>

#include "radbias/channels.h"
#include "radbias/io/wall_clock.h"

namespace radbias::service {
namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;

// How long the service thread sleeps when nothing arrives: the resolution of
// the wall-clock checks (feed silence, status period, stop).
constexpr std::chrono::milliseconds kIdleWait(100);

using io::wall_now_ns;

// What a rate-limited warning stands for besides itself (log_rate_limiter.h).
std::string suppressed_note(std::uint64_t suppressed, const char* what) {
  if (suppressed == 0) return {};
  return fmt::format("; {} more {} since the last such line", suppressed, what);
}

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// A reader or writer of a topic that credentials made before the topic
// existed do not grant: true if it was made; with security on, false once
// the service has logged its error and what it goes on without (`without`,
// after the error); without security its error is the service's.
template <typename Entity>
Result<bool> made_unless_not_granted(const Result<Entity>& made, bool secured, spdlog::logger& log,
                                     std::string_view without) {
  if (made) return true;
  if (!secured) return Result<bool>::failure(made.error());
  log.warn("{}{}", made.error(), without);
  return false;
}

}  // namespace

template <typename T>
void EstimatorService::HandOver<T>::on_data_available(dds::DataReader* reader) {
  bus::take_in_writer_order<T>(reader, [this](T&& sample) {
    ++*taken_;
    if (!queue_->push(std::move(sample))) ++*dropped_;
  });
}

template <>
void EstimatorService::PlotHandOver<RadarPlot>::on_data_available(dds::DataReader* reader) {
  bus::take_in_writer_order<RadarPlot>(
      reader, [this](RadarPlot&& plot, const eprosima::fastrtps::rtps::GUID_t& writer) {
        ++*taken_;
        if (!queue_->push(ReceivedPlot{std::move(plot), writer})) ++*dropped_;
      });
}

template <>
void EstimatorService::PlotHandOver<RadarPlotBatch>::on_data_available(dds::DataReader* reader) {
  bus::take_in_writer_order<RadarPlotBatch>(
      reader, [this](RadarPlotBatch&& batch, const eprosima::fastrtps::rtps::GUID_t& writer) {
        const auto plots = static_cast<std::int64_t>(batch.plots().size());
        *taken_ += plots;
        // Fails only once the service stops: what it held is not processed.
        if (!queue_->push_waiting(ReceivedBatch{std::move(batch), writer})) *dropped_ += plots;
      });
}

template <>
void EstimatorService::PlotHandOver<v2::RadarPlotBatch>::on_data_available(
    dds::DataReader* reader) {
  bus::take_in_writer_order<v2::RadarPlotBatch>(
      reader, [this](v2::RadarPlotBatch&& batch, const eprosima::fastrtps::rtps::GUID_t& writer) {
        const auto plots = static_cast<std::int64_t>(batch.plots().size());
        *taken_ += plots;
        if (!queue_->push_waiting(ReceivedBatchV2{std::move(batch), writer})) *dropped_ += plots;
      });
}

template <typename T>
void EstimatorService::PlotHandOver<T>::on_subscription_matched(
    dds::DataReader*, const dds::SubscriptionMatchedStatus& status) {
  if (status.current_count_change >= 0) return;
  WriterLost lost;
  eprosima::fastrtps::rtps::iHandle2GUID(lost.writer, status.last_publication_handle);
  queue_->push(lost);  // a full queue loses the event; the radar_silence_s deadline remains
}

Result<std::unique_ptr<EstimatorService>> EstimatorService::start(
    const ServiceConfig& config, std::shared_ptr<spdlog::logger> log) {
  using Failure = Result<std::unique_ptr<EstimatorService>>;
  std::unique_ptr<EstimatorService> service(new EstimatorService(config, std::move(log)));
  // The snapshot first: a configured radar whose site changed since then
  // drops its restored observations, like any change of site.
  service->restore_snapshot();
  for (Radar radar : config.radars) {
    // A radar whose channels the snapshot holds apart stays so.
    radar.separate_channels = radar.separate_channels || service->estimated_apart(radar.id);
    const auto added = service->estimator_.set_radar(radar);
    if (!added) return Failure::failure("configured " + added.error());
  }

  bus::BusOptions options;
  options.domain_id = config.domain_id;
  options.qos_file = config.qos_file;
  options.participant_profile = config.participant_profile;
  options.participant_name = "radbias-service " + config.estimator_id;
  options.security = config.security;
  options.discovery_servers = config.discovery_servers;
  auto joined = bus::Bus::join(options);
  if (!joined) return Failure::failure(joined.error());
  service->bus_ = std::move(joined.value());

  // The bias topics: shared ownership, or exclusive for a hot standby, at
  // the low strength until the estimate is VALID (ownership_gate.h), then
  // at the configured one.
  const std::optional<std::uint32_t> strength = config.ownership_strength;
  if (strength) service->ownership_strength_ = *strength;
  if (strength && *strength > OwnershipGate::kLowStrength) {
    service->ownership_gate_.emplace(
        accepted_solves(service->estimator_.estimate(), service->estimator_.counters()));
    service->ownership_strength_ = OwnershipGate::kLowStrength;
  }
  auto bias_writer = strength ? service->bus_->create_exclusive_writer(bus::Topic::kBiases,
                                                                       service->ownership_strength_)
                              : service->bus_->create_writer(bus::Topic::kBiases);
  if (!bias_writer) return Failure::failure(bias_writer.error());
  service->bias_writer_ = *bias_writer;
  // radbias/v2/biases: the same estimates with the time offsets. Credentials
  // made before the topic existed do not grant it; the service then runs on
  // without it (today's topics are complete) and says so.
  auto bias_v2_writer = strength ? service->bus_->create_exclusive_writer(
                                       bus::Topic::kBiasesV2, service->ownership_strength_)
                                 : service->bus_->create_writer(bus::Topic::kBiasesV2);
  const auto v2_made = made_unless_not_granted(
      bias_v2_writer, service->bus_->secured(), *service->log_,
      ": radbias/v2/biases (the time offsets) is not published; make-credentials.sh of this "
      "release grants it to the service role");
  if (!v2_made) return Failure::failure(v2_made.error());
  if (*v2_made) service->bias_v2_writer_ = *bias_v2_writer;
  if (strength) {
    // Liveliness is MANUAL_BY_TOPIC (deploy/radbias-qos.xml): a thread of
    // its own asserts it four times a lease, so that a long solve on the
    // service thread does not hand the corrections to the standby, while a
    // dead process or a lost network does within the lease. A reader takes
    // the standby's samples once the primary is dead to it and the standby
    // writes again: the estimates are written again twice a lease.
    dds::DataWriterQos qos;
    (*bias_writer)->get_qos(qos);
    double lease_s = static_cast<double>(qos.liveliness().lease_duration.to_ns()) * 1e-9;
    if (!std::isfinite(lease_s) || lease_s <= 0.0 || lease_s > 3600.0) lease_s = 1.0;
    service->republish_period_s_ = 0.5 * lease_s;
    service->liveliness_period_s_ = 0.25 * lease_s;
  }
  // radbias/v2/channel_biases: the channels of radars whose channels are
  // separate, as radbias/v2/biases (and with its ownership).
  auto channel_writer = strength ? service->bus_->create_exclusive_writer(
                                       bus::Topic::kChannelBiases, service->ownership_strength_)
                                 : service->bus_->create_writer(bus::Topic::kChannelBiases);
  const auto channels_made = made_unless_not_granted(
      channel_writer, service->bus_->secured(), *service->log_,
      ": radbias/v2/channel_biases (the PSR and SSR channels of radars whose channels are "
      "separate) is not published; make-credentials.sh of this release grants it");
  if (!channels_made) return Failure::failure(channels_made.error());
  if (*channels_made) service->channel_bias_writer_ = *channel_writer;
  auto status_writer = service->bus_->create_writer(bus::Topic::kStatus);
  if (!status_writer) return Failure::failure(status_writer.error());
  service->status_writer_ = *status_writer;
  // Readers last: samples may arrive as soon as they exist.
  // radbias/adsb: ml takes ADS-B as its absolute reference (docs/online.md,
  // "ADS-B"); wls has no use for it. Before the plots' reader: a gateway
  // that waits for that one to match (--wait-readers) has matched this one
  // too when it starts sending, and loses no report to discovery.
  if (config.use_adsb && config.estimator.estimator.method == EstimationMethod::kMl) {
    // Credentials made before the service read radbias/adsb do not grant it.
    const auto adsb_made = made_unless_not_granted(
        service->bus_->create_reader(bus::Topic::kAdsb, &service->adsb_listener_),
        config.security.enabled(), *service->log_, "; the estimate goes on without ADS-B");
    if (!adsb_made) return Failure::failure(adsb_made.error());
    service->adsb_subscribed_ = *adsb_made;
  }
  auto site_reader = service->bus_->create_reader(bus::Topic::kSites, &service->site_listener_);
  if (!site_reader) return Failure::failure(site_reader.error());
  // The channels' topics: a radar's channels and its plots' detections.
  // Credentials made before them grant neither: the service goes on
  // without (every radar then as its configuration says).
  auto site_v2_reader =
      service->bus_->create_reader(bus::Topic::kSitesV2, &service->site_v2_listener_);
  auto batch_v2_reader = service->bus_->create_reader(
      bus::Topic::kPlotBatchesV2, &service->batch_v2_listener_,
      dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  for (const auto* reader : {&site_v2_reader, &batch_v2_reader}) {
    const auto made =
        made_unless_not_granted(*reader, config.security.enabled(), *service->log_,
                                "; radars' channels come from the configuration only");
    if (!made) return Failure::failure(made.error());
  }
  auto plot_reader = service->bus_->create_reader(bus::Topic::kPlots, &service->plot_listener_,
                                                  dds::StatusMask::data_available()
                                                      << dds::StatusMask::subscription_matched());
  if (!plot_reader) return Failure::failure(plot_reader.error());
  auto batch_reader = service->bus_->create_reader(
      bus::Topic::kPlotBatches, &service->batch_listener_,
      dds::StatusMask::data_available() << dds::StatusMask::subscription_matched());
  // Credentials issued before radbias/plot_batches existed grant only
  // radbias/plots: the service goes on without batches.
  const auto batches_made =
      made_unless_not_granted(batch_reader, config.security.enabled(), *service->log_,
                              "; plots are taken from radbias/plots only");
  if (!batches_made) return Failure::failure(batches_made.error());

  service->log_->info(
      "estimator '{}' joined DDS domain {} (profile {}, QoS {}); {} configured radar(s), sites "
      "from radbias/sites {}",
      config.estimator_id, config.domain_id, config.participant_profile, bus::qos_file_of(options),
      config.radars.size(), config.learn_sites ? "on" : "off");
  if (strength) {
    const std::string until = service->ownership_gate_
                                  ? fmt::format("{} until every radar estimated is VALID, then {}",
                                                service->ownership_strength_, *strength)
                                  : std::to_string(*strength);
    service->log_->info(
        "hot standby: radbias/biases and radbias/v2/biases with EXCLUSIVE ownership, strength "
        "{}; their subscribers need the exclusive reader profiles (service/README.md)",
        until);
  }
  if (config.security.enabled()) {
    service->log_->info("DDS Security on: certificate {}, permissions {}, governance {}",
                        config.security.identity_certificate, config.security.permissions,
                        config.security.governance);
  }
  if (config.http_port) {
    // The loop beats at least every 100 ms (kIdleWait); a loop silent for
    // 10 s is stuck.
    LiveViewOptions live;
    live.history_points = config.http_history_points;
    live.estimate_elevation = config.estimator.estimator.estimate_elevation;
    const std::filesystem::path web_dir = config.http_web_dir.empty()
                                              ? bus::share_path("web")
                                              : std::filesystem::path(config.http_web_dir);
    auto endpoint = MetricsEndpoint::start(*config.http_port, /*stall_s=*/10.0, live, web_dir);
    if (!endpoint) return Failure::failure(endpoint.error());
    service->metrics_ = std::move(endpoint.value());
    service->log_->info("metrics on http://0.0.0.0:{}/metrics, liveness on /healthz",
                        *config.http_port);
    std::error_code error;
    if (std::filesystem::is_regular_file(web_dir / "index.html", error)) {
      service->log_->info("live view on http://0.0.0.0:{}/ (files {}), its data on /api/state",
                          *config.http_port, web_dir.string());
    } else {
      // The estimates do not need the page: say what is missing and go on.
      service->log_->warn(
          "live view: no {} (install share/radbias/web, or set http.web_dir); / answers 404, "
          "/metrics and /api/state are served",
          (web_dir / "index.html").string());
    }
  }
  service->thread_ = std::thread([raw = service.get()] { raw->run(); });
  if (service->liveliness_period_s_ > 0.0) {
    service->liveliness_thread_ = std::thread([raw = service.get()] { raw->assert_liveliness(); });
  }
  if (!config.snapshot_file.empty()) {
    service->snapshot_thread_ = std::thread([raw = service.get()] { raw->write_snapshots(); });
  }
  return service;
}

EstimatorService::EstimatorService(const ServiceConfig& config, std::shared_ptr<spdlog::logger> log)
    : config_(config),
      log_(std::move(log)),
      estimator_(without_pending_sites_unless_learnt(config)),
      queue_(config.max_queued_samples),
      site_listener_(&queue_, &sites_taken_, &sites_dropped_),
      site_v2_listener_(&queue_, &sites_taken_, &sites_dropped_),
      plot_listener_(&queue_, &plots_taken_, &plots_dropped_),
      batch_listener_(&queue_, &plots_taken_, &plots_dropped_),
      batch_v2_listener_(&queue_, &plots_taken_, &plots_dropped_),
      adsb_listener_(&queue_, &adsb_taken_, &adsb_dropped_),
      rejection_log_(config.log_interval_s) {}

EstimatorService::~EstimatorService() {
  stop();
  bus_.reset();  // readers stop calling the listeners before these go
}

OnlineEstimatorOptions EstimatorService::without_pending_sites_unless_learnt(
    const ServiceConfig& config) {
  OnlineEstimatorOptions options = config.estimator;
  // Without learn_from_dds no site comes on radbias/sites that the service
  // would take: a plot of an unknown radar is rejected at once, and holds
  // no release back.
  options.hold_plots_for_sites = config.learn_sites && config.pending_site_s > 0.0;
  return options;
}

void EstimatorService::stop() {
  stopping_ = true;
  queue_.close();
  if (thread_.joinable()) thread_.join();  // its last act is the shutdown snapshot
  {
    const std::lock_guard<std::mutex> lock(liveliness_mutex_);
    liveliness_done_ = true;
  }
  liveliness_stop_.notify_all();
  if (liveliness_thread_.joinable()) liveliness_thread_.join();
  {
    const std::lock_guard<std::mutex> lock(snapshot_mutex_);
    snapshots_done_ = true;
  }
  snapshot_ready_.notify_all();
  if (snapshot_thread_.joinable()) snapshot_thread_.join();
}

void EstimatorService::assert_liveliness() {
  const auto period = std::chrono::duration<double>(liveliness_period_s_);
  std::unique_lock<std::mutex> lock(liveliness_mutex_);
  while (!liveliness_stop_.wait_for(lock, period, [this] { return liveliness_done_; })) {
    bias_writer_->assert_liveliness();
    if (bias_v2_writer_ != nullptr) bias_v2_writer_->assert_liveliness();
  }
}

void EstimatorService::run() {
  last_plot_wall_ = Clock::now();
  last_status_wall_ = Clock::now() - std::chrono::hours(1);  // a first status at once
  last_snapshot_wall_ = Clock::now();
  publish_estimate();
  while (!stopping_) {
    const std::vector<Sample> batch = queue_.pop_all(kIdleWait);
    if (metrics_) metrics_->beat();
    const Clock::time_point batch_start = Clock::now();
    const int solves_before = estimator_.estimate().solves;
    bool plots_arrived = false;
    const Clock::time_point arrived = Clock::now();
    for (const Sample& sample : batch) {
      if (const auto* site = std::get_if<RadarSite>(&sample)) {
        handle_site(*site);
      } else if (const auto* received = std::get_if<ReceivedPlot>(&sample)) {
        note_writer(received->plot.radar_id(), received->writer, arrived);
        handle_plot(received->plot);
        plots_arrived = true;
      } else if (const auto* plots = std::get_if<ReceivedBatch>(&sample)) {
        handle_batch(*plots, arrived);
        plots_arrived = plots_arrived || !plots->batch.plots().empty();
      } else if (const auto* plots_v2 = std::get_if<ReceivedBatchV2>(&sample)) {
        handle_batch(*plots_v2, arrived);
        plots_arrived = plots_arrived || !plots_v2->batch.plots().empty();
      } else if (const auto* site_v2 = std::get_if<v2::RadarSite>(&sample)) {
        handle_site(*site_v2);
      } else if (const auto* adsb = std::get_if<AdsbTargetReport>(&sample)) {
        handle_adsb(*adsb);
      } else {
        handle_writer_lost(std::get<WriterLost>(sample));
      }
    }
    const Clock::time_point now = Clock::now();
    if (plots_arrived) last_plot_wall_ = now;
    // As of the queue's pop: what arrived while this batch was handled is in
    // the next one, so a batch that took longer than radar_silence_s (solves
    // of a large window) makes no radar silent.
    check_radar_silence(arrived);
    check_pending_sites(now);
    if (!config_.snapshot_file.empty() &&
        seconds_between(last_snapshot_wall_, now) >= config_.snapshot_period_s) {
      take_snapshot();
      last_snapshot_wall_ = now;
    }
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
    if (estimator_.estimate().solves != solves_before) {
      last_solve_s_ = seconds_between(batch_start, Clock::now());
      log_rejected_solves();
    }
    const bool raised = raise_ownership_strength_when_valid();
    const bool changed = estimator_.estimate().sequence != published_sequence_;
    if (changed || raised) {
      publish_estimate();
      last_estimate_write_wall_ = now;
    } else if (republish_period_s_ > 0.0 &&
               seconds_between(last_estimate_write_wall_, now) >= republish_period_s_) {
      write_estimates();  // a hot standby's: see start()
      last_estimate_write_wall_ = now;
    }
    if (changed || raised || seconds_between(last_status_wall_, now) >= config_.status_period_s) {
      publish_status();
      last_status_wall_ = now;
    }
  }
  if (!config_.snapshot_file.empty()) take_snapshot();
  log_->info("service thread stopped");
}

template <typename Received>
void EstimatorService::handle_batch(const Received& received, Clock::time_point arrived) {
  // A batch is one radar's as a rule: its writer is noted once for each run
  // of plots of one radar (noting the same radar, writer and time again
  // changes nothing; handle_plot leaves what note_writer keeps).
  std::optional<std::uint16_t> noted;
  for (const auto& plot : received.batch.plots()) {
    if (noted != plot.radar_id()) {
      note_writer(plot.radar_id(), received.writer, arrived);
      noted = plot.radar_id();
    }
    if constexpr (std::is_same_v<Received, ReceivedBatchV2>) {
      handle_plot(wire::plot_v1_of(plot), wire::detection_from_wire(plot.detection()));
    } else {
      handle_plot(plot);
    }
  }
}

void EstimatorService::handle_site(const RadarSite& wire_site) {
  Radar radar = wire::radar_from_site(wire_site);
  // radbias/sites says nothing of channels: what radbias/v2/sites said stands.
  radar.separate_channels = separate_on_dds_.contains(radar.id);
  take_site(radar, wire_site.radar_id(), wire_site.latitude_deg(), wire_site.longitude_deg());
}

void EstimatorService::handle_site(const v2::RadarSite& wire_site) {
  Radar radar = wire::radar_from_site(wire_site);
  if (radar.separate_channels) separate_on_dds_.insert(radar.id);
  // Once separate, a radar's channels stay so (OnlineEstimator::set_radar).
  radar.separate_channels = separate_on_dds_.contains(radar.id);
  take_site(radar, wire_site.radar_id(), wire_site.latitude_deg(), wire_site.longitude_deg());
}

bool EstimatorService::estimated_apart(std::uint16_t radar_id) const {
  for (const Radar& sensor : estimator_.radars()) {
    if (sensor.id == radar_id && sensor.channel != Channel::kWhole) return true;
  }
  return false;
}

void EstimatorService::take_site(Radar radar, std::uint16_t wire_radar_id, double latitude_deg,
                                 double longitude_deg) {
  // Apart already (radbias/v2/sites, or a restored snapshot): it stays so.
  radar.separate_channels = radar.separate_channels || estimated_apart(radar.id);
  for (const Radar& configured : config_.radars) {
    if (configured.id != radar.id) continue;
    if (!same_radar_model(configured, radar) && !site_conflict_logged_[radar.id]) {
      log_->warn("radar {}: radbias/sites differs from the configuration; the configuration wins",
                 radar.id);
      site_conflict_logged_[radar.id] = true;
    }
    // The configured site, with the channels separate if either says so.
    if (radar.separate_channels && !configured.separate_channels) {
      Radar separate = configured;
      separate.separate_channels = true;
      if (const auto change = estimator_.set_radar(separate);
          change && *change == OnlineEstimator::RadarChange::kReplaced) {
        log_->info("radar {}: PSR and SSR channels estimated apart (radbias/v2/sites)", radar.id);
      }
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
    ++sites_rejected_;
    // The site's own reason slot: kPlotRejectionCount is no plot reason.
    if (const auto suppressed =
            rejection_log_.admit({wire_radar_id, kPlotRejectionCount}, Clock::now())) {
      log_->warn("radbias/sites: site refused: {}{}", change.error(),
                 suppressed_note(*suppressed, "refused"));
    }
    return;
  }
  switch (*change) {
    case OnlineEstimator::RadarChange::kAdded:
      log_->info("radar {} ({}) learned from radbias/sites: {:.6f} {:.6f} {:.1f} m, scan {} s{}",
                 radar.id, radar.name, latitude_deg, longitude_deg, radar.site.height_m,
                 radar.scan_period_s,
                 radar.separate_channels ? ", PSR and SSR channels estimated apart" : "");
      break;
    case OnlineEstimator::RadarChange::kReplaced:
      log_->warn("radar {}: new site{} on radbias/sites; its observations start over", radar.id,
                 radar.separate_channels ? " or separate channels" : "");
      break;
    case OnlineEstimator::RadarChange::kUnchanged:
      break;
  }
}

void EstimatorService::handle_plot(const RadarPlot& wire_plot, Detection detection) {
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

  // The latest plausible time: the wall clock plus max_future_s. Past times
  // are always plausible (recorded traffic replayed), and the epoch is set
  // only by a plot within the bound, so that one plot stamped in 2262 cannot
  // move every later plot's seconds out of precision.
  const std::int64_t latest_ns =
      wall_now_ns() + static_cast<std::int64_t>(std::llround(config_.max_future_s * 1e9));
  const bool plausible = wire_plot.time_ns() <= latest_ns;
  if (!epoch_ && plausible) {
    epoch_ = wire::MeasurementEpoch::day_of(wire_plot.time_ns());
    log_->info("measurement epoch {} ns (midnight UTC before the first plot)", epoch_->epoch_ns());
  }
  // Before the epoch exists, a plot is judged on the epoch it would have set.
  const wire::MeasurementEpoch epoch =
      epoch_ ? *epoch_ : wire::MeasurementEpoch::day_of(wire_plot.time_ns());
  Plot plot = wire::plot_from_wire(wire_plot, epoch);
  plot.detection = detection;
  const std::optional<PlotRejection> rejected =
      estimator_.add_plot(plot, epoch.seconds_since(latest_ns));
  if (!rejected) {
    feed.last_plot_time_ns = std::max(feed.last_plot_time_ns, wire_plot.time_ns());
    return;
  }
  const int reason = static_cast<int>(*rejected);
  if (const auto suppressed = rejection_log_.admit({wire_plot.radar_id(), reason}, Clock::now())) {
    log_->warn("radar {}: plot rejected ({}, time {} ns){}; all are counted in radbias/status",
               wire_plot.radar_id(), to_string(*rejected), wire_plot.time_ns(),
               suppressed_note(*suppressed, "rejected"));
  }
}

void EstimatorService::handle_adsb(const AdsbTargetReport& wire_report) {
  // The plots' rules: the latest plausible time, and the epoch set by the
  // first sample within it, so that ADS-B and plots share one clock.
  const std::int64_t latest_ns =
      wall_now_ns() + static_cast<std::int64_t>(std::llround(config_.max_future_s * 1e9));
  if (!epoch_ && wire_report.time_ns() <= latest_ns) {
    epoch_ = wire::MeasurementEpoch::day_of(wire_report.time_ns());
    log_->info("measurement epoch {} ns (midnight UTC before the first ADS-B report)",
               epoch_->epoch_ns());
  }
  const wire::MeasurementEpoch epoch =
      epoch_ ? *epoch_ : wire::MeasurementEpoch::day_of(wire_report.time_ns());
  const std::optional<AdsbRejection> rejected =
      estimator_.add_adsb(wire::adsb_from_wire(wire_report, epoch), epoch.seconds_since(latest_ns));
  if (!rejected) return;
  // Radar id 0 is no radar: the ADS-B reasons have keys of their own.
  const int reason = kPlotRejectionCount + 1 + static_cast<int>(*rejected);
  if (const auto suppressed = rejection_log_.admit({0, reason}, Clock::now())) {
    log_->warn("ADS-B report of {:06X} rejected ({}, time {} ns){}; all are counted in /metrics",
               wire_report.address(), to_string(*rejected), wire_report.time_ns(),
               suppressed_note(*suppressed, "rejected"));
  }
}

std::optional<AdsbExtras> EstimatorService::adsb_extras() const {
  if (!adsb_subscribed_) return std::nullopt;
  const OnlineCounters& counters = estimator_.counters();
  AdsbExtras adsb;
  adsb.received = static_cast<std::uint64_t>(adsb_taken_.load());
  adsb.accepted = static_cast<std::uint64_t>(counters.adsb_accepted);
  for (int i = 0; i < kAdsbRejectionCount; ++i) {
    adsb.rejected.emplace_back(to_string(static_cast<AdsbRejection>(i)),
                               static_cast<std::uint64_t>(counters.adsb_rejected[i]));
  }
  adsb.rejected.emplace_back("queue full", static_cast<std::uint64_t>(adsb_dropped_.load()));
  adsb.held = static_cast<std::uint64_t>(estimator_.adsb_held());
  adsb.used = static_cast<std::uint64_t>(estimator_.estimate().adsb_used);
  adsb.addresses_rejected = estimator_.estimate().adsb_addresses_rejected;
  return adsb;
}

bool EstimatorService::raise_ownership_strength_when_valid() {
  if (!ownership_gate_ || ownership_gate_->open()) return false;
  if (!ownership_gate_->update(estimator_.estimate(),
                               accepted_solves(estimator_.estimate(), estimator_.counters()))) {
    return false;
  }
  const std::uint32_t from = ownership_strength_;
  const std::uint32_t to = *config_.ownership_strength;
  // Before the estimates that opened the gate are written: they go out at
  // the new strength. A reader that gets a sample before the writer's new
  // announcement arbitrates it by the old one; the next write, at most half
  // a lease later, by the new.
  bool refused = false;
  for (dds::DataWriter* writer : {bias_writer_, bias_v2_writer_, channel_bias_writer_}) {
    if (writer == nullptr) continue;
    const auto set = bus::set_ownership_strength(writer, to);
    if (!set) log_->error("{}; it stays at strength {}", set.error(), from);
    refused |= !set;
  }
  // What radbias/biases has now (radbias_ownership_strength); set_qos either
  // took the new strength or left the old.
  dds::DataWriterQos qos;
  bias_writer_->get_qos(qos);
  ownership_strength_ = qos.ownership_strength().value;
  if (refused) return true;
  std::string radars;
  for (const std::uint16_t id : ownership_gate_->valid_in_run()) {
    radars += (radars.empty() ? "" : ", ") + std::to_string(id);
  }
  log_->info(
      "ownership strength {} -> {} on radbias/biases and radbias/v2/biases: every radar "
      "estimated is VALID (VALID in this run: radar {}); exclusive readers take these "
      "corrections over a weaker live writer's from now on",
      from, to, radars);
  return true;
}

void EstimatorService::publish_estimate() {
  const OnlineEstimate& estimate = estimator_.estimate();
  published_sequence_ = estimate.sequence;
  if (estimate.solves != published_solves_) {
    published_solves_ = estimate.solves;
    last_estimate_wall_ns_ = wall_now_ns();
  }
  write_estimates();
  log_estimate();
}

void EstimatorService::write_estimates() {
  const OnlineEstimate& estimate = estimator_.estimate();
  const wire::MeasurementEpoch epoch = epoch_.value_or(wire::MeasurementEpoch());
  for (const RadarEstimateState& radar : estimate.radars) {
    // A radar whose channels are separate: each channel on
    // radbias/v2/channel_biases, its SSR channel on the radar's topics too.
    if (radar.channel != Channel::kWhole && channel_bias_writer_ != nullptr) {
      v2::ChannelBiasEstimate sample = wire::channel_estimate_to_wire(radar, estimate, epoch);
      if (!channel_bias_writer_->write(&sample)) {
        log_->warn("{}: could not write its v2::ChannelBiasEstimate",
                   sensor_name(radar.radar_id, radar.channel));
      }
    }
    if (radar.channel == Channel::kPsr) continue;
    BiasEstimate sample = wire::estimate_to_wire(radar, estimate, epoch);
    if (!bias_writer_->write(&sample)) {
      log_->warn("radar {}: could not write its BiasEstimate", radar.radar_id);
    }
    if (bias_v2_writer_ == nullptr) continue;
    v2::BiasEstimate sample_v2 = wire::estimate_to_wire_v2(radar, estimate, epoch);
    if (!bias_v2_writer_->write(&sample_v2)) {
      log_->warn("radar {}: could not write its v2::BiasEstimate", radar.radar_id);
    }
  }
}

void EstimatorService::log_rejected_solves() {
  const OnlineCounters& counters = estimator_.counters();
  for (int i = 0; i < kSolveRejectionCount; ++i) {
    std::int64_t& logged = logged_solves_rejected_[i];
    if (counters.solves_rejected[i] == logged) continue;
    // Once per cause: the first of each reason; the rest are counted
    // (radbias_solves_rejected_total, radbias/status) and logged at debug.
    // Waiting for information at a cold start is expected: info, not warn.
    const bool waiting = static_cast<SolveRejection>(i) == SolveRejection::kIllConditioned;
    const auto level =
        logged != 0 ? spdlog::level::debug : (waiting ? spdlog::level::info : spdlog::level::warn);
    logged = counters.solves_rejected[i];
    log_->log(level, "{} ({} so far; later ones are counted in radbias/status and /metrics)",
              estimator_.estimate().message, logged);
  }
}

void EstimatorService::log_estimate() {
  const OnlineEstimate& estimate = estimator_.estimate();
  for (const RadarEstimateState& radar : estimate.radars) {
    const std::uint32_t sensor = radar.radar_id | (static_cast<std::uint32_t>(radar.channel) << 16);
    const auto logged = logged_status_.try_emplace(sensor, BiasStatus::kConverging);
    BiasStatus& previous = logged.first->second;
    const bool transition = logged.second || previous != radar.status;
    previous = radar.status;
    const auto level = transition ? spdlog::level::info : spdlog::level::debug;
    log_->log(level,
              "{} {}: drb {:.1f} +- {:.1f} m, drg {:.4f} +- {:.4f} %, da {:.3f} +- {:.3f} "
              "mrad; {} observations, Deg({}) {:.3g}, {} clusters{}{}",
              sensor_name(radar.radar_id, radar.channel), to_string(radar.status),
              radar.bias.range_offset_m, radar.std.range_offset_m, 100.0 * radar.bias.range_gain,
              100.0 * radar.std.range_gain, 1e3 * radar.bias.azimuth_offset_rad,
              1e3 * radar.std.azimuth_offset_rad, radar.observations_used,
              to_string(estimate.deg_kind), estimate.deg, estimate.clusters,
              estimate.message.empty() ? "" : "; ", estimate.message);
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
  // Rejected solves travel in the same list, each reason after
  // kSolveRejectionPrefix: they are not plots (plots_rejected leaves them out).
  for (int i = 0; i < kSolveRejectionCount; ++i) {
    RejectionCount count;
    count.reason(solve_rejection_label(static_cast<SolveRejection>(i)));
    count.count(static_cast<std::uint64_t>(counters.solves_rejected[i]));
    status.rejections().push_back(count);
  }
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
    entry.writer_changes(feed.writer_changes);
    // Every radar a plot was seen for has a feed; its rejections are the
    // estimator's count for its id (unknown radars included), non-zero only.
    if (const auto it = counters.rejected_by_radar.find(radar_id);
        it != counters.rejected_by_radar.end()) {
      for (int i = 0; i < kPlotRejectionCount; ++i) {
        if (it->second[i] == 0) continue;
        RejectionCount count;
        count.reason(to_string(static_cast<PlotRejection>(i)));
        count.count(static_cast<std::uint64_t>(it->second[i]));
        entry.rejections().push_back(count);
      }
    }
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
  status.sites_rejected(sites_rejected_);
  if (!status_writer_->write(&status)) log_->warn("could not write EstimatorStatus");
  if (metrics_) {
    MetricsExtras extras;
    extras.queue_depth = queue_.depth();
    extras.last_solve_s = last_solve_s_;
    extras.estimate_elevation = config_.estimator.estimator.estimate_elevation;
    if (config_.ownership_strength) extras.ownership_strength = ownership_strength_;
    extras.adsb = adsb_extras();
    if (last_snapshot_taken_) {
      extras.snapshot_age_s = seconds_between(*last_snapshot_taken_, Clock::now());
    }
    metrics_->publish(render_metrics(status, estimate, extras));
    metrics_->publish_live(status, estimate, extras, epoch_ ? epoch.time_ns(estimate.clock_s) : 0,
                           status.time_ns());
  }
}

// ---- Restart without loss; gateway faults ----------------------------------

void EstimatorService::restore_snapshot() {
  const std::string& path = config_.snapshot_file;
  std::error_code error;
  if (path.empty() || !std::filesystem::exists(path, error)) {
    if (path.empty()) return;
    const std::filesystem::path directory = std::filesystem::path(path).parent_path();
    if (!directory.empty() && !std::filesystem::is_directory(directory, error)) {
      log_->warn(
          "no directory {} for the snapshot {}: no snapshot will be written until it exists "
          "(the systemd unit makes it; or set persistence.file)",
          directory.string(), path);
    } else {
      log_->info("no snapshot {} yet: starting afresh", path);
    }
    return;
  }
  auto snapshot = io::read_snapshot_file(path);
  auto feeds = snapshot ? decode_feeds(snapshot->service_state)
                        : Result<std::vector<FeedSnapshot>>::failure(snapshot.error());
  Result<bool> restored =
      !feeds ? Result<bool>::failure(feeds.error()) : estimator_.restore(snapshot->estimator);
  if (!restored) {
    const std::string aside = path + ".corrupt";
    std::filesystem::rename(path, aside, error);
    log_->error("{}; moved aside to {}{}; starting afresh", restored.error(), aside,
                error ? " (failed: " + error.message() + ")" : "");
    return;
  }
  if (snapshot->epoch_ns) epoch_ = wire::MeasurementEpoch::day_of(*snapshot->epoch_ns);
  for (const FeedSnapshot& f : *feeds) {
    static_cast<FeedSnapshot&>(feeds_[f.radar_id]) = f;
    plots_taken_ += static_cast<std::int64_t>(f.plots);  // EstimatorStatus.plots_received goes on
  }
  snapshot_mark_ = std::make_tuple(estimator_.counters().plots_received,
                                   estimator_.estimate().sequence, estimator_.radars().size());
  const double age_s = 1e-9 * static_cast<double>(wall_now_ns() - snapshot->written_wall_ns);
  log_->info(
      "restored {}: {} observations of {} radar(s), {} plots counted, measurement clock {:.3f} s, "
      "estimate #{}; written {:.1f} s ago",
      path, estimator_.observations_held(), estimator_.radars().size(),
      estimator_.counters().plots_received, estimator_.estimate().clock_s,
      estimator_.estimate().sequence, age_s);
}

void EstimatorService::take_snapshot() {
  last_snapshot_taken_ = Clock::now();
  const auto mark = std::make_tuple(estimator_.counters().plots_received,
                                    estimator_.estimate().sequence, estimator_.radars().size());
  if (snapshot_mark_ == mark) return;  // the file holds this state already
  snapshot_mark_ = mark;
  const Clock::time_point start = Clock::now();
  io::ServiceSnapshot snapshot;
  snapshot.written_wall_ns = wall_now_ns();
  if (epoch_) snapshot.epoch_ns = epoch_->epoch_ns();
  std::vector<FeedSnapshot> feeds;
  for (const auto& [radar_id, feed] : feeds_) {
    FeedSnapshot f = feed;  // the counters, without the writer
    f.radar_id = radar_id;
    feeds.push_back(f);
  }
  snapshot.service_state = encode_feeds(feeds);
  snapshot.estimator = estimator_.export_state();
  const double copy_ms = 1e3 * seconds_between(start, Clock::now());
  log_->debug("snapshot of {} observations taken in {:.1f} ms",
              snapshot.estimator.observations.size(), copy_ms);
  {
    const std::lock_guard<std::mutex> lock(snapshot_mutex_);
    pending_snapshot_ = std::move(snapshot);
  }
  snapshot_ready_.notify_all();
}

void EstimatorService::write_snapshots() {
  for (;;) {
    std::optional<io::ServiceSnapshot> snapshot;
    {
      std::unique_lock<std::mutex> lock(snapshot_mutex_);
      snapshot_ready_.wait(lock, [this] { return pending_snapshot_ || snapshots_done_; });
      if (!pending_snapshot_) return;  // done, and nothing left to write
      snapshot = std::move(pending_snapshot_);
      pending_snapshot_.reset();
    }
    const Clock::time_point start = Clock::now();
    const std::string bytes = io::encode_snapshot(*snapshot);
    const auto written = io::write_snapshot_file(config_.snapshot_file, bytes);
    const double ms = 1e3 * seconds_between(start, Clock::now());
    // A failure is logged when it starts or changes, and its end once: a
    // missing directory must not fill the log every period.
    if (!written) {
      if (written.error() != failed_snapshot_) {
        log_->error("snapshot not written: {} (logged again when this changes)", written.error());
        failed_snapshot_ = written.error();
      }
    } else {
      if (!failed_snapshot_.empty())
        log_->info("snapshots written again to {}", config_.snapshot_file);
      failed_snapshot_.clear();
      log_->debug("snapshot {} written: {} observations, {} window plots, {} bytes, {:.1f} ms",
                  config_.snapshot_file, snapshot->estimator.observations.size(),
                  snapshot->estimator.window_plots.size(), bytes.size(), ms);
    }
  }
}

void EstimatorService::note_writer(std::uint16_t radar_id,
                                   const eprosima::fastrtps::rtps::GUID_t& writer,
                                   Clock::time_point now) {
  writer_radars_[writer].insert(radar_id);
  radar_last_wall_[radar_id] = now;
  radars_marked_silent_.erase(radar_id);
  Feed& feed = feeds_[radar_id];
  if (feed.writer && *feed.writer != writer) {
    // A gateway that came back is a new writer whose sequence numbers start
    // again: counted once here, not as repeats from now on.
    ++feed.writer_changes;
    feed.last_sequence.reset();
    log_->info(
        "radar {}: plots from a new writer (gateway restart {}); its sequence numbers "
        "start a new count",
        radar_id, feed.writer_changes);
  }
  feed.writer = writer;
}

void EstimatorService::handle_writer_lost(const WriterLost& lost) {
  const auto it = writer_radars_.find(lost.writer);
  std::ostringstream writer;
  writer << lost.writer;
  log_->debug("writer {} of radbias/plots left the bus", writer.str());
  if (it == writer_radars_.end()) return;  // a writer that sent no plot
  const std::set<std::uint16_t> radars = std::move(it->second);
  writer_radars_.erase(it);
  if (config_.radar_silence_s <= 0.0) return;
  for (const std::uint16_t radar_id : radars) {
    // Another live writer of the same radar keeps it going.
    bool fed_elsewhere = false;
    for (const auto& [writer, ids] : writer_radars_) fed_elsewhere |= ids.contains(radar_id);
    if (fed_elsewhere || !estimator_.mark_radar_silent(radar_id)) continue;
    radars_marked_silent_.insert(radar_id);
    log_->warn("radar {}: its writer left the bus; STALE until its next plot", radar_id);
  }
}

void EstimatorService::check_pending_sites(Clock::time_point now) {
  const std::vector<std::uint16_t> waiting = estimator_.radars_waiting_for_site();
  std::erase_if(waiting_since_, [&](const auto& entry) {
    return std::find(waiting.begin(), waiting.end(), entry.first) == waiting.end();
  });
  for (const std::uint16_t radar_id : waiting) {
    const auto [it, first] = waiting_since_.try_emplace(radar_id, now);
    if (first) {
      log_->info(
          "radar {}: plots before its site; they wait up to {:.0f} s for it on radbias/sites",
          radar_id, config_.pending_site_s);
      continue;
    }
    if (seconds_between(it->second, now) < config_.pending_site_s) continue;
    const int rejected = estimator_.give_up_site(radar_id);
    log_->warn(
        "radar {}: no site on radbias/sites within {:.0f} s of its first plot: its {} held plots "
        "and its later ones are rejected (unknown radar) until its site comes",
        radar_id, config_.pending_site_s, rejected);
    waiting_since_.erase(it);
  }
}

void EstimatorService::check_radar_silence(Clock::time_point popped) {
  if (config_.radar_silence_s <= 0.0) return;
  for (const auto& [radar_id, last] : radar_last_wall_) {
    if (radars_marked_silent_.contains(radar_id)) continue;
    if (seconds_between(last, popped) <= config_.radar_silence_s) continue;
    if (!estimator_.mark_radar_silent(radar_id)) continue;
    radars_marked_silent_.insert(radar_id);
    log_->warn("radar {}: no plot for {:.1f} s (radar_silence_s); STALE until its next plot",
               radar_id, config_.radar_silence_s);
  }
}

}  // namespace radbias::service
