// radbias-service's configuration: the shipped example reads, and bad files
// get "FILE:LINE: reason".
#include "service_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace radbias::service {
namespace {

namespace fs = std::filesystem;

class ServiceConfigTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("radbias_config_test_" +
            std::to_string(::testing::UnitTest::GetInstance()->random_seed()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& text) {
    const fs::path path = dir_ / name;
    std::ofstream(path) << text;
    return path.string();
  }

  fs::path dir_;
};

TEST_F(ServiceConfigTest, TheShippedExampleReads) {
  const auto config = read_service_config("deploy/radbias-service.yaml");
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->estimator_id, "radbias-1");
  EXPECT_TRUE(config->learn_sites);
  EXPECT_EQ(config->estimator.estimator.deg_kind, DegKind::kScaled);
  EXPECT_GT(config->estimator.min_deg, 0.0);
  EXPECT_TRUE(fs::is_regular_file(config->qos_file)) << config->qos_file;
  EXPECT_TRUE(check_options(config->estimator).ok());
  // The service's best estimate, on an hour, with no cap that cuts it.
  EXPECT_EQ(config->estimator.estimator.method, EstimationMethod::kMl);
  EXPECT_EQ(config->estimator.window_s, 3600.0);
  EXPECT_EQ(config->estimator.max_observations, 0);
}

TEST_F(ServiceConfigTest, TheShippedExampleIsTheDeployedEstimator) {
  // What the in-process campaigns run (deployed_service_options) is what
  // the shipped file configures.
  const auto config = read_service_config("deploy/radbias-service.yaml");
  ASSERT_TRUE(config.ok()) << config.error();
  const OnlineEstimatorOptions& file = config->estimator;
  const OnlineEstimatorOptions code = deployed_service_options();
  EXPECT_EQ(file.estimator.method, code.estimator.method);
  EXPECT_EQ(file.estimator.deg_kind, code.estimator.deg_kind);
  EXPECT_EQ(file.estimator.wls.cluster_bucket_s, code.estimator.wls.cluster_bucket_s);
  EXPECT_EQ(file.estimator.estimate_elevation, code.estimator.estimate_elevation);
  EXPECT_EQ(file.estimator.prune, code.estimator.prune);
  EXPECT_EQ(file.ml_segment_s, code.ml_segment_s);
  EXPECT_EQ(file.min_deg, code.min_deg);
  EXPECT_EQ(file.min_observations, code.min_observations);
  EXPECT_EQ(file.require_cluster_covariance, code.require_cluster_covariance);
  EXPECT_EQ(file.solve_period_s, code.solve_period_s);
  EXPECT_EQ(file.solve_every_observations, code.solve_every_observations);
  EXPECT_EQ(file.stale_after_s, code.stale_after_s);
  EXPECT_EQ(file.reorder_window_s, code.reorder_window_s);
  EXPECT_EQ(file.window_s, code.window_s);
  EXPECT_EQ(file.max_observations, code.max_observations);
  EXPECT_EQ(file.time_backwards_tolerance_s, code.time_backwards_tolerance_s);
  EXPECT_EQ(file.duplicate_memory, code.duplicate_memory);
  EXPECT_EQ(file.pending_site_plots, code.pending_site_plots);
  EXPECT_EQ(config->learn_sites, code.hold_plots_for_sites);
  EXPECT_EQ(config->pending_site_s, 60.0);
  EXPECT_EQ(file.limits.range_offset_m, code.limits.range_offset_m);
  EXPECT_EQ(file.limits.range_gain, code.limits.range_gain);
  EXPECT_EQ(file.limits.azimuth_offset_rad, code.limits.azimuth_offset_rad);
  EXPECT_EQ(file.limits.elevation_offset_rad, code.limits.elevation_offset_rad);
  EXPECT_EQ(file.limits.time_offset_s, code.limits.time_offset_s);
}

