#include "heli/config/sensors_yaml.hpp"

#include <cstdint>
#include <exception>
#include <limits>

namespace heli::config {
namespace {

sensors::AxisNoise parse_noise(const YamlNode& n) {
  n.expect_only(
      {"white_noise_std", "bias_initial_std", "bias_random_walk_std", "quantum", "range"});
  sensors::AxisNoise a;
  a.white_noise_std = n.number("white_noise_std");
  a.bias_initial_std = n.number("bias_initial_std");
  a.bias_random_walk_std = n.number("bias_random_walk_std");
  a.quantum = n.number("quantum");
  a.range = n.number("range");
  return a;
}

sensors::ChannelConfig parse_channel(const YamlNode& n) {
  n.expect_only({"enabled", "rate_hz", "delay_s", "dropout_probability", "noise"});
  sensors::ChannelConfig c;
  // enabled defaults to true: listing a channel means having it.
  c.enabled = n.boolean_or("enabled", true);
  c.rate_hz = n.number("rate_hz");
  c.delay_s = n.number("delay_s");
  c.dropout_probability = n.number("dropout_probability");
  c.noise = parse_noise(n.child("noise"));
  return c;
}

}  // namespace

sensors::SensorConfig parse_sensor_config(const YamlNode& root) {
  root.expect_only({"description", "seed", "gyro", "accel", "attitude"});
  sensors::SensorConfig c;
  // YAML integers are read as signed 64-bit; seeds above 2^63 - 1 are not needed.
  c.seed =
      static_cast<std::uint64_t>(root.integer_in("seed", 0, std::numeric_limits<long long>::max()));
  c.gyro = parse_channel(root.child("gyro"));
  c.accel = parse_channel(root.child("accel"));
  c.attitude = parse_channel(root.child("attitude"));
  return c;
}

sensors::SensorConfig load_sensor_config(const std::string& file, double base_rate_hz) {
  const YamlNode root = YamlNode::load_file(file);
  const sensors::SensorConfig c = parse_sensor_config(root);
  try {
    sensors::validate(c, base_rate_hz);
  } catch (const std::exception& e) {
    rethrow_with_file(file, e);
  }
  return c;
}

}  // namespace heli::config
