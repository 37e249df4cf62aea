#include "heli/model/forces.hpp"

#include <algorithm>
#include <cmath>

namespace heli::model {
namespace {

using math::kPi;

// Blade-element thrust acts at an effective 2/3 of the radius for a rectangular, untwisted
// blade in the Heffley & Mnich (1988) formulation.
constexpr double kBladeElementRadiusFraction = 2.0 / 3.0;
// Profile-power growth with advance ratio, C_Q0 = C_D0 sigma / 8 (1 + 7/3 mu^2) (task spec /
// Gavrilets 2001).
constexpr double kProfilePowerMuFactor = 7.0 / 3.0;
// Newton iterations of the inflow solve: it converges in ~5-8; the cap only bounds the cost.
constexpr int kInflowMaxIterations = 60;
constexpr double kInflowTolerance = 1e-13;

struct InflowEval {
  double thrust_n;
  double residual;  // v - F(v)
};

InflowEval eval_inflow(const RotorInflowInput& in, double k_thrust, double t_max, double area,
                       double v) noexcept {
  const double w_b =
      in.normal_mps + kBladeElementRadiusFraction * in.speed_radps * in.radius_m * in.pitch_rad;
  const double thrust = std::clamp(k_thrust * (w_b - v), -t_max, t_max);
  const double vhat_sq = in.in_plane_sq_m2ps2 + in.normal_mps * (in.normal_mps - 2.0 * v);
  const double half = 0.5 * vhat_sq;
  const double t_term = thrust / (2.0 * in.air_density_kgpm3 * area);
  const double vi_sq = std::max(0.0, std::sqrt(half * half + t_term * t_term) - half);
  return InflowEval{thrust, v - std::sqrt(vi_sq)};
}

// Normal force of a lifting surface: linear lift a*alpha*q*S up to the stall angle (then held)
// plus the flat-plate cross-flow term |v_n| v_n, which takes over at large angle of attack and in
// hover (Gavrilets 2001 uses the two regimes separately; their sum keeps the force continuous so
// the trim's Newton iteration and RK4 see a Lipschitz right-hand side). > 0 opposes v_n.
double surface_normal_force(double rho, const LiftingSurfaceParams& s, double v_axial,
                            double v_normal) noexcept {
  const double ax = std::abs(v_axial);
  const double v_lin = std::tan(s.stall_angle_rad) * ax;
  const double lift = s.lift_slope_per_rad * ax * std::clamp(v_normal, -v_lin, v_lin);
  return -0.5 * rho * s.area_m2 * (lift + std::abs(v_normal) * v_normal);
}

}  // namespace

RotorInflow solve_rotor_inflow(const RotorInflowInput& in_raw) noexcept {
  // The momentum relation above only yields v_i >= 0, i.e. thrust along the positive axis. For
  // a blade-element inflow w_b < 0 (negative pitch, e.g. the pedal of a clockwise rotor, or
  // negative collective) the symmetric, untwisted rotor is solved mirrored -- pitch and normal
  // velocity negated -- and thrust and induced velocity are negated back, so thrust(pitch) is
  // odd and v_i has the sign of the thrust.
  const double w_b_raw = in_raw.normal_mps + kBladeElementRadiusFraction * in_raw.speed_radps *
                                                 in_raw.radius_m * in_raw.pitch_rad;
  const double mirror = (w_b_raw < 0.0) ? -1.0 : 1.0;
  RotorInflowInput in = in_raw;
  in.pitch_rad *= mirror;
  in.normal_mps *= mirror;
  const double area = kPi * in.radius_m * in.radius_m;
  const double tip_speed = in.speed_radps * in.radius_m;
  const double k_thrust = in.air_density_kgpm3 * in.speed_radps * in.radius_m * in.radius_m *
                          in.lift_slope_per_rad * static_cast<double>(in.blade_count) * in.chord_m /
                          4.0;
  const double t_max = in.ct_max * in.air_density_kgpm3 * area * tip_speed * tip_speed;

  // r(v) = v - F(v) with F >= 0, so r(0) <= 0. Find an upper bracket by doubling.
  double lo = 0.0;
  double hi = std::max(
      {1.0, std::sqrt(t_max / (2.0 * in.air_density_kgpm3 * area)), 2.0 * std::abs(in.normal_mps)});
  for (int i = 0; i < 40 && eval_inflow(in, k_thrust, t_max, area, hi).residual < 0.0; ++i) {
    lo = hi;
    hi *= 2.0;
  }
  const InflowEval at_zero = eval_inflow(in, k_thrust, t_max, area, 0.0);
  if (at_zero.residual >= 0.0) return RotorInflow{mirror * at_zero.thrust_n, 0.0};

  // Start from the hover momentum value of the zero-inflow thrust.
  double v = std::sqrt(std::abs(at_zero.thrust_n) / (2.0 * in.air_density_kgpm3 * area));
  if (!(v > lo && v < hi)) v = 0.5 * (lo + hi);
  InflowEval e = eval_inflow(in, k_thrust, t_max, area, v);
  for (int i = 0; i < kInflowMaxIterations; ++i) {
    if (std::abs(e.residual) <= kInflowTolerance * (1.0 + v)) break;
    if (e.residual < 0.0) {
      lo = v;
    } else {
      hi = v;
    }
    if (hi - lo <= kInflowTolerance * (1.0 + v)) break;
    const double dv = 1e-7 * (1.0 + v);
    const double slope =
        (eval_inflow(in, k_thrust, t_max, area, v + dv).residual - e.residual) / dv;
    double next = (slope > 0.0) ? v - e.residual / slope : 0.5 * (lo + hi);
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    v = next;
    e = eval_inflow(in, k_thrust, t_max, area, v);
  }
  return RotorInflow{mirror * e.thrust_n, mirror * v};
}

ForcesMoments compute_forces_moments(const HelicopterParams& p, const StateVector& x,
                                     const Environment& env) noexcept {
  ForcesMoments out;
  const Quat q = attitude(x);
  const Vec3 omega = rates(x);
  const double rho = p.air_density_kgpm3;

  out.external.force_body_n = env.force_body_n;
  out.external.moment_body_nm = env.torque_body_nm;
  if (p.gravity_enabled) {
    out.gravity.force_body_n = q.conjugate() * Vec3(0.0, 0.0, p.mass_kg * p.gravity_mps2);
  }

  if (p.aero_enabled) {
    // Air-relative velocity of the cg in body axes.
    const Vec3 v_air = velocity_body(x) - q.conjugate() * env.wind_ned_mps;
    const double ua = v_air.x(), va = v_air.y(), wa = v_air.z();
    const double a1 = a1s(x), b1 = b1s(x);
    const ActuatorCommand pitch = servo_positions(x);

    // --- Main rotor (Gavrilets 2001 eqs for T_mr, Q_mr; Heffley & Mnich 1988 inflow) ---
    const MainRotorParams& mr = p.main_rotor;
    const double area = kPi * mr.radius_m * mr.radius_m;
    const double tip = mr.speed_radps * mr.radius_m;
    // Velocity normal to the tilted disc (positive down through it).
    const double w_r = wa + a1 * ua - b1 * va;
    const RotorInflow mri = solve_rotor_inflow(
        RotorInflowInput{rho, mr.speed_radps, mr.radius_m, mr.lift_slope_per_rad, mr.blade_count,
                         mr.chord_m, mr.ct_max, pitch.collective_rad, w_r, ua * ua + va * va});
    const double thrust = mri.thrust_n;
    const double ct = thrust / (rho * area * tip * tip);
    const double mu_sq = (ua * ua + va * va) / (tip * tip);
    const double solidity = static_cast<double>(mr.blade_count) * mr.chord_m / (kPi * mr.radius_m);
    // C_Q = C_T (v_i - w_r)/(Omega R) + C_D0 sigma/8 (1 + 7/3 mu^2): induced + profile power.
    const double cq =
        ct * (mri.induced_mps - w_r) / tip +
        mr.profile_drag_coeff * solidity / 8.0 * (1.0 + kProfilePowerMuFactor * mu_sq);
    const double torque = cq * rho * area * tip * tip * mr.radius_m;
    const Vec3 f_mr(-thrust * std::sin(a1), thrust * std::sin(b1),
                    -thrust * std::cos(a1) * std::cos(b1));
    const Vec3 hub(0.0, 0.0, -mr.hub_height_m);
    const double spin_sign = (mr.spin == SpinDirection::kCounterClockwiseFromAbove) ? 1.0 : -1.0;
    // Hub spring K_beta acts on the flapping angles directly (Gavrilets 2001: L = (K_beta +
    // T h) b1s, M = (K_beta + T h) a1s; the T h part is hub x F below).
    out.main_rotor.force_body_n = f_mr;
    out.main_rotor.moment_body_nm =
        hub.cross(f_mr) + Vec3(mr.hub_stiffness_nm_per_rad * b1, mr.hub_stiffness_nm_per_rad * a1,
                               spin_sign * torque);
    out.main_rotor_thrust_n = thrust;
    out.main_rotor_torque_nm = torque;
    out.main_rotor_induced_mps = mri.induced_mps;

    // --- Tail rotor: same inflow model, thrust along +y_body ---
    const TailRotorParams& tr = p.tail_rotor;
    const Vec3 tr_pos(-tr.arm_m, 0.0, -tr.height_m);
    const Vec3 v_tr = v_air + omega.cross(tr_pos);
    const RotorInflow tri = solve_rotor_inflow(
        RotorInflowInput{rho, tr.gear_ratio * mr.speed_radps, tr.radius_m, tr.lift_slope_per_rad,
                         tr.blade_count, tr.chord_m, tr.ct_max, pitch.pedal_rad, -v_tr.y(),
                         v_tr.x() * v_tr.x() + v_tr.z() * v_tr.z()});
    const Vec3 f_tr(0.0, tri.thrust_n, 0.0);
    out.tail_rotor.force_body_n = f_tr;
    out.tail_rotor.moment_body_nm = tr_pos.cross(f_tr);
    out.tail_rotor_thrust_n = tri.thrust_n;
    out.tail_rotor_induced_mps = tri.induced_mps;

    // --- Fuselage: flat-plate drag in the rotor downwash (Gavrilets 2001) ---
    const double w_fus = wa - mri.induced_mps;
    const double v_inf = std::sqrt(ua * ua + va * va + w_fus * w_fus);
    const FuselageParams& fu = p.fuselage;
    out.fuselage.force_body_n =
        -0.5 * rho * v_inf *
        Vec3(fu.drag_area_x_m2 * ua, fu.drag_area_y_m2 * va, fu.drag_area_z_m2 * w_fus);

    // --- Vertical fin: side force from the side-slip at the fin ---
    const Vec3 fin_pos(-p.fin.arm_m, 0.0, -p.fin.height_m);
    Vec3 v_fin = v_air + omega.cross(fin_pos);
    v_fin.z() -= p.fin.downwash_factor * mri.induced_mps;
    const Vec3 f_fin(0.0, surface_normal_force(rho, p.fin, v_fin.x(), v_fin.y()), 0.0);
    out.fin.force_body_n = f_fin;
    out.fin.moment_body_nm = fin_pos.cross(f_fin);

    // --- Horizontal stabiliser: vertical force, sits in the main-rotor downwash ---
    const Vec3 ht_pos(-p.stabiliser.arm_m, 0.0, -p.stabiliser.height_m);
    Vec3 v_ht = v_air + omega.cross(ht_pos);
    v_ht.z() -= p.stabiliser.downwash_factor * mri.induced_mps;
    const Vec3 f_ht(0.0, 0.0, surface_normal_force(rho, p.stabiliser, v_ht.x(), v_ht.z()));
    out.stabiliser.force_body_n = f_ht;
    out.stabiliser.moment_body_nm = ht_pos.cross(f_ht);
  }

  const ComponentWrench* parts[] = {&out.main_rotor, &out.tail_rotor, &out.fuselage, &out.fin,
                                    &out.stabiliser, &out.gravity,    &out.external};
  for (const ComponentWrench* c : parts) {
    out.total_force_body_n += c->force_body_n;
    out.total_moment_body_nm += c->moment_body_nm;
  }
  return out;
}

}  // namespace heli::model
