#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <functional>
#include <string>

#include "error_message.hpp"
#include "heli/config/yaml_reader.hpp"

namespace heli::config {
namespace {

// Writes `text` to a temporary YAML file and returns its path.
std::string temp_yaml(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

std::string error_of(const std::function<void()>& f) {
  return test::error_message<ConfigError>(f);
}

TEST(YamlReader, GivenMissingFile_WhenLoaded_ThenErrorNamesFile) {
  const std::string msg = error_of([] { YamlNode::load_file("/nonexistent/x.yaml"); });
  EXPECT_NE(msg.find("/nonexistent/x.yaml"), std::string::npos);
}

TEST(YamlReader, GivenSyntaxError_WhenLoaded_ThenErrorNamesFileAndLine) {
  const std::string path = temp_yaml("bad_syntax.yaml", "a: 1\nb: [1, 2\n");
  const std::string msg = error_of([&] { YamlNode::load_file(path); });
  EXPECT_NE(msg.find(path), std::string::npos);
  EXPECT_NE(msg.find("line"), std::string::npos);
}

TEST(YamlReader, GivenNestedValues_WhenRead_ThenErrorsNameFullPathValueAndRange) {
  // GIVEN a nested mapping with a value out of range, a non-number and an unknown key
  const std::string path =
      temp_yaml("nested.yaml", "rotor:\n  radius_m: 5.0\n  chord_m: wide\n  colour: red\n");
  const YamlNode root = YamlNode::load_file(path);
  const YamlNode rotor = root.child("rotor");
  // WHEN / THEN each error names file, field path, value and what is accepted
  const std::string range = error_of([&] { rotor.number_in("radius_m", 0.1, 2.0); });
  EXPECT_NE(range.find(path + ": rotor.radius_m: got 5"), std::string::npos) << range;
  EXPECT_NE(range.find("accepted: 0.1 to 2"), std::string::npos) << range;
  const std::string nan = error_of([&] { rotor.number("chord_m"); });
  EXPECT_NE(nan.find("rotor.chord_m: expected a number, got 'wide'"), std::string::npos) << nan;
  const std::string unknown = error_of([&] { rotor.expect_only({"radius_m", "chord_m"}); });
  EXPECT_NE(unknown.find("rotor.colour: unknown field"), std::string::npos) << unknown;
  const std::string missing = error_of([&] { rotor.number("blades"); });
  EXPECT_NE(missing.find("rotor.blades: missing"), std::string::npos) << missing;
}

TEST(YamlReader, GivenInfiniteOrChoice_WhenRead_ThenRejectedWithAcceptedValues) {
  const std::string path = temp_yaml("values.yaml", "x: .inf\nmode: fast\nn: 2.5\n");
  const YamlNode root = YamlNode::load_file(path);
  EXPECT_NE(error_of([&] { root.number("x"); }).find("finite"), std::string::npos);
  EXPECT_NE(error_of([&] {
              root.choice("mode", {"linear", "nonlinear"});
            }).find("accepted: linear, nonlinear"),
            std::string::npos);
  EXPECT_NE(error_of([&] { root.integer_in("n", 0, 10); }).find("whole number"), std::string::npos);
  EXPECT_DOUBLE_EQ(root.number_or("absent", 7.0), 7.0);
}

// Found by fuzz_helicopter / fuzz_study_plan: a list or mapping as a key made expect_only()
// throw yaml-cpp's bare "bad conversion", without the file or the field.
TEST(YamlReader, GivenKeyThatIsNotText_WhenCheckedForUnknownFields_ThenConfigErrorNamesFile) {
  // GIVEN a mapping whose second key is a list and a file whose nested key is a mapping
  const std::string path = temp_yaml("list_key.yaml", "rotor:\n  radius_m: 1\n  ? [1, 2]\n  : 3\n");
  const YamlNode rotor = YamlNode::load_file(path).child("rotor");
  const std::string map_path = temp_yaml("map_key.yaml", "? {a: 1}\n: 2\n");
  const YamlNode map_root = YamlNode::load_file(map_path);
  // WHEN the fields are checked THEN the error is a ConfigError naming the file, the path and
  // what a key must be
  std::string msg;
  EXPECT_NO_THROW(msg = error_of([&] { rotor.expect_only({"radius_m"}); }));
  EXPECT_NE(msg.find(path + ": rotor: got a list as a key, accepted: field names"),
            std::string::npos)
      << msg;
  EXPECT_NO_THROW(msg = error_of([&] { map_root.expect_only({"a"}); }));
  EXPECT_NE(msg.find(map_path + ": "), std::string::npos) << msg;
  EXPECT_NE(msg.find("got a mapping as a key"), std::string::npos) << msg;
}

}  // namespace
}  // namespace heli::config
