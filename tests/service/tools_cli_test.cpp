// radbias-service, radbias-replay and radbias-echo on bad input: a clear
// message on stderr and a non-zero exit, before anything touches the bus.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

#include "../command_runner.h"

namespace {

namespace fs = std::filesystem;

using radbias::testing::CommandResult;

CommandResult run(const std::string& command) { return radbias::testing::run_command(command); }

const std::string kReplay = RADBIAS_REPLAY;
const std::string kService = RADBIAS_SERVICE;
const std::string kEcho = RADBIAS_ECHO;
const std::string kSample = std::string(RADBIAS_SOURCE_DIR) + "/samples/paper-two-radar";

void expect_failure(const CommandResult& r, const std::string& message) {
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.out.find(message), std::string::npos) << r.out;
}

TEST(ReplayCli, RefusesBadInputWithAClearMessage) {
  expect_failure(run(kReplay), "give --scenario S.yaml, or --plots P.csv with --sites F.yaml");
  expect_failure(run(kReplay + " --scenario /nonexistent/s.yaml"), "/nonexistent/s.yaml");
  expect_failure(run(kReplay + " --plots " + kSample + "/plots.csv"), "--sites");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --rate fast"),
                 "--rate must be a positive factor or 'max' (got 'fast')");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --rate 0"),
                 "--rate must be a positive factor");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --seed -4"),
                 "--seed must be an integer");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --domain 300"),
                 "--domain");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --qos /nowhere.xml"),
                 "/nowhere.xml: no such QoS profiles file");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --participant-profile "
                               "nobody"),
                 "no participant profile 'nobody'");
}

TEST(ReplayCli, ABadRowOfARecordingNamesItsFileAndLine) {
  const fs::path dir = fs::temp_directory_path() / "radbias_replay_cli_test";
  fs::create_directories(dir);
  std::ofstream(dir / "plots.csv")
      << "time_s,radar_id,target_id,range_m,elevation_rad,azimuth_rad\n"
      << "0.5,1,101,1000.0,0.01,1.0\n"
      << "0.7,1,101,nan,0.01,1.0\n";
  const CommandResult r = run(kReplay + " --plots " + (dir / "plots.csv").string() + " --sites " +
                              kSample + "/sites.yaml");
  expect_failure(r, (dir / "plots.csv").string() + ":3:");
  fs::remove_all(dir);
}

TEST(ReplayCli, WithoutAServiceItSaysWhatItWaitedFor) {
  const CommandResult r = run(kReplay +
                              " --scenario scenarios/paper-two-radar.yaml --domain 59 "
                              "--participant-profile radbias_participant_loopback "
                              "--wait-timeout-s 0.5");
  expect_failure(r, "no reader of radbias/plots and radbias/sites matched within");
  EXPECT_NE(r.out.find("is radbias-service running there?"), std::string::npos) << r.out;
}

TEST(ServiceCli, RefusesABadConfigurationOrLogLevel) {
  expect_failure(run(kService), "--config");
  expect_failure(run(kService + " --config /nonexistent/c.yaml"),
                 "radbias-service: /nonexistent/c.yaml: no such file");
  expect_failure(run(kService + " --config deploy/radbias-service.yaml --log-level loud"),
                 "--log-level must be one of");
}

TEST(EchoCli, RefusesABadDomainOrProfilesFile) {
  expect_failure(run(kEcho + " --domain 999"), "--domain");
  expect_failure(run(kEcho + " --qos /nowhere.xml"), "/nowhere.xml: no such QoS profiles file");
  expect_failure(run(kEcho + " --discovery-server 10.0.0.1"),
                 "discovery server '10.0.0.1': no address and port (expected ADDRESS:PORT");
  expect_failure(run(kReplay + " --scenario scenarios/paper-two-radar.yaml --discovery-server "
                               "10.0.0.1:99999"),
                 "port '99999' is not 1..65535");
}

// Every installed program: --version is its name and the project's version
// (CMake's), a usage error exits 2 naming the program (interfaces.md
// section 3).
TEST(EveryProgram, AnswersVersionAndExitsTwoNamingItselfOnAUsageError) {
  const std::pair<std::string, std::string> programs[] = {
      {"radbias", RADBIAS_CLI},
      {"radbias-service", kService},
      {"radbias-replay", kReplay},
      {"radbias-echo", kEcho},
      {"radbias-gateway", RADBIAS_GATEWAY},
      {"radbias-throughput", RADBIAS_THROUGHPUT},
  };
  for (const auto& [name, path] : programs) {
    SCOPED_TRACE(name);
    const CommandResult version = run(path + " --version");
    EXPECT_EQ(version.status, 0) << version.out;
    EXPECT_EQ(version.out, name + " " + RADBIAS_VERSION + "\n");
    const CommandResult usage = run(path + " --no-such-option");
    EXPECT_EQ(usage.status, 2) << usage.out;
    EXPECT_EQ(usage.out.rfind(name + ": ", 0), 0u) << usage.out;
    EXPECT_NE(usage.out.find("--no-such-option"), std::string::npos) << usage.out;
  }
  // A missing required option is a usage error too.
  const CommandResult missing = run(kService);
  EXPECT_EQ(missing.status, 2) << missing.out;
  EXPECT_EQ(missing.out.rfind("radbias-service: ", 0), 0u) << missing.out;
}

TEST(EchoCli, ExitsCleanlyAfterItsTime) {
  const CommandResult r = run(kEcho +
                              " --domain 58 --participant-profile radbias_participant_loopback "
                              "--exit-after-s 0.3");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_NE(r.out.find("listening on DDS domain 58"), std::string::npos) << r.out;
}

}  // namespace
