#include "radbias/io/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

namespace radbias::io {

Result<bool> write_text_file(const std::string& path, const std::string& text) {
  // Readers of `path` (a replay, a script) see the old file or the whole new
  // one, never a half-written one.
  const std::string temporary_path = path + ".tmp";
  {
    std::ofstream file(temporary_path, std::ios::binary | std::ios::trunc);
    if (!file) {
      return Result<bool>::failure(path + ": cannot write file (" + std::strerror(errno) + ")");
    }
    file.write(text.data(), static_cast<std::streamsize>(text.size()));
    file.close();
    if (!file) {
      std::error_code ignored;
      std::filesystem::remove(temporary_path, ignored);
      return Result<bool>::failure(path + ": cannot write file (write failed)");
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary_path, path, error);
  if (error) {
    std::error_code ignored;
    std::filesystem::remove(temporary_path, ignored);
    return Result<bool>::failure(path + ": cannot write file (" + error.message() + ")");
  }
  return true;
}

}  // namespace radbias::io
