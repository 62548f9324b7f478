// radbias-echo: subscribes to radbias/biases (or, with --v2, to
// radbias/v2/biases, which adds the time offsets; with --channels, to
// radbias/v2/channel_biases, the PSR and SSR channels of radars whose
// channels are separate) and radbias/status and prints them as they change —
// what a user starts to see what the service says.

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <type_traits>
#include <variant>

#include "../common/bus_options.h"
#include "../common/command_line.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/wire.h"
#include "radbias/io/json_number.h"
#include "radbias/io/wall_clock.h"
#include "radbias/plausibility.h"

namespace {

namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using Value = std::variant<radbias::BiasEstimate, radbias::v2::BiasEstimate,
                           radbias::v2::ChannelBiasEstimate, radbias::EstimatorStatus>;
using eprosima::fastrtps::rtps::GuidPrefix_t;

// A sample as it arrived: from which participant, when (wall clock, ns).
struct Sample {
  Value value;
  GuidPrefix_t writer;
  std::int64_t received_ns = 0;
};

using radbias::io::wall_now_ns;

std::atomic<bool> g_interrupted{false};
void on_signal(int) { g_interrupted = true; }

struct EchoArgs {
  radbias::bus::BusOptions bus;  // domain, QoS file, participant profile
  bool json = false;
  bool biases_only = false;
  bool v2 = false;         // radbias/v2/biases instead of radbias/biases
  bool channels = false;   // radbias/v2/channel_biases instead of radbias/biases
  bool exclusive = false;  // the exclusive reader profile: a hot-standby pair's estimates
  double exit_after_s = 0.0;
};

// DDS listener threads only queue; the main thread prints.
class Inbox {
 public:
  void push(Sample sample) {
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      samples_.push_back(std::move(sample));
    }
    ready_.notify_one();
  }
  std::deque<Sample> pop_all(std::chrono::milliseconds wait) {
    std::unique_lock<std::mutex> lock(mutex_);
    ready_.wait_for(lock, wait, [this] { return !samples_.empty(); });
    std::deque<Sample> out;
    out.swap(samples_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Sample> samples_;
};

template <typename T>
class HandOver : public dds::DataReaderListener {
 public:
  explicit HandOver(Inbox* inbox) : inbox_(inbox) {}
  void on_data_available(dds::DataReader* reader) override {
    T sample;
    dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) {
        inbox_->push({sample, info.sample_identity.writer_guid().guidPrefix, wall_now_ns()});
      }
    }
  }

 private:
  Inbox* inbox_;
};