TEST_F(ServiceConfigTest, PlausibilityAndPendingSitesAreReadAndCheckedByName) {
  fs::create_directories(dir_ / "qos");
  write("qos/profiles.xml",
        "<profiles><participant profile_name=\"radbias_participant\"/></profiles>\n");
  const std::string good = write("good.yaml", R"(qos_file: qos/profiles.xml
estimator:
  pending_site_s: 5
  pending_site_plots: 100
  plausibility: {range_offset_m: 2000, range_gain: 0.01, azimuth_offset_rad: 0.05,
                 elevation_offset_rad: 0.02, time_offset_s: 3}
)");
  const auto config = read_service_config(good);
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->pending_site_s, 5.0);
  EXPECT_EQ(config->estimator.pending_site_plots, 100);
  EXPECT_EQ(config->estimator.limits.range_offset_m, 2000.0);
  EXPECT_EQ(config->estimator.limits.range_gain, 0.01);
  EXPECT_EQ(config->estimator.limits.azimuth_offset_rad, 0.05);
  EXPECT_EQ(config->estimator.limits.elevation_offset_rad, 0.02);
  EXPECT_EQ(config->estimator.limits.time_offset_s, 3.0);
  const std::string bad = write("bad.yaml", R"(qos_file: qos/profiles.xml
estimator:
  plausibility: {range_gain: -0.01}
)");
  const auto refused = read_service_config(bad);
  ASSERT_FALSE(refused.ok());
  EXPECT_NE(refused.error().find("bad.yaml:3"), std::string::npos) << refused.error();
  EXPECT_NE(refused.error().find("estimator.plausibility.range_gain"), std::string::npos)
      << refused.error();
  const std::string unknown = write("unknown.yaml", R"(qos_file: qos/profiles.xml
estimator:
  plausibility: {range_offset: 100}
)");
  const auto refused_key = read_service_config(unknown);
  ASSERT_FALSE(refused_key.ok());
  EXPECT_NE(refused_key.error().find("range_offset"), std::string::npos) << refused_key.error();
}

