// radbias-throughput's default service path and --rates (args.h).
#include "args.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <system_error>

#include "radbias/idl/bus.h"

namespace radbias::tools::throughput {

namespace fs = std::filesystem;

std::string default_service_path() {
  const fs::path directory = radbias::bus::executable_directory();
  const fs::path beside = directory / "radbias-service";
  const fs::path build_tree = directory / ".." / ".." / "service" / "radbias-service";
  std::error_code error;
  if (!fs::exists(beside, error) && fs::exists(build_tree, error)) {
    return build_tree.lexically_normal().string();
  }
  return beside.string();
}

std::optional<std::vector<double>> parse_rates(const std::string& text) {
  std::vector<double> rates;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    double rate = 0.0;
    const auto [end, error] = std::from_chars(item.data(), item.data() + item.size(), rate);
    if (error != std::errc() || end != item.data() + item.size() || !(rate > 0.0) ||
        !std::isfinite(rate)) {
      return std::nullopt;
    }
    rates.push_back(rate);
  }
  if (rates.empty()) return std::nullopt;
  return rates;
}

}  // namespace radbias::tools::throughput