// UTC, ISO 8601 with milliseconds; "-" for 0 (no time).
std::string utc_text(std::int64_t time_ns) {
  if (time_ns == 0) return "-";
  const std::int64_t seconds =
      time_ns >= 0 ? time_ns / 1'000'000'000 : -((-time_ns + 999'999'999) / 1'000'000'000);
  const int millis = static_cast<int>((time_ns - seconds * 1'000'000'000) / 1'000'000);
  const auto t = static_cast<std::time_t>(seconds);
  std::tm utc{};
  gmtime_r(&t, &utc);
  char text[64];
  std::snprintf(text, sizeof(text), "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900,
                utc.tm_mon + 1, utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, millis);
  return text;
}

using radbias::io::number_or_null;

// Either version of the estimate; the v2 one prints its time offset too.
// `source`: the estimator_id of the service that wrote it (from its
// radbias/status), empty while unknown.
// A channel's estimate (radbias/v2/channel_biases) has the v2 fields and
// its channel ("ssr", "psr").
template <typename Estimate>
constexpr bool kIsChannel = std::is_same_v<Estimate, radbias::v2::ChannelBiasEstimate>;

template <typename Estimate>
std::string channel_name(const Estimate& e) {
  if constexpr (kIsChannel<Estimate>) {
    const auto channel = radbias::wire::channel_from_wire(e.channel());
    return channel ? radbias::to_string(*channel) : "channel " + std::to_string(e.channel());
  }
  return "";
}

template <typename Estimate>
void print_bias(const Estimate& e, const std::string& source, std::int64_t received_ns, bool json) {
  constexpr bool kChannel = kIsChannel<Estimate>;
  constexpr bool kV2 = std::is_same_v<Estimate, radbias::v2::BiasEstimate> || kChannel;
  if (json) {
    nlohmann::json line = {
        {"topic", kChannel ? "radbias/v2/channel_biases"
                  : kV2    ? "radbias/v2/biases"
                           : "radbias/biases"},
        {"radar_id", e.radar_id()},
        {"status", radbias::wire::status_name(e.status())},
        {"time_ns", e.time_ns()},
        {"range_offset_m", number_or_null(e.range_offset_m())},
        {"range_gain", number_or_null(e.range_gain())},
        {"azimuth_offset_rad", number_or_null(e.azimuth_offset_rad())},
        {"elevation_offset_rad", number_or_null(e.elevation_offset_rad())},
        {"std_range_offset_m", number_or_null(e.std_range_offset_m())},
        {"std_range_gain", number_or_null(e.std_range_gain())},
        {"std_azimuth_offset_rad", number_or_null(e.std_azimuth_offset_rad())},
        {"std_elevation_offset_rad", number_or_null(e.std_elevation_offset_rad())},
        {"observability", number_or_null(e.observability())},
        {"observations_used", e.observations_used()},
        {"observations_pruned", e.observations_pruned()},
        {"source", source.empty() ? nlohmann::json(nullptr) : nlohmann::json(source)},
        {"received_ns", received_ns},
    };
    if constexpr (kChannel) line["channel"] = channel_name(e);
    if constexpr (kV2) {
      line["time_offset_s"] = number_or_null(e.time_offset_s());
      line["std_time_offset_s"] = number_or_null(e.std_time_offset_s());
      line["time_reference"] = e.time_reference().to_string();
    }
    std::printf("%s\n", line.dump().c_str());
  } else {
    std::string clock;
    if constexpr (kV2) {
      if (e.time_reference().size() > 0) {
        char text[96];
        std::snprintf(text, sizeof(text), "  dt %7.1f +- %5.1f ms (%s)", 1e3 * e.time_offset_s(),
                      1e3 * e.std_time_offset_s(), e.time_reference().c_str());
        clock = text;
      }
    }
    const std::string channel = kChannel ? " " + channel_name(e) : "";
    std::printf(
        "radar %-5u%s %-12s drb %8.1f +- %6.1f m  drg %7.4f +- %6.4f %%  da %7.3f +- %6.3f "
        "mrad%s  Deg %.2e  obs %u  newest %s%s\n",
        static_cast<unsigned>(e.radar_id()), channel.c_str(),
        radbias::wire::status_name(e.status()).c_str(), e.range_offset_m(), e.std_range_offset_m(),
        100.0 * e.range_gain(), 100.0 * e.std_range_gain(), 1e3 * e.azimuth_offset_rad(),
        1e3 * e.std_azimuth_offset_rad(), clock.c_str(), e.observability(), e.observations_used(),
        utc_text(e.time_ns()).c_str(), source.empty() ? "" : ("  from " + source).c_str());
  }
  std::fflush(stdout);
}

// A radar's last estimate printed, and whose it was.
template <typename Estimate>
struct Printed {
  Estimate estimate;
  std::string source;
};

// Prints an estimate unless it repeats the radar's last one from the same
// source: a hot-standby pair's takeover is printed even when the standby's
// numbers are the primary's.
// Keyed by radar id (and channel: radar id | channel << 16).
template <typename Estimate>
void print_if_changed(const Estimate& e, const std::string& source, std::int64_t received_ns,
                      bool json, std::map<std::uint32_t, Printed<Estimate>>* last) {
  std::uint32_t key = e.radar_id();
  if constexpr (kIsChannel<Estimate>) key |= static_cast<std::uint32_t>(e.channel()) << 16;
  auto [it, inserted] = last->try_emplace(key, Printed<Estimate>{e, source});
  if (inserted || !(it->second.estimate == e) || it->second.source != source) {
    print_bias(e, source, received_ns, json);
  }
  it->second = {e, source};
}

void print_status(const radbias::EstimatorStatus& s, std::int64_t received_ns, bool json) {
  if (json) {
    nlohmann::json rejections = nlohmann::json::object();
    for (const radbias::RejectionCount& r : s.rejections())
      rejections[r.reason().to_string()] = r.count();
    nlohmann::json radars = nlohmann::json::array();
    for (const radbias::RadarFeed& f : s.radars()) {
      nlohmann::json radar_rejections = nlohmann::json::object();
      for (const radbias::RejectionCount& r : f.rejections()) {
        radar_rejections[r.reason().to_string()] = r.count();
      }
      radars.push_back({{"radar_id", f.radar_id()},
                        {"rejections", radar_rejections},
                        {"plots_received", f.plots_received()},
                        {"sequence_gaps", f.sequence_gaps()},
                        {"plots_missing", f.plots_missing()},
                        {"sequence_repeats", f.sequence_repeats()},
                        {"last_plot_time_ns", f.last_plot_time_ns()}});
    }
    nlohmann::json line = {{"topic", "radbias/status"},
                           {"estimator_id", s.estimator_id().to_string()},
                           {"time_ns", s.time_ns()},
                           {"epoch_ns", s.epoch_ns()},
                           {"plots_received", s.plots_received()},
                           {"plots_rejected", s.plots_rejected()},
                           {"rejections", rejections},
                           {"radars", radars},
                           {"observations_formed", s.observations_formed()},
                           {"observations_held", s.observations_held()},
                           {"estimates_computed", s.estimates_computed()},
                           {"last_estimate_time_ns", s.last_estimate_time_ns()},
                           {"last_estimate_wall_ns", s.last_estimate_wall_ns()},
                           {"observability", s.observability()},
                           {"deg_kind", s.deg_kind().to_string()},
                           {"feed_silent", s.feed_silent()},
                           {"message", s.message().to_string()},
                           {"sites_rejected", s.sites_rejected()},
                           {"received_ns", received_ns}};
    std::printf("%s\n", line.dump().c_str());
  } else {
    // Plots rejected by reason; rejected solves apart (they are no plots).
    std::string rejected;
    std::string solves;
    for (const radbias::RejectionCount& r : s.rejections()) {
      if (r.count() == 0) continue;
      const std::string reason = r.reason().to_string();
      if (radbias::is_solve_rejection(reason)) {
        solves += (solves.empty() ? "; solves rejected: " : ", ") +
                  reason.substr(radbias::kSolveRejectionPrefix.size()) + " " +
                  std::to_string(r.count());
        continue;
      }
      rejected += (rejected.empty() ? " (" : ", ") + reason + " " + std::to_string(r.count());
    }
    if (!rejected.empty()) rejected += ")";
    std::uint64_t missing = 0;
    for (const radbias::RadarFeed& f : s.radars()) missing += f.plots_missing();
    std::printf(
        "status %s: plots %llu, rejected %llu%s, missing %llu; observations %llu (held %u); "
        "estimates %u%s; Deg(%s) %.2e%s%s%s\n",
        s.estimator_id().c_str(), static_cast<unsigned long long>(s.plots_received()),
        static_cast<unsigned long long>(s.plots_rejected()), rejected.c_str(),
        static_cast<unsigned long long>(missing),
        static_cast<unsigned long long>(s.observations_formed()), s.observations_held(),
        s.estimates_computed(), solves.c_str(), s.deg_kind().c_str(), s.observability(),
        s.feed_silent() ? "; feed silent" : "", s.message().size() > 0 ? "; " : "",
        s.message().c_str());
  }
  std::fflush(stdout);
}

// Two statuses that differ only in when they were sent say the same thing.
bool same_status(radbias::EstimatorStatus a, const radbias::EstimatorStatus& b) {
  a.time_ns(b.time_ns());
  return a == b;
}

int run(const EchoArgs& args) {
  radbias::bus::BusOptions options = args.bus;
  options.participant_name = "radbias-echo";
  Inbox inbox;
  HandOver<radbias::BiasEstimate> bias_listener(&inbox);
  HandOver<radbias::v2::BiasEstimate> bias_v2_listener(&inbox);
  HandOver<radbias::v2::ChannelBiasEstimate> channel_listener(&inbox);
  HandOver<radbias::EstimatorStatus> status_listener(&inbox);
  {
    auto bus = radbias::bus::Bus::join(options);
    if (!bus) {
      std::cerr << "radbias-echo: " << bus.error() << "\n";
      return 1;
    }
    const radbias::bus::Topic topic = args.channels ? radbias::bus::Topic::kChannelBiases
                                      : args.v2     ? radbias::bus::Topic::kBiasesV2
                                                    : radbias::bus::Topic::kBiases;
    dds::DataReaderListener* listener =
        args.channels ? static_cast<dds::DataReaderListener*>(&channel_listener)
        : args.v2     ? static_cast<dds::DataReaderListener*>(&bias_v2_listener)
                      : &bias_listener;
    auto biases = args.exclusive ? (*bus)->create_exclusive_reader(topic, listener)
                                 : (*bus)->create_reader(topic, listener);
    if (!biases) {
      std::cerr << "radbias-echo: " << biases.error() << "\n";
      return 1;
    }
    if (!args.biases_only) {
      auto status = (*bus)->create_reader(radbias::bus::Topic::kStatus, &status_listener);
      if (!status) {
        std::cerr << "radbias-echo: " << status.error() << "\n";
        return 1;
      }
    }
    std::cerr << "radbias-echo: listening on DDS domain " << args.bus.domain_id << " ("
              << radbias::bus::topic_name(topic) << (args.biases_only ? "" : ", radbias/status")
              << ")\n";

    std::map<std::uint32_t, Printed<radbias::BiasEstimate>> last_bias;
    std::map<std::uint32_t, Printed<radbias::v2::BiasEstimate>> last_bias_v2;
    std::map<std::uint32_t, Printed<radbias::v2::ChannelBiasEstimate>> last_channel;
    std::map<std::string, radbias::EstimatorStatus> last_status;
    // Which service each participant is: its radbias/status names it.
    std::map<GuidPrefix_t, std::string> estimator_of;
    const auto source_of = [&estimator_of](const GuidPrefix_t& writer) {
      const auto it = estimator_of.find(writer);
      return it == estimator_of.end() ? std::string() : it->second;
    };
    const Clock::time_point start = Clock::now();
    while (!g_interrupted) {
      if (args.exit_after_s > 0.0 &&
          std::chrono::duration<double>(Clock::now() - start).count() >= args.exit_after_s) {
        break;
      }
      for (const Sample& sample : inbox.pop_all(std::chrono::milliseconds(100))) {
        if (const auto* bias = std::get_if<radbias::BiasEstimate>(&sample.value)) {
          print_if_changed(*bias, source_of(sample.writer), sample.received_ns, args.json,
                           &last_bias);
        } else if (const auto* bias_v2 = std::get_if<radbias::v2::BiasEstimate>(&sample.value)) {
          print_if_changed(*bias_v2, source_of(sample.writer), sample.received_ns, args.json,
                           &last_bias_v2);
        } else if (const auto* channel =
                       std::get_if<radbias::v2::ChannelBiasEstimate>(&sample.value)) {
          print_if_changed(*channel, source_of(sample.writer), sample.received_ns, args.json,
                           &last_channel);
        } else {
          const auto& status = std::get<radbias::EstimatorStatus>(sample.value);
          estimator_of[sample.writer] = status.estimator_id().to_string();
          auto [it, inserted] = last_status.try_emplace(status.estimator_id().to_string(), status);
          if (inserted || !same_status(it->second, status)) {
            print_status(status, sample.received_ns, args.json);
          }
          it->second = status;
        }
      }
    }
  }  // leaves the domain before the listeners go
  return 0;
}

int run(int argc, char** argv) {
  CLI::App app{"radbias-echo: prints the biases and the status radbias-service publishes"};
  EchoArgs args;
  radbias::tools::add_bus_options(app, &args.bus);
  app.add_flag("--json", args.json, "one JSON object per line (SI units; null = no information)");
  app.add_flag("--biases-only", args.biases_only, "do not subscribe to radbias/status");
  app.add_flag("--v2", args.v2,
               "radbias/v2/biases instead of radbias/biases: the estimates with the radars' time "
               "offsets");
  app.add_flag("--channels", args.channels,
               "radbias/v2/channel_biases instead of radbias/biases: the PSR and SSR channels of "
               "radars whose channels are separate, with their time offsets")
      ->excludes("--v2");
  app.add_flag("--exclusive", args.exclusive,
               "read the biases with EXCLUSIVE ownership: the estimates of a hot-standby pair "
               "(services with ownership_strength), which a shared reader does not match");
  app.add_option("--exit-after-s", args.exit_after_s, "exit after this many seconds (0: never)")
      ->check(CLI::NonNegativeNumber);
  radbias::tools::add_version_flag(app, "radbias-echo");
  if (const auto done = radbias::tools::parse_command_line(app, "radbias-echo", argc, argv)) {
    return *done;
  }
  struct sigaction action = {};
  action.sa_handler = on_signal;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return run(args);
}

}  // namespace

int main(int argc, char** argv) {
  return radbias::tools::guarded_main("radbias-echo", [&] { return run(argc, argv); });
}
