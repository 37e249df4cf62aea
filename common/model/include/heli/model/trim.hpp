#pragma once
// Hover trim and the hover control-moment matrix the controller's nominal model is built from.
#include <Eigen/Core>
#include <heli/model/params.hpp>
#include <heli/model/state.hpp>

namespace heli::model {

struct TrimResult {
  StateVector state;        ///< trimmed state: at the origin, at rest, flapping/servos steady
  ActuatorCommand command;  ///< trim blade pitch [rad]
  math::Euler attitude;     ///< trim roll, pitch [rad] (yaw as requested)
  double max_residual{0};   ///< max |body acceleration| over u,v,w_dot [m/s^2], p,q,r_dot [rad/s^2]
  int iterations{0};        ///< Newton iterations used
  bool converged{false};    ///< max_residual < 1e-9 and the command within the limits
};

/// Solves collective, lon_cyclic, lat_cyclic, pedal, roll and pitch (six unknowns) so that the
/// six body accelerations vanish in hover at heading `yaw_rad`, with zero velocity and rates,
/// flapping at its steady state and the servos at the command. Newton's method with a
/// central-difference Jacobian and a backtracking step. The small roll is needed because the
/// tail-rotor side force must be balanced by a tilted main-rotor thrust vector.
TrimResult trim_hover(const HelicopterParams& p, double yaw_rad = 0.0);

/// d(L, M, N)/d(pedal, lon_cyclic, lat_cyclic) [N·m/rad] at the trim point, rows [L, M, N],
/// columns in the paper's input order [theta_t (pedal), theta_z (lon), theta_h (lat)], with
/// flapping at its (quasi-)steady state for each perturbed input. Central differences.
/// Dividing row i by the inertia gives the paper's G(x) entries for the compensated channel.
Eigen::Matrix3d hover_control_moments(const HelicopterParams& p, const TrimResult& trim);

/// The state trim_hover() evaluates for a given command and attitude (exposed for tests).
StateVector hover_state(const HelicopterParams& p, const ActuatorCommand& u,
                        const math::Euler& attitude);

}  // namespace heli::model
