// Hot standby over real Fast DDS on loopback: two radbias-service processes
// with ownership_strength take the same plots; a subscriber with the
// exclusive reader profile receives the strongest live one's estimates only,
// and the other's once the first is killed; a primary that returns cold
// takes them back only once its own estimate is VALID. Each test has its
// own domain.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_typesPubSubTypes.h"
#include "radbias/idl/wire.h"
#include "service_test_support.h"
// Last: it includes cpp-httplib, whose system headers' macros would rename
// Eigen's code.
#include "standby_restart.h"

namespace radbias {
namespace {

namespace dds = eprosima::fastdds::dds;
using eprosima::fastrtps::rtps::GuidPrefix_t;
using namespace service_test;  // ScratchDir, Process, write_service_config, kQos, ...

const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";

// A bias estimate as received: when, from which participant.
struct Received {
  Clock::time_point at;
  GuidPrefix_t participant;
  BiasEstimate estimate;
  std::int64_t received_ns;  // UTC, as `at`
};

// Records radbias/biases and radbias/v2/biases through the exclusive reader
// profiles, and which participant each estimator's radbias/status comes
// from.
class StandbySubscriber {
 public:
  explicit StandbySubscriber(int domain_id) : biases_(this), biases_v2_(this), statuses_(this) {
    bus::BusOptions options = loopback_options(domain_id, "standby subscriber");
    auto joined = bus::Bus::join(options);
    if (!joined) {
      error_ = joined.error();
      return;
    }
    bus_ = std::move(joined.value());
    auto exclusive = bus_->create_exclusive_reader(bus::Topic::kBiases, &biases_);
    auto exclusive_v2 = bus_->create_exclusive_reader(bus::Topic::kBiasesV2, &biases_v2_);
    auto shared = bus_->create_reader(bus::Topic::kBiases);  // today's profile
    auto status = bus_->create_reader(bus::Topic::kStatus, &statuses_);
    if (!exclusive || !exclusive_v2 || !shared || !status) {
      error_ = "cannot create the readers";
      return;
    }
    shared_reader_ = *shared;
  }
  ~StandbySubscriber() { bus_.reset(); }

  const std::string& error() const { return error_; }
  dds::DataReader* shared_reader() const { return shared_reader_; }

  bool wait_until(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    return changed_.wait_for(lock, timeout, done);
  }
  // For wait_until's predicate (under the lock) or after a wait.
  const std::vector<Received>& received() const { return received_; }
  std::optional<GuidPrefix_t> participant_of(const std::string& estimator_id) const {
    const auto it = status_participant_.find(estimator_id);
    if (it == status_participant_.end()) return std::nullopt;
    return it->second;
  }
  std::optional<EstimatorStatus> status_of(const std::string& estimator_id) const {
    const auto it = statuses_seen_.find(estimator_id);
    if (it == statuses_seen_.end()) return std::nullopt;
    return it->second;
  }
  // Every estimate of radbias/biases (v2: radbias/v2/biases) so far, its
  // source the estimator_id of its participant's status (a restarted
  // service is a new participant with the same id). Locks.
  std::vector<service_test::SeenEstimate> seen(bool v2 = false) {
    const std::lock_guard<std::mutex> lock(mutex_);
    std::vector<service_test::SeenEstimate> out;
    const auto source = [this](const GuidPrefix_t& p) {
      const auto it = estimator_of_.find(p);
      return it == estimator_of_.end() ? std::string() : it->second;
    };
    const auto add = [&](const auto& r) {
      service_test::SeenEstimate e;
      e.received_ns = r.received_ns;
      e.source = source(r.participant);
      e.radar_id = r.estimate.radar_id();
      e.status = wire::status_name(r.estimate.status());
      e.time_ns = r.estimate.time_ns();
      e.observations_used = r.estimate.observations_used();
      e.std_range_offset_m = r.estimate.std_range_offset_m();
      out.push_back(e);
    };
    if (v2) {
      for (const auto& r : received_v2_) add(r);
    } else {
      for (const auto& r : received_) add(r);
    }
    return out;
  }

 private:
  template <typename T, typename Sink>
  class Listener : public dds::DataReaderListener {
   public:
    explicit Listener(StandbySubscriber* owner) : owner_(owner) {}
    void on_data_available(dds::DataReader* reader) override {
      T sample;
      dds::SampleInfo info;
      while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
        if (!info.valid_data) continue;
        {
          const std::lock_guard<std::mutex> lock(owner_->mutex_);
          Sink()(owner_, sample, info.sample_identity.writer_guid().guidPrefix);
        }
        owner_->changed_.notify_all();
      }
    }