TEST_F(ServiceConfigTest, EveryKeyIsRead) {
  const std::string sites = write("sites.yaml", R"(radars:
  - {id: 1, lat_deg: 45.0, lon_deg: 16.0, height_m: 100.0, sigma_range_m: 100.0,
     sigma_elevation_rad: 0.0087, sigma_azimuth_rad: 0.0087, scan_period_s: 2.0}
)");
  fs::create_directories(dir_ / "qos");  // the profiles file must exist
  write("qos/profiles.xml",
        "<profiles><participant profile_name=\"radbias_participant_loopback\"/></profiles>\n");
  const std::string path = write("c.yaml", R"(estimator_id: centre-7
domain_id: 17
qos_file: qos/profiles.xml
participant_profile: radbias_participant_loopback
log_level: debug
sites:
  learn_from_dds: false
  file: sites.yaml
  radars:
    - {id: 0x0203, name: east, lat_deg: 45.0, lon_deg: 17.6, height_m: 150.0,
       sigma_range_m: 90.0, sigma_elevation_rad: 0.008, sigma_azimuth_rad: 0.009,
       scan_period_s: 4.0}
estimator:
  method: wls
  knot_spacing_s: 8
  segment_s: 240
  relinearise_sigma: 0.5
  relinearise_shift_m: 4
  threads: 1
  deg_kind: raw
  min_deg: 1.0e-12
  min_observations: 50
  require_cluster_covariance: false
  solve_period_s: 5
  solve_every_observations: 100
  stale_after_s: 12
  reorder_window_s: 0.5
  window_s: 600
  max_observations: 10000
  prune: true
  estimate_elevation: true
  cluster_bucket_s: 60
feed_silence_s: 7.5
status_period_s: 2
max_queued_samples: 5000
)");
  const auto config = read_service_config(path);
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->estimator_id, "centre-7");
  EXPECT_EQ(config->domain_id, 17);
  EXPECT_EQ(config->qos_file, (dir_ / "qos/profiles.xml").lexically_normal().string());
  EXPECT_EQ(config->participant_profile, "radbias_participant_loopback");
  EXPECT_EQ(config->log_level, "debug");
  EXPECT_FALSE(config->learn_sites);
  ASSERT_EQ(config->radars.size(), 2u);
  EXPECT_EQ(config->radars[0].id, 1);
  EXPECT_EQ(config->radars[1].id, 0x0203);
  EXPECT_EQ(config->radars[1].scan_period_s, 4.0);
  const OnlineEstimatorOptions& e = config->estimator;
  EXPECT_EQ(e.estimator.method, EstimationMethod::kWls);
  EXPECT_EQ(e.estimator.trajectory.knot_spacing_s, 8.0);
  EXPECT_EQ(e.ml_segment_s, 240.0);
  EXPECT_EQ(e.ml_relinearise_sigma, 0.5);
  EXPECT_EQ(e.ml_relinearise_shift_m, 4.0);
  EXPECT_EQ(e.threads, 1);
  EXPECT_EQ(e.estimator.deg_kind, DegKind::kRaw);
  EXPECT_EQ(e.min_deg, 1e-12);
  EXPECT_EQ(e.min_observations, 50);
  EXPECT_FALSE(e.require_cluster_covariance);
  EXPECT_EQ(e.solve_period_s, 5.0);
  EXPECT_EQ(e.solve_every_observations, 100);
  EXPECT_EQ(e.stale_after_s, 12.0);
  EXPECT_EQ(e.reorder_window_s, 0.5);
  EXPECT_EQ(e.window_s, 600.0);
  EXPECT_EQ(e.max_observations, 10000);
  EXPECT_TRUE(e.estimator.prune);
  EXPECT_TRUE(e.estimator.estimate_elevation);
  EXPECT_EQ(e.estimator.wls.cluster_bucket_s, 60.0);
  EXPECT_EQ(config->feed_silence_s, 7.5);
  EXPECT_EQ(config->status_period_s, 2.0);
  EXPECT_EQ(config->max_queued_samples, 5000u);
}

TEST_F(ServiceConfigTest, AnEmptyMappingIsAllDefaults) {
  const auto config = read_service_config(write("c.yaml", "{}\n"));
  ASSERT_TRUE(config.ok()) << config.error();
  EXPECT_EQ(config->domain_id, 0);
  EXPECT_TRUE(config->radars.empty());
  EXPECT_TRUE(config->learn_sites);
  EXPECT_EQ(config->estimator.estimator.method, EstimationMethod::kMl);
}

TEST_F(ServiceConfigTest, OwnershipStrengthTurnsOnTheHotStandbyAndIsAbsentByDefault) {
  const auto plain = read_service_config(write("plain.yaml", "{}\n"));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_FALSE(plain->ownership_strength.has_value());
  const auto primary = read_service_config(write("p.yaml", "ownership_strength: 20\n"));
  ASSERT_TRUE(primary.ok()) << primary.error();
  EXPECT_EQ(primary->ownership_strength, 20u);
  for (const char* bad : {"-1", "2147483648", "high", "1.5"}) {
    const auto refused =
        read_service_config(write("bad.yaml", std::string("\nownership_strength: ") + bad + "\n"));
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(refused.error().find("bad.yaml:2: ownership_strength must be an integer in "
                                   "0..2147483647"),
              std::string::npos)
        << refused.error();
  }
}

