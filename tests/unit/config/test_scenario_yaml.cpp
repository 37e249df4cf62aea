#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "error_message.hpp"
#include "heli/config/scenario_yaml.hpp"
#include "heli/config/yaml_reader.hpp"

namespace heli::config {
namespace {

const std::string kScenarios = std::string(HELI_DEPLOY_DIR) + "/scenarios/";

std::string error_of(const std::string& file) {
  return test::error_message<ConfigError>([&] { load_scenario(file); });
}

// A copy of paper.yaml with one line replaced, written next to it so relative paths resolve.
std::string variant(const std::string& from, const std::string& to) {
  std::ifstream in(kScenarios + "paper.yaml");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  // Relative file names resolve against the scenario's folder: point them at deploy/.
  for (std::string::size_type p; (p = text.find("../config/")) != std::string::npos;) {
    text.replace(p, 10, std::string(HELI_DEPLOY_DIR) + "/config/");
  }
  const std::string path = testing::TempDir() + "variant.yaml";
  std::ofstream(path) << text;
  return path;
}

TEST(ScenarioYaml, GivenShippedScenarios_WhenLoaded_ThenValidWithReferences) {
  // Every shipped scenario, the study's own (scenarios/study/) included.
  for (const auto& entry : std::filesystem::recursive_directory_iterator(kScenarios)) {
    if (!entry.is_regular_file()) continue;
    SCOPED_TRACE(entry.path().string());
    const scenario::Scenario s = load_scenario(entry.path().string());
    EXPECT_FALSE(s.name.empty());
    EXPECT_GT(s.duration_s, 0.0);
    EXPECT_TRUE(std::filesystem::exists(s.helicopter_file));
    EXPECT_TRUE(std::filesystem::exists(s.controller_file));
  }
}

TEST(ScenarioYaml, GivenPaperScenario_WhenLoaded_ThenStepsInRadiansAndCriteriaRead) {
  const scenario::Scenario s = load_scenario(kScenarios + "paper.yaml");
  ASSERT_EQ(s.references[scenario::kRoll].segments.size(), 2u);
  EXPECT_NEAR(s.references[scenario::kRoll].segments[0].amplitude_rad, 10.0 * math::kRadPerDeg,
              1e-12);
  EXPECT_NEAR(s.references[scenario::kYaw].segments[0].amplitude_rad, 30.0 * math::kRadPerDeg,
              1e-12);
  EXPECT_GE(s.criteria.size(), 8u);
}

TEST(ScenarioYaml, GivenTypoedField_WhenLoaded_ThenErrorNamesFileAndField) {
  const std::string path = variant("duration_s: 20.0", "duraton_s: 20.0");
  const std::string msg = error_of(path);
  EXPECT_NE(msg.find(path), std::string::npos) << msg;
  EXPECT_NE(msg.find("duraton_s: unknown field"), std::string::npos) << msg;
}

TEST(ScenarioYaml, GivenBadSignalType_WhenLoaded_ThenAcceptedTypesListed) {
  const std::string msg =
      error_of(variant("{type: step, t_start_s: 1.0", "{type: stair, t_start_s: 1.0"));
  EXPECT_NE(msg.find("references.roll[0].type: got 'stair', accepted: step, ramp, sine, doublet"),
            std::string::npos)
      << msg;
}

TEST(ScenarioYaml, GivenBadRate_WhenLoaded_ThenValidateMessageCarriesFile) {
  const std::string path = variant("controller_hz: 1000", "controller_hz: 300");
  const std::string msg = error_of(path);
  EXPECT_NE(msg.find(path + ": rates.controller_hz"), std::string::npos) << msg;
}

TEST(ScenarioYaml, GivenMissingHelicopterFile_WhenLoaded_ThenPathNamed) {
  const std::string msg = error_of(
      variant("helicopter: ../config/helicopter/xcell60.yaml", "helicopter: ../config/nope.yaml"));
  EXPECT_NE(msg.find("helicopter: file"), std::string::npos) << msg;
  EXPECT_NE(msg.find("does not exist"), std::string::npos) << msg;
}

}  // namespace
}  // namespace heli::config