   private:
    StandbySubscriber* owner_;
  };
  struct KeepBias {
    void operator()(StandbySubscriber* s, const BiasEstimate& e, const GuidPrefix_t& p) const {
      s->received_.push_back({Clock::now(), p, e, service_test::wall_now_ns()});
    }
  };
  struct KeepBiasV2 {
    void operator()(StandbySubscriber* s, const v2::BiasEstimate& e, const GuidPrefix_t& p) const {
      s->received_v2_.push_back({p, e, service_test::wall_now_ns()});
    }
  };
  struct KeepStatus {
    void operator()(StandbySubscriber* s, const EstimatorStatus& e, const GuidPrefix_t& p) const {
      s->status_participant_[e.estimator_id().to_string()] = p;
      s->statuses_seen_[e.estimator_id().to_string()] = e;
      s->estimator_of_[p] = e.estimator_id().to_string();
    }
  };
  struct ReceivedV2 {
    GuidPrefix_t participant;
    v2::BiasEstimate estimate;
    std::int64_t received_ns;  // UTC
  };

  Listener<BiasEstimate, KeepBias> biases_;
  Listener<v2::BiasEstimate, KeepBiasV2> biases_v2_;
  Listener<EstimatorStatus, KeepStatus> statuses_;
  std::unique_ptr<bus::Bus> bus_;
  dds::DataReader* shared_reader_ = nullptr;
  std::string error_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::vector<Received> received_;
  std::vector<ReceivedV2> received_v2_;
  std::map<std::string, GuidPrefix_t> status_participant_;
  std::map<GuidPrefix_t, std::string> estimator_of_;  // every participant's
  std::map<std::string, EstimatorStatus> statuses_seen_;
};

// A service with its configuration and log in `dir` (one each).
std::unique_ptr<Process> start_service(const ScratchDir& dir, const std::string& id, int domain,
                                       int strength) {
  return service_test::start_service(
      dir, {.estimator_id = id,
            .domain_id = domain,
            .feed_silence_s = 3.0,
            .extra_yaml = "ownership_strength: " + std::to_string(strength) + "\n"});
}

// Both radars' last estimate from `participant` is STALE with a solution.
bool final_from(const std::vector<Received>& received, const GuidPrefix_t& participant) {
  std::map<std::uint16_t, const BiasEstimate*> last;
  for (const Received& r : received) {
    if (r.participant == participant) last[r.estimate.radar_id()] = &r.estimate;
  }
  if (last.size() != 2) return false;
  for (const auto& [radar, e] : last) {
    if (e->status() != STALE || e->observations_used() == 0) return false;
  }
  return true;
}

TEST(HotStandby, TheStandbysCorrectionsFollowThePrimarysDeathWithinTwoLeases) {
  constexpr int kDomain = 49;
  ScratchDir dir, primary_dir, standby_dir;
  StandbySubscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  auto primary = start_service(primary_dir, "primary", kDomain, 20);
  auto standby = start_service(standby_dir, "standby", kDomain, 10);
  ASSERT_TRUE(primary->started() && standby->started());
  ASSERT_TRUE(subscriber.wait_until(
      [&] { return subscriber.participant_of("primary") && subscriber.participant_of("standby"); },
      20s))
      << primary->describe() << standby->describe();
  // radbias-echo --exclusive is such a subscriber too.
  Process echo("radbias-echo",
               {RADBIAS_ECHO, "--domain", std::to_string(kDomain), "--qos", kQos,
                "--participant-profile", kLoopback, "--exclusive", "--json", "--biases-only"},
               dir.file("echo.log"));
  const GuidPrefix_t primary_participant = *subscriber.participant_of("primary");
  const GuidPrefix_t standby_participant = *subscriber.participant_of("standby");

  // The same plots to both: the replay waits for both services' readers.
  Process replay("radbias-replay",
                 {RADBIAS_REPLAY, "--domain", std::to_string(kDomain), "--qos", kQos,
                  "--participant-profile", kLoopback, "--scenario", kScenario, "--seed", "3",
                  "--rate", "300", "--wait-readers", "2", "--linger-s", "0.5"},
                 dir.file("replay.log"));
  ASSERT_EQ(replay.wait_exit(40s), 0) << replay.describe();
  ASSERT_TRUE(subscriber.wait_until(
      [&] { return final_from(subscriber.received(), primary_participant); }, 30s))
      << primary->describe();
  // Both have taken every plot.
  ASSERT_TRUE(subscriber.wait_until(
      [&] {
        const auto p = subscriber.status_of("primary");
        const auto s = subscriber.status_of("standby");
        return p && s && p->feed_silent() && s->feed_silent() && p->plots_received() > 3000 &&
               p->plots_received() == s->plots_received();
      },
      10s))
      << primary->describe() << standby->describe();

  // Two sources never interleave once the primary is VALID. Both started
  // cold and write at strength 0 until VALID (ownership_gate.h): before,
  // either one's estimates may arrive (the same numbers from the same
  // plots; a reader takes the lower GUID's), and the standby's first VALID
  // ones when it is VALID a moment before the primary. From the primary's
  // first VALID estimate on, every one is the primary's, give or take one
  // write again (half a lease) while the readers learn its new strength.
  // And today's shared-ownership reader does not match an exclusive writer.
  std::vector<Received> before;
  subscriber.wait_until(
      [&] {
        before = subscriber.received();
        return true;
      },
      0ms);
  ASSERT_FALSE(before.empty());
  std::map<std::uint16_t, Clock::time_point> primary_valid;
  int from_primary = 0;
  for (const Received& r : before) {
    if (r.participant != primary_participant) continue;
    ++from_primary;
    if (r.estimate.status() == VALID) primary_valid.try_emplace(r.estimate.radar_id(), r.at);
  }
  EXPECT_EQ(primary_valid.size(), 2u);
  EXPECT_GT(from_primary, 20);
  for (const Received& r : before) {
    if (r.participant == primary_participant) continue;
    const std::uint16_t radar = r.estimate.radar_id();
    SCOPED_TRACE("radar " + std::to_string(radar) + ", the standby's " +
                 wire::status_name(r.estimate.status()));
    EXPECT_TRUE(r.estimate.observations_used() == 0 || r.estimate.status() == VALID);
    const auto valid = primary_valid.find(radar);
    if (valid != primary_valid.end()) {
      EXPECT_LT(r.at, valid->second + 1s) << "the standby's estimate after the primary's";
    }
  }
  EXPECT_EQ(bus::matched_writers(subscriber.shared_reader()), 0);
  const BiasEstimate primary_last = before.back().estimate;

  // The primary dies; the standby's corrections follow.
  const Clock::time_point killed = Clock::now();
  ASSERT_TRUE(primary->kill_now(5s));
  std::optional<Received> first_standby;
  ASSERT_TRUE(subscriber.wait_until(
      [&] {
        for (const Received& r : subscriber.received()) {
          if (r.participant == standby_participant && r.at >= killed) {
            first_standby = r;
            return true;
          }
        }
        return false;
      },
      10s))
      << standby->describe();
  const double takeover_s = std::chrono::duration<double>(first_standby->at - killed).count();
  std::printf("takeover after the primary was killed: %.2f s\n", takeover_s);
  // A lease (1 s) to notice, half a lease until the standby writes again.
  EXPECT_LT(takeover_s, 3.0);  // measured: see service/README.md, "Hot standby"
  EXPECT_GT(takeover_s, 0.5);  // the standby waited for the primary's lease to end
  // The same plots, the same estimate: no jump at the takeover.
  const auto standby_estimate = [&] {
    std::optional<BiasEstimate> found;
    for (const Received& r : subscriber.received()) {
      if (r.participant == standby_participant && r.at >= killed &&
          r.estimate.radar_id() == primary_last.radar_id()) {
        found = r.estimate;
      }
    }
    return found;
  };
  ASSERT_TRUE(subscriber.wait_until([&] { return standby_estimate().has_value(); }, 5s));
  const BiasEstimate taken_over = *standby_estimate();
  EXPECT_EQ(taken_over.status(), primary_last.status());
  EXPECT_NEAR(taken_over.range_offset_m(), primary_last.range_offset_m(),
              1e-6 * primary_last.std_range_offset_m());
  EXPECT_NEAR(taken_over.azimuth_offset_rad(), primary_last.azimuth_offset_rad(),
              1e-6 * primary_last.std_azimuth_offset_rad());
  EXPECT_EQ(taken_over.observations_used(), primary_last.observations_used());
  EXPECT_EQ(echo.terminate(5s), 0) << echo.describe();
  EXPECT_NE(echo.output().find("\"status\":\"STALE\""), std::string::npos) << echo.describe();
  EXPECT_EQ(standby->terminate(10s), 0) << standby->describe();
  EXPECT_NE(standby->output().find("hot standby: radbias/biases and radbias/v2/biases"),
            std::string::npos)
      << standby->describe();
}

// The primary dies while both are VALID and comes back cold (no snapshot):
// the standby's corrections follow its death, and the primary's return
// to the subscriber only once its own estimate is VALID again, none of
// them CONVERGING or older than the standby's; on radbias/biases and
// radbias/v2/biases alike.
TEST(HotStandby, AColdPrimaryTakesTheCorrectionsBackOnlyOnceItsEstimateIsValid) {
  constexpr int kDomain = 67;
  StandbySubscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  ColdReturn measured;
  run_cold_return(
      kDomain, [&] { return subscriber.seen(); }, &measured);
  if (HasFatalFailure()) return;
  std::printf("radbias/biases: %d estimates checked from the restart to the feed's end\n",
              measured.estimates_checked);
  EXPECT_GT(measured.estimates_checked, 20);
  // The standby after the kill: a lease, then its next write.
  EXPECT_LT(measured.standby_after_kill_s, 3.0);
  // Cold, the primary needs about 240 s of traffic (8 s here) to be VALID.
  EXPECT_GT(measured.primary_after_restart_s, 4.0);
  // radbias/v2/biases went the same way: its writer changed strength too.
  std::printf("radbias/v2/biases:\n");
  const int checked_v2 = expect_nothing_worse_from_the_returning_primary(
      subscriber.seen(/*v2=*/true), measured.restart_ns, measured.zero_ns, measured.end_ns);
  EXPECT_GT(checked_v2, 20);
}

}  // namespace
}  // namespace radbias
