#include "heli/linear_hover/linear_hover.hpp"

#include <algorithm>
#include <cmath>
#include <heli/math/rk4.hpp>
#include <stdexcept>
#include <string>

namespace heli::linear_hover {
namespace {

/// Largest trim attitude accepted [rad]: a hover far from level is not a hover.
constexpr double kMaxTrimAngleRad = 30.0 * math::kRadPerDeg;
constexpr const char* kChannel[kServoCount] = {"collective", "lon_cyclic", "lat_cyclic", "pedal"};

[[noreturn]] void reject(const std::string& field, double value, const std::string& accepted) {
  throw std::invalid_argument(field + ": got " + std::to_string(value) + ", accepted: " + accepted);
}

void finite(const std::string& field, double v) {
  if (!std::isfinite(v)) reject(field, v, "a finite number");
}

void positive(const std::string& field, double v) {
  if (!(std::isfinite(v) && v > 0.0)) reject(field, v, "> 0");
}

}  // namespace

void validate(const Params& p) {
  for (const auto& [name, v] : {std::pair<const char*, double>{"roll.l_p_per_s", p.l_p_per_s},
                                {"roll.l_r_per_s", p.l_r_per_s},
                                {"roll.l_pedal_per_s2", p.l_pedal_per_s2},
                                {"pitch.m_q_per_s", p.m_q_per_s},
                                {"yaw.n_r_per_s", p.n_r_per_s},
                                {"yaw.n_collective_per_s2", p.n_collective_per_s2}}) {
    finite(name, v);
  }
  for (const auto& [name, v] : {std::pair<const char*, double>{"roll.l_b_per_s2", p.l_b_per_s2},
                                {"pitch.m_a_per_s2", p.m_a_per_s2},
                                {"flapping.time_constant_s", p.flap_time_constant_s},
                                {"flapping.a_lon", p.a_lon},
                                {"flapping.b_lat", p.b_lat},
                                {"servo.time_constant_s", p.servo_time_constant_s},
                                {"servo.rate_limit_radps", p.servo_rate_limit_radps},
                                {"gravity_mps2", p.gravity_mps2}}) {
    positive(name, v);
  }
  if (!(std::isfinite(p.n_pedal_per_s2) && p.n_pedal_per_s2 != 0.0)) {
    reject("yaw.n_pedal_per_s2", p.n_pedal_per_s2, "finite and != 0");
  }
  for (const auto& [name, v] : {std::pair<const char*, double>{"trim.roll_rad", p.roll_trim_rad},
                                {"trim.pitch_rad", p.pitch_trim_rad}}) {
    if (!(std::isfinite(v) && std::abs(v) < kMaxTrimAngleRad)) {
      reject(name, v, "|angle| < 30 deg (0.5236 rad)");
    }
  }
  for (int i = 0; i < kServoCount; ++i) {
    const std::string c = kChannel[i];
    finite("limits." + c + ".min_rad", p.command_min(i));
    finite("limits." + c + ".max_rad", p.command_max(i));
    if (!(p.command_min(i) < p.command_max(i))) {
      reject("limits." + c + ".max_rad", p.command_max(i),
             "> limits." + c + ".min_rad (" + std::to_string(p.command_min(i)) + ")");
    }
    const double t = p.trim_command(i);
    if (!(std::isfinite(t) && t >= p.command_min(i) && t <= p.command_max(i))) {
      reject("trim.command_rad." + c, t, "inside the limits of " + c);
    }
  }
}

State trim_state(const Params& p, double yaw_rad) noexcept {
  State x = State::Zero();
  x(kAngles) = p.roll_trim_rad;
  x(kAngles + 1) = p.pitch_trim_rad;
  x(kAngles + 2) = yaw_rad;
  x.segment<kServoCount>(kServo) = p.trim_command;
  return x;
}

State derivative(const Params& p, const State& x, const Command& u) noexcept {
  const Command servo = x.segment<kServoCount>(kServo);
  const Command d = servo - p.trim_command;  // deviation of the actual blade pitch
  const double pr = x(kRates), qr = x(kRates + 1), rr = x(kRates + 2);
  const double a1s = x(kFlap), b1s = x(kFlap + 1);
  State xd = State::Zero();
  // Kinematics linearised at the trim attitude (paper eqs 8-10 with W held at the trim point).
  xd.segment<3>(kAngles) =
      math::euler_rate_matrix(p.roll_trim_rad, p.pitch_trim_rad) * x.segment<3>(kRates);
  xd(kRates) =
      p.l_p_per_s * pr + p.l_r_per_s * rr + p.l_b_per_s2 * b1s + p.l_pedal_per_s2 * d(kPedal);
  xd(kRates + 1) = p.m_q_per_s * qr + p.m_a_per_s2 * a1s;
  xd(kRates + 2) =
      p.n_r_per_s * rr + p.n_pedal_per_s2 * d(kPedal) + p.n_collective_per_s2 * d(kCollective);
  // First-order flapping (Mettler et al. 2002): the disc lags the body's rotation (-q, -p) and
  // relaxes with tau towards the cyclic's steady flapping.
  const double tau = p.flap_time_constant_s;
  xd(kFlap) = -qr + (-a1s + p.a_lon * d(kLonCyclic)) / tau;
  xd(kFlap + 1) = -pr + (-b1s + p.b_lat * d(kLatCyclic)) / tau;
  for (int i = 0; i < kServoCount; ++i) {
    const double target = std::clamp(u(i), p.command_min(i), p.command_max(i));
    const double rate = (target - servo(i)) / p.servo_time_constant_s;
    xd(kServo + i) = std::clamp(rate, -p.servo_rate_limit_radps, p.servo_rate_limit_radps);
  }
  return xd;
}

math::Euler attitude(const State& x) noexcept {
  return math::Euler{x(kAngles), x(kAngles + 1), x(kAngles + 2)};
}

math::Vec3 rates(const State& x) noexcept {
  return x.segment<3>(kRates);
}

math::Vec3 specific_force_body(const Params& p, const State& x) noexcept {
  const math::Quat q = math::quat_from_euler(attitude(x));
  return q.conjugate() * math::Vec3(0.0, 0.0, -p.gravity_mps2);
}

void Plant::configure(const Params& p) {
  validate(p);
  params_ = p;
  state_ = trim_state(p, 0.0);
}

void Plant::step(const Command& u, double dt_s) noexcept {
  auto f = [&](double /*t*/, const State& x) { return derivative(params_, x, u); };
  state_ = math::rk4_step(f, 0.0, state_, dt_s);
}

}  // namespace heli::linear_hover
