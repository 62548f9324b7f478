// The core library (core/src, core/io/src) is clean under the project's
// .clang-tidy (docs/style.md, "Lint"): the check that `.ci/run` runs through
// ctest. The rest of the tree is linted by the command in docs/style.md,
// which costs more than CI's budget.
#include <gtest/gtest.h>

#include <string>

#include "../command_runner.h"
#include "../temp_file.h"

namespace {

using radbias::testing::run_command;

const std::string kSource = RADBIAS_SOURCE_DIR;

TEST(Lint, TheCoreLibraryIsCleanUnderClangTidy) {
  // run-clang-tidy takes the files of the build's compile_commands.json
  // whose path matches the pattern, and exits non-zero on any finding
  // (.clang-tidy: WarningsAsErrors).
  const auto result =
      run_command("run-clang-tidy -quiet -j 2 -p '" + std::string(RADBIAS_BUILD_DIR) + "' '^" +
                  kSource + "/core/(io/)?src/'");
  EXPECT_EQ(result.status, 0) << "clang-tidy findings in the core library; run\n"
                              << "  run-clang-tidy -p build '/core/(io/)?src/'\n"
                              << result.out;
}

TEST(Lint, TheCheckFindsAFinding) {
  // The project's checks on a file with a stray semicolon after an if must
  // fail, so that the check above can fail at all.
  const std::string path = radbias::testing::write_temp(
      "stray_semicolon.cpp", "int f(int x) {\n  if (x > 0);\n  return x;\n}\n");
  const auto result = run_command("clang-tidy --quiet --config-file='" + kSource +
                                  "/.clang-tidy' '" + path + "' -- -std=c++20");
  EXPECT_NE(result.status, 0) << result.out;
  EXPECT_NE(result.out.find("bugprone-suspicious-semicolon"), std::string::npos) << result.out;
}

}  // namespace