TEST_F(ServiceConfigTest, DiscoveryServersAreAListOfAddressesAndPortsCheckedAtTheirLine) {
  const auto plain = read_service_config(write("plain.yaml", "{}\n"));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_TRUE(plain->discovery_servers.empty());
  const auto two = read_service_config(
      write("two.yaml", "discovery_servers: [10.0.0.1:11811, \"discovery.example:11812\"]\n"));
  ASSERT_TRUE(two.ok()) << two.error();
  EXPECT_EQ(two->discovery_servers,
            (std::vector<std::string>{"10.0.0.1:11811", "discovery.example:11812"}));
  EXPECT_EQ(bus::discovery_server_list(two->discovery_servers).value(),
            "10.0.0.1:11811;discovery.example:11812");
  const std::pair<const char*, const char*> bad[] = {
      {"discovery_servers: 10.0.0.1:11811", "bad.yaml:2: discovery_servers must be a list"},
      {"discovery_servers: []", "bad.yaml:2: discovery_servers must be a list"},
      {"discovery_servers: [10.0.0.1]", "bad.yaml:2: discovery server '10.0.0.1': no address"},
      {"discovery_servers: [\"10.0.0.1:0\"]", "port '0' is not 1..65535"},
      {"discovery_servers: [\"10.0.0.1:70000\"]", "port '70000' is not 1..65535"},
      {"discovery_servers: [\"a;b:1\"]", "a separator in it"},
  };
  for (const auto& [yaml, expected] : bad) {
    const auto refused = read_service_config(write("bad.yaml", std::string("\n") + yaml + "\n"));
    ASSERT_FALSE(refused.ok()) << yaml;
    EXPECT_NE(refused.error().find(expected), std::string::npos) << yaml << ": " << refused.error();
  }
}

TEST_F(ServiceConfigTest, TimeOffsetsAreMlsAndOffByDefault) {
  const auto plain = read_service_config(write("plain.yaml", "{}\n"));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_FALSE(plain->estimator.estimator.estimate_time);
  const auto timed = read_service_config(write("t.yaml", "estimator:\n  estimate_time: true\n"));
  ASSERT_TRUE(timed.ok()) << timed.error();
  EXPECT_TRUE(timed->estimator.estimator.estimate_time);
  const auto wls =
      read_service_config(write("w.yaml", "estimator:\n  method: wls\n  estimate_time: true\n"));
  ASSERT_FALSE(wls.ok());
  EXPECT_NE(wls.error().find("w.yaml"), std::string::npos) << wls.error();
  EXPECT_NE(wls.error().find("time offsets with method ml only"), std::string::npos) << wls.error();
}

