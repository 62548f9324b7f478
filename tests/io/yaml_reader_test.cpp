// The YAML reading layer (core/io/include/radbias/io/yaml_reader.h): keys
// given twice found at any depth, numbers finite, integers in their range,
// every message "FILE:LINE: reason".
#include "radbias/io/yaml_reader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "../temp_file.h"

namespace radbias::io {
namespace {

// The message of what parse(reader, root) of `text` throws, or "" if nothing.
template <typename Parse>
std::string problem(const std::string& text, Parse parse) {
  const Result<bool> read =
      read_yaml_text<bool>(text, "f.yaml", [&](const YamlReader& reader, const YAML::Node& root) {
        parse(reader, root);
        return true;
      });
  return read.ok() ? std::string() : read.error();
}

TEST(LoadYamlTest, AKeyGivenTwiceIsRefusedAtItsSecondLine) {
  const Result<YAML::Node> top = load_yaml_text("a: 1\nb: 2\na: 3\n", "f.yaml");
  ASSERT_FALSE(top.ok());
  EXPECT_EQ(top.error(), "f.yaml:3: key 'a' given twice (first on line 1)");
  // Nested, in a list's mapping, and in flow style.
  const Result<YAML::Node> nested =
      load_yaml_text("x:\n  - {id: 1, lat: 2}\n  - id: 2\n    lat: 3\n    lat: 4\n", "f.yaml");
  ASSERT_FALSE(nested.ok());
  EXPECT_EQ(nested.error(), "f.yaml:5: key 'lat' given twice (first on line 4)");
  const Result<YAML::Node> flow = load_yaml_text("x: {a: 1,\n    a: 2}\n", "f.yaml");
  ASSERT_FALSE(flow.ok());
  EXPECT_EQ(flow.error(), "f.yaml:2: key 'a' given twice (first on line 1)");
  // The node API alone would answer the first value and drop the second.
  EXPECT_EQ(YAML::Load("a: 1\na: 3\n")["a"].Scalar(), "1");
}

TEST(LoadYamlTest, TheSameKeyInDifferentMappingsAndAsAValueIsFine) {
  const Result<YAML::Node> read = load_yaml_text(
      "radars:\n  - {id: 1, id_text: id}\n  - id: 2\n    sub: {id: 3}\nid: [id, id]\n", "f.yaml");
  ASSERT_TRUE(read.ok()) << read.error();
  EXPECT_EQ((*read)["radars"][1]["sub"]["id"].Scalar(), "3");
  // A mapping as a key, then scalars again: keys and values stay in turn.
  const Result<YAML::Node> complex = load_yaml_text("? {k: 1}\n: v\nk: 2\n", "f.yaml");
  ASSERT_TRUE(complex.ok()) << complex.error();
}

TEST(LoadYamlTest, BadTextAndAMissingFileAreNamed) {
  const Result<YAML::Node> bad = load_yaml_text("a: [1, 2\n", "f.yaml");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().rfind("f.yaml:", 0), 0u) << bad.error();
  EXPECT_NE(bad.error().find("invalid YAML"), std::string::npos) << bad.error();
  const Result<YAML::Node> missing = load_yaml_file("/nonexistent/radbias/f.yaml");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error(), "/nonexistent/radbias/f.yaml: cannot open file");
  const std::string path = testing::write_temp("twice.yaml", "k: 1\n\nk: 2\n");
  const Result<YAML::Node> twice = load_yaml_file(path);
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error(), path + ":3: key 'k' given twice (first on line 1)");
}

TEST(YamlReaderTest, NumbersAreFiniteAndWhollyNumbers) {
  const auto number = [](const std::string& text) {
    return problem("\nv: " + text + "\n", [](const YamlReader& reader, const YAML::Node& root) {
      reader.number(root["v"], "v");
    });
  };
  EXPECT_EQ(number("1.5"), "");
  EXPECT_EQ(number("+7"), "");
  EXPECT_EQ(number("-2e3"), "");
  for (const char* non_finite : {".nan", ".NaN", ".inf", "-.Inf", "+.INF", "nan", "inf", "-inf"}) {
    EXPECT_EQ(number(non_finite),
              std::string("f.yaml:2: v must be a finite number (got '") + non_finite + "')");
  }
  EXPECT_EQ(number("1e999"), "f.yaml:2: v is out of range (got '1e999')");
  EXPECT_EQ(number("12 m"), "f.yaml:2: v must be a number (got '12 m')");
  EXPECT_EQ(number("0x10"), "f.yaml:2: v must be a number (got '0x10')");
  EXPECT_EQ(number("[1]"), "f.yaml:2: v must be a number (got a list)");
  EXPECT_EQ(number("~"), "f.yaml:2: v must be a number (got nothing)");
  const auto ranged = [](const std::string& text, bool positive) {
    return problem(
        "v: " + text + "\n", [positive](const YamlReader& reader, const YAML::Node& root) {
          positive ? reader.positive(root["v"], "v") : reader.non_negative(root["v"], "v");
        });
  };
  EXPECT_EQ(ranged("0", true), "f.yaml:1: v must be > 0 (got '0')");
  EXPECT_EQ(ranged("0", false), "");
  EXPECT_EQ(ranged("-1e-300", false), "f.yaml:1: v must be >= 0 (got '-1e-300')");
}

