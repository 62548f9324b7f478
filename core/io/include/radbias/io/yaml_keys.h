// The keys of a YAML mapping in the project's files (scenarios, the
// service's configuration): a key that is not known, or one given twice, is
// an error, never a silent default or a silent choice of one of the two.
#pragma once

#include <yaml-cpp/yaml.h>

#include <optional>
#include <set>
#include <string>

namespace radbias::io {

struct KeyProblem {
  YAML::Node key;       // where it is (its Mark)
  std::string message;  // "unknown key 'x'" or "key 'x' given twice (first on line N)"
};

// The first unknown or repeated key of `map`, in file order.
inline std::optional<KeyProblem> check_keys(const YAML::Node& map,
                                            const std::set<std::string>& known) {
  std::set<std::string> seen;
  for (const auto& entry : map) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    if (!known.contains(key)) return KeyProblem{entry.first, "unknown key '" + key + "'"};
    if (!seen.insert(key).second) {
      return KeyProblem{entry.first, "key '" + key + "' given twice (first on line " +
                                         std::to_string(map[key].Mark().line + 1) + ")"};
    }
  }
  return std::nullopt;
}

}  // namespace radbias::io
