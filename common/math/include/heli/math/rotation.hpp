#pragma once
// Attitude conventions used everywhere in the project:
//  - NED earth frame (x north, y east, z down), FRD body frame (x forward, y right, z down),
//    as in the paper's section 2.1.
//  - Unit quaternion q rotates body vectors into NED: v_ned = q * v_body.
//  - Euler angles are ZYX (yaw psi, pitch theta, roll phi) [rad]; the paper's eqs 8-10.
#include <Eigen/Geometry>
#include <cmath>

namespace heli::math {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// Euler angles [rad], ZYX order. roll = phi, pitch = theta, yaw = psi.
struct Euler {
  double roll_rad{0.0};
  double pitch_rad{0.0};
  double yaw_rad{0.0};
};

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;
constexpr double kRadPerDeg = kPi / 180.0;

inline constexpr double deg_to_rad(double deg) {
  return deg * kRadPerDeg;
}
inline constexpr double rad_to_deg(double rad) {
  return rad * kDegPerRad;
}

/// Body->NED quaternion from ZYX Euler angles [rad].
inline Quat quat_from_euler(const Euler& e) {
  const Eigen::AngleAxisd yaw(e.yaw_rad, Vec3::UnitZ());
  const Eigen::AngleAxisd pitch(e.pitch_rad, Vec3::UnitY());
  const Eigen::AngleAxisd roll(e.roll_rad, Vec3::UnitX());
  return Quat(yaw * pitch * roll);
}

/// ZYX Euler angles [rad] of a body->NED unit quaternion. Pitch in [-pi/2, pi/2],
/// roll and yaw in (-pi, pi]. Near pitch = +-90 deg roll and yaw are not unique.
inline Euler euler_from_quat(const Quat& q_in) {
  const Quat q = q_in.normalized();
  const double w = q.w(), x = q.x(), y = q.y(), z = q.z();
  Euler e;
  e.roll_rad = std::atan2(2.0 * (w * x + y * z), 1.0 - 2.0 * (x * x + y * y));
  const double s = 2.0 * (w * y - z * x);
  e.pitch_rad = std::asin(s > 1.0 ? 1.0 : (s < -1.0 ? -1.0 : s));
  e.yaw_rad = std::atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z));
  return e;
}

/// Quaternion time derivative for body rates omega [rad/s]: q_dot = 0.5 * q (x) [0, omega].
inline Eigen::Vector4d quat_derivative(const Quat& q, const Vec3& omega_body) {
  const Quat dq = q * Quat(0.0, omega_body.x(), omega_body.y(), omega_body.z());
  return 0.5 * Eigen::Vector4d(dq.w(), dq.x(), dq.y(), dq.z());
}

/// Euler-angle rates from body rates, paper eqs 8-10: [phi_dot, theta_dot, psi_dot] = W * omega.
/// Singular at theta = +-90 deg.
inline Mat3 euler_rate_matrix(double roll_rad, double pitch_rad) {
  const double sp = std::sin(roll_rad), cp = std::cos(roll_rad);
  const double tt = std::tan(pitch_rad), ct = std::cos(pitch_rad);
  Mat3 w;
  w << 1.0, sp * tt, cp * tt,  //
      0.0, cp, -sp,            //
      0.0, sp / ct, cp / ct;
  return w;
}

/// Body rates from Euler-angle rates, the inverse of euler_rate_matrix: omega = E * eta_dot.
/// Defined at every attitude (it is W that is singular at theta = +-90 deg).
inline Mat3 body_rate_matrix(double roll_rad, double pitch_rad) {
  const double sp = std::sin(roll_rad), cp = std::cos(roll_rad);
  const double st = std::sin(pitch_rad), ct = std::cos(pitch_rad);
  Mat3 e;
  e << 1.0, 0.0, -st,    //
      0.0, cp, sp * ct,  //
      0.0, -sp, cp * ct;
  return e;
}

/// Both matrices at once, with one evaluation of the trigonometric functions.
inline void euler_rate_matrices(double roll_rad, double pitch_rad, Mat3& w, Mat3& e) {
  const double sp = std::sin(roll_rad), cp = std::cos(roll_rad);
  const double st = std::sin(pitch_rad), ct = std::cos(pitch_rad);
  const double tt = st / ct;
  w << 1.0, sp * tt, cp * tt,  //
      0.0, cp, -sp,            //
      0.0, sp / ct, cp / ct;
  e << 1.0, 0.0, -st,    //
      0.0, cp, sp * ct,  //
      0.0, -sp, cp * ct;
}

/// Wraps an angle [rad] into (-pi, pi].
inline double wrap_pi(double a) {
  a = std::remainder(a, 2.0 * kPi);
  return a <= -kPi ? a + 2.0 * kPi : a;
}

}  // namespace heli::math
