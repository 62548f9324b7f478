// radbias-service's DDS side and its thread (architecture.md): listeners
// hand sites and plots over to a queue; the service thread converts them,
// feeds the OnlineEstimator of core/, and publishes BiasEstimate per radar
// and EstimatorStatus.
#pragma once

#include <spdlog/logger.h>

#include <array>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <tuple>

#include "feed_state.h"
#include "log_rate_limiter.h"
#include "metrics.h"
#include "ownership_gate.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
#include "radbias/io/snapshot.h"
#include "radbias/online_estimator.h"
#include "radbias/result.h"
#include "sample_queue.h"
#include "service_config.h"

namespace radbias::service {

class EstimatorService {
 public:
  // Joins the domain, creates the readers and writers, and starts the
  // service thread. Fails with a message for the log.
  static Result<std::unique_ptr<EstimatorService>> start(const ServiceConfig& config,
                                                         std::shared_ptr<spdlog::logger> log);
  // Stops the thread, then leaves the domain.
  ~EstimatorService();
  EstimatorService(const EstimatorService&) = delete;
  EstimatorService& operator=(const EstimatorService&) = delete;

  void stop();

 private:
  // Takes every available sample of its reader and queues it: nothing else.
  template <typename T>
  class HandOver : public eprosima::fastdds::dds::DataReaderListener {
   public:
    HandOver(SampleQueue* queue, std::atomic<std::int64_t>* taken,
             std::atomic<std::int64_t>* dropped)
        : queue_(queue), taken_(taken), dropped_(dropped) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;

   private:
    SampleQueue* queue_;
    std::atomic<std::int64_t>* taken_;
    std::atomic<std::int64_t>* dropped_;
  };

  // The feed of one radar as received, for EstimatorStatus.
  // The counters are what a snapshot keeps (FeedSnapshot, feed_state.h: plots,
  // gaps, missing, repeats, last sequence and plot time, writer changes — a
  // new writer's sequence numbers start their own count); the writer is not.
  struct Feed : FeedSnapshot {
    std::optional<eprosima::fastrtps::rtps::GUID_t> writer;
  };

  // The listener of radbias/plots (T = RadarPlot) and of radbias/plot_batches
  // (T = RadarPlotBatch): queues each sample with its writer, and a writer's
  // departure (unmatched) as an event; the service thread does the rest. A
  // plot that meets a full queue is dropped (counted: queue full); a batch waits
  // for room, which holds back the reader and, through its KEEP_ALL history,
  // the writer (deploy/radbias-qos.xml): batches are never dropped.
  template <typename T>
  class PlotHandOver : public eprosima::fastdds::dds::DataReaderListener {
   public:
    PlotHandOver(SampleQueue* queue, std::atomic<std::int64_t>* taken,
                 std::atomic<std::int64_t>* dropped)
        : queue_(queue), taken_(taken), dropped_(dropped) {}
    void on_data_available(eprosima::fastdds::dds::DataReader* reader) override;
    void on_subscription_matched(
        eprosima::fastdds::dds::DataReader* reader,
        const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override;

   private:
    SampleQueue* queue_;
    std::atomic<std::int64_t>* taken_;
    std::atomic<std::int64_t>* dropped_;
  };

  EstimatorService(const ServiceConfig& config, std::shared_ptr<spdlog::logger> log);
  void run();
  // ---- Restart without loss; gateway faults (service/README.md) ----
  // Restores the snapshot file if there is one; a bad one is logged and
  // renamed aside (FILE.corrupt) and the service starts afresh.
  void restore_snapshot();
  // Hands the state to the snapshot writer thread: the copy is all the
  // service thread pays; encoding and the file are the writer's.
  void take_snapshot();
  void write_snapshots();
  // Notes the writer of a plot of radar_id (gateway restarts) and the plot's
  // wall-clock arrival `now`.
  void note_writer(std::uint16_t radar_id, const eprosima::fastrtps::rtps::GUID_t& writer,
                   std::chrono::steady_clock::time_point now);
  void handle_writer_lost(const WriterLost& lost);
  // Marks STALE each radar with no plot in the radar_silence_s before
  // `popped`, the time the queue's latest batch was taken (not the end of
  // its handling, which solves may make long).
  void check_radar_silence(std::chrono::steady_clock::time_point popped);
  // A site of radbias/sites, or of radbias/v2/sites with its channels: a
  // radar's channels are separate when its configured site or its
  // radbias/v2/sites sample says so (and stay so).
  void handle_site(const RadarSite& site);
  void handle_site(const v2::RadarSite& site);
  void take_site(Radar radar, std::uint16_t wire_radar_id, double latitude_deg,
                 double longitude_deg);
  // Whether the estimator holds the radar as its two channels.
  bool estimated_apart(std::uint16_t radar_id) const;
  // A plot of any plot topic; `detection` from radbias/v2/plot_batches.
  void handle_plot(const RadarPlot& plot, Detection detection = Detection::kUnknown);
  // The plots of a batch of either topic (ReceivedBatch, ReceivedBatchV2).
  template <typename Received>
  void handle_batch(const Received& received, std::chrono::steady_clock::time_point arrived);
  // An ADS-B report of radbias/adsb to the estimator (OnlineEstimator::add_adsb).
  void handle_adsb(const AdsbTargetReport& report);
  // What /metrics and the live view say of ADS-B; empty when not read.
  std::optional<AdsbExtras> adsb_extras() const;
  // Hot standby: raises the bias writers to the configured ownership
  // strength once the gate opens (ownership_gate.h); true when it did now.
  bool raise_ownership_strength_when_valid();
  void publish_estimate();  // writes the estimates and logs them
  void write_estimates();   // every radar's estimate on the bias topics
  void publish_status();
  void log_estimate();

