#include "radbias/io/yaml_reader.h"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string_view>
#include <system_error>
#include <vector>

namespace radbias::io {
namespace {

// Walks the parse events of one document and finds the first mapping key
// given twice: the node API keeps both entries but answers the first, so a
// second value would be dropped without a word. Only scalar keys are
// compared (the project's files have no other).
class DuplicateKeyFinder : public YAML::EventHandler {
 public:
  struct Duplicate {
    std::string key;
    int line = 0;        // of the second, from 1
    int first_line = 0;  // of the first
  };

  const std::optional<Duplicate>& duplicate() const { return duplicate_; }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "~", true); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, "", false); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, value, true);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark, "", false);
    frames_.push_back(Frame{false, true, {}});
  }
  void OnSequenceEnd() override { frames_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark, "", false);
    frames_.push_back(Frame{true, true, {}});
  }
  void OnMapEnd() override { frames_.pop_back(); }

 private:
  struct Frame {
    bool is_map;
    bool expects_key;                  // maps: the next node is a key
    std::map<std::string, int> lines;  // maps: scalar key -> its line, from 1
  };

  // A node begins at `mark`; in a mapping it is a key or a value in turn.
  void node(const YAML::Mark& mark, const std::string& scalar, bool is_scalar) {
    if (frames_.empty() || !frames_.back().is_map) return;
    Frame& frame = frames_.back();
    const bool is_key = frame.expects_key;
    frame.expects_key = !frame.expects_key;
    if (!is_key || !is_scalar || duplicate_) return;
    const auto [it, inserted] = frame.lines.emplace(scalar, mark.line + 1);
    if (!inserted) duplicate_ = Duplicate{scalar, mark.line + 1, it->second};
  }

  std::vector<Frame> frames_;
  std::optional<Duplicate> duplicate_;
};

std::string line_prefix(const std::string& name, const YAML::Mark& mark) {
  if (mark.is_null()) return name + ": ";
  return name + ":" + std::to_string(mark.line + 1) + ": ";
}

// A number or the reason it is not one.
struct ParsedNumber {
  std::optional<double> value;
  std::string reason;  // set when value is empty
};

ParsedNumber parse_number(std::string_view text) {
  // YAML's own spellings of the non-finite values (1.2, 10.2.1.4).
  static constexpr std::string_view kNonFinite[] = {".nan",  ".NaN",  ".NAN",  ".inf",
                                                    ".Inf",  ".INF",  "+.inf", "+.Inf",
                                                    "+.INF", "-.inf", "-.Inf", "-.INF"};
  for (std::string_view spelling : kNonFinite) {
    if (text == spelling) return {std::nullopt, "must be a finite number"};
  }
  // YAML allows an explicit plus sign; from_chars does not.
  if (text.size() > 1 && text.front() == '+' && text[1] != '-') text.remove_prefix(1);
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, value);
  if (ec == std::errc::result_out_of_range && ptr == end) return {std::nullopt, "is out of range"};
  if (ec != std::errc() || ptr != end) return {std::nullopt, "must be a number"};
  if (!std::isfinite(value)) return {std::nullopt, "must be a finite number"};
  return {value, ""};
}

}  // namespace

Result<YAML::Node> load_yaml_text(const std::string& text, const std::string& name) {
  using R = Result<YAML::Node>;
  try {
    DuplicateKeyFinder finder;
    std::istringstream stream(text);
    YAML::Parser parser(stream);
    parser.HandleNextDocument(finder);
    if (const auto& duplicate = finder.duplicate()) {
      return R::failure(name + ":" + std::to_string(duplicate->line) + ": key '" + duplicate->key +
                        "' given twice (first on line " + std::to_string(duplicate->first_line) +
                        ")");
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    return R::failure(line_prefix(name, e.mark) + "invalid YAML: " + e.msg);
  } catch (const std::exception& e) {
    return R::failure(name + ": " + e.what());
  }
}

Result<YAML::Node> load_yaml_file(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) return Result<YAML::Node>::failure(path + ": cannot open file");
  std::ostringstream contents;
  contents << file.rdbuf();
  if (file.bad()) return Result<YAML::Node>::failure(path + ": cannot read file");
  return load_yaml_text(contents.str(), path);
}

