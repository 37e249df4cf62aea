#pragma once
// Physical parameters of the small-helicopter plant (Gavrilets 2001 model family, the X-Cell 60
// SE as the built-in set). Every field carries its unit in its name; "arm" is a distance behind
// the centre of gravity along -x_body, "height" a distance above it along -z_body (FRD body).
#include <heli/math/rotation.hpp>

namespace heli::model {

using math::Vec3;

/// Direction the main rotor turns, seen from above. It decides the sign of the main-rotor torque
/// reaction on the fuselage and so the sign of the tail-rotor thrust needed in hover.
enum class SpinDirection { kCounterClockwiseFromAbove, kClockwiseFromAbove };

/// Main rotor with its stabiliser bar folded into a first-order tip-path-plane (TPP) model.
struct MainRotorParams {
  double radius_m{0.775};                 ///< blade radius R [m]
  double speed_radps{167.0};              ///< rotor speed Omega [rad/s], governed (constant)
  double chord_m{0.058};                  ///< blade chord c [m]
  int blade_count{2};                     ///< number of blades B [-]
  double lift_slope_per_rad{5.5};         ///< blade lift-curve slope a [1/rad]
  double profile_drag_coeff{0.024};       ///< blade profile drag coefficient C_D0 [-]
  double ct_max{0.0055};                  ///< bound on |thrust coefficient| C_T [-]
  double hub_height_m{0.235};             ///< hub above the centre of gravity h_mr [m]
  double hub_stiffness_nm_per_rad{54.0};  ///< effective flapping spring K_beta [N·m/rad]
  double flap_time_constant_s{0.1};       ///< effective rotor (with bar) time constant tau_e [s]
  double a_lon_rad_per_rad{4.2};  ///< longitudinal cyclic -> a1s steady gain A_lon [rad/rad]
  double a_lat_rad_per_rad{0.0};  ///< lateral cyclic -> a1s cross gain A_lat [rad/rad]
  double b_lat_rad_per_rad{4.2};  ///< lateral cyclic -> b1s steady gain B_lat [rad/rad]
  double b_lon_rad_per_rad{0.0};  ///< longitudinal cyclic -> b1s cross gain B_lon [rad/rad]
  double blowback_scale{0.2};     ///< K_mu: scales the flapping-vs-advance-ratio derivative [-]
  SpinDirection spin{SpinDirection::kCounterClockwiseFromAbove};
};

/// Tail rotor: thrust along +y_body for positive pedal (blade pitch).
struct TailRotorParams {
  double radius_m{0.13};           ///< blade radius [m]
  double gear_ratio{4.66};         ///< Omega_tr / Omega_mr [-]
  double chord_m{0.029};           ///< blade chord [m]
  int blade_count{2};              ///< number of blades [-]
  double lift_slope_per_rad{5.0};  ///< blade lift-curve slope [1/rad]
  double ct_max{0.05};             ///< bound on |thrust coefficient| [-]
  double arm_m{0.91};              ///< hub behind the centre of gravity [m]
  double height_m{0.08};           ///< hub above the centre of gravity [m]
};

/// Fuselage as three flat-plate drag areas; its centre of pressure sits at the cg (no moment).
struct FuselageParams {
  double drag_area_x_m2{0.1};   ///< frontal equivalent flat-plate area S_x [m^2]
  double drag_area_y_m2{0.22};  ///< side equivalent flat-plate area S_y [m^2]
  double drag_area_z_m2{0.15};  ///< vertical equivalent flat-plate area S_z [m^2]
};

/// A lifting surface at the tail (vertical fin or horizontal stabiliser).
struct LiftingSurfaceParams {
  double area_m2{0.01};            ///< planform area [m^2]
  double lift_slope_per_rad{3.0};  ///< lift-curve slope [1/rad]
  double stall_angle_rad{0.29};    ///< angle of attack where linear lift stops growing [rad]
  double arm_m{0.71};              ///< aerodynamic centre behind the cg [m]
  double height_m{0.0};            ///< aerodynamic centre above the cg [m]
  double downwash_factor{0.0};     ///< share of main-rotor induced velocity it sees [-], 0..2
};

/// First-order blade-pitch servo with a rate limit, the same for all four channels.
struct ServoParams {
  double time_constant_s{0.025};  ///< lag time constant [s]
  double rate_limit_radps{6.0};   ///< blade-pitch rate limit [rad/s]
};

/// Travel of one blade-pitch channel [rad].
struct ChannelLimits {
  double min_rad{0.0};
  double max_rad{0.0};
};

struct ControlLimits {
  ChannelLimits collective{-0.1745, 0.2618};  ///< main-rotor collective [rad]
  ChannelLimits lon_cyclic{-0.06, 0.06};      ///< longitudinal cyclic [rad]
  ChannelLimits lat_cyclic{-0.06, 0.06};      ///< lateral cyclic [rad]
  ChannelLimits pedal{-0.4, 0.4};             ///< tail-rotor collective [rad]
};

/// Complete plant description. The defaults equal xcell60_params().
struct HelicopterParams {
  double mass_kg{8.2};  ///< total mass m [kg]
  Vec3 inertia_kgm2{
      0.18, 0.34,
      0.28};  ///< diagonal inertia Ixx, Iyy, Izz [kg·m^2] (Ixz neglected, paper sec. 2.3)
  double gravity_mps2{9.81};        ///< gravitational acceleration g [m/s^2]
  double air_density_kgpm3{1.204};  ///< air density rho [kg/m^3]
  MainRotorParams main_rotor{};
  TailRotorParams tail_rotor{};
  FuselageParams fuselage{};
  LiftingSurfaceParams fin{0.012, 2.0, 0.29, 0.91, 0.05, 0.0};
  LiftingSurfaceParams stabiliser{0.01, 3.0, 0.29, 0.71, 0.0, 1.0};
  ServoParams servo{};
  ControlLimits limits{};
  /// Test switches: false removes every aerodynamic force and moment (rotors, fuselage, fin,
  /// stabiliser) / gravity, leaving the rigid body with external loads only.
  bool aero_enabled{true};
  bool gravity_enabled{true};
};

/// Throws std::invalid_argument "field.path: got V, accepted: ..." for the first bad field.
void validate(const HelicopterParams& p);

/// The built-in X-Cell 60 SE set (identical to deploy/config/helicopter/xcell60.yaml).
HelicopterParams xcell60_params();

/// A copy with inertia scaled by `inertia_scale` and mass by `mass_scale` (both > 0, else
/// std::invalid_argument) -- for plant/model mismatch studies.
HelicopterParams scaled(const HelicopterParams& p, double inertia_scale, double mass_scale);

bool operator==(const ChannelLimits& a, const ChannelLimits& b);
bool operator==(const MainRotorParams& a, const MainRotorParams& b);
bool operator==(const TailRotorParams& a, const TailRotorParams& b);
bool operator==(const FuselageParams& a, const FuselageParams& b);
bool operator==(const LiftingSurfaceParams& a, const LiftingSurfaceParams& b);
bool operator==(const ServoParams& a, const ServoParams& b);
bool operator==(const ControlLimits& a, const ControlLimits& b);
bool operator==(const HelicopterParams& a, const HelicopterParams& b);
inline bool operator!=(const HelicopterParams& a, const HelicopterParams& b) {
  return !(a == b);
}

}  // namespace heli::model
