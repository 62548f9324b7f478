// The readers' tests' one check of a refused file: the message names the
// file and the line, "PATH:LINE: ", and says why.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "radbias/result.h"

namespace radbias::testing {

// The read failed with a message that starts with "PATH:LINE: " and
// contains `reason`.
template <typename T>
::testing::AssertionResult fails_at(const Result<T>& result, const std::string& path, int line,
                                    const std::string& reason) {
  if (result.ok()) return ::testing::AssertionFailure() << "read succeeded";
  const std::string prefix = path + ":" + std::to_string(line) + ": ";
  if (result.error().rfind(prefix, 0) != 0 || result.error().find(reason) == std::string::npos) {
    return ::testing::AssertionFailure()
           << "message '" << result.error() << "' does not start with '" << prefix
           << "' and contain '" << reason << "'";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace radbias::testing
