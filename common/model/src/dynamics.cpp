#include "heli/model/dynamics.hpp"

#include <algorithm>

namespace heli::model {
namespace {

// 4/3 theta_col in the blow-back derivative da1s/dmu = 2 K_mu (4/3 theta_col - lambda_0)
// (Gavrilets 2001, after Mettler).
constexpr double kBlowbackCollectiveFactor = 4.0 / 3.0;

double clamp_channel(double v, const ChannelLimits& lim) noexcept {
  return std::clamp(v, lim.min_rad, lim.max_rad);
}

// Flapping right-hand sides without the -a1s/tau, -b1s/tau decay: returns tau_e * (a1s_dot +
// a1s/tau_e) style forcing terms, shared by derivative() and steady_state_flapping().
Eigen::Vector2d flapping_forcing(const HelicopterParams& p, const StateVector& x,
                                 const Environment& env, double induced_mps) noexcept {
  const MainRotorParams& mr = p.main_rotor;
  const ActuatorCommand s = servo_positions(x);
  const Vec3 omega = rates(x);
  const double tau = mr.flap_time_constant_s;
  const Vec3 v_air = velocity_body(x) - attitude(x).conjugate() * env.wind_ned_mps;
  const double tip = mr.speed_radps * mr.radius_m;
  const double lambda0 = induced_mps / tip;
  const double dflap_dmu =
      2.0 * mr.blowback_scale * (kBlowbackCollectiveFactor * s.collective_rad - lambda0);
  const double a_force = -tau * omega.y() + mr.a_lon_rad_per_rad * s.lon_cyclic_rad +
                         mr.a_lat_rad_per_rad * s.lat_cyclic_rad + dflap_dmu * v_air.x() / tip;
  const double b_force = -tau * omega.x() + mr.b_lat_rad_per_rad * s.lat_cyclic_rad +
                         mr.b_lon_rad_per_rad * s.lon_cyclic_rad - dflap_dmu * v_air.y() / tip;
  return Eigen::Vector2d(a_force, b_force);
}

}  // namespace

ActuatorCommand clamp_to_limits(const HelicopterParams& p, const ActuatorCommand& u) noexcept {
  return ActuatorCommand{clamp_channel(u.collective_rad, p.limits.collective),
                         clamp_channel(u.lon_cyclic_rad, p.limits.lon_cyclic),
                         clamp_channel(u.lat_cyclic_rad, p.limits.lat_cyclic),
                         clamp_channel(u.pedal_rad, p.limits.pedal)};
}

StateVector derivative(const HelicopterParams& p, const StateVector& x, const ActuatorCommand& u,
                       const Environment& env) noexcept {
  const ForcesMoments fm = compute_forces_moments(p, x, env);
  const Quat q = attitude(x);
  const Vec3 v = velocity_body(x);
  const Vec3 omega = rates(x);
  const Vec3& inertia = p.inertia_kgm2;

  StateVector xd = StateVector::Zero();
  xd.segment<3>(kPos) = q * v;
  xd.segment<3>(kVel) = fm.total_force_body_n / p.mass_kg - omega.cross(v);
  // Derivative of the stored (possibly slightly unnormalised) quaternion, so RK4 integrates
  // exactly what it holds; Plant renormalises after each step.
  const Quat q_raw(x(kQuat), x(kQuat + 1), x(kQuat + 2), x(kQuat + 3));
  xd.segment<4>(kQuat) = math::quat_derivative(q_raw, omega);
  const Vec3 h = inertia.cwiseProduct(omega);  // angular momentum I omega, diagonal I
  xd.segment<3>(kOmega) = (fm.total_moment_body_nm - omega.cross(h)).cwiseQuotient(inertia);

  const double tau = p.main_rotor.flap_time_constant_s;
  const Eigen::Vector2d forcing = flapping_forcing(p, x, env, fm.main_rotor_induced_mps);
  xd(kA1s) = (forcing.x() - a1s(x)) / tau;
  xd(kB1s) = (forcing.y() - b1s(x)) / tau;

  const ActuatorCommand c = clamp_to_limits(p, u);
  const double cmd[4] = {c.collective_rad, c.lon_cyclic_rad, c.lat_cyclic_rad, c.pedal_rad};
  const double tau_s = p.servo.time_constant_s;
  const double rate = p.servo.rate_limit_radps;
  for (int i = 0; i < 4; ++i) {
    xd(kServo + i) = std::clamp((cmd[i] - x(kServo + i)) / tau_s, -rate, rate);
  }
  return xd;
}

Vec3 specific_force_body(const HelicopterParams& p, const StateVector& x,
                         const Environment& env) noexcept {
  const ForcesMoments fm = compute_forces_moments(p, x, env);
  return (fm.total_force_body_n - fm.gravity.force_body_n) / p.mass_kg;
}

Eigen::Vector2d steady_state_flapping(const HelicopterParams& p, const StateVector& x,
                                      const Environment& env) noexcept {
  // The forcing depends on the flapping only through the induced velocity (lambda_0 in the
  // blow-back term); a few substitutions settle it to machine precision.
  StateVector xs = x;
  Eigen::Vector2d flap(a1s(x), b1s(x));
  for (int i = 0; i < 8; ++i) {
    const ForcesMoments fm = compute_forces_moments(p, xs, env);
    flap = flapping_forcing(p, xs, env, fm.main_rotor_induced_mps);
    set_flapping(xs, flap.x(), flap.y());
  }
  return flap;
}

}  // namespace heli::model