std::string YamlReader::at(const YAML::Node& node) const {
  if (!node.IsDefined() || node.Mark().is_null()) return path_;
  return path_ + ":" + std::to_string(node.Mark().line + 1);
}

void YamlReader::fail(const YAML::Node& node, const std::string& reason) const {
  throw YamlError{at(node) + ": " + reason};
}

void YamlReader::check_keys(const YAML::Node& map, const std::set<std::string>& known,
                            const std::string& context) const {
  for (const auto& entry : map) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : std::string();
    if (!known.contains(key)) fail(entry.first, context + "unknown key '" + key + "'");
  }
}

YAML::Node YamlReader::required(const YAML::Node& map, const std::string& key,
                                const std::string& context) const {
  const YAML::Node value = map[key];
  if (!value.IsDefined() || value.IsNull()) fail(map, context + "missing key '" + key + "'");
  return value;
}

std::string YamlReader::text(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a string (got " + kind_of(node) + ")");
  return node.Scalar();
}

double YamlReader::number(const YAML::Node& node, const std::string& what) const {
  if (!node.IsScalar()) fail(node, what + " must be a number (got " + kind_of(node) + ")");
  const ParsedNumber parsed = parse_number(node.Scalar());
  if (!parsed.value) fail(node, what + " " + parsed.reason + " (got " + kind_of(node) + ")");
  return *parsed.value;
}

double YamlReader::positive(const YAML::Node& node, const std::string& what) const {
  const double value = number(node, what);
  if (!(value > 0.0)) fail(node, what + " must be > 0 (got " + kind_of(node) + ")");
  return value;
}

double YamlReader::non_negative(const YAML::Node& node, const std::string& what) const {
  const double value = number(node, what);
  if (!(value >= 0.0)) fail(node, what + " must be >= 0 (got " + kind_of(node) + ")");
  return value;
}

std::int64_t YamlReader::integer(const YAML::Node& node, const std::string& what, std::int64_t min,
                                 std::int64_t max, bool hexadecimal) const {
  const std::string digits = node.IsScalar() ? node.Scalar() : std::string();
  const bool is_hex = hexadecimal && digits.size() > 2 && digits[0] == '0' &&
                      (digits[1] == 'x' || digits[1] == 'X');
  const char* begin = digits.data() + (is_hex ? 2 : 0);
  const char* end = digits.data() + digits.size();
  std::int64_t value = 0;
  const auto [ptr, ec] = std::from_chars(begin, end, value, is_hex ? 16 : 10);
  if (!node.IsScalar() || digits.empty() || ec != std::errc() || ptr != end || value < min ||
      value > max) {
    fail(node, what + " must be an integer in " + std::to_string(min) + ".." + std::to_string(max) +
                   (hexadecimal ? " (decimal, or hexadecimal after 0x)" : "") + " (got " +
                   kind_of(node) + ")");
  }
  return value;
}

std::uint64_t YamlReader::unsigned_integer(const YAML::Node& node, const std::string& what) const {
  const std::string digits = node.IsScalar() ? node.Scalar() : std::string();
  std::uint64_t value = 0;
  const char* end = digits.data() + digits.size();
  const auto [ptr, ec] = std::from_chars(digits.data(), end, value);
  if (digits.empty() || ec != std::errc() || ptr != end) {
    fail(node, what + " must be an integer in 0..2^64-1 (got " + kind_of(node) + ")");
  }
  return value;
}

bool YamlReader::boolean(const YAML::Node& node, const std::string& what) const {
  if (node.IsScalar() && node.Scalar() == "true") return true;
  if (node.IsScalar() && node.Scalar() == "false") return false;
  fail(node, what + " must be true or false (got " + kind_of(node) + ")");
}

std::string YamlReader::kind_of(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  // A long scalar is a file of something else (a CSV passed as sites): its
  // beginning says which, the rest would bury the message.
  constexpr std::size_t kMaxShown = 60;
  const std::string& text = node.Scalar();
  if (text.size() > kMaxShown) return "'" + text.substr(0, kMaxShown) + "...'";
  return "'" + text + "'";
}

}  // namespace radbias::io