TEST(YamlReaderTest, IntegersAreInTheirRange) {
  const auto integer = [](const std::string& text, bool hexadecimal) {
    std::int64_t value = 0;
    const std::string message =
        problem("v: " + text + "\n", [&](const YamlReader& reader, const YAML::Node& root) {
          value = reader.integer(root["v"], "v", -3, 300, hexadecimal);
        });
    return message.empty() ? std::to_string(value) : message;
  };
  EXPECT_EQ(integer("-3", false), "-3");
  EXPECT_EQ(integer("300", false), "300");
  EXPECT_EQ(integer("301", false), "f.yaml:1: v must be an integer in -3..300 (got '301')");
  EXPECT_EQ(integer("-4", false), "f.yaml:1: v must be an integer in -3..300 (got '-4')");
  EXPECT_EQ(integer("1.5", false), "f.yaml:1: v must be an integer in -3..300 (got '1.5')");
  EXPECT_EQ(integer("99999999999999999999", false),
            "f.yaml:1: v must be an integer in -3..300 (got '99999999999999999999')");
  EXPECT_EQ(integer("0x10", false), "f.yaml:1: v must be an integer in -3..300 (got '0x10')");
  EXPECT_EQ(integer("0x10", true), "16");
  EXPECT_EQ(integer("0x1000", true),
            "f.yaml:1: v must be an integer in -3..300 (decimal, or hexadecimal after 0x) (got "
            "'0x1000')");
  const auto seed = [](const std::string& text) {
    std::uint64_t value = 0;
    const std::string message =
        problem("v: " + text + "\n", [&](const YamlReader& reader, const YAML::Node& root) {
          value = reader.unsigned_integer(root["v"], "v");
        });
    return message.empty() ? std::to_string(value) : message;
  };
  EXPECT_EQ(seed("18446744073709551615"), "18446744073709551615");
  EXPECT_EQ(seed("18446744073709551616"),
            "f.yaml:1: v must be an integer in 0..2^64-1 (got '18446744073709551616')");
  EXPECT_EQ(seed("-1"), "f.yaml:1: v must be an integer in 0..2^64-1 (got '-1')");
}

TEST(YamlReaderTest, KeysStringsAndBooleans) {
  EXPECT_EQ(problem("a: 1\nb: 2\n",
                    [](const YamlReader& reader, const YAML::Node& root) {
                      reader.check_keys(root, {"a"}, "top: ");
                    }),
            "f.yaml:2: top: unknown key 'b'");
  EXPECT_EQ(problem("m:\n  a: 1\n",
                    [](const YamlReader& reader, const YAML::Node& root) {
                      reader.required(root["m"], "b", "m: ");
                    }),
            "f.yaml:2: m: missing key 'b'");
  EXPECT_EQ(problem("a: [x]\n", [](const YamlReader& reader,
                                   const YAML::Node& root) { reader.text(root["a"], "a"); }),
            "f.yaml:1: a must be a string (got a list)");
  EXPECT_EQ(problem("a: yes\n", [](const YamlReader& reader,
                                   const YAML::Node& root) { reader.boolean(root["a"], "a"); }),
            "f.yaml:1: a must be true or false (got 'yes')");
  EXPECT_EQ(problem("a: false\n",
                    [](const YamlReader& reader, const YAML::Node& root) {
                      EXPECT_FALSE(reader.boolean(root["a"], "a"));
                    }),
            "");
  // What yaml-cpp throws on a tree used wrongly is a message too.
  EXPECT_EQ(
      problem("a: [1]\n", [](const YamlReader&, const YAML::Node& root) { root["a"].as<int>(); })
          .rfind("f.yaml:1: ", 0),
      0u);
}

}  // namespace
}  // namespace radbias::io
