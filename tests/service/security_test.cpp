// DDS Security end to end, over real Fast DDS on loopback with the material
// of deploy/security/make-credentials.sh: the secured pipeline converges;
// participants without valid credentials neither read the corrections nor
// get a plot accepted; a gateway's permissions forbid it to publish biases.
// The programs run as child processes (service_test_support.h), the
// credential script and openssl through the shell (tests/command_runner.h);
// each test has its own DDS domain and bounds every wait.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "../command_runner.h"
#include "radbias/idl/bus.h"
#include "radbias/idl/radbias_typesPubSubTypes.h"
#include "radbias/io/scenario_yaml.h"
#include "service_config.h"
#include "service_test_support.h"

namespace radbias {
namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;
using Json = nlohmann::json;
using namespace std::chrono_literals;
using service_test::kLoopback;
using service_test::kQos;
using service_test::kSource;
using service_test::loopback_options;
using service_test::Process;
using service_test::read_text;
using service_test::ScratchDir;
using service_test::write_service_config;
using testing::run_command;

const std::string kScenario = kSource + "/scenarios/paper-two-radar.yaml";
const std::string kMakeCredentials = kSource + "/deploy/security/make-credentials.sh";
// The seed of tests/service/dds_end_to_end_test.cpp: its single-pass WLS
// estimate lies within 1.3 reported sigma of the truth for every bias.
const std::string kSeed = "3";

std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (const char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

// Two sets of credentials for the whole suite: ours, and those of another
// CA with the same identity names (a stranger who copied the layout).
class Credentials {
 public:
  static Credentials& get() {
    static Credentials credentials;
    return credentials;
  }
  const std::string& ours() const { return ours_; }
  const std::string& foreign() const { return foreign_; }
  const std::string& error() const { return error_; }

 private:
  Credentials() {
    std::string pattern = (fs::temp_directory_path() / "radbias_security_XXXXXX").string();
    root_ = mkdtemp(pattern.data());
    ours_ = (root_ / "ours").string();
    foreign_ = (root_ / "foreign").string();
    for (const std::string& dir : {ours_, foreign_}) {
      const auto made = run_command("bash " + shell_quoted(kMakeCredentials) + " " +
                                    shell_quoted(dir) + " --gateways 1 --domains 70-75");
      if (made.status != 0) error_ += made.out;
    }
  }
  ~Credentials() {
    std::error_code ignored;
    fs::remove_all(root_, ignored);
  }
  fs::path root_;
  std::string ours_;
  std::string foreign_;
  std::string error_;
};

std::vector<std::string> security_args(const std::string& dir, const std::string& identity) {
  return {"--security-dir", dir, "--identity", identity};
}

std::vector<std::string> bus_args(int domain) {
  return {"--domain", std::to_string(domain), "--qos", kQos, "--participant-profile", kLoopback};
}

std::vector<std::string> join(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

// A secured service on the domain: fast solves, 3 s to feed silence.
std::unique_ptr<Process> start_service(const ScratchDir& dir, int domain) {
  return service_test::start_service(
      dir,
      {.estimator_id = "secured-" + std::to_string(domain),
       .domain_id = domain,
       .feed_silence_s = 3.0,
       .extra_yaml = "security:\n  dir: " + Credentials::get().ours() + "\n  identity: service\n"});
}

// radbias-echo --json; `security` empty: unsecured.
std::unique_ptr<Process> start_echo(const ScratchDir& dir, const std::string& name, int domain,
                                    const std::vector<std::string>& security) {
  return std::make_unique<Process>(name,
                                   join(join({RADBIAS_ECHO, "--json"}, bus_args(domain)), security),
                                   dir.file(name + ".log"));
}

// The JSON lines radbias-echo printed so far, of one topic.
std::vector<Json> lines_of(const Process& echo, const std::string& topic) {
  std::vector<Json> lines;
  std::istringstream in(echo.output());
  std::string line;
  while (std::getline(in, line)) {
    const Json parsed = Json::parse(line, nullptr, /*allow_exceptions=*/false);
    if (parsed.is_object() && parsed.value("topic", "") == topic) lines.push_back(parsed);
  }
  return lines;
}

// Polls `done` every 50 ms until it holds or the timeout passes.
bool eventually(const std::function<bool()>& done, std::chrono::milliseconds timeout) {
  const Clock::time_point deadline = Clock::now() + timeout;
  while (!done()) {
    if (Clock::now() >= deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

// The last estimate of a radar with this status, from echo's JSON.
std::optional<Json> last_bias(const Process& echo, int radar, const std::string& status) {
  std::optional<Json> found;
  for (const Json& line : lines_of(echo, "radbias/biases")) {
    if (line["radar_id"] == radar && line["status"] == status) found = line;
  }
  return found;
}

bool both_final(const Process& echo) {
  for (const int radar : {1, 2}) {
    const auto lines = lines_of(echo, "radbias/biases");
    std::optional<Json> last;
    for (const Json& line : lines) {
      if (line["radar_id"] == radar) last = line;
    }
    if (!last || (*last)["status"] != "STALE" || (*last)["observations_used"] == 0) return false;
  }
  return true;
}

void expect_within_three_sigma(const Json& e, const RadarBias& truth) {
  SCOPED_TRACE(e.dump());
  const double drb = e["range_offset_m"], drg = e["range_gain"], da = e["azimuth_offset_rad"];
  const double s_drb = e["std_range_offset_m"], s_drg = e["std_range_gain"],
               s_da = e["std_azimuth_offset_rad"];
  EXPECT_GT(s_drb, 0.0);
  EXPECT_LT(std::abs(drb - truth.range_offset_m), 3.0 * s_drb);
  EXPECT_LT(std::abs(drg - truth.range_gain), 3.0 * s_drg);
  EXPECT_LT(std::abs(da - truth.azimuth_offset_rad), 3.0 * s_da);
}

class Security : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(Credentials::get().error().empty()) << "make-credentials.sh failed:\n"
                                                    << Credentials::get().error();
  }
  const std::string& ours() const { return Credentials::get().ours(); }
  const std::string& foreign() const { return Credentials::get().foreign(); }
};

// The scenario and checks of dds_end_to_end_test.cpp's first test, every
// participant secured with its own identity. (What security costs in time:
// deploy/security/measure.sh.)
TEST_F(Security, TheSecuredPipelineConvergesWithinThreeSigmaOfTheTruth) {
  constexpr int kDomain = 70;
  ScratchDir dir;
  auto service = start_service(dir, kDomain);
  auto echo = start_echo(dir, "echo", kDomain, security_args(ours(), "subscriber"));
  // The service's status reaching the secured subscriber: both joined,
  // authenticated each other and matched.
  ASSERT_TRUE(eventually([&] { return !lines_of(*echo, "radbias/status").empty(); }, 20s))
      << service->describe() << echo->describe();

  // In batches: a gateway's permissions grant radbias/plot_batches too.
  Process replay("replay",
                 join(join({RADBIAS_REPLAY, "--scenario", kScenario, "--seed", kSeed, "--rate",
                            "300", "--batch", "64", "--wait-readers", "1", "--linger-s", "0.5"},
                           bus_args(kDomain)),
                      security_args(ours(), "gateway-1")),
                 dir.file("replay.log"));
  ASSERT_EQ(replay.wait_exit(40s), 0) << replay.describe() << service->describe();
  EXPECT_NE(replay.output().find("on radbias/plot_batches"), std::string::npos)
      << replay.describe();
  ASSERT_TRUE(eventually([&] { return both_final(*echo); }, 20s))
      << echo->describe() << service->describe();

  const auto scenario = io::read_scenario_yaml(kScenario);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  for (const SimulatedRadar& radar : scenario->radars) {
    const auto valid = last_bias(*echo, radar.radar.id, "VALID");
    ASSERT_TRUE(valid.has_value()) << "radar " << radar.radar.id << " was never VALID\n"
                                   << echo->describe();
    expect_within_three_sigma(*valid, radar.bias);
  }
  // Every plot the gateway sent was accepted, none rejected.
  ASSERT_TRUE(eventually(
      [&] {
        const auto statuses = lines_of(*echo, "radbias/status");
        return !statuses.empty() && statuses.back()["plots_received"].get<std::uint64_t>() > 3000 &&
               statuses.back()["plots_rejected"] == 0;
      },
      5s))
      << echo->describe();
  EXPECT_EQ(echo->terminate(5s), 0) << echo->describe();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
  EXPECT_NE(service->output().find("DDS Security on"), std::string::npos) << service->describe();
}

TEST_F(Security, NoCredentialsOrAnotherCaNeitherReadsBiasesNorGetsAPlotAccepted) {
  constexpr int kDomain = 71;
  ScratchDir dir;
  auto service = start_service(dir, kDomain);
  auto secured = start_echo(dir, "secured-echo", kDomain, security_args(ours(), "subscriber"));
  auto unsecured = start_echo(dir, "unsecured-echo", kDomain, {});
  auto stranger = start_echo(dir, "stranger-echo", kDomain, security_args(foreign(), "subscriber"));
  ASSERT_TRUE(eventually([&] { return !lines_of(*secured, "radbias/status").empty(); }, 20s))
      << service->describe() << secured->describe();

  // An unsecured gateway and one with another CA's gateway-1 send the whole
  // scenario (3 s at 300 times real time) without waiting for a reader: not
  // one plot may count.
  const std::vector<std::string> intrusion =
      join({RADBIAS_REPLAY, "--scenario", kScenario, "--seed", kSeed, "--rate", "300",
            "--wait-readers", "0", "--linger-s", "1"},
           bus_args(kDomain));
  Process intruder("unsecured-replay", intrusion, dir.file("unsecured-replay.log"));
  Process forger("stranger-replay", join(intrusion, security_args(foreign(), "gateway-1")),
                 dir.file("stranger-replay.log"));
  ASSERT_EQ(intruder.wait_exit(30s), 0) << intruder.describe();
  ASSERT_EQ(forger.wait_exit(30s), 0) << forger.describe();
  // The service sends a status every 0.5 s; radbias-echo prints one when it
  // differs from the last in more than its time: a single plot accepted
  // would show.
  std::this_thread::sleep_for(2s);
  const std::vector<Json> statuses = lines_of(*secured, "radbias/status");
  ASSERT_FALSE(statuses.empty());
  EXPECT_EQ(statuses.back()["plots_received"], 0) << statuses.back().dump();
  EXPECT_TRUE(statuses.back()["radars"].empty()) << statuses.back().dump();

  // A secured gateway: the secured subscriber gets estimates ...
  Process gateway("replay",
                  join(join({RADBIAS_REPLAY, "--scenario", kScenario, "--seed", kSeed, "--rate",
                             "max", "--wait-readers", "1", "--linger-s", "0.5"},
                            bus_args(kDomain)),
                       security_args(ours(), "gateway-1")),
                  dir.file("replay.log"));
  ASSERT_EQ(gateway.wait_exit(40s), 0) << gateway.describe() << service->describe();
  ASSERT_TRUE(eventually([&] { return both_final(*secured); }, 20s))
      << secured->describe() << service->describe();
  EXPECT_GT(lines_of(*secured, "radbias/status").back()["plots_received"].get<std::uint64_t>(),
            3000u);
  // ... while the other two, running all along, got nothing at all: neither
  // a bias, nor a status.
  EXPECT_EQ(secured->terminate(5s), 0) << secured->describe();
  EXPECT_EQ(unsecured->terminate(5s), 0) << unsecured->describe();
  EXPECT_EQ(stranger->terminate(5s), 0) << stranger->describe();
  EXPECT_TRUE(lines_of(*unsecured, "radbias/biases").empty()) << unsecured->describe();
  EXPECT_TRUE(lines_of(*unsecured, "radbias/status").empty()) << unsecured->describe();
  EXPECT_TRUE(lines_of(*stranger, "radbias/biases").empty()) << stranger->describe();
  EXPECT_TRUE(lines_of(*stranger, "radbias/status").empty()) << stranger->describe();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

TEST_F(Security, AGatewayCannotPublishBiases) {
  constexpr int kDomain = 72;
  constexpr std::uint16_t kForgedRadar = 99;
  ScratchDir dir;
  auto service = start_service(dir, kDomain);
  auto echo = start_echo(dir, "echo", kDomain, security_args(ours(), "subscriber"));
  ASSERT_TRUE(eventually([&] { return !lines_of(*echo, "radbias/status").empty(); }, 20s))
      << service->describe() << echo->describe();

  // gateway-1's participant joins: its credentials are valid ...
  bus::BusOptions options = loopback_options(kDomain, "forging gateway");
  options.security = bus::security_files_in(ours(), "gateway-1");
  auto joined = bus::Bus::join(options);
  ASSERT_TRUE(joined.ok()) << joined.error();
  std::unique_ptr<bus::Bus> gateway = std::move(joined.value());
  // ... and it may publish plots, which the service's reader matches ...
  auto plots = gateway->create_writer(bus::Topic::kPlots);
  ASSERT_TRUE(plots.ok()) << plots.error();
  EXPECT_TRUE(eventually([&] { return bus::matched_readers(*plots) >= 1; }, 15s));

  // ... but a writer of radbias/biases is refused, saying why.
  auto biases = gateway->create_writer(bus::Topic::kBiases);
  EXPECT_FALSE(biases.ok());
  if (!biases.ok()) {
    EXPECT_NE(biases.error().find("access denied"), std::string::npos) << biases.error();
    EXPECT_NE(biases.error().find("radbias/biases"), std::string::npos) << biases.error();
  } else {
    // Without security the writer exists: publish the forgery, for the
    // subscriber's check below to see.
    eventually([&] { return bus::matched_readers(*biases) >= 1; }, 10s);
    BiasEstimate forged;
    forged.radar_id(kForgedRadar);
    forged.status(VALID);
    (*biases)->write(&forged);
  }
  // The same for a reader of what only the service and subscribers may read.
  auto status_reader = gateway->create_reader(bus::Topic::kStatus);
  EXPECT_FALSE(status_reader.ok());

  // No estimate of the forged radar reaches the subscriber (which has been
  // getting the service's statuses all along) within 2 s.
  std::this_thread::sleep_for(2s);
  EXPECT_EQ(echo->terminate(5s), 0) << echo->describe();
  EXPECT_FALSE(lines_of(*echo, "radbias/status").empty()) << echo->describe();
  for (const Json& line : lines_of(*echo, "radbias/biases")) {
    EXPECT_NE(line["radar_id"], kForgedRadar) << line.dump();
  }
  gateway.reset();
  EXPECT_EQ(service->terminate(10s), 0) << service->describe();
}

// Permissions signed before radbias/v2/biases existed grant the service
// radbias/biases and radbias/status only: it says what it does not publish
// and serves today's topics, which a secured subscriber receives.
TEST_F(Security, PermissionsWithoutTheV2TopicRunTheServiceOnTodaysTopics) {
  constexpr int kDomain = 74;
  ScratchDir dir;
  const std::string old = dir.file("old-material");
  fs::copy(ours(), old, fs::copy_options::recursive);
  const std::string xml = old + "/service/permissions.xml";
  std::string permissions = read_text(xml);
  const std::string v2 = "<topic>radbias/v2/biases</topic>";
  ASSERT_NE(permissions.find(v2), std::string::npos) << permissions;
  for (std::size_t at; (at = permissions.find(v2)) != std::string::npos;) {
    permissions.erase(at, v2.size());
  }
  std::ofstream(xml) << permissions;
  const auto signed_now =
      run_command("openssl smime -sign -text -in " + shell_quoted(xml) + " -out " +
                  shell_quoted(old + "/service/permissions.p7s") + " -signer " +
                  shell_quoted(old + "/permissions-ca.pem") + " -inkey " +
                  shell_quoted(old + "/private/permissions-ca.key") + " 2>&1");
  ASSERT_EQ(signed_now.status, 0) << signed_now.out;

  const std::string config = write_service_config(
      dir, {.estimator_id = "secured-74",
            .domain_id = kDomain,
            .feed_silence_s = 3.0,
            .extra_yaml = "security:\n  dir: " + old + "\n  identity: service\n"});
  Process service("radbias-service", {RADBIAS_SERVICE, "--config", config},
                  dir.file("service.log"));
  auto echo = start_echo(dir, "echo", kDomain, security_args(old, "subscriber"));
  ASSERT_TRUE(eventually([&] { return !lines_of(*echo, "radbias/status").empty(); }, 20s))
      << service.describe() << echo->describe();
  EXPECT_NE(service.output().find("radbias/v2/biases (the time offsets) is not published"),
            std::string::npos)
      << service.describe();
  EXPECT_NE(service.output().find("access denied"), std::string::npos) << service.describe();
  EXPECT_EQ(echo->terminate(5s), 0) << echo->describe();
  EXPECT_EQ(service.terminate(10s), 0) << service.describe();
}

// The material: idempotent, CAs kept unless --force, errors that say what.
TEST_F(Security, MakeCredentialsKeepsItsCasAndIdentitiesUnlessForced) {
  ScratchDir dir;
  const std::string out = dir.file("material");
  const std::string script = "bash " + shell_quoted(kMakeCredentials) + " ";
  auto fingerprint = [](const std::string& cert) {
    return run_command("openssl x509 -noout -fingerprint -sha256 -in " + shell_quoted(cert)).out;
  };
  ASSERT_EQ(run_command(script + shell_quoted(out) + " --gateways 2").status, 0);
  const std::string ca = fingerprint(out + "/identity-ca.pem");
  const std::string gateway = fingerprint(out + "/gateway-2/cert.pem");
  ASSERT_FALSE(ca.empty());
  // Again, adding a gateway: everything kept, the new one issued by the same CA.
  const auto again = run_command(script + shell_quoted(out) + " --gateway north");
  ASSERT_EQ(again.status, 0) << again.out;
  EXPECT_NE(again.out.find("kept     " + out + "/identity-ca.pem"), std::string::npos) << again.out;
  EXPECT_EQ(fingerprint(out + "/identity-ca.pem"), ca);
  EXPECT_EQ(fingerprint(out + "/gateway-2/cert.pem"), gateway);
  EXPECT_EQ(run_command("openssl verify -CAfile " + shell_quoted(out + "/identity-ca.pem") + " " +
                        shell_quoted(out + "/north/cert.pem"))
                .status,
            0);
  // The subject of the permissions is the certificate's, in RFC 2253 form.
  EXPECT_NE(read_text(out + "/north/permissions.xml")
                .find("<subject_name>CN=north,OU=gateway,O=radbias</subject_name>"),
            std::string::npos)
      << read_text(out + "/north/permissions.xml");
  // A certificate of another CA in place of one of ours is refused.
  fs::copy_file(Credentials::get().foreign() + "/subscriber/cert.pem", out + "/subscriber/cert.pem",
                fs::copy_options::overwrite_existing);
  const auto foreign = run_command(script + shell_quoted(out));
  EXPECT_NE(foreign.status, 0);
  EXPECT_NE(foreign.out.find("subscriber/cert.pem is not signed by"), std::string::npos)
      << foreign.out;
  // --force: new CAs, every identity re-issued with them.
  const auto forced = run_command(script + shell_quoted(out) + " --force");
  ASSERT_EQ(forced.status, 0) << forced.out;
  EXPECT_NE(fingerprint(out + "/identity-ca.pem"), ca);
  EXPECT_NE(fingerprint(out + "/gateway-2/cert.pem"), gateway);
  EXPECT_EQ(run_command("openssl verify -CAfile " + shell_quoted(out + "/identity-ca.pem") + " " +
                        shell_quoted(out + "/north/cert.pem"))
                .status,
            0);
  // Bad arguments.
  const auto bad = run_command(script + shell_quoted(out) + " --gateways 0");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.out.find("--gateways must be 1..999"), std::string::npos) << bad.out;
}

TEST_F(Security, TheServiceConfigurationNamesTheSixFilesOrTheMissingOne) {
  ScratchDir dir;
  fs::create_directories(dir.file("etc"));
  fs::create_symlink(ours(), dir.file("material"));
  const std::string path = dir.file("etc/service.yaml");
  // Relative to the configuration file, like its other paths.
  std::ofstream(path) << "security:\n  dir: ../material\n  identity: gateway-1\n";
  const auto config = service::read_service_config(path);
  ASSERT_TRUE(config.ok()) << config.error();
  const fs::path material = dir.file("material");
  EXPECT_EQ(config->security.identity_ca, (material / "identity-ca.pem").string());
  EXPECT_EQ(config->security.identity_certificate, (material / "gateway-1/cert.pem").string());
  EXPECT_EQ(config->security.private_key, (material / "gateway-1/key.pem").string());
  EXPECT_EQ(config->security.permissions_ca, (material / "permissions-ca.pem").string());
  EXPECT_EQ(config->security.governance, (material / "governance.p7s").string());
  EXPECT_EQ(config->security.permissions, (material / "gateway-1/permissions.p7s").string());

  std::ofstream(path) << "security:\n  dir: ../material\n  identity: nobody\n";
  const auto missing = service::read_service_config(path);
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("service.yaml:2: security: identity_certificate"),
            std::string::npos)
      << missing.error();
  EXPECT_NE(missing.error().find("nobody/cert.pem: no such file"), std::string::npos)
      << missing.error();

  std::ofstream(path) << "security:\n  identity_ca: " << ours() << "/identity-ca.pem\n";
  const auto partial = service::read_service_config(path);
  ASSERT_FALSE(partial.ok());
  EXPECT_NE(partial.error().find("identity_certificate is not set"), std::string::npos)
      << partial.error();

  std::ofstream(path) << "security:\n  dir: ../material\n  certificate: x.pem\n";
  const auto unknown = service::read_service_config(path);
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().find("service.yaml:3: security: unknown key 'certificate'"),
            std::string::npos)
      << unknown.error();
}

// A key that is not the certificate's: the join fails, saying which files to
// look at; the tool exits 1 instead of running unsecured or hanging.
TEST_F(Security, ToolsRefuseCredentialsThePluginsReject) {
  ScratchDir dir;
  const fs::path copy = dir.file("material");
  fs::copy(ours(), copy, fs::copy_options::recursive);
  fs::copy_file(copy / "gateway-1/key.pem", copy / "subscriber/key.pem",
                fs::copy_options::overwrite_existing);
  const auto wrong_key = run_command(
      "timeout 20 " + shell_quoted(RADBIAS_ECHO) + " --domain 73 --participant-profile " +
      kLoopback + " --qos " + shell_quoted(kQos) + " --security-dir " +
      shell_quoted(copy.string()) + " --identity subscriber --exit-after-s 1");
  EXPECT_EQ(wrong_key.status, 1) << wrong_key.out;
  EXPECT_NE(wrong_key.out.find("cannot join DDS domain 73 secured"), std::string::npos)
      << wrong_key.out;
  EXPECT_NE(wrong_key.out.find((copy / "subscriber/cert.pem").string()), std::string::npos)
      << wrong_key.out;

  const auto no_identity = run_command("timeout 20 " + shell_quoted(RADBIAS_ECHO) +
                                       " --security-dir " + shell_quoted(ours()));
  EXPECT_NE(no_identity.status, 0);
  EXPECT_NE(no_identity.out.find("--security-dir requires --identity"), std::string::npos)
      << no_identity.out;

  const auto missing = run_command("timeout 20 " + shell_quoted(RADBIAS_REPLAY) + " --scenario " +
                                   shell_quoted(kScenario) + " --security-dir " +
                                   shell_quoted(ours()) + " --identity gateway-9");
  EXPECT_EQ(missing.status, 1) << missing.out;
  EXPECT_NE(
      missing.out.find("identity_certificate " + ours() + "/gateway-9/cert.pem: no such file"),
      std::string::npos)
      << missing.out;
}

}  // namespace
}  // namespace radbias
