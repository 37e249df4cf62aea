// unit.config.model_yaml: the helicopter parameter loader and the shipped X-Cell file.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "error_message.hpp"
#include "heli/config/model_yaml.hpp"
#include "heli/config/yaml_reader.hpp"

namespace heli::config {
namespace {

const std::string kShipped = std::string(HELI_DEPLOY_DIR) + "/config/helicopter/xcell60.yaml";

std::string read_all(const std::string& file) {
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Writes the shipped file with one textual replacement to a temporary file; returns its path.
std::string variant(const std::string& name, const std::string& from, const std::string& to) {
  std::string text = read_all(kShipped);
  const std::size_t pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << "test setup: '" << from << "' not in the shipped file";
  if (pos != std::string::npos) text.replace(pos, from.size(), to);
  const std::string path = ::testing::TempDir() + "heli_model_yaml_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

std::string load_error(const std::string& file) {
  return test::error_message<ConfigError>([&] { load_helicopter_params(file); });
}

TEST(ModelYaml, GivenShippedXcellFile_WhenLoaded_ThenEqualsBuiltInParams) {
  // GIVEN the shipped file WHEN loaded THEN it equals xcell60_params() field for field
  const model::HelicopterParams p = load_helicopter_params(kShipped);
  EXPECT_TRUE(p == model::xcell60_params());
}

TEST(ModelYaml, GivenUnknownKey_WhenLoaded_ThenErrorNamesFileAndField) {
  // GIVEN a misspelt key inside main_rotor
  const std::string f = variant("unknown", "  chord_m: 0.058", "  cord_m: 0.058");
  // WHEN loaded THEN the error names the file and main_rotor.cord_m
  const std::string m = load_error(f);
  EXPECT_NE(m.find(f), std::string::npos) << m;
  EXPECT_NE(m.find("main_rotor.cord_m"), std::string::npos) << m;
  std::remove(f.c_str());
}

TEST(ModelYaml, GivenMissingField_WhenLoaded_ThenErrorNamesFileAndField) {
  // GIVEN the servo time constant removed
  const std::string f = variant(
      "missing",
      "  time_constant_s: 0.025         # [s] assumed (digital RC servos, 0.02-0.03 s)\n", "");
  // WHEN loaded THEN the error names the file and servo.time_constant_s as missing
  const std::string m = load_error(f);
  EXPECT_NE(m.find(f), std::string::npos) << m;
  EXPECT_NE(m.find("servo.time_constant_s"), std::string::npos) << m;
  EXPECT_NE(m.find("missing"), std::string::npos) << m;
  std::remove(f.c_str());
}

TEST(ModelYaml, GivenNegativeRadius_WhenLoaded_ThenValidateErrorCarriesFileAndField) {
  // GIVEN a negative main-rotor radius
  const std::string f = variant("negative", "  radius_m: 0.775", "  radius_m: -1");
  // WHEN loaded THEN validate()'s message is prefixed with the file
  const std::string m = load_error(f);
  EXPECT_EQ(m, f + ": main_rotor.radius_m: got -1, accepted: > 0");
  std::remove(f.c_str());
}

TEST(ModelYaml, GivenBadSpinChoice_WhenLoaded_ThenAcceptedValuesListed) {
  // GIVEN an invalid spin direction WHEN loaded THEN the accepted values are listed
  const std::string f = variant("spin", "spin: ccw_from_above", "spin: sideways");
  const std::string m = load_error(f);
  EXPECT_NE(m.find("main_rotor.spin"), std::string::npos) << m;
  EXPECT_NE(m.find("cw_from_above"), std::string::npos) << m;
  std::remove(f.c_str());
}

}  // namespace
}  // namespace heli::config