  ServiceConfig config_;
  std::shared_ptr<spdlog::logger> log_;
  OnlineEstimator estimator_;
  SampleQueue queue_;
  std::atomic<std::int64_t> sites_taken_{0};
  std::atomic<std::int64_t> plots_taken_{0};
  std::atomic<std::int64_t> sites_dropped_{0};
  std::atomic<std::int64_t> plots_dropped_{0};  // queue full
  std::atomic<std::int64_t> adsb_taken_{0};
  std::atomic<std::int64_t> adsb_dropped_{0};  // queue full
  bool adsb_subscribed_ = false;               // radbias/adsb read
  HandOver<RadarSite> site_listener_;
  HandOver<v2::RadarSite> site_v2_listener_;
  PlotHandOver<RadarPlot> plot_listener_;
  PlotHandOver<RadarPlotBatch> batch_listener_;
  PlotHandOver<v2::RadarPlotBatch> batch_v2_listener_;
  HandOver<AdsbTargetReport> adsb_listener_;
  // Declared after the listeners: the bus (and its readers) goes first.
  std::unique_ptr<bus::Bus> bus_;
  eprosima::fastdds::dds::DataWriter* bias_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* bias_v2_writer_ = nullptr;       // null: not granted
  eprosima::fastdds::dds::DataWriter* channel_bias_writer_ = nullptr;  // null: not granted
  // Radars whose radbias/v2/sites sample said separate_channels.
  std::set<std::uint16_t> separate_on_dds_;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;

  std::optional<wire::MeasurementEpoch> epoch_;  // by the first plot within max_future_s
  std::map<std::uint16_t, Feed> feeds_;
  // Per sensor: radar id | channel << 16.
  std::map<std::uint32_t, BiasStatus> logged_status_;
  std::map<std::uint16_t, bool> site_conflict_logged_;
  // Warnings of rejected plots and refused sites, per (radar, reason).
  LogRateLimiter rejection_log_;
  // Rejected solves already logged, per SolveRejection.
  std::array<std::int64_t, kSolveRejectionCount> logged_solves_rejected_{};
  void log_rejected_solves();
  // Gives up the sites of radars whose plots have waited pending_site_s.
  void check_pending_sites(std::chrono::steady_clock::time_point now);
  std::map<std::uint16_t, std::chrono::steady_clock::time_point> waiting_since_;
  static OnlineEstimatorOptions without_pending_sites_unless_learnt(const ServiceConfig& config);
  std::uint64_t sites_rejected_ = 0;
  int published_sequence_ = -1;
  int published_solves_ = 0;
  std::int64_t last_estimate_wall_ns_ = 0;
  std::chrono::steady_clock::time_point last_plot_wall_;
  std::chrono::steady_clock::time_point last_status_wall_;
  // With ownership_strength: whether the estimate is VALID enough for the
  // configured strength, and the bias writers' strength now.
  std::optional<OwnershipGate> ownership_gate_;
  std::uint32_t ownership_strength_ = 0;
  // With ownership_strength: the estimates are written again this often
  // (wall clock) while unchanged; 0 otherwise.
  double republish_period_s_ = 0.0;
  std::chrono::steady_clock::time_point last_estimate_write_wall_;

  std::atomic<bool> stopping_{false};
  std::thread thread_;

  // Which radars each writer of radbias/plots has sent, and when (wall
  // clock) each radar's last plot arrived.
  std::map<eprosima::fastrtps::rtps::GUID_t, std::set<std::uint16_t>> writer_radars_;
  std::map<std::uint16_t, std::chrono::steady_clock::time_point> radar_last_wall_;
  std::set<std::uint16_t> radars_marked_silent_;
  std::chrono::steady_clock::time_point last_snapshot_wall_;
  // What the last snapshot held (plots counted, estimate sequence, radars):
  // an unchanged state is not written again. Empty: nothing written yet.
  std::optional<std::tuple<std::int64_t, int, std::size_t>> snapshot_mark_;
  // The snapshot writer thread and the one state waiting for it (a newer
  // state replaces one not yet written).
  std::mutex snapshot_mutex_;
  std::condition_variable snapshot_ready_;
  std::optional<io::ServiceSnapshot> pending_snapshot_;
  bool snapshots_done_ = false;
  // The last write failure logged (the snapshot thread's own; empty: none).
  std::string failed_snapshot_;
  std::thread snapshot_thread_;
  // With ownership_strength: the thread that asserts the bias writers'
  // liveliness every liveliness_period_s_ (0: none).
  void assert_liveliness();
  double liveliness_period_s_ = 0.0;
  std::mutex liveliness_mutex_;
  std::condition_variable liveliness_stop_;
  bool liveliness_done_ = false;
  std::thread liveliness_thread_;
  // http: /metrics and /healthz (null: not configured), and what only the
  // metrics say.
  std::unique_ptr<MetricsEndpoint> metrics_;
  std::optional<double> last_solve_s_;
  std::optional<std::chrono::steady_clock::time_point> last_snapshot_taken_;
};

}  // namespace radbias::service
