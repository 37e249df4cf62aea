#pragma once
// x_dot = f(x, u, env, p) of the helicopter and nothing else: no integrator, no time loop
// (Drake's separation; math::rk4_step integrates it, Plant owns the state).
#include <Eigen/Core>
#include <heli/model/forces.hpp>
#include <heli/model/params.hpp>
#include <heli/model/state.hpp>

namespace heli::model {

/// Full state derivative:
///  - position: p_dot = R(q) v_body (NED);
///  - Newton-Euler in body axes (paper eq 1; eqs 2-7 in the standard sign form with gravity
///    taken from the quaternion): v_dot = F/m - omega x v, omega_dot = I^-1 (M - omega x I omega);
///  - quaternion: q_dot = 0.5 q (x) [0, omega] (math::quat_derivative);
///  - tip-path-plane flapping, first order (Gavrilets 2001):
///      a1s_dot = -q - a1s/tau_e + (A_lon lon + A_lat lat)/tau_e + (da1s/dmu) mu_x / tau_e
///      b1s_dot = -p - b1s/tau_e + (B_lat lat + B_lon lon)/tau_e - (db1s/dmu_v) mu_y / tau_e
///    with da1s/dmu = db1s/dmu_v = 2 K_mu (4/3 theta_col - lambda_0) (blow-back: the disc tilts
///    away from the relative wind);
///  - servos: x_dot = clamp((clamp(cmd, min, max) - x)/tau, -rate, +rate).
/// The command enters only through the servo states. noexcept, no allocation.
StateVector derivative(const HelicopterParams& p, const StateVector& x, const ActuatorCommand& u,
                       const Environment& env) noexcept;

/// What an ideal accelerometer at the cg measures [m/s^2]: all non-gravitational force / mass
/// (aerodynamics plus the external force), body axes. About (0, 0, -g) in trimmed hover.
Vec3 specific_force_body(const HelicopterParams& p, const StateVector& x,
                         const Environment& env) noexcept;

/// Flapping angles (a1s, b1s) [rad] that make the flapping derivatives zero at the state's
/// rates, air speed and blade pitch (the quasi-steady TPP used by trim and linearisation).
Eigen::Vector2d steady_state_flapping(const HelicopterParams& p, const StateVector& x,
                                      const Environment& env) noexcept;

/// Command clamped to the parameter limits.
ActuatorCommand clamp_to_limits(const HelicopterParams& p, const ActuatorCommand& u) noexcept;

}  // namespace heli::model
