// unit.config.sensors_yaml: loading the sensor files and the errors for bad ones.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "error_message.hpp"
#include "heli/config/sensors_yaml.hpp"
#include "heli/config/yaml_reader.hpp"
#include "heli/sensors/sensor_suite.hpp"

namespace heli::config {
namespace {

namespace fs = std::filesystem;

constexpr double kBaseRate_hz = 1000.0;

std::string shipped(const std::string& name) {
  return std::string(HELI_DEPLOY_DIR) + "/config/sensors/" + name;
}

// Writes `text` to a file named after the running test in the temp folder.
std::string write_temp(const std::string& text) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const fs::path p =
      fs::temp_directory_path() / (std::string("heli_sensors_yaml_") + info->name() + ".yaml");
  std::ofstream(p) << text;
  return p.string();
}

// A valid file with one channel's text replaceable.
std::string file_text(const std::string& gyro_extra, const std::string& gyro_rate = "1000") {
  const std::string noise =
      "  noise: {white_noise_std: 0.001, bias_initial_std: 0.0, bias_random_walk_std: 0.0, "
      "quantum: 0.0, range: 0.0}\n";
  const std::string channel_tail = "  delay_s: 0.0\n  dropout_probability: 0.0\n" + noise;
  return "seed: 7\n"
         "gyro:\n  rate_hz: " +
         gyro_rate + "\n" + gyro_extra + channel_tail + "accel:\n  rate_hz: 500\n" + channel_tail +
         "attitude:\n  rate_hz: 200\n" + channel_tail;
}

std::string error_of(const std::string& file) {
  return test::error_message<ConfigError>([&] { load_sensor_config(file, kBaseRate_hz); });
}

TEST(SensorsYaml, GivenShippedDefault_WhenLoaded_ThenValuesAsDocumentedAndSuiteConfigures) {
  // GIVEN deploy/config/sensors/default.yaml
  // WHEN loaded for a 1 kHz plant
  const sensors::SensorConfig c = load_sensor_config(shipped("default.yaml"), kBaseRate_hz);
  // THEN it holds the documented MEMS IMU + AHRS numbers
  EXPECT_TRUE(c.gyro.enabled);
  EXPECT_EQ(c.gyro.rate_hz, 1000.0);
  EXPECT_EQ(c.gyro.delay_s, 0.001);
  EXPECT_EQ(c.gyro.noise.white_noise_std, 0.0035);
  EXPECT_EQ(c.gyro.noise.quantum, 2.66e-4);
  EXPECT_EQ(c.accel.noise.white_noise_std, 0.05);
  EXPECT_EQ(c.attitude.noise.white_noise_std, 8.7e-4);
  EXPECT_EQ(c.attitude.delay_s, 0.002);
  EXPECT_EQ(c.attitude.dropout_probability, 0.0);
  EXPECT_EQ(c.seed, 20240601U);
  // AND a suite accepts it with the expected delay lines
  sensors::SensorSuite suite;
  suite.configure(c, kBaseRate_hz);
  EXPECT_EQ(suite.channel(sensors::Channel::kGyro).delay_steps(), 1U);
  EXPECT_EQ(suite.channel(sensors::Channel::kAttitude).delay_steps(), 2U);
}

TEST(SensorsYaml, GivenShippedIdeal_WhenLoaded_ThenNoNoiseNoDelay) {
  // GIVEN deploy/config/sensors/ideal.yaml WHEN loaded
  const sensors::SensorConfig c = load_sensor_config(shipped("ideal.yaml"), kBaseRate_hz);
  // THEN every channel is at the base rate with no error terms
  for (const sensors::ChannelConfig* ch : {&c.gyro, &c.accel, &c.attitude}) {
    EXPECT_TRUE(ch->enabled);
    EXPECT_EQ(ch->rate_hz, kBaseRate_hz);
    EXPECT_EQ(ch->delay_s, 0.0);
    EXPECT_EQ(ch->dropout_probability, 0.0);
    EXPECT_EQ(ch->noise.white_noise_std, 0.0);
    EXPECT_EQ(ch->noise.bias_initial_std, 0.0);
    EXPECT_EQ(ch->noise.bias_random_walk_std, 0.0);
    EXPECT_EQ(ch->noise.quantum, 0.0);
    EXPECT_EQ(ch->noise.range, 0.0);
  }
}

TEST(SensorsYaml, GivenValidTempFile_WhenLoaded_ThenFieldsReadAndEnabledDefaultsTrue) {
  // GIVEN a valid file without `enabled` keys, the gyro disabled explicitly
  const std::string file = write_temp(file_text("  enabled: false\n"));
  // WHEN loaded
  const sensors::SensorConfig c = load_sensor_config(file, kBaseRate_hz);
  // THEN values are read and missing `enabled` means true
  EXPECT_FALSE(c.gyro.enabled);
  EXPECT_TRUE(c.accel.enabled);
  EXPECT_EQ(c.accel.rate_hz, 500.0);
  EXPECT_EQ(c.attitude.rate_hz, 200.0);
  EXPECT_EQ(c.gyro.noise.white_noise_std, 0.001);
  EXPECT_EQ(c.seed, 7U);
}

TEST(SensorsYaml, GivenUnknownKey_WhenLoaded_ThenConfigErrorNamesFileAndField) {
  // GIVEN a typo 'dealy_s' in the gyro block
  const std::string file = write_temp(file_text("  dealy_s: 0.001\n"));
  // WHEN loaded
  const std::string m = error_of(file);
  // THEN the error names the file, the field path and the accepted fields
  EXPECT_NE(m.find(file), std::string::npos) << m;
  EXPECT_NE(m.find("gyro.dealy_s: unknown field"), std::string::npos) << m;
  EXPECT_NE(m.find("delay_s"), std::string::npos) << m;
}

TEST(SensorsYaml, GivenRateNotDividingBase_WhenLoaded_ThenConfigErrorNamesFileFieldAndValue) {
  // GIVEN a 300 Hz gyro on a 1 kHz plant
  const std::string file = write_temp(file_text("", "300"));
  // WHEN loaded
  const std::string m = error_of(file);
  // THEN the message is "file: gyro.rate_hz: got 300, accepted: a divisor of 1000 Hz ..."
  EXPECT_EQ(m.rfind(file + ": gyro.rate_hz: got 300, accepted: a divisor of 1000 Hz", 0), 0U) << m;
}

TEST(SensorsYaml, GivenMissingOrNonNumericField_WhenLoaded_ThenConfigErrorNamesField) {
  // GIVEN a file without a seed, and one with a text rate
  std::string text = file_text("");
  const std::string no_seed = write_temp(text.substr(text.find('\n') + 1U));
  // WHEN loaded THEN the missing field is named
  EXPECT_NE(error_of(no_seed).find("seed: missing"), std::string::npos) << error_of(no_seed);
  const std::string bad_rate = write_temp(file_text("", "fast"));
  EXPECT_NE(error_of(bad_rate).find("gyro.rate_hz: expected a number"), std::string::npos)
      << error_of(bad_rate);
}

TEST(SensorsYaml, GivenMissingFile_WhenLoaded_ThenConfigErrorNamesFile) {
  // GIVEN a path that does not exist WHEN loaded THEN ConfigError naming it
  const std::string m = error_of("/nonexistent/sensors.yaml");
  EXPECT_NE(m.find("/nonexistent/sensors.yaml"), std::string::npos) << m;
}

TEST(SensorsYaml, GivenNegativeSeed_WhenLoaded_ThenRefusedNamingTheRange) {
  // GIVEN seed: -1 (a uint64 cast would run on seed 2^64 - 1)
  std::string text = file_text("");
  const std::string file = write_temp("seed: -1\n" + text.substr(text.find('\n') + 1U));
  // WHEN loaded THEN "file: seed: got -1, accepted: 0 to 9223372036854775807"
  EXPECT_EQ(error_of(file), file + ": seed: got -1, accepted: 0 to 9223372036854775807");
}

}  // namespace
}  // namespace heli::config
