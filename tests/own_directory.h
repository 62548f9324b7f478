// A test's own directory, for tests that write files: under GoogleTest's
// temporary directory, named after the test's suite, its name (parameters
// included) and the process, so that tests may run in parallel (ctest -j)
// and beside the same tests of another checkout; empty when the test
// starts, removed when it ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

namespace radbias::testing {

class OwnDirectoryTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const ::testing::TestInfo* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = std::string(info->test_suite_name()) + "_" + info->name();
    for (char& c : name) {
      if (c == '/') c = '_';
    }
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("radbias_" + name + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }

  // The path of `name` in the directory.
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  // Writes `text` to `name` in the directory, byte for byte; its path.
  std::string write(const std::string& name, const std::string& text) const {
    std::string file_path = path(name);
    std::ofstream(file_path, std::ios::binary) << text;
    return file_path;
  }

  std::filesystem::path dir_;
};

}  // namespace radbias::testing
