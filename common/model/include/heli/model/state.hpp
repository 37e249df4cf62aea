#pragma once
// The plant's continuous state, its input and the external environment.
//
// State layout (19 entries):
//   kPos   0..2   position in NED [m]
//   kVel   3..5   velocity in FRD body axes (u, v, w) [m/s]
//   kQuat  6..9   body->NED unit quaternion (w, x, y, z)
//   kOmega 10..12 body rates (p, q, r) [rad/s]
//   kFlap  13..14 tip-path-plane flapping a1s (longitudinal, > 0 = disc tilted aft) and
//                 b1s (lateral, > 0 = disc tilted to the right) relative to the body [rad]
//   kServo 15..18 actual blade pitch of collective, lon_cyclic, lat_cyclic, pedal [rad]
#include <Eigen/Core>
#include <heli/math/rotation.hpp>

namespace heli::model {

using math::Quat;
using math::Vec3;

constexpr int kStateSize = 19;
using StateVector = Eigen::Matrix<double, kStateSize, 1>;

constexpr int kPos = 0;
constexpr int kVel = 3;
constexpr int kQuat = 6;
constexpr int kOmega = 10;
constexpr int kFlap = 13;
constexpr int kA1s = 13;
constexpr int kB1s = 14;
constexpr int kServo = 15;
constexpr int kServoCollective = 15;
constexpr int kServoLonCyclic = 16;
constexpr int kServoLatCyclic = 17;
constexpr int kServoPedal = 18;

/// Blade-pitch commands [rad]. The paper's u = [theta_t, theta_z, theta_h] are pedal,
/// lon_cyclic and lat_cyclic; the collective holds hover. Signs: lon_cyclic > 0 tilts the disc
/// aft (nose-up moment), lat_cyclic > 0 tilts it right (right-roll moment), pedal > 0 gives
/// tail-rotor thrust along +y_body (nose-left yaw moment), collective > 0 gives upward thrust.
struct ActuatorCommand {
  double collective_rad{0};
  double lon_cyclic_rad{0};
  double lat_cyclic_rad{0};
  double pedal_rad{0};
};

/// External disturbances on top of the aerodynamic model.
struct Environment {
  Vec3 wind_ned_mps{0, 0, 0};    ///< air-mass velocity in NED [m/s]
  Vec3 force_body_n{0, 0, 0};    ///< extra force at the cg, body axes [N]
  Vec3 torque_body_nm{0, 0, 0};  ///< extra torque, body axes [N·m]
};

inline Vec3 position(const StateVector& x) {
  return x.segment<3>(kPos);
}
inline Vec3 velocity_body(const StateVector& x) {
  return x.segment<3>(kVel);
}
/// The stored quaternion, normalised.
inline Quat attitude(const StateVector& x) {
  return Quat(x(kQuat), x(kQuat + 1), x(kQuat + 2), x(kQuat + 3)).normalized();
}
inline math::Euler attitude_euler(const StateVector& x) {
  return math::euler_from_quat(attitude(x));
}
inline Vec3 rates(const StateVector& x) {
  return x.segment<3>(kOmega);
}
inline double a1s(const StateVector& x) {
  return x(kA1s);
}
inline double b1s(const StateVector& x) {
  return x(kB1s);
}
/// Actual (servo-lagged) blade pitch.
inline ActuatorCommand servo_positions(const StateVector& x) {
  return ActuatorCommand{x(kServoCollective), x(kServoLonCyclic), x(kServoLatCyclic),
                         x(kServoPedal)};
}
/// Velocity in NED [m/s].
inline Vec3 velocity_ned(const StateVector& x) {
  return attitude(x) * velocity_body(x);
}

inline void set_position(StateVector& x, const Vec3& p) {
  x.segment<3>(kPos) = p;
}
inline void set_velocity_body(StateVector& x, const Vec3& v) {
  x.segment<3>(kVel) = v;
}
inline void set_attitude(StateVector& x, const Quat& q) {
  const Quat n = q.normalized();
  x(kQuat) = n.w();
  x(kQuat + 1) = n.x();
  x(kQuat + 2) = n.y();
  x(kQuat + 3) = n.z();
}
inline void set_rates(StateVector& x, const Vec3& w) {
  x.segment<3>(kOmega) = w;
}
inline void set_flapping(StateVector& x, double a1s_rad, double b1s_rad) {
  x(kA1s) = a1s_rad;
  x(kB1s) = b1s_rad;
}
inline void set_servo_positions(StateVector& x, const ActuatorCommand& u) {
  x(kServoCollective) = u.collective_rad;
  x(kServoLonCyclic) = u.lon_cyclic_rad;
  x(kServoLatCyclic) = u.lat_cyclic_rad;
  x(kServoPedal) = u.pedal_rad;
}

/// At rest at the origin, level, north-facing, everything else zero.
inline StateVector zero_state() {
  StateVector x = StateVector::Zero();
  x(kQuat) = 1.0;
  return x;
}

}  // namespace heli::model
