#pragma once
// Force and moment build-up of the paper's section 2.2 (main rotor T_m and Q_mr, tail rotor T_r,
// fuselage F_jz, fin F_c, stabiliser F_p, gravity G), one component at a time, in the form of
// Gavrilets 2001 / Heffley & Mnich 1988. All forces in FRD body axes at the cg [N], moments
// about the cg in body axes [N·m].
//
// Sign conventions (derived here, relied on by the trim and by the controller's nominal model):
//  - Main rotor thrust T > 0 points along the tip-path-plane normal, i.e. up (-z_body) when the
//    disc is level: X = -T sin a1s, Y = T sin b1s, Z = -T cos a1s cos b1s.
//  - Counter-clockwise seen from above, the rotor spin vector is -z_body; the engine drives
//    the rotor with a torque along -z, so the fuselage feels +Q about z (nose-right yaw).
//    The tail rotor must then push the tail to the right: its thrust is along +y_body and the
//    hover pedal is positive. A clockwise rotor flips the torque sign (and the trim pedal).
//  - Tail-rotor thrust at (-arm, 0, -height) gives L = +height*T_tr, N = -arm*T_tr.
#include <heli/model/params.hpp>
#include <heli/model/state.hpp>

namespace heli::model {

/// One component's contribution.
struct ComponentWrench {
  Vec3 force_body_n{0, 0, 0};
  Vec3 moment_body_nm{0, 0, 0};
};

struct ForcesMoments {
  ComponentWrench main_rotor, tail_rotor, fuselage, fin, stabiliser, gravity, external;
  Vec3 total_force_body_n{0, 0, 0};    ///< sum of all components [N]
  Vec3 total_moment_body_nm{0, 0, 0};  ///< sum of all components [N·m]
  double main_rotor_thrust_n{0};       ///< T_mr [N], > 0 = up through the disc
  double main_rotor_torque_nm{0};      ///< shaft torque Q_mr [N·m], > 0 while powered
  double main_rotor_induced_mps{0};    ///< induced velocity v_i [m/s], sign of the thrust
  double tail_rotor_thrust_n{0};       ///< T_tr [N], > 0 = along +y_body
  double tail_rotor_induced_mps{0};    ///< tail-rotor induced velocity [m/s], sign of thrust
};

/// Result of the momentum/blade-element inflow solution for one rotor.
struct RotorInflow {
  double thrust_n{0};
  double induced_mps{0};
};

/// Inputs of the inflow solution. `normal_mps` is the rotor's velocity relative to the air along
/// the direction opposite to its thrust (w_r of Heffley & Mnich: > 0 when moving into the thrust
/// direction's wake side, e.g. descending for the main rotor); `in_plane_sq_m2ps2` the squared
/// air speed in the disc plane.
struct RotorInflowInput {
  double air_density_kgpm3;
  double speed_radps;
  double radius_m;
  double lift_slope_per_rad;
  int blade_count;
  double chord_m;
  double ct_max;
  double pitch_rad;
  double normal_mps;
  double in_plane_sq_m2ps2;
};

/// Solves Heffley & Mnich (1988) / Gavrilets (2001):
///   T   = (w_b - v_i) rho Omega R^2 a B c / 4,  w_b = w_r + (2/3) Omega R theta   (blade element)
///   v_i^2 = sqrt((vhat^2/2)^2 + (T/(2 rho A))^2) - vhat^2/2,
///   vhat^2 = u^2 + v^2 + w_r (w_r - 2 v_i)                                         (momentum)
/// with |T| <= C_T,max rho A (Omega R)^2, by a bracketed Newton iteration on v_i (converges to
/// ~1e-13 relative; bisection guards the steps, so it cannot diverge). Negative blade-element
/// inflow is solved mirrored, so thrust is odd in pitch and the returned induced velocity has
/// the sign of the thrust. noexcept, no allocation.
RotorInflow solve_rotor_inflow(const RotorInflowInput& in) noexcept;

/// All components at state x (flapping and blade pitch are read from the state: the servos'
/// actual positions, not the commands).
ForcesMoments compute_forces_moments(const HelicopterParams& p, const StateVector& x,
                                     const Environment& env) noexcept;

}  // namespace heli::model