TEST_F(ServiceConfigTest, AdsbIsReadByDefaultAndItsOptionsAreCheckedByName) {
  const auto plain = read_service_config(write("plain.yaml", "{}\n"));
  ASSERT_TRUE(plain.ok()) << plain.error();
  EXPECT_TRUE(plain->use_adsb);
  EXPECT_EQ(plain->estimator.estimator.adsb.reject_z, 5.0);
  const auto set = read_service_config(write("a.yaml", R"(estimator:
  adsb: {use: false, reject_z: 7, sigma_horizontal_m: 20, sigma_vertical_m: 30}
)"));
  ASSERT_TRUE(set.ok()) << set.error();
  EXPECT_FALSE(set->use_adsb);
  EXPECT_EQ(set->estimator.estimator.adsb.reject_z, 7.0);
  EXPECT_EQ(set->estimator.estimator.adsb.sigma_horizontal_m, 20.0);
  EXPECT_EQ(set->estimator.estimator.adsb.sigma_vertical_m, 30.0);
  for (const char* bad : {"  adsb: {reject_z: 0}\n", "  adsb: {sigma_vertical_m: -1}\n",
                          "  adsb: {reject: 5}\n", "  adsb: 5\n"}) {
    const auto refused = read_service_config(write("bad.yaml", std::string("estimator:\n") + bad));
    ASSERT_FALSE(refused.ok()) << bad;
    EXPECT_NE(refused.error().find("bad.yaml:2"), std::string::npos) << refused.error();
    EXPECT_NE(refused.error().find("adsb"), std::string::npos) << refused.error();
  }
}

void expect_error(const Result<ServiceConfig>& config, const std::string& where,
                  const std::string& what) {
  ASSERT_FALSE(config.ok());
  EXPECT_NE(config.error().find(where), std::string::npos) << config.error();
  EXPECT_NE(config.error().find(what), std::string::npos) << config.error();
}

TEST_F(ServiceConfigTest, BadFilesNameTheFileTheLineAndTheReason) {
  expect_error(read_service_config((dir_ / "missing.yaml").string()), "missing.yaml",
               "no such file");
  expect_error(read_service_config(write("a.yaml", "domain_id: 0\nestimater: {}\n")), "a.yaml:2",
               "unknown key 'estimater'");
  expect_error(read_service_config(write("b.yaml", "domain_id: 300\n")), "b.yaml:1",
               "domain_id must be an integer in 0..232");
  expect_error(read_service_config(write("c.yaml", "estimator:\n  min_deg: nan\n")), "c.yaml:2",
               "min_deg must be a finite number");
  expect_error(read_service_config(write("d.yaml", "log_level: loud\n")), "d.yaml:1",
               "log_level must be one of");
  expect_error(
      read_service_config(write("k.yaml", "domain_id: 1\nlog_level: info\ndomain_id: 2\n")),
      "k.yaml:3", "key 'domain_id' given twice (first on line 1)");
  expect_error(read_service_config(write("m.yaml", "estimator:\n  method: iterated\n")), "m.yaml:2",
               "estimator.method must be ml or wls");
  expect_error(read_service_config(write("p.yaml", "estimator:\n  prune: true\n")), "p.yaml",
               "prune");
  expect_error(read_service_config(write("e.yaml", "estimator:\n  solve_period_s: 0\n")),
               "e.yaml:2", "nothing would be solved");
  expect_error(
      read_service_config(write("f.yaml", "sites:\n  radars:\n    - {id: 1, lat_deg: 95}\n")),
      "f.yaml:3", "lat_deg");
  expect_error(read_service_config(write("g.yaml", "sites:\n  file: nowhere.yaml\n")), "g.yaml:2",
               "nowhere.yaml");
  expect_error(read_service_config(write("h.yaml", "estimator: [1, 2\n")),
               "h.yaml:", "end of sequence flow not found");
  expect_error(read_service_config(write("i.yaml", "estimator:\n  prune: yes please\n")),
               "i.yaml:2", "prune must be true or false");
  expect_error(read_service_config(write("q.yaml", "domain_id: 0\nqos_file: nowhere.xml\n")),
               "q.yaml:2", "nowhere.xml: no such file");
  expect_error(read_service_config(write("z.yaml", "")), "z.yaml:1:", "expected a mapping");
  expect_error(read_service_config(write("n.yaml", "domain_id: 0\nparticipant_profile: nobody\n")),
               "n.yaml:2", "participant_profile: no participant profile 'nobody' in");
  expect_error(read_service_config(write("s.yaml",
                                         "estimator:\n  window_s: 60\n  min_deg: 1\n"
                                         "  window_s: 30\n")),
               "s.yaml:4", "key 'window_s' given twice (first on line 2)");
  expect_error(read_service_config(write("t.yaml", "\nfeed_silence_s: .inf\n")), "t.yaml:2",
               "feed_silence_s must be a finite number (got '.inf')");
  expect_error(read_service_config(write("u.yaml", "estimator:\n  window_s: .NaN\n")), "u.yaml:2",
               "estimator.window_s must be a finite number (got '.NaN')");
  expect_error(read_service_config(write("v.yaml", "http:\n  port: 65536\n")), "v.yaml:2",
               "http.port must be an integer in 1..65535 (got '65536')");
  expect_error(read_service_config(write("w.yaml", "domain_id: 233\n")), "w.yaml:1",
               "domain_id must be an integer in 0..232 (got '233')");
  expect_error(read_service_config(write("r.yaml",
                                         "sites:\n  radars:\n    - {id: 1, lat_deg: 45,\n"
                                         "       lon_dg: 16}\n")),
               "r.yaml:4", "radar 1: unknown key 'lon_dg'");
}

}  // namespace
}  // namespace radbias::service
