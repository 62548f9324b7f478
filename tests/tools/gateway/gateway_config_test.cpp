// gateway.yaml (tools/gateway/gateway_config.h): every setting read, paths
// relative to the file, and a bad file refused with "FILE:LINE: reason".
#include "gateway_config.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../../temp_file.h"

namespace radbias::tools {
namespace {

using radbias::testing::write_temp;

TEST(GatewayConfigTest, ReadsEverySettingWithPathsRelativeToTheFile) {
  const std::string path =
      write_temp("gateway-all.yaml",
                 "udp: [232.1.1.11:21111@eth0, 232.2.1.11:21111/from=10.1.1.5]\n"
                 "copy_window_s: 3.5\n"
                 "cat021_edition: \"0.23\"\n"
                 "pcap: capture.pcap\n"
                 "rate: max\n"
                 "sites: /etc/radbias/sites.yaml\n"
                 "domain_id: 232\n"
                 "qos_file: qos.xml\n"
                 "participant_profile: radbias_participant_loopback\n"
                 "discovery_servers: [10.0.0.1:11811]\n"
                 "security: {dir: creds, identity: gateway-1}\n"
                 "batch: 512\n"
                 "batch_span_s: 0.25\n"
                 "wait_readers: 2\n"
                 "wait_timeout_s: 3\n"
                 "linger_s: 0\n"
                 "stats_interval_s: 10\n"
                 "cat063_out: [232.9.63.1:8600@lo, 10.0.0.7:8601]\n"
                 "cat063_sac: 25\n"
                 "cat063_sic: 200\n"
                 "cat063_service_id: 3\n"
                 "site_mismatch_m: 120\n"
                 "cat063_exclusive: true\n"
                 "cat063_refresh_s: 30\n");
  GatewayArgs args;
  const Result<bool> read = read_gateway_config(path, &args);
  ASSERT_TRUE(read.ok()) << read.error();
  const std::filesystem::path dir = std::filesystem::path(path).parent_path();
  EXPECT_EQ(args.udp,
            (std::vector<std::string>{"232.1.1.11:21111@eth0", "232.2.1.11:21111/from=10.1.1.5"}));
  EXPECT_EQ(args.copy_window_s, 3.5);
  EXPECT_EQ(args.cat021_edition, "0.23");
  EXPECT_EQ(args.pcap_path, (dir / "capture.pcap").string());
  EXPECT_EQ(args.rate_text, "max");
  EXPECT_EQ(args.sites_path, "/etc/radbias/sites.yaml");
  EXPECT_EQ(args.bus.domain_id, 232);
  EXPECT_EQ(args.bus.qos_file, (dir / "qos.xml").string());
  EXPECT_EQ(args.bus.participant_profile, "radbias_participant_loopback");
  EXPECT_EQ(args.bus.discovery_servers, std::vector<std::string>{"10.0.0.1:11811"});
  EXPECT_EQ(args.bus.security.private_key, (dir / "creds" / "gateway-1" / "key.pem").string());
  EXPECT_EQ(args.batch, 512);
  EXPECT_EQ(args.batch_span_s, 0.25);
  EXPECT_EQ(args.wait_readers, 2);
  EXPECT_EQ(args.wait_timeout_s, 3.0);
  EXPECT_EQ(args.linger_s, 0.0);
  EXPECT_EQ(args.stats_interval_s, 10.0);
  EXPECT_EQ(args.cat063_out, (std::vector<std::string>{"232.9.63.1:8600@lo", "10.0.0.7:8601"}));
  EXPECT_EQ(args.cat063_sac, 25);
  EXPECT_EQ(args.cat063_sic, 200);
  EXPECT_EQ(args.cat063_service_id, 3);
  EXPECT_EQ(args.site_mismatch_m, 120.0);
  EXPECT_TRUE(args.cat063_exclusive);
  EXPECT_EQ(args.cat063_refresh_s, 30.0);
}

TEST(GatewayConfigTest, OneGroupMayBeGivenWithoutAList) {
  GatewayArgs args;
  const Result<bool> read =
      read_gateway_config(write_temp("gateway-one.yaml", "udp: 239.1.48.1:8600\n"), &args);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(args.udp, std::vector<std::string>{"239.1.48.1:8600"});
}

TEST(GatewayConfigTest, TheDeployedExampleReads) {
  GatewayArgs args;
  const Result<bool> read =
      read_gateway_config(std::string(RADBIAS_SOURCE_DIR) + "/deploy/radbias-gateway.yaml", &args);
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ(args.udp.size(), 2u);
  EXPECT_EQ(args.stats_interval_s, 10.0);
}

TEST(GatewayConfigTest, BadFilesFailWithFileLineAndReason) {
  struct Case {
    std::string name;
    std::string text;
    std::string message;  // after "PATH:"
  };
  const std::vector<Case> cases = {
      {"duplicate", "sites: a.yaml\nbatch: 4\nsites: b.yaml\n",
       "3: key 'sites' given twice (first on line 1)"},
      {"duplicate_security", "security:\n  dir: d\n  identity: a\n  dir: e\n",
       "4: key 'dir' given twice (first on line 2)"},
      {"unknown", "sites: a.yaml\nport: 8600\n", "2: unknown key 'port'"},
      {"nan_span", "batch_span_s: .nan\n", "1: batch_span_s must be a finite number (got '.nan')"},
      {"inf_linger", "\nlinger_s: .inf\n", "2: linger_s must be a finite number (got '.inf')"},
      {"text_timeout", "wait_timeout_s: soon\n", "1: wait_timeout_s must be a number (got 'soon')"},
      {"zero_interval", "stats_interval_s: 0\n", "1: stats_interval_s must be > 0 (got '0')"},
      {"negative_linger", "linger_s: -1\n", "1: linger_s must be >= 0 (got '-1')"},
      {"domain_233", "domain_id: 233\n", "1: domain_id must be an integer in 0..232 (got '233')"},
      {"domain_fraction", "domain_id: 1.5\n",
       "1: domain_id must be an integer in 0..232 (got '1.5')"},
      {"batch_513", "batch: 513\n", "1: batch must be an integer in 0..512 (got '513')"},
      {"negative_wait", "wait_readers: -1\n",
       "1: wait_readers must be an integer in 0..1000000 (got '-1')"},
      {"security_without_identity", "security:\n  dir: d\n", "2: security: missing key 'identity'"},
      {"security_unknown", "security: {dir: d, identity: a, ca: x}\n",
       "1: security: unknown key 'ca'"},
      {"servers_not_a_list", "discovery_servers: 10.0.0.1:11811\n",
       "1: discovery_servers must be a list of ADDRESS:PORT, e.g. [10.0.0.1:11811]"},
      {"cat063_sac_256", "cat063_sac: 256\n",
       "1: cat063_sac must be an integer in 0..255 (got '256')"},
      {"sites_a_list", "sites: [a.yaml]\n", "1: sites must be a string (got a list)"},
      {"cat021_edition_026", "sites: a.yaml\ncat021_edition: \"0.26\"\n",
       "2: cat021_edition: the CAT021 edition must be 2.1 ... 2.6 (or 2) or 0.23 (got '0.26')"},
      {"not_a_mapping", "- udp\n", "1: expected a mapping of settings (got a list)"},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string path = write_temp("gateway-" + c.name + ".yaml", c.text);
    GatewayArgs args;
    const Result<bool> read = read_gateway_config(path, &args);
    ASSERT_FALSE(read.ok());
    EXPECT_EQ(read.error(), path + ":" + c.message);
  }
  GatewayArgs args;
  const Result<bool> missing = read_gateway_config("/nonexistent/radbias/gateway.yaml", &args);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), "/nonexistent/radbias/gateway.yaml: cannot open file");
}

}  // namespace
}  // namespace radbias::tools
