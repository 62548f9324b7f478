// Several hosts on one machine: the gateway, a hot-standby pair of services,
// a subscriber and a Fast DDS discovery server each in a network namespace of
// its own, joined by veth pairs to a bridge (the switch) on a network
// without multicast, discovering each other through the discovery server. The test makes and
// removes the namespaces; their addresses (10.77.0.0/24) exist inside them only. A primary's link
// is cut (`ip link set ... down` on its switch port) and healed, then the primary is killed: the
// subscriber's corrections come from the standby within the liveliness lease each time, from the
// primary again after the heal, and the standby, which stayed connected, loses no plot. Needs root
// (network namespaces); skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../command_runner.h"
#include "service_test_support.h"
#include "subscriber_lines.h"

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, write_service_config, kQos, ...
using radbias::testing::CommandResult;
using radbias::testing::run_command;

constexpr int kDomain = 57;
const std::string kScenario = kSource + "/scenarios/three-radar-2d.yaml";
constexpr std::uint16_t kRadars[] = {1, 2, 3};
const std::string kPrimary = "radbias-primary";
const std::string kStandby = "radbias-standby";

double seconds(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

// `ip`, wherever this system keeps it.
std::string ip_program() {
  for (const char* path : {"/usr/sbin/ip", "/sbin/ip", "/usr/bin/ip", "/bin/ip"}) {
    if (::access(path, X_OK) == 0) return path;
  }
  return "ip";
}

// The hosts: one namespace each, eth0 10.77.0.<n>/24 without multicast, its
// peer p-<host> a port of the bridge br0 in the switch's namespace. Names carry this
// process's id, so that two runs never share one; a run that died leaves its
// namespaces behind, and the next removes them.
class Network {
 public:
  explicit Network(const std::vector<std::string>& hosts)
      : prefix_("rbh" + std::to_string(::getpid()) + "-"), switch_(prefix_ + "sw") {
    remove_leftovers();
    made_.push_back(switch_);
    if (!run("netns add " + switch_) || !run("-n " + switch_ + " link add br0 type bridge") ||
        !run("-n " + switch_ + " link set br0 up")) {
      return;
    }
    for (std::size_t i = 0; i < hosts.size(); ++i) {
      const std::string ns = prefix_ + hosts[i];
      const std::string address = "10.77.0." + std::to_string(i + 1);
      made_.push_back(ns);
      if (!run("netns add " + ns) ||
          !run("link add eth0 netns " + ns + " type veth peer name p-" + hosts[i] + " netns " +
               switch_) ||
          !run("-n " + switch_ + " link set p-" + hosts[i] + " master br0 up") ||
          !run("-n " + ns + " addr add " + address + "/24 dev eth0") ||
          // A network without multicast, as many WANs are: discovery has
          // the server or nothing.
          !run("-n " + ns + " link set eth0 multicast off") ||
          !run("-n " + ns + " link set eth0 up") || !run("-n " + ns + " link set lo up")) {
        return;
      }
      addresses_[hosts[i]] = address;
    }
  }
  ~Network() {
    for (const std::string& ns : made_) run_command(ip_program() + " netns del " + ns);
  }
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  const std::string& error() const { return error_; }
  std::string address(const std::string& host) const { return addresses_.at(host); }

  // args run on `host`: the program sees only that host's network.
  std::vector<std::string> on(const std::string& host, std::vector<std::string> args) const {
    std::vector<std::string> full = {ip_program(), "netns", "exec", prefix_ + host};
    full.insert(full.end(), args.begin(), args.end());
    return full;
  }
  // The host's cable, pulled out of the switch and put back.
  bool cut(const std::string& host) {
    return run("-n " + switch_ + " link set p-" + host + " down");
  }
  bool heal(const std::string& host) {
    return run("-n " + switch_ + " link set p-" + host + " up");
  }

 private:
  bool run(const std::string& arguments) {
    const CommandResult r = run_command(ip_program() + " " + arguments);
    if (r.status == 0) return true;
    if (error_.empty()) error_ = "ip " + arguments + ": " + r.out;
    return false;
  }
  // Namespaces of runs whose process is gone.
  void remove_leftovers() {
    std::istringstream list(run_command(ip_program() + " netns list").out);
    for (std::string line; std::getline(list, line);) {
      const std::string name = line.substr(0, line.find(' '));
      if (name.rfind("rbh", 0) != 0) continue;
      const std::string pid = name.substr(3, name.find('-') - 3);
      if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
      if (::kill(std::stoi(pid), 0) != 0) run_command(ip_program() + " netns del " + name);
    }
  }

  std::string prefix_;
  std::string switch_;
  std::vector<std::string> made_;
  std::map<std::string, std::string> addresses_;
  std::string error_;
};

// When every radar's corrections came from `source` after `since_ns` (with
// `status`, if given): the latest of the radars' first such arrivals, or
// nothing yet.
std::optional<std::int64_t> all_from(const std::vector<nlohmann::json>& lines,
                                     const std::string& source, std::int64_t since_ns,
                                     const std::string& status = "") {
  std::map<std::uint16_t, std::int64_t> first;
  for (const nlohmann::json& line : lines) {
    if (!is_bias(line) || source_of(line) != source) continue;
    if (!status.empty() && line.value("status", "") != status) continue;
    const std::int64_t at = line["received_ns"].get<std::int64_t>();
    if (at >= since_ns) first.try_emplace(line["radar_id"].get<std::uint16_t>(), at);
  }
  if (first.size() != std::size(kRadars)) return std::nullopt;
  std::int64_t latest = 0;
  for (const auto& [radar, at] : first) latest = std::max(latest, at);
  return latest;
}

// Corrections from `source` that arrived in [from_ns, to_ns).
int count_from(const std::vector<nlohmann::json>& lines, const std::string& source,
               std::int64_t from_ns, std::int64_t to_ns) {
  int n = 0;
  for (const nlohmann::json& line : lines) {
    if (!is_bias(line) || source_of(line) != source) continue;
    const std::int64_t at = line["received_ns"].get<std::int64_t>();
    if (at >= from_ns && at < to_ns) ++n;
  }
  return n;
}

// What the subscriber saw across a takeover at `at_ns`: per radar the
// last correction from `before` and the first from `after` (radbias-echo
// prints a correction when it changes or its source does), and how far
// apart their range offsets are in the earlier one's sigmas.
void print_handover(const std::vector<nlohmann::json>& lines, const std::string& before,
                    const std::string& after, std::int64_t at_ns, double* worst_sigmas) {
  *worst_sigmas = 0.0;
  for (const std::uint16_t radar : kRadars) {
    const nlohmann::json* last = nullptr;
    const nlohmann::json* first = nullptr;
    for (const nlohmann::json& line : lines) {
      if (!is_bias(line) || line["radar_id"].get<std::uint16_t>() != radar) continue;
      const std::int64_t at = line["received_ns"].get<std::int64_t>();
      if (at < at_ns && source_of(line) == before) last = &line;
      if (at >= at_ns && source_of(line) == after && first == nullptr) first = &line;
    }
    if (last == nullptr || first == nullptr) continue;
    const double sigma = (*last)["std_range_offset_m"].is_number()
                             ? (*last)["std_range_offset_m"].get<double>()
                             : 0.0;
    const double drb_last = (*last)["range_offset_m"].get<double>();
    const double drb_first = (*first)["range_offset_m"].get<double>();
    std::printf("  radar %u: %s's last drb %.1f +- %.1f m (%s), then %s's %.1f m (%s)\n", radar,
                before.c_str(), drb_last, sigma, (*last)["status"].get<std::string>().c_str(),
                after.c_str(), drb_first, (*first)["status"].get<std::string>().c_str());
    if (sigma > 0.0)
      *worst_sigmas = std::max(*worst_sigmas, std::abs(drb_first - drb_last) / sigma);
  }
}

// The last status `estimator` published, as the subscriber printed it.
std::optional<nlohmann::json> last_status(const std::vector<nlohmann::json>& lines,
                                          const std::string& estimator) {
  std::optional<nlohmann::json> last;
  for (const nlohmann::json& line : lines) {
    if (line.value("topic", "") == "radbias/status" &&
        line.value("estimator_id", "") == estimator) {
      last = line;
    }
  }
  return last;
}

std::uint64_t missing_of(const nlohmann::json& status) {
  std::uint64_t missing = 0;
  for (const nlohmann::json& radar : status["radars"])
    missing += radar["plots_missing"].get<std::uint64_t>();
  return missing;
}

TEST(Hosts, AStandbyOnAnotherHostTakesOverWhenThePrimarysLinkIsCutAndHandsBackAfterTheHeal) {
  if (::geteuid() != 0) GTEST_SKIP() << "network namespaces need root";
  ScratchDir dir;
  // The 2D network's 900 s as ASTERIX, at 20 times real time: 45 s of feed,
  // long enough for a cut, a heal and the primary's return inside it.
  const CommandResult simulated =
      run_command(std::string(RADBIAS_CLI) + " simulate --scenario " + kScenario + " --out " +
                  dir.file("sim") + " --asterix " + dir.file("sim/plots.pcap"));
  ASSERT_EQ(simulated.status, 0) << simulated.out;
  std::size_t plots = 0;
  {
    std::istringstream csv(read_text(dir.file("sim/plots.csv")));
    for (std::string line; std::getline(csv, line);) ++plots;
    plots -= 1;  // the header
  }
  ASSERT_GT(plots, 3000u);

  Network network({"ds", "gw", "a", "b", "sub"});
  ASSERT_TRUE(network.error().empty()) << network.error();
  const std::string server = network.address("ds") + ":11811";

  // The discovery server: every participant below finds the others through
  // it alone (the profile's multicast discovery is replaced).
  Process discovery("discovery server",
                    network.on("ds", {"/usr/bin/fast-discovery-server", "-i", "0", "-l",
                                      network.address("ds"), "-p", "11811"}),
                    dir.file("discovery.log"));
  ASSERT_TRUE(discovery.started()) << discovery.describe();

  // The pair: the deployment's default participant profile (shared memory
  // and UDPv4), each a discovery client.
  const auto service_on = [&](const std::string& host, const std::string& id, int strength) {
    const std::filesystem::path sub = dir.file(id);
    std::filesystem::create_directories(sub);
    const std::string config = sub / "service.yaml";
    std::ofstream(config) << "estimator_id: " << id << "\n"
                          << "domain_id: " << kDomain << "\n"
                          << "qos_file: " << kQos << "\n"
                          << "log_level: debug\n"
                          << "discovery_servers: [" << server << "]\n"
                          << "ownership_strength: " << strength << "\n"
                          << "estimator:\n"
                          << "  deg_kind: scaled\n"
                          << "  min_deg: 1.0e-3\n"
                          << "  min_observations: 300\n"
                          << "  solve_period_s: 30\n"
                          << "feed_silence_s: 3\n"
                          << "status_period_s: 0.5\n";
    return std::make_unique<Process>(id, network.on(host, {RADBIAS_SERVICE, "--config", config}),
                                     (sub / "service.log").string());
  };
  auto primary = service_on("a", kPrimary, 20);
  auto standby = service_on("b", kStandby, 10);
  Process echo("radbias-echo",
               network.on("sub", {RADBIAS_ECHO, "--domain", std::to_string(kDomain), "--qos", kQos,
                                  "--discovery-server", server, "--exclusive", "--json"}),
               dir.file("echo.log"));
  // Beside it, a subscriber that discovers the usual way, by multicast: on
  // this network it finds nobody.
  Process multicast_echo("radbias-echo by multicast",
                         network.on("sub", {RADBIAS_ECHO, "--domain", std::to_string(kDomain),
                                            "--qos", kQos, "--exclusive", "--json"}),
                         dir.file("multicast-echo.log"));
  const auto everyone = [&] {
    return primary->describe() + standby->describe() + echo.describe() + discovery.describe();
  };

  Process gateway(
      "radbias-gateway",
      network.on("gw", {RADBIAS_GATEWAY, "--sites", dir.file("sim/sites.yaml"), "--domain",
                        std::to_string(kDomain), "--qos", kQos, "--discovery-server", server,
                        "--pcap", dir.file("sim/plots.pcap"), "--rate", "20", "--wait-readers", "2",
                        "--wait-timeout-s", "30", "--linger-s", "1"}),
      dir.file("gateway.log"));

  // The primary's corrections reach the subscriber on its own host, VALID.
  const auto first_primary = wait_for<std::int64_t>(
      echo, [](const Lines& l) { return all_from(l, kPrimary, 0); }, std::chrono::seconds(40));
  ASSERT_TRUE(first_primary.has_value()) << gateway.describe() << everyone();
  const auto valid = wait_for<std::int64_t>(
      echo, [](const Lines& l) { return all_from(l, kPrimary, 0, "VALID"); },
      std::chrono::seconds(40));
  ASSERT_TRUE(valid.has_value()) << everyone();
  ASSERT_TRUE(gateway.running()) << "the feed ended before the cut: " << gateway.describe();
  std::this_thread::sleep_for(std::chrono::seconds(1));

  // The cut. (Until both are VALID both write at strength 0 and either's
  // estimates may arrive, the standby's VALID ones too when it is VALID a
  // moment before the primary; once the primary is VALID and has written
  // again at its full strength, half a lease later, nothing of the
  // standby's reaches the subscriber while the primary is live.)
  ASSERT_TRUE(network.cut("a")) << network.error();
  const std::int64_t cut_ns = wall_now_ns();
  EXPECT_EQ(count_from(lines_of(echo.output()), kStandby, *valid + 1'000'000'000, cut_ns), 0)
      << "the standby's corrections while the primary is live";
  const auto taken = wait_for<std::int64_t>(
      echo, [cut_ns](const Lines& l) { return all_from(l, kStandby, cut_ns); },
      std::chrono::seconds(10));
  ASSERT_TRUE(taken.has_value()) << everyone();
  const double takeover_cut_s = seconds(*taken - cut_ns);
  std::printf("link cut: every radar's corrections from the standby %.3f s after the cut\n",
              takeover_cut_s);
  // Within two leases of 1 s: the last assertion before the cut, the lease,
  // the standby's next write (every half lease).
  EXPECT_LT(takeover_cut_s, 2.0);
  // The standby had the same plots: it carries on where the primary was.
  double apart_sigmas = 0.0;
  print_handover(lines_of(echo.output()), kPrimary, kStandby, cut_ns, &apart_sigmas);
  EXPECT_LT(apart_sigmas, 1.0);
  EXPECT_GT(takeover_cut_s, 0.5) << "a takeover before the lease could end";
  std::this_thread::sleep_for(std::chrono::seconds(5));
  const std::int64_t heal_ns = wall_now_ns();
  ASSERT_TRUE(network.heal("a")) << network.error();
  {
    const Lines l = lines_of(echo.output());
    // Not two sources at once: nothing of the isolated primary's.
    EXPECT_EQ(count_from(l, kPrimary, *taken, heal_ns), 0);
  }
  ASSERT_TRUE(gateway.running()) << "the feed ended before the heal: " << gateway.describe();

  // After the heal the primary finds everyone again through the server and,
  // the strongest, is the subscriber's source again.
  const auto back = wait_for<std::int64_t>(
      echo, [heal_ns](const Lines& l) { return all_from(l, kPrimary, heal_ns); },
      std::chrono::seconds(30));
  ASSERT_TRUE(back.has_value()) << everyone();
  std::printf(
      "link healed: every radar's corrections from the primary again %.3f s after the "
      "heal\n",
      seconds(*back - heal_ns));
  print_handover(lines_of(echo.output()), kStandby, kPrimary, heal_ns, &apart_sigmas);
  // The primary missed the cut's plots and was STALE meanwhile; with the
  // feed back it solves again.
  const auto valid_again = wait_for<std::int64_t>(
      echo, [heal_ns](const Lines& l) { return all_from(l, kPrimary, heal_ns, "VALID"); },
      std::chrono::seconds(30));
  ASSERT_TRUE(valid_again.has_value()) << everyone();
  std::printf("  the primary's corrections VALID again %.3f s after the heal\n",
              seconds(*valid_again - heal_ns));

  // The feed's end: the standby, connected throughout, took every plot.
  ASSERT_EQ(gateway.wait_exit(std::chrono::seconds(90)), 0) << gateway.describe();
  EXPECT_NE(gateway.output().find("published " + std::to_string(plots) + " plots"),
            std::string::npos)
      << gateway.describe();
  const auto standby_final = wait_for<nlohmann::json>(
      echo,
      [plots](const Lines& l) -> std::optional<nlohmann::json> {
        auto s = last_status(l, kStandby);
        if (s && (*s)["feed_silent"].get<bool>() &&
            (*s)["plots_received"].get<std::uint64_t>() == plots) {
          return s;
        }
        return std::nullopt;
      },
      std::chrono::seconds(20));
  ASSERT_TRUE(standby_final.has_value())
      << "the standby did not receive all " << plots << " plots: "
      << last_status(lines_of(echo.output()), kStandby).value_or(nlohmann::json()).dump()
      << everyone();
  EXPECT_EQ(missing_of(*standby_final), 0u);
  EXPECT_EQ((*standby_final)["plots_rejected"].get<std::uint64_t>(), 0u);
  // The primary's cable was out: it missed what was sent meanwhile, and
  // says so by the sequence numbers.
  const auto primary_final = last_status(lines_of(echo.output()), kPrimary);
  ASSERT_TRUE(primary_final.has_value());
  const std::uint64_t primary_received = (*primary_final)["plots_received"].get<std::uint64_t>();
  std::printf(
      "plots: %zu sent; the standby received %llu, missing 0; the primary %llu, missing "
      "%llu\n",
      plots,
      static_cast<unsigned long long>((*standby_final)["plots_received"].get<std::uint64_t>()),
      static_cast<unsigned long long>(primary_received),
      static_cast<unsigned long long>(missing_of(*primary_final)));
  EXPECT_LT(primary_received, plots) << "the cut did not cut the primary off";
  EXPECT_GT(missing_of(*primary_final), 0u);

  // The primary killed on its host: the standby again, within the lease.
  ASSERT_TRUE(all_from(lines_of(echo.output()), kPrimary, heal_ns).has_value());
  const std::int64_t kill_ns = wall_now_ns();
  ASSERT_TRUE(primary->kill_now(std::chrono::seconds(5)));
  const auto after_kill = wait_for<std::int64_t>(
      echo, [kill_ns](const Lines& l) { return all_from(l, kStandby, kill_ns); },
      std::chrono::seconds(10));
  ASSERT_TRUE(after_kill.has_value()) << everyone();
  const double takeover_kill_s = seconds(*after_kill - kill_ns);
  std::printf("primary killed: every radar's corrections from the standby %.3f s after SIGKILL\n",
              takeover_kill_s);
  print_handover(lines_of(echo.output()), kPrimary, kStandby, kill_ns, &apart_sigmas);
  EXPECT_LT(takeover_kill_s, 2.0);

  EXPECT_EQ(lines_of(multicast_echo.output()).size(), 0u)
      << "multicast discovery found the services: " << multicast_echo.describe();
  EXPECT_EQ(standby->terminate(std::chrono::seconds(10)), 0) << standby->describe();
  EXPECT_TRUE(echo.stop(std::chrono::seconds(5)));
  EXPECT_TRUE(discovery.stop(std::chrono::seconds(5)));
}

}  // namespace
}  // namespace radbias
