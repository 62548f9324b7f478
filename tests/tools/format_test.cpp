// Every C and C++ file of the tree is as clang-format makes it with the
// project's .clang-format (docs/style.md): the check that
// `.ci/run` runs through ctest, so that a misformatted file turns CI red.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "../command_runner.h"
#include "../temp_file.h"

namespace {

namespace fs = std::filesystem;
using radbias::testing::run_command;

// The folders that hold the project's own C and C++ (build trees and
// generated code live elsewhere).
const std::vector<std::string> kSourceFolders = {"core",  "asterix", "service",
                                                 "tools", "tests",   "idl"};

bool is_c_or_cpp(const fs::path& path) {
  const std::string ext = path.extension().string();
  return ext == ".cpp" || ext == ".h" || ext == ".c" || ext == ".hpp" || ext == ".cc";
}

std::vector<std::string> source_files() {
  std::vector<std::string> files;
  const fs::path root = RADBIAS_SOURCE_DIR;
  for (const std::string& folder : kSourceFolders) {
    if (!fs::exists(root / folder)) continue;
    for (const auto& entry : fs::recursive_directory_iterator(root / folder)) {
      const std::string path = entry.path().string();
      if (path.find("/generated/") != std::string::npos) continue;
      if (entry.is_regular_file() && is_c_or_cpp(entry.path())) files.push_back(path);
    }
  }
  return files;
}

TEST(Format, EveryCAndCppFileIsAsClangFormatMakesIt) {
  const std::vector<std::string> files = source_files();
  ASSERT_GT(files.size(), 150u) << "the source folders were not found from " << RADBIAS_SOURCE_DIR;
  std::string command = "clang-format --dry-run -Werror";
  for (const std::string& file : files) command += " '" + file + "'";
  const auto result = run_command(command);
  EXPECT_EQ(result.status, 0) << "files differ from .clang-format; run\n"
                              << "  git ls-files '*.cpp' '*.h' '*.c' | xargs clang-format -i\n"
                              << result.out;
}

TEST(Format, TheCheckFindsAMisformattedFile) {
  // The same command on a file as a careless editor leaves it must fail, so
  // that the check above can fail at all.
  const std::string path =
      radbias::testing::write_temp("misformatted.cpp", "int  f( int x ){return x+1 ;}\n");
  const std::string as_if = std::string(RADBIAS_SOURCE_DIR) + "/core/src/misformatted.cpp";
  const auto result =
      run_command("clang-format --dry-run -Werror --assume-filename='" + as_if + "' < " + path);
  EXPECT_NE(result.status, 0) << result.out;
}

}  // namespace
