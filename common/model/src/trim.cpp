#include "heli/model/trim.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "heli/model/dynamics.hpp"
#include "heli/model/forces.hpp"

namespace heli::model {
namespace {

using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr int kTrimMaxIterations = 50;
constexpr double kTrimTolerance = 1e-9;      // [m/s^2] / [rad/s^2], far below the 1e-6 goal
constexpr double kJacobianStep = 1e-7;       // [rad], central differences
constexpr double kControlMomentStep = 1e-5;  // [rad]
// Starting point: ~6 deg collective, as momentum theory gives for the X-Cell, and a tail-rotor
// pitch of the sign that cancels the main-rotor torque.
constexpr double kCollectiveGuessRad = 0.1;
constexpr double kPedalGuessRad = 0.15;

struct Unknowns {
  ActuatorCommand u;
  math::Euler e;
};

Unknowns unpack(const Vec6& z, double yaw) {
  return Unknowns{ActuatorCommand{z(0), z(1), z(2), z(3)}, math::Euler{z(4), z(5), yaw}};
}

Vec6 accelerations(const HelicopterParams& p, const Vec6& z, double yaw) {
  const Unknowns k = unpack(z, yaw);
  const StateVector x = hover_state(p, k.u, k.e);
  const StateVector xd = derivative(p, x, k.u, Environment{});
  Vec6 r;
  r << xd.segment<3>(kVel), xd.segment<3>(kOmega);
  return r;
}

bool within(double v, const ChannelLimits& l) {
  return v >= l.min_rad && v <= l.max_rad;
}

}  // namespace

StateVector hover_state(const HelicopterParams& p, const ActuatorCommand& u,
                        const math::Euler& attitude) {
  StateVector x = zero_state();
  set_attitude(x, math::quat_from_euler(attitude));
  set_servo_positions(x, u);
  const Eigen::Vector2d flap = steady_state_flapping(p, x, Environment{});
  set_flapping(x, flap.x(), flap.y());
  return x;
}

TrimResult trim_hover(const HelicopterParams& p, double yaw_rad) {
  const double pedal_sign =
      (p.main_rotor.spin == SpinDirection::kCounterClockwiseFromAbove) ? 1.0 : -1.0;
  Vec6 z;
  z << kCollectiveGuessRad, 0.0, 0.0, pedal_sign * kPedalGuessRad, 0.0, 0.0;
  Vec6 r = accelerations(p, z, yaw_rad);
  int it = 0;
  for (; it < kTrimMaxIterations && r.cwiseAbs().maxCoeff() >= kTrimTolerance; ++it) {
    Mat6 jac;
    for (int j = 0; j < 6; ++j) {
      Vec6 zp = z, zm = z;
      zp(j) += kJacobianStep;
      zm(j) -= kJacobianStep;
      jac.col(j) =
          (accelerations(p, zp, yaw_rad) - accelerations(p, zm, yaw_rad)) / (2.0 * kJacobianStep);
    }
    const Vec6 step = jac.fullPivLu().solve(-r);
    // Backtracking keeps Newton from overshooting into a region where C_T saturates.
    double scale = 1.0;
    Vec6 z_new = z + step;
    Vec6 r_new = accelerations(p, z_new, yaw_rad);
    while (r_new.norm() > r.norm() && scale > 1e-3) {
      scale *= 0.5;
      z_new = z + scale * step;
      r_new = accelerations(p, z_new, yaw_rad);
    }
    z = z_new;
    r = r_new;
  }

  TrimResult out;
  const Unknowns k = unpack(z, yaw_rad);
  out.command = k.u;
  out.attitude = k.e;
  out.state = hover_state(p, k.u, k.e);
  out.max_residual = r.cwiseAbs().maxCoeff();
  out.iterations = it;
  out.converged = std::isfinite(out.max_residual) && out.max_residual < kTrimTolerance &&
                  within(k.u.collective_rad, p.limits.collective) &&
                  within(k.u.lon_cyclic_rad, p.limits.lon_cyclic) &&
                  within(k.u.lat_cyclic_rad, p.limits.lat_cyclic) &&
                  within(k.u.pedal_rad, p.limits.pedal);
  return out;
}

Eigen::Matrix3d hover_control_moments(const HelicopterParams& p, const TrimResult& trim) {
  auto moment = [&](const ActuatorCommand& u) {
    const StateVector x = hover_state(p, u, trim.attitude);
    return compute_forces_moments(p, x, Environment{}).total_moment_body_nm;
  };
  Eigen::Matrix3d b;
  for (int j = 0; j < 3; ++j) {
    ActuatorCommand up = trim.command, um = trim.command;
    double* const plus[3] = {&up.pedal_rad, &up.lon_cyclic_rad, &up.lat_cyclic_rad};
    double* const minus[3] = {&um.pedal_rad, &um.lon_cyclic_rad, &um.lat_cyclic_rad};
    *plus[j] += kControlMomentStep;
    *minus[j] -= kControlMomentStep;
    b.col(j) = (moment(up) - moment(um)) / (2.0 * kControlMomentStep);
  }
  return b;
}

}  // namespace heli::model
