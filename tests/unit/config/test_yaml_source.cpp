#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <string>

#include "error_message.hpp"
#include "heli/config/yaml_reader.hpp"
#include "heli/config/yaml_source.hpp"

namespace heli::config {
namespace {

std::string error_of(const std::function<void()>& f) {
  return test::error_message<ConfigError>(f);
}

std::string temp_yaml(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

TEST(YamlSource, GivenWellFormedUtf8_WhenChecked_ThenAccepted) {
  // GIVEN ASCII, 2-, 3- and 4-byte sequences (é, €, U+10FFFF) and a BOM
  const std::string text = "\xEF\xBB\xBFname: caf\xC3\xA9 \xE2\x82\xAC \xF4\x8F\xBF\xBF\n";
  // WHEN checked THEN no error
  EXPECT_EQ(error_of([&] { check_utf8("f.yaml", text); }), "");
}

TEST(YamlSource, GivenMalformedUtf8_WhenChecked_ThenLineColumnAndByteNamed) {
  // GIVEN a stray byte, a truncated sequence, an overlong '/', a surrogate and U+110000, each on
  // line 2 after "b: x"
  const char* bad[] = {"\xFF", "\xC3", "\xC0\xAF", "\xED\xA0\x80", "\xF4\x90\x80\x80"};
  const char* first_byte[] = {"0xff", "0xc3", "0xc0", "0xed", "0xf4"};
  for (std::size_t i = 0; i < std::size(bad); ++i) {
    const std::string text = std::string("a: 1\nb: x") + bad[i] + "\n";
    // WHEN checked
    const std::string m = error_of([&] { check_utf8("s.yaml", text); });
    // THEN "s.yaml: line 2, column 5: invalid UTF-8 (byte 0x..), accepted: UTF-8 text"
    EXPECT_EQ(m, std::string("s.yaml: line 2, column 5: invalid UTF-8 (byte ") + first_byte[i] +
                     "), accepted: UTF-8 text")
        << i;
  }
}

TEST(YamlSource, GivenKeyTwiceInNestedMapping_WhenChecked_ThenPathAndBothLinesNamed) {
  // GIVEN rates.plant_hz on lines 3 and 4 (yaml-cpp keeps both; node[key] gives the first)
  const YAML::Node root = YAML::Load("name: x\nrates:\n  plant_hz: 1000\n  plant_hz: 500\n");
  // WHEN checked
  const std::string m = error_of([&] { check_unique_keys("s.yaml", root); });
  // THEN the field, both lines and what is accepted are named
  EXPECT_EQ(m, "s.yaml: rates.plant_hz: given twice (lines 3 and 4), accepted: each field once");
}

TEST(YamlSource, GivenKeyTwiceInsideAListOrQuoted_WhenChecked_ThenRefused) {
  // GIVEN a duplicate inside a list element (flow style), and one key once quoted
  const YAML::Node list = YAML::Load("refs:\n  - {type: step, type: ramp}\n");
  const YAML::Node quoted = YAML::Load("seed: 1\n\"seed\": 2\n");
  // WHEN checked THEN both are refused, the list element by index
  EXPECT_NE(error_of([&] { check_unique_keys("f", list); }).find("refs[0].type: given twice"),
            std::string::npos);
  EXPECT_NE(error_of([&] { check_unique_keys("f", quoted); }).find("seed: given twice"),
            std::string::npos);
}

TEST(YamlSource, GivenSameKeyInSiblingMappingsAndAliases_WhenChecked_ThenAccepted) {
  // GIVEN the same key in two different mappings, and a mapping reused through an alias
  const YAML::Node root =
      YAML::Load("roll: {td: {r: 1}}\npitch: {td: {r: 2}}\nbase: &b {k: 1}\nyaw: *b\n");
  // WHEN checked THEN no error
  EXPECT_EQ(error_of([&] { check_unique_keys("f", root); }), "");
}

TEST(YamlSource, GivenNestedAliasBomb_WhenChecked_ThenFinishesAndAccepts) {
  // GIVEN 40 levels each naming the previous twice (2^40 paths if every alias were walked)
  std::string text = "l0: &a0 {x: 1}\n";
  for (int i = 1; i <= 40; ++i) {
    text += "l" + std::to_string(i) + ": &a" + std::to_string(i) + " [*a" + std::to_string(i - 1) +
            ", *a" + std::to_string(i - 1) + "]\n";
  }
  const YAML::Node root = YAML::Load(text);
  // WHEN checked THEN it returns (each shared node visited once) without an error
  EXPECT_EQ(error_of([&] { check_unique_keys("f", root); }), "");
}

TEST(YamlSource, GivenFileWithDuplicateOrBadUtf8_WhenLoaded_ThenLoadFileRefusesIt) {
  // GIVEN files a loader would read: a duplicated top-level field, and a Latin-1 'é'
  const std::string dup = temp_yaml("dup.yaml", "duration_s: 20\nname: x\nduration_s: 5\n");
  const std::string latin1 = temp_yaml("latin1.yaml", "name: caf\xE9\n");
  // WHEN loaded through YamlNode::load_file (every loader's entry)
  const std::string m_dup = error_of([&] { YamlNode::load_file(dup); });
  const std::string m_utf = error_of([&] { YamlNode::load_file(latin1); });
  // THEN both are refused naming the file
  EXPECT_EQ(m_dup, dup + ": duration_s: given twice (lines 1 and 3), accepted: each field once");
  EXPECT_EQ(m_utf, latin1 + ": line 1, column 10: invalid UTF-8 (byte 0xe9), accepted: UTF-8 text");
}

}  // namespace
}  // namespace heli::config
