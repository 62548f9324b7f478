// Writing a whole text file (the CSV, YAML and JSON writers, the tools'
// reports).
#pragma once

#include <string>

#include "radbias/result.h"

namespace radbias::io {

// Writes `text` to `path` through a temporary file renamed over it: readers
// of `path` (a replay, a script) see the old file or the whole new one, never
// a half-written one. Fails with "PATH: cannot write file (reason)".
Result<bool> write_text_file(const std::string& path, const std::string& text);

}  // namespace radbias::io
