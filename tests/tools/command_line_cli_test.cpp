// `radbias` as every program answers (tools/common/command_line.h):
// --version prints its name and the project's version from CMake, a usage
// error exits 2 with the program's name (interfaces.md section 3).
#include <gtest/gtest.h>

#include <string>

#include "../command_runner.h"

namespace {

using radbias::testing::CommandResult;
using radbias::testing::run_radbias;

TEST(CommandLine, VersionIsTheProjectsVersion) {
  const CommandResult r = run_radbias("--version");
  EXPECT_EQ(r.status, 0) << r.out;
  EXPECT_EQ(r.out, std::string("radbias ") + RADBIAS_VERSION + "\n");
}

TEST(CommandLine, UsageErrorsExitTwoNamingTheProgram) {
  for (const std::string arguments :
       {"--no-such-option", "estimate --no-such-option", "estimate --plots p.csv",
        "simulate --scenario", "no-such-command", ""}) {
    SCOPED_TRACE(arguments);
    const CommandResult r = run_radbias(arguments);
    EXPECT_EQ(r.status, 2) << r.out;
    EXPECT_EQ(r.out.rfind("radbias: ", 0), 0u) << r.out;
    EXPECT_NE(r.out.find("radbias: run 'radbias --help' for the usage"), std::string::npos)
        << r.out;
  }
}

}  // namespace
