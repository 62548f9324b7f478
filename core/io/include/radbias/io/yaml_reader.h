// The one way the project's YAML files are read: the sites file, scenarios,
// the service's configuration and the gateway's. A file is loaded with every
// mapping checked for a key given twice (yaml-cpp keeps both and answers the
// first, so the second would be dropped without a word); its values are then
// taken by kind (known keys, finite numbers, integers in a range, strings,
// booleans), and every problem reads "FILE:LINE: message".
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <exception>
#include <set>
#include <string>
#include <utility>

#include "radbias/result.h"

namespace radbias::io {

// A problem in a YAML file, already "FILE:LINE: message" ("FILE: message"
// where no line is known). YamlReader's checks throw it so that a nested
// parse stops at the first problem; read_yaml_file and read_yaml_text (below)
// turn it into a failed Result, and it leaves no reader of a file.
struct YamlError {
  std::string message;
};

// The first document of `text`, `name` standing for the file in messages.
// Fails with "NAME:LINE: invalid YAML: ..." or, for a key given twice in any
// mapping, "NAME:LINE: key 'K' given twice (first on line N)" at the second.
Result<YAML::Node> load_yaml_text(const std::string& text, const std::string& name);

// The same for the file at `path`; "PATH: cannot open file" if it cannot be
// read.
Result<YAML::Node> load_yaml_file(const std::string& path);

// The checks of one file's values. `what` names a value in messages
// ("radar 1: lat_deg", "estimator.min_deg"); `context` prefixes the messages
// about a mapping ("target 101: ", "" at the top level).
class YamlReader {
 public:
  explicit YamlReader(std::string path) : path_(std::move(path)) {}

  const std::string& path() const { return path_; }

  // "PATH:LINE" of a node (lines from 1), or "PATH" for one without a mark.
  std::string at(const YAML::Node& node) const;

  // Throws YamlError{at(node) + ": " + reason}.
  [[noreturn]] void fail(const YAML::Node& node, const std::string& reason) const;

  // The first key of `map` that is not in `known`, in file order, is an
  // error at its line: "CONTEXTunknown key 'K'".
  void check_keys(const YAML::Node& map, const std::set<std::string>& known,
                  const std::string& context) const;

  // The value of a key that must be there; a missing (or empty) one is
  // reported at the line of the mapping: "CONTEXTmissing key 'K'".
  YAML::Node required(const YAML::Node& map, const std::string& key,
                      const std::string& context) const;

  // A scalar as it is written.
  std::string text(const YAML::Node& node, const std::string& what) const;

  // A finite number. YAML's .nan and .inf (any spelling) and nan, inf are
  // refused ("WHAT must be a finite number (got '.nan')"), as is text that is
  // not wholly a number. Read locale-independently and exactly (from_chars);
  // an explicit plus sign is allowed.
  double number(const YAML::Node& node, const std::string& what) const;
  double positive(const YAML::Node& node, const std::string& what) const;      // > 0
  double non_negative(const YAML::Node& node, const std::string& what) const;  // >= 0

  // An integer in [min, max], in decimal (with `hexadecimal`, also 0x...):
  // "1.5", "-1" against min 0, "0x10" without it and values out of the range
  // are refused with "WHAT must be an integer in MIN..MAX (got 'TEXT')".
  std::int64_t integer(const YAML::Node& node, const std::string& what, std::int64_t min,
                       std::int64_t max, bool hexadecimal = false) const;

  // An integer in 0..2^64-1, in decimal (a seed).
  std::uint64_t unsigned_integer(const YAML::Node& node, const std::string& what) const;

  // true or false, written so.
  bool boolean(const YAML::Node& node, const std::string& what) const;

  // What a node holds, for messages: "nothing", "a list", "a mapping" or
  // the scalar quoted (its first 60 characters).
  static std::string kind_of(const YAML::Node& node);

 private:
  std::string path_;
};

// Loads the file at `path` and runs parse(reader, root) on it, T parse(const
// YamlReader&, const YAML::Node&). Every problem, the parse's YamlError and
// whatever yaml-cpp throws on a malformed tree included, becomes a failure
// "PATH:LINE: message".
template <typename T, typename Parse>
Result<T> read_yaml_file(const std::string& path, Parse&& parse);

// The same on YAML text already in memory; `name` stands for the file.
template <typename T, typename Parse>
Result<T> read_yaml_text(const std::string& text, const std::string& name, Parse&& parse);

// Runs parse(reader, root), turning what it throws into a failure.
template <typename T, typename Parse>
Result<T> parse_yaml(const YamlReader& reader, const YAML::Node& root, Parse&& parse) {
  try {
    return Result<T>(parse(reader, root));
  } catch (const YamlError& error) {
    return Result<T>::failure(error.message);
  } catch (const YAML::Exception& error) {
    if (error.mark.is_null()) return Result<T>::failure(reader.path() + ": " + error.msg);
    return Result<T>::failure(reader.path() + ":" + std::to_string(error.mark.line + 1) + ": " +
                              error.msg);
  } catch (const std::exception& error) {
    return Result<T>::failure(reader.path() + ": " + error.what());
  }
}

template <typename T, typename Parse>
Result<T> read_yaml_file(const std::string& path, Parse&& parse) {
  Result<YAML::Node> root = load_yaml_file(path);
  if (!root) return Result<T>::failure(root.error());
  return parse_yaml<T>(YamlReader(path), *root, std::forward<Parse>(parse));
}

template <typename T, typename Parse>
Result<T> read_yaml_text(const std::string& text, const std::string& name, Parse&& parse) {
  Result<YAML::Node> root = load_yaml_text(text, name);
  if (!root) return Result<T>::failure(root.error());
  return parse_yaml<T>(YamlReader(name), *root, std::forward<Parse>(parse));
}

}  // namespace radbias::io
