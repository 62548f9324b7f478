// radbias-service's DDS side and its thread (architecture.md): listeners
// hand sites and plots over to a queue; the service thread converts them,
// feeds the OnlineEstimator of core/, and publishes BiasEstimate per radar
// and EstimatorStatus.
#pragma once

#include <spdlog/logger.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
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
  struct Feed {
    std::uint64_t plots = 0;
    std::uint64_t gaps = 0;
    std::uint64_t missing = 0;
    std::uint64_t repeats = 0;
    std::optional<std::uint64_t> last_sequence;
    std::int64_t last_plot_time_ns = 0;
  };

  EstimatorService(const ServiceConfig& config, std::shared_ptr<spdlog::logger> log);
  void run();
  void handle_site(const RadarSite& site);
  void handle_plot(const RadarPlot& plot);
  void publish_estimate();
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
  HandOver<RadarSite> site_listener_;
  HandOver<RadarPlot> plot_listener_;
  // Declared after the listeners: the bus (and its readers) goes first.
  std::unique_ptr<bus::Bus> bus_;
  eprosima::fastdds::dds::DataWriter* bias_writer_ = nullptr;
  eprosima::fastdds::dds::DataWriter* status_writer_ = nullptr;

  std::optional<wire::MeasurementEpoch> epoch_;  // set by the first plot
  std::map<std::uint16_t, Feed> feeds_;
  std::map<std::uint16_t, BiasStatus> logged_status_;
  std::map<std::uint16_t, bool> site_conflict_logged_;
  int published_sequence_ = -1;
  int published_solves_ = 0;
  std::int64_t last_estimate_wall_ns_ = 0;
  std::chrono::steady_clock::time_point last_plot_wall_;
  std::chrono::steady_clock::time_point last_status_wall_;

  std::atomic<bool> stopping_{false};
  std::thread thread_;
};

}  // namespace radbias::service
