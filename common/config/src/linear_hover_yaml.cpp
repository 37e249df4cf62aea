#include "heli/config/linear_hover_yaml.hpp"

#include <exception>

namespace heli::config {
namespace {

constexpr std::initializer_list<const char*> kChannels = {"collective", "lon_cyclic", "lat_cyclic",
                                                          "pedal"};

linear_hover::Command parse_command(const YamlNode& n) {
  n.expect_only(kChannels);
  linear_hover::Command c;
  int i = 0;
  for (const char* ch : kChannels) c(i++) = n.number(ch);
  return c;
}

}  // namespace

linear_hover::Params load_linear_hover_params(const std::string& file) {
  const YamlNode root = YamlNode::load_file(file);
  root.expect_only({"description", "trim", "roll", "pitch", "yaw", "flapping", "servo", "limits",
                    "gravity_mps2"});
  linear_hover::Params p;
  const YamlNode trim = root.child("trim");
  trim.expect_only({"roll_rad", "pitch_rad", "command_rad"});
  p.roll_trim_rad = trim.number("roll_rad");
  p.pitch_trim_rad = trim.number("pitch_rad");
  p.trim_command = parse_command(trim.child("command_rad"));
  const YamlNode roll = root.child("roll");
  roll.expect_only({"l_p_per_s", "l_r_per_s", "l_b_per_s2", "l_pedal_per_s2"});
  p.l_p_per_s = roll.number("l_p_per_s");
  p.l_r_per_s = roll.number("l_r_per_s");
  p.l_b_per_s2 = roll.number("l_b_per_s2");
  p.l_pedal_per_s2 = roll.number("l_pedal_per_s2");
  const YamlNode pitch = root.child("pitch");
  pitch.expect_only({"m_q_per_s", "m_a_per_s2"});
  p.m_q_per_s = pitch.number("m_q_per_s");
  p.m_a_per_s2 = pitch.number("m_a_per_s2");
  const YamlNode yaw = root.child("yaw");
  yaw.expect_only({"n_r_per_s", "n_pedal_per_s2", "n_collective_per_s2"});
  p.n_r_per_s = yaw.number("n_r_per_s");
  p.n_pedal_per_s2 = yaw.number("n_pedal_per_s2");
  p.n_collective_per_s2 = yaw.number("n_collective_per_s2");
  const YamlNode flap = root.child("flapping");
  flap.expect_only({"time_constant_s", "a_lon", "b_lat"});
  p.flap_time_constant_s = flap.number("time_constant_s");
  p.a_lon = flap.number("a_lon");
  p.b_lat = flap.number("b_lat");
  const YamlNode servo = root.child("servo");
  servo.expect_only({"time_constant_s", "rate_limit_radps"});
  p.servo_time_constant_s = servo.number("time_constant_s");
  p.servo_rate_limit_radps = servo.number("rate_limit_radps");
  const YamlNode limits = root.child("limits");
  limits.expect_only(kChannels);
  int i = 0;
  for (const char* ch : kChannels) {
    const YamlNode l = limits.child(ch);
    l.expect_only({"min_rad", "max_rad"});
    p.command_min(i) = l.number("min_rad");
    p.command_max(i) = l.number("max_rad");
    ++i;
  }
  p.gravity_mps2 = root.number("gravity_mps2");
  try {
    linear_hover::validate(p);
  } catch (const std::exception& e) {
    rethrow_with_file(file, e);
  }
  return p;
}

}  // namespace heli::config
