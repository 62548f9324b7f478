// The tests' one way to put a text in a file of their own (GoogleTest's
// temporary directory), for readers that take a path.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

namespace radbias::testing {

// Writes `text` to `name` in the temporary directory; its path.
inline std::string write_temp(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace radbias::testing
