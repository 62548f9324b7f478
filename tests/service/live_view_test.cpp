// The live view (service/README.md, "Live view"): LiveView's state and
// history (live_view.h) from made-up moments; the page's files and
// /api/state on MetricsEndpoint; and the real service, fed a replay over
// DDS, as Debian's headless Chromium shows it: every radar with the values
// of /api/state to the printed digits, its status, and a screenshot.
#include "live_view.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <vector>

#include "metrics.h"
#include "prometheus_text.h"
#include "service_config.h"
#include "service_test_support.h"
// Last: a macro of its system headers (resolv.h) would rename Eigen's code.
#include <httplib.h>

namespace radbias {
namespace {

using namespace service_test;  // ScratchDir, Process, Subscriber, kQos, ...
using nlohmann::json;

const std::string kChromium = "/usr/bin/chromium";
const std::string kWebDir = kSource + "/service/web";

RadarEstimateState solved(std::uint16_t radar_id, BiasStatus status, double range_offset_m) {
  RadarEstimateState radar;
  radar.radar_id = radar_id;
  radar.status = status;
  radar.has_solution = true;
  radar.bias = {range_offset_m, 0.005, 0.0087, 0.001, 0.25};
  radar.std = {12.0, 1.5e-4, 8e-4, 2e-4, 0.01};
  radar.observations_used = 900;
  radar.observations_held = 950;
  return radar;
}

TEST(LiveView, StateHoldsEachRadarsEstimateAndFeedAndABoundedHistory) {
  service::LiveView view({.history_points = 3, .estimate_elevation = true});
  EXPECT_EQ(view.state(0).at("radars").size(), 0u);  // before the first moment

  OnlineEstimate estimate;
  estimate.deg = 2.5e-3;
  RadarEstimateState unsolved;
  unsolved.radar_id = 2;
  unsolved.std = {INFINITY, INFINITY, INFINITY, INFINITY, INFINITY};
  estimate.radars = {solved(1, BiasStatus::kConverging, 1000.0), unsolved};
  EstimatorStatus status = status_with_feed(1, 100);
  // Radar 7 sends plots the estimator does not know.
  RadarFeed stranger;
  stranger.radar_id(7);
  stranger.plots_received(5);
  status.radars().push_back(stranger);
  service::MetricsExtras extras;
  extras.queue_depth = 4;
  view.update(status, estimate, extras, /*clock_time_ns=*/1'000'000'000'000, /*wall_ns=*/5);

  json state = view.state(0);
  EXPECT_EQ(state.at("estimator_id"), "unit");
  EXPECT_EQ(state.at("deg"), 2.5e-3);
  EXPECT_EQ(state.at("deg_kind"), "scaled");
  EXPECT_EQ(state.at("time_reference"), nullptr);
  EXPECT_EQ(state.at("feed").at("plots_received"), 100);
  EXPECT_EQ(state.at("feed").at("rejections").at("late"), 2);
  EXPECT_EQ(state.at("feed").at("queue_depth"), 4);
  EXPECT_EQ(state.at("history_points"), 3);
  ASSERT_EQ(state.at("radars").size(), 3u);
  const json& one = state.at("radars").at(0);
  EXPECT_EQ(one.at("radar_id"), 1);
  EXPECT_EQ(one.at("status"), "CONVERGING");
  EXPECT_EQ(one.at("range_offset_m"), 1000.0);
  EXPECT_EQ(one.at("std_range_gain"), 1.5e-4);
  EXPECT_EQ(one.at("elevation_offset_rad"), 0.001);
  // No time offset without estimator.estimate_time (time_reference empty).
  EXPECT_FALSE(one.contains("time_offset_s"));
  EXPECT_EQ(one.at("observations_used"), 900);
  EXPECT_EQ(one.at("feed").at("plots_received"), 100);
  EXPECT_EQ(one.at("feed").at("rejections").at("late"), 2);
  ASSERT_EQ(one.at("history").size(), 1u);
  EXPECT_EQ(one.at("history").at(0).at("time_ns"), 1'000'000'000'000);
  EXPECT_EQ(one.at("history").at(0).at("range_offset_m"), 1000.0);
  // Without a solution: nulls, not the zero of RadarEstimateState, and no point.
  const json& two = state.at("radars").at(1);
  EXPECT_EQ(two.at("has_solution"), false);
  EXPECT_EQ(two.at("range_offset_m"), nullptr);
  EXPECT_EQ(two.at("std_range_offset_m"), nullptr);
  EXPECT_EQ(two.at("feed"), nullptr);
  EXPECT_EQ(two.at("history").size(), 0u);
  const json& seven = state.at("radars").at(2);
  EXPECT_EQ(seven.at("radar_id"), 7);
  EXPECT_EQ(seven.at("known"), false);
  EXPECT_EQ(seven.at("feed").at("plots_received"), 5);

  // The same solution again adds no point; five new ones keep the last three.
  view.update(status, estimate, extras, 1'000'000'000'001, 6);
  EXPECT_EQ(view.points_held(1), 1u);
  for (int i = 1; i <= 5; ++i) {
    estimate.radars[0] = solved(1, BiasStatus::kValid, 1000.0 + i);
    view.update(status, estimate, extras, 1'000'000'000'000 + i * 30'000'000'000LL, 6 + i);
  }
  EXPECT_EQ(view.points_held(1), 3u);
  state = view.state(0);
  const json& history = state.at("radars").at(0).at("history");
  ASSERT_EQ(history.size(), 3u);
  EXPECT_EQ(history.at(0).at("range_offset_m"), 1003.0);
  EXPECT_EQ(history.at(2).at("range_offset_m"), 1005.0);
  EXPECT_EQ(history.at(2).at("status"), "VALID");
  EXPECT_EQ(state.at("last_index"), 6);
  // The run's start, by which a page tells a restarted service.
  const std::int64_t now_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                                  std::chrono::system_clock::now().time_since_epoch())
                                  .count();
  EXPECT_GT(state.at("started_ns").get<std::int64_t>(), now_ns - 60'000'000'000);
  EXPECT_LE(state.at("started_ns").get<std::int64_t>(), now_ns);
  EXPECT_EQ(history.at(2).at("index"), 6);
  // ?since= gives only the newer points: what a page that has the rest asks.
  const json newer = view.state(5).at("radars").at(0).at("history");
  ASSERT_EQ(newer.size(), 1u);
  EXPECT_EQ(newer.at(0).at("index"), 6);
  EXPECT_EQ(view.state(6).at("radars").at(0).at("history").size(), 0u);
  // A status change alone is a new point.
  estimate.radars[0].status = BiasStatus::kStale;
  view.update(status, estimate, extras, 1'000'000'000'000, 20);
  EXPECT_EQ(view.state(6).at("radars").at(0).at("history").at(0).at("status"), "STALE");
}

TEST(LiveView, ElevationOnlyWhereSolvedAndTimeOffsetWithATimeReference) {
  service::LiveView view({.history_points = 10, .estimate_elevation = true});
  OnlineEstimate estimate;
  estimate.time_reference = "mean";
  RadarEstimateState two_d = solved(3, BiasStatus::kValid, -600.0);
  two_d.std.elevation_offset_rad = 0.0;  // left out of the solution: a 2D radar
  estimate.radars = {solved(1, BiasStatus::kValid, 1000.0), two_d};
  view.update(status_with_feed(1, 10), estimate, {}, 1, 1);
  const json state = view.state(0);
  EXPECT_EQ(state.at("time_reference"), "mean");
  const json& three_d = state.at("radars").at(0);
  EXPECT_EQ(three_d.at("elevation_offset_rad"), 0.001);
  EXPECT_EQ(three_d.at("time_offset_s"), 0.25);
  EXPECT_EQ(three_d.at("std_time_offset_s"), 0.01);
  EXPECT_EQ(three_d.at("history").at(0).at("time_offset_s"), 0.25);
  const json& flat = state.at("radars").at(1);
  EXPECT_FALSE(flat.contains("elevation_offset_rad"));
  EXPECT_FALSE(flat.at("history").at(0).contains("elevation_offset_rad"));
  EXPECT_EQ(flat.at("time_offset_s"), 0.25);

  // Without estimator.estimate_elevation no radar shows one.
  service::LiveView plain({.history_points = 10, .estimate_elevation = false});
  estimate.time_reference.clear();
  plain.update(status_with_feed(1, 10), estimate, {}, 1, 1);
  EXPECT_FALSE(plain.state(0).at("radars").at(0).contains("elevation_offset_rad"));
  EXPECT_FALSE(plain.state(0).at("radars").at(0).contains("time_offset_s"));
}

TEST(LiveView, ServesThePageFilesAndTheStateAndNothingOutsideTheWebDirectory) {
  const int port = free_port();
  auto endpoint = service::MetricsEndpoint::start(port, 10.0, {}, kWebDir);
  ASSERT_TRUE(endpoint.ok()) << endpoint.error();
  OnlineEstimate estimate;
  estimate.radars = {solved(1, BiasStatus::kValid, 1000.0)};
  (*endpoint)->publish_live(status_with_feed(1, 10), estimate, {}, 1, 1);
  httplib::Client http("127.0.0.1", port);
  const auto page = http.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_EQ(page->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_NE(page->body.find("<script src=\"live-view.js\">"), std::string::npos);
  // No file of the page names another host: nothing comes from the internet.
  for (const char* name : {"index.html", "live-view.js", "live-view.css"}) {
    const auto file = http.Get(std::string("/") + name);
    ASSERT_TRUE(file) << name;
    EXPECT_EQ(file->status, 200) << name;
    EXPECT_EQ(file->body, read_text(kWebDir + "/" + name)) << name;
    EXPECT_EQ(file->body.find("http://"), std::string::npos) << name;
    EXPECT_EQ(file->body.find("https://"), std::string::npos) << name;
    EXPECT_EQ(file->body.find("//cdn"), std::string::npos) << name;
  }
  EXPECT_EQ(http.Get("/live-view.js")->get_header_value("Content-Type"),
            "text/javascript; charset=utf-8");
  const auto state = http.Get("/api/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(state->get_header_value("Content-Type"), "application/json");
  EXPECT_EQ(json::parse(state->body).at("radars").at(0).at("range_offset_m"), 1000.0);
  EXPECT_EQ(json::parse(http.Get("/api/state?since=1")->body).at("radars").at(0).at("history"),
            json::array());
  EXPECT_EQ(http.Get("/api/state?since=-1")->status, 400);
  EXPECT_EQ(http.Get("/api/state?since=abc")->status, 400);
  // Only names without a slash, of the page's kinds.
  EXPECT_EQ(http.Get("/../CMakeLists.txt")->status, 404);
  EXPECT_EQ(http.Get("/%2e%2e/CMakeLists.txt")->status, 404);
  EXPECT_EQ(http.Get("/live_view_test.cpp")->status, 404);
  EXPECT_EQ(http.Get("/absent.js")->status, 404);
}

TEST(LiveView, MissingWebFilesAre404sNamingThemWhileMetricsAndStateServe) {
  ScratchDir dir;
  const std::string nowhere = dir.file("no-web");
  const int port = free_port();
  auto endpoint = service::MetricsEndpoint::start(port, 10.0, {}, nowhere);
  ASSERT_TRUE(endpoint.ok()) << endpoint.error();
  (*endpoint)->publish("radbias_x 1\n");
  httplib::Client http("127.0.0.1", port);
  const auto page = http.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 404);
  EXPECT_NE(page->body.find(nowhere + "/index.html"), std::string::npos) << page->body;
  EXPECT_NE(page->body.find("Live view"), std::string::npos) << page->body;
  EXPECT_EQ(http.Get("/metrics")->body, "radbias_x 1\n");
  EXPECT_EQ(http.Get("/healthz")->status, 200);
  EXPECT_EQ(http.Get("/api/state")->status, 200);
}

TEST(LiveView, ConfigurationTakesTheWebDirectoryAndTheHistoryLength) {
  ScratchDir dir;
  const auto write = [&dir](const std::string& text) { return dir.write("c.yaml", text); };
  const auto plain = service::read_service_config(write("http: {port: 9100}\n"));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_EQ(plain->http_web_dir, "");  // share/radbias/web above the executable
  EXPECT_EQ(plain->http_history_points, 720u);
  // Relative to the file, as every path of the configuration; a missing
  // directory is no reason to refuse to estimate.
  const auto set = service::read_service_config(
      write("http: {port: 9100, web_dir: page, history_points: 2880}\n"));
  ASSERT_TRUE(set.ok()) << set.error();
  EXPECT_EQ(set->http_web_dir, dir.file("page"));
  EXPECT_EQ(set->http_history_points, 2880u);
  for (const char* bad :
       {"http: {port: 9100, history_points: 0}\n", "http: {port: 9100, history_points: x}\n",
        "http: {port: 9100, web_dirs: page}\n"}) {
    const auto config = service::read_service_config(write(bad));
    ASSERT_FALSE(config.ok()) << bad;
    EXPECT_NE(config.error().find("c.yaml:1:"), std::string::npos) << config.error();
  }
}

// The build tree's share/radbias (service/CMakeLists.txt links web/ there),
// found from this test's executable as the service finds it from its own.
TEST(LiveView, ThePageIsFoundWhereTheQosProfilesAre) {
  const std::filesystem::path share = std::filesystem::path(RADBIAS_BUILD_DIR) / "share/radbias";
  EXPECT_EQ(bus::share_path("web"), share / "web");
  EXPECT_TRUE(std::filesystem::is_regular_file(bus::share_path("web") / "index.html"));
  if (std::getenv("RADBIAS_QOS_FILE") == nullptr) {  // which would name another
    EXPECT_EQ(bus::qos_file_of(bus::BusOptions()), (share / "radbias-qos.xml").string());
  }
  // Nowhere: where an installed program would expect it, beside bin/.
  EXPECT_EQ(bus::share_path("absent"),
            bus::executable_directory().parent_path() / "share/radbias/absent");
}

// Runs Debian's Chromium headless with `args`: its stdout in OUT, its
// stderr in ERR (the DOM it dumps is not mixed with its warnings). Its own
// profile directory: no other Chromium's lock or cache.
std::optional<int> run_chromium(const ScratchDir& dir, const std::string& out,
                                const std::vector<std::string>& args) {
  std::vector<std::string> argv = {
      "/bin/sh", "-c", "exec " + kChromium + " \"$@\" >'" + out + "' 2>'" + out + ".err'",
      "chromium", "--headless", "--no-sandbox", "--disable-gpu", "--no-first-run",
      "--user-data-dir=" + dir.file("chromium-profile"),
      // Virtual time: five polls of the page, at once.
      "--virtual-time-budget=5000"};
  argv.insert(argv.end(), args.begin(), args.end());
  Process chromium("chromium", argv, out + ".log");
  if (!chromium.started()) return std::nullopt;
  return chromium.wait_exit(90s);
}

// The text of the element that carries data-field="FIELD" in `html`, from
// `from` on: what the page wrote there. Empty when there is none.
std::string field_text(const std::string& html, const std::string& field, std::size_t from = 0) {
  const std::size_t at = html.find("data-field=\"" + field + "\"", from);
  if (at == std::string::npos) return {};
  const std::size_t open = html.find('>', at);
  const std::size_t close = html.find('<', open);
  if (open == std::string::npos || close == std::string::npos) return {};
  return html.substr(open + 1, close - open - 1);
}

std::string printed(double value, double scale, int digits) {
  char text[64];
  std::snprintf(text, sizeof(text), "%.*f", digits, scale * value);
  return text;
}

TEST(LiveView, HeadlessChromiumShowsEveryRadarAsTheServiceStateSays) {
  ASSERT_TRUE(std::filesystem::exists(kChromium))
      << kChromium
      << " is missing: the live view is tested in Debian's chromium (apt-get install chromium; "
         "deploy/install-deps.sh installs it)";
  constexpr int kDomain = 56;
  const std::vector<std::uint16_t> radars = {1, 2, 3};
  const int port = free_port();
  ScratchDir dir;
  Subscriber subscriber(kDomain);
  ASSERT_TRUE(subscriber.error().empty()) << subscriber.error();
  // The feed never counts as silent here: after the replay each radar keeps
  // the status of its last solve, as in a running centre, and nothing
  // changes while Chromium looks.
  Process service("radbias-service",
                  {RADBIAS_SERVICE, "--config",
                   write_service_config(dir, {.estimator_id = "live-view-56",
                                              .domain_id = kDomain,
                                              .feed_silence_s = 600.0,
                                              .extra_yaml = "http: {port: " + std::to_string(port) +
                                                            ", web_dir: " + kWebDir + "}\n",
                                              .estimator_yaml = "  estimate_time: true\n"})},
                  dir.file("service.log"));
  ASSERT_TRUE(service.started());
  // 1200 s of three radars whose clocks are off, at 300 times real time.
  Process replay(
      "radbias-replay",
      {RADBIAS_REPLAY, "--domain", std::to_string(kDomain), "--qos", kQos, "--participant-profile",
       kLoopback, "--scenario", kSource + "/scenarios/three-radar-clocks.yaml", "--seed", "6",
       "--rate", "300", "--batch", "64", "--wait-readers", "1", "--linger-s", "0.5"},
      dir.file("replay.log"));
  ASSERT_EQ(replay.wait_exit(40s), 0) << replay.describe() << service.describe();
  ASSERT_TRUE(subscriber.wait_until(
      [&radars](const Subscriber& s) {
        for (const std::uint16_t radar : radars) {
          const auto e = s.latest(radar);
          if (!e || e->observations_used() == 0) return false;
        }
        return true;
      },
      20s))
      << subscriber.summary() << service.describe();
  // The last solve's status is out with the status that follows it.
  std::this_thread::sleep_for(1500ms);
  httplib::Client http("127.0.0.1", port);
  const auto before = http.Get("/api/state");
  ASSERT_TRUE(before) << service.describe();
  ASSERT_EQ(before->status, 200);

  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  const std::string dom_file = dir.file("dom.html");
  ASSERT_EQ(run_chromium(dir, dom_file, {"--dump-dom", url}), 0)
      << read_text(dom_file + ".err") << read_text(dom_file + ".log");
  const std::string dom = read_text(dom_file);
  const auto after = http.Get("/api/state");
  ASSERT_TRUE(after);
  const json state = json::parse(after->body);
  // Nothing changed while Chromium looked: the page shows this state.
  ASSERT_EQ(json::parse(before->body).at("last_index"), state.at("last_index"));
  ASSERT_EQ(json::parse(before->body).at("feed"), state.at("feed"));

  // The script ran: the placeholder is gone, the page took the whole history.
  ASSERT_NE(dom.find("<main id=\"view\" data-state=\"live\""), std::string::npos) << dom;
  EXPECT_EQ(dom.find("id=\"placeholder\""), std::string::npos) << dom;
  EXPECT_NE(dom.find("data-last-index=\"" + state.at("last_index").dump() + "\""),
            std::string::npos);
  EXPECT_EQ(field_text(dom, "estimator_id"), "live-view-56");
  char deg[32];
  std::snprintf(deg, sizeof(deg), "%.2e", state.at("deg").get<double>());
  EXPECT_EQ(field_text(dom, "deg"), deg);
  EXPECT_EQ(field_text(dom, "estimates_computed"),
            state.at("feed").at("estimates_computed").dump());
  EXPECT_EQ(field_text(dom, "plots_received"), state.at("feed").at("plots_received").dump());
  EXPECT_EQ(field_text(dom, "observations_held"), state.at("feed").at("observations_held").dump());
  EXPECT_EQ(field_text(dom, "time_reference"), "mean");

  // /metrics carries the same numbers as /api/state.
  const Parsed metrics = parse(http.Get("/metrics")->body);
  struct Shown {
    const char* key;
    const char* metric;
    double scale;  // as radbias-echo prints: m, %, mrad, ms
    int digits;
  };
  const Shown shown[] = {
      {"range_offset_m", "radbias_range_offset_meters", 1.0, 1},
      {"range_gain", "radbias_range_gain_ratio", 100.0, 4},
      {"azimuth_offset_rad", "radbias_azimuth_offset_radians", 1e3, 3},
      {"time_offset_s", "radbias_time_offset_seconds", 1e3, 1},
  };
  const History seen = subscriber.snapshot();
  ASSERT_EQ(state.at("radars").size(), radars.size()) << after->body;
  for (const json& radar : state.at("radars")) {
    const std::uint16_t id = radar.at("radar_id");
    SCOPED_TRACE("radar " + std::to_string(id));
    const std::size_t section =
        dom.find(R"(<section class="radar" data-radar=")" + std::to_string(id) + "\"");
    ASSERT_NE(section, std::string::npos) << dom;
    const std::string panel = dom.substr(section, dom.find("</section>", section) - section);
    // The status as the service has it, and as radbias/biases carried it.
    const auto published = latest_of(seen, id);
    ASSERT_TRUE(published.has_value());
    EXPECT_EQ(radar.at("status"), wire::status_name(published->status()));
    EXPECT_EQ(field_text(panel, "status"), radar.at("status"));
    EXPECT_EQ(radar.at("range_offset_m"), published->range_offset_m());
    for (const Shown& s : shown) {
      SCOPED_TRACE(s.key);
      const double value = radar.at(s.key);
      const double sigma = radar.at(std::string("std_") + s.key);
      EXPECT_EQ(field_text(panel, s.key), printed(value, s.scale, s.digits));
      EXPECT_EQ(field_text(panel, std::string("std_") + s.key), printed(sigma, s.scale, s.digits));
      EXPECT_EQ(sample(metrics, std::string(s.metric) + "{radar=\"" + std::to_string(id) + "\"}"),
                value);
    }
    EXPECT_EQ(field_text(panel, "observations_used"), radar.at("observations_used").dump());
    EXPECT_EQ(field_text(panel, "feed_plots"), radar.at("feed").at("plots_received").dump());
    // A curve per component, from a history of several solves.
    EXPECT_GT(radar.at("history").size(), 3u);
    for (const Shown& s : shown) {
      EXPECT_NE(panel.find(std::string("data-chart=\"") + s.key + "\""), std::string::npos);
    }
  }

  // The screenshot: a PNG of the window's size, with more in it than a blank page.
  const std::string png = std::string(RADBIAS_TEST_BINARY_DIR) + "/live-view.png";
  std::filesystem::remove(png);
  ASSERT_EQ(
      run_chromium(dir, dir.file("screenshot"),
                   {"--screenshot=" + png, "--window-size=1280,900", "--hide-scrollbars", url}),
      0)
      << read_text(dir.file("screenshot.err"));
  ASSERT_TRUE(std::filesystem::exists(png)) << read_text(dir.file("screenshot.err"));
  const std::string image = read_text(png);
  EXPECT_GT(image.size(), 30'000u);
  ASSERT_GT(image.size(), 24u);
  EXPECT_EQ(image.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  const auto big_endian = [&image](std::size_t at) {
    return (static_cast<unsigned char>(image[at]) << 24) |
           (static_cast<unsigned char>(image[at + 1]) << 16) |
           (static_cast<unsigned char>(image[at + 2]) << 8) |
           static_cast<unsigned char>(image[at + 3]);
  };
  EXPECT_EQ(image.substr(12, 4), "IHDR");
  EXPECT_EQ(big_endian(16), 1280u);  // width, then height
  EXPECT_EQ(big_endian(20), 900u);
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

// A radar whose PSR and SSR channels are separate: an entry per channel with
// "channel", each with its own history; a whole radar's entry has none.
TEST(LiveView, ASeparateRadarHasAnEntryAndAHistoryPerChannel) {
  service::LiveView view({.history_points = 3, .estimate_elevation = false});
  OnlineEstimate estimate;
  RadarEstimateState ssr = solved(2, BiasStatus::kValid, 1000.0);
  ssr.channel = Channel::kSsr;
  RadarEstimateState psr = solved(2, BiasStatus::kConverging, 250.0);
  psr.channel = Channel::kPsr;
  estimate.radars = {solved(1, BiasStatus::kValid, 500.0), ssr, psr};
  view.update(status_with_feed(2, 100), estimate, {}, 1'000'000'000, 2'000'000'000);
  psr.bias.range_offset_m = 260.0;
  estimate.radars[2] = psr;
  view.update(status_with_feed(2, 200), estimate, {}, 2'000'000'000, 3'000'000'000);

  const json state = view.state(0);
  ASSERT_EQ(state.at("radars").size(), 3u);
  const json& one = state.at("radars").at(0);
  const json& two_ssr = state.at("radars").at(1);
  const json& two_psr = state.at("radars").at(2);
  EXPECT_FALSE(one.contains("channel"));
  EXPECT_EQ(two_ssr.at("radar_id"), 2);
  EXPECT_EQ(two_ssr.at("channel"), "ssr");
  EXPECT_EQ(two_psr.at("channel"), "psr");
  EXPECT_EQ(two_ssr.at("range_offset_m"), 1000.0);
  EXPECT_EQ(two_psr.at("range_offset_m"), 260.0);
  // Both channels' feed is the radar's.
  EXPECT_EQ(two_ssr.at("feed"), two_psr.at("feed"));
  EXPECT_EQ(two_ssr.at("history").size(), 1u);
  ASSERT_EQ(two_psr.at("history").size(), 2u);
  EXPECT_EQ(two_psr.at("history").at(0).at("range_offset_m"), 250.0);
  EXPECT_EQ(two_psr.at("history").at(1).at("range_offset_m"), 260.0);
  EXPECT_EQ(view.points_held(2, Channel::kPsr), 2u);
  EXPECT_EQ(view.points_held(2, Channel::kSsr), 1u);
  EXPECT_EQ(view.points_held(2), 0u);
  EXPECT_EQ(view.points_held(1), 1u);
}

}  // namespace
}  // namespace radbias
