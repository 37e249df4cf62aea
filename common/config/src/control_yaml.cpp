#include "heli/config/control_yaml.hpp"

#include <cmath>
#include <sstream>

#include "heli/control/presets.hpp"
#include "heli/math/rotation.hpp"

namespace heli::config {
namespace {

// rate_hz must describe the same step as the caller's h_s to this relative precision: the
// numbers in a preset (fhan's h, the ESO pole radius) are only right at their own rate.
constexpr double kRateRelTolerance = 1e-9;

control::TdParams parse_td(const YamlNode& n, double h_s) {
  n.expect_only({"r", "h_s"});
  control::TdParams td;
  td.r = n.number("r");
  td.h_s = n.number_or("h_s", h_s);
  return td;
}

control::EsoParams parse_eso(const YamlNode& n) {
  control::EsoParams eso;
  const control::EsoType type = n.choice("type", control::kEsoTypeNames);
  if (type == control::EsoType::kRateAided) {
    n.expect_only({"type", "omega0", "angle_gain", "b0"});
    constexpr double kMaxRate = 1e6;  // [rad/s], [1/s]: far beyond any discrete observer
    return control::rate_aided_eso(n.number_in("omega0", 1e-6, kMaxRate),
                                   n.number_in("angle_gain", 1e-6, kMaxRate),
                                   n.number_or("b0", 1.0));
  }
  if (type == control::EsoType::kLinear) {
    n.expect_only({"type", "omega0", "beta1", "beta2", "beta3", "b0", "current_measurement"});
    const double b0 = n.number_or("b0", 1.0);
    if (n.has("omega0")) {
      if (n.has("beta1") || n.has("beta2") || n.has("beta3")) {
        n.fail("omega0", "give either omega0 or beta1/beta2/beta3, not both");
      }
      // Named here so an error points at the key the user wrote, not at a derived beta.
      constexpr double kMaxOmega0 = 1e6;  // [rad/s], far beyond any discrete ESO at >= 1 Hz
      eso = control::linear_eso_from_bandwidth(n.number_in("omega0", 1e-6, kMaxOmega0), b0);
    } else {
      eso.type = control::EsoType::kLinear;
      eso.beta1 = n.number("beta1");
      eso.beta2 = n.number("beta2");
      eso.beta3 = n.number("beta3");
      eso.b0 = b0;
    }
    eso.current_measurement = n.boolean_or("current_measurement", false);
    return eso;
  }
  n.expect_only({"type", "beta1", "beta2", "beta3", "delta", "b0", "current_measurement"});
  eso.type = control::EsoType::kNonlinear;
  eso.beta1 = n.number("beta1");
  eso.beta2 = n.number("beta2");
  eso.beta3 = n.number("beta3");
  eso.delta = n.number("delta");
  eso.b0 = n.number_or("b0", 1.0);
  eso.current_measurement = n.boolean_or("current_measurement", false);
  return eso;
}

control::NlsefParams parse_nlsef(const YamlNode& n) {
  const control::NlsefType type = n.choice("type", control::kNlsefTypeNames);
  control::NlsefParams p;
  p.literal_paper_sign = n.boolean_or("literal_paper_sign", false);
  p.type = type;
  if (type == control::NlsefType::kLinear) {
    n.expect_only({"type", "wc", "kp", "kd", "literal_paper_sign"});
    if (n.has("wc")) {
      if (n.has("kp") || n.has("kd")) n.fail("wc", "give either wc or kp/kd, not both");
      constexpr double kMaxWc = 1e4;  // [rad/s]
      const double wc = n.number_in("wc", 1e-6, kMaxWc);
      p.kp = wc * wc;  // Gao 2003 bandwidth parameterisation
      p.kd = 2.0 * wc;
    } else {
      p.kp = n.number("kp");
      p.kd = n.number("kd");
    }
  } else if (type == control::NlsefType::kFal) {
    n.expect_only({"type", "kp", "kd", "alpha1", "alpha2", "delta", "literal_paper_sign"});
    p.kp = n.number("kp");
    p.kd = n.number("kd");
    p.alpha1 = n.number("alpha1");
    p.alpha2 = n.number("alpha2");
    p.delta = n.number("delta");
  } else {
    n.expect_only({"type", "r1", "h1_s", "c", "literal_paper_sign"});
    p.r1 = n.number("r1");
    p.h1_s = n.number("h1_s");
    p.c = n.number_or("c", 1.0);
  }
  return p;
}

control::ChannelParams parse_channel(const YamlNode& n, double h_s) {
  n.expect_only({"td", "eso", "nlsef", "u_limit", "reference_feedforward", "input_lag_s",
                 "delay_compensation"});
  control::ChannelParams c;
  c.td = parse_td(n.child("td"), h_s);
  c.eso = parse_eso(n.child("eso"));
  c.nlsef = parse_nlsef(n.child("nlsef"));
  c.u_limit = n.number("u_limit");
  c.reference_feedforward = n.boolean_or("reference_feedforward", false);
  c.input_lag_s = n.number_or("input_lag_s", 0.0);
  c.delay_compensation = n.boolean_or("delay_compensation", false);
  return c;
}

void check_rate(const YamlNode& root, double h_s) {
  if (!std::isfinite(h_s) || h_s <= 0.0) {
    std::ostringstream msg;
    msg << "controller step h_s: got " << h_s << ", accepted: finite and > 0";
    root.fail("", msg.str());
  }
  const double rate_expected_hz = 1.0 / h_s;
  const double rate_hz = root.number("rate_hz");
  if (!(std::fabs(rate_hz - rate_expected_hz) <= kRateRelTolerance * rate_expected_hz)) {
    std::ostringstream msg;
    msg.precision(12);
    msg << "got " << rate_hz << ", accepted: " << rate_expected_hz
        << " (1/h_s of the run; a preset is only valid at its own rate)";
    root.fail("rate_hz", msg.str());
  }
}

control::RatePidParams parse_rate_pid(const YamlNode& n) {
  n.expect_only({"kp", "ki", "kd", "kff", "d_cutoff_hz", "i_limit_deg"});
  control::RatePidParams r;
  r.kp = n.number("kp");
  r.ki = n.number_or("ki", 0.0);
  r.kd = n.number_or("kd", 0.0);
  r.kff = n.number_or("kff", 0.0);
  r.d_cutoff_hz = n.number_or("d_cutoff_hz", r.d_cutoff_hz);
  r.i_limit_rad = math::deg_to_rad(n.number_or("i_limit_deg", math::rad_to_deg(r.i_limit_rad)));
  return r;
}

control::AxisPidParams parse_axis_pid(const YamlNode& n) {
  n.expect_only({"angle_p", "rate_limit_dps", "rate"});
  control::AxisPidParams a;
  a.angle_p = n.number("angle_p");
  a.rate_limit_radps =
      math::deg_to_rad(n.number_or("rate_limit_dps", math::rad_to_deg(a.rate_limit_radps)));
  a.rate = parse_rate_pid(n.child("rate"));
  return a;
}

}  // namespace

control::AdrcParams parse_adrc_preset(const YamlNode& root, double h_s) {
  check_rate(root, h_s);
  const std::string name = root.string("preset");

  control::AdrcParams p;
  if (root.has("rule")) {
    root.choice("rule", {"paper"});
    root.expect_only({"type", "preset", "rate_hz", "rule", "literal_paper_sign"});
    p = control::paper_preset(h_s);
    // Defect 1 reproduced on demand: eq (23)'s U0 = -fhan(e1, e2, ...) exactly as printed.
    const bool literal = root.boolean_or("literal_paper_sign", false);
    for (control::ChannelParams* c : {&p.roll, &p.pitch, &p.yaw}) {
      c->nlsef.literal_paper_sign = literal;
    }
  } else {
    root.expect_only({"type", "preset", "rate_hz", "rotor_rate_compensation", "keep_rotor_damping",
                      "roll", "pitch", "yaw"});
    p.h_s = h_s;
    p.rotor_rate_compensation = root.boolean_or("rotor_rate_compensation", false);
    p.keep_rotor_damping = root.boolean_or("keep_rotor_damping", false);
    p.roll = parse_channel(root.child("roll"), h_s);
    p.pitch = parse_channel(root.child("pitch"), h_s);
    p.yaw = parse_channel(root.child("yaw"), h_s);
  }
  p.preset_name = name;
  try {
    control::validate(p);
  } catch (const std::invalid_argument& e) {
    rethrow_with_file(root.file(), e);
  }
  return p;
}

control::AdrcParams load_adrc_preset(const std::string& file, double h_s) {
  return parse_adrc_preset(YamlNode::load_file(file), h_s);
}

control::CascadedPidParams parse_pid_preset(const YamlNode& root, double h_s) {
  check_rate(root, h_s);
  root.expect_only({"type", "preset", "rate_hz", "roll", "pitch", "yaw"});
  control::CascadedPidParams p;
  p.preset_name = root.string("preset");
  p.h_s = h_s;
  p.roll = parse_axis_pid(root.child("roll"));
  p.pitch = parse_axis_pid(root.child("pitch"));
  p.yaw = parse_axis_pid(root.child("yaw"));
  try {
    control::validate(p);
  } catch (const std::invalid_argument& e) {
    rethrow_with_file(root.file(), e);
  }
  return p;
}

control::ControllerParams parse_controller_preset(const YamlNode& root, double h_s) {
  control::ControllerParams p;
  p.type = root.choice_or("type", control::kControllerTypeNames, control::ControllerType::kAdrc);
  if (p.type == control::ControllerType::kCascadedPid) {
    p.pid = parse_pid_preset(root, h_s);
  } else {
    p.adrc = parse_adrc_preset(root, h_s);
  }
  return p;
}

control::ControllerParams load_controller_preset(const std::string& file, double h_s) {
  return parse_controller_preset(YamlNode::load_file(file), h_s);
}

}  // namespace heli::config
