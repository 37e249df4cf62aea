// unit.model.forces: inflow solution and the per-component force/moment build-up.
#include <gtest/gtest.h>

#include <cmath>

#include "heli/model/forces.hpp"
#include "heli/model/trim.hpp"

namespace heli::model {
namespace {

RotorInflowInput main_rotor_input(const HelicopterParams& p, double pitch_rad, double normal) {
  const MainRotorParams& m = p.main_rotor;
  return RotorInflowInput{p.air_density_kgpm3,
                          m.speed_radps,
                          m.radius_m,
                          m.lift_slope_per_rad,
                          m.blade_count,
                          m.chord_m,
                          m.ct_max,
                          pitch_rad,
                          normal,
                          0.0};
}

TEST(Forces, GivenHoverInflow_WhenSolved_ThenMomentumAndBladeElementAgree) {
  // GIVEN the X-Cell main rotor in hover at 6 deg collective
  const HelicopterParams p = xcell60_params();
  const RotorInflowInput in = main_rotor_input(p, math::deg_to_rad(6.0), 0.0);
  // WHEN the inflow is solved
  const RotorInflow r = solve_rotor_inflow(in);
  // THEN hover momentum theory T = 2 rho A v_i^2 holds to 1e-9 relative
  const double area = math::kPi * in.radius_m * in.radius_m;
  EXPECT_GT(r.thrust_n, 0.0);
  EXPECT_NEAR(r.thrust_n, 2.0 * in.air_density_kgpm3 * area * r.induced_mps * r.induced_mps,
              1e-9 * r.thrust_n);
}

TEST(Forces, GivenOppositePitch_WhenSolved_ThenThrustIsOdd) {
  // GIVEN +-5 deg collective in hover
  const HelicopterParams p = xcell60_params();
  // WHEN solved
  const RotorInflow plus = solve_rotor_inflow(main_rotor_input(p, 0.087, 0.0));
  const RotorInflow minus = solve_rotor_inflow(main_rotor_input(p, -0.087, 0.0));
  // THEN the thrust and induced velocity flip sign with equal magnitude
  EXPECT_NEAR(plus.thrust_n, -minus.thrust_n, 1e-9);
  EXPECT_NEAR(plus.induced_mps, -minus.induced_mps, 1e-9);
}

TEST(Forces, GivenClimbVelocity_WhenSolved_ThenThrustDrops) {
  // GIVEN the same collective while climbing at 2 m/s (normal velocity -2 m/s)
  const HelicopterParams p = xcell60_params();
  // WHEN solved THEN the thrust is lower than in hover (climb reduces angle of attack)
  const double hover = solve_rotor_inflow(main_rotor_input(p, 0.1, 0.0)).thrust_n;
  const double climb = solve_rotor_inflow(main_rotor_input(p, 0.1, -2.0)).thrust_n;
  EXPECT_LT(climb, hover);
}

TEST(Forces, GivenHugeCollective_WhenSolved_ThenThrustBoundedByCtMax) {
  // GIVEN 40 deg collective
  const HelicopterParams p = xcell60_params();
  const RotorInflowInput in = main_rotor_input(p, 0.7, 0.0);
  // WHEN solved THEN T <= C_T,max rho A (Omega R)^2
  const double tip = in.speed_radps * in.radius_m;
  const double t_max =
      in.ct_max * in.air_density_kgpm3 * math::kPi * in.radius_m * in.radius_m * tip * tip;
  EXPECT_LE(solve_rotor_inflow(in).thrust_n, t_max * (1.0 + 1e-12));
  EXPECT_GT(solve_rotor_inflow(in).thrust_n, 0.99 * t_max);
}

TEST(Forces, GivenTrimmedHover_WhenComponentsSummed_ThenTotalsMatchAndSignsAsDerived) {
  // GIVEN the trimmed hover
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  ASSERT_TRUE(t.converged);
  // WHEN the forces are computed
  const ForcesMoments f = compute_forces_moments(p, t.state, Environment{});
  // THEN the totals equal the component sum and vanish
  const Vec3 sum = f.main_rotor.force_body_n + f.tail_rotor.force_body_n + f.fuselage.force_body_n +
                   f.fin.force_body_n + f.stabiliser.force_body_n + f.gravity.force_body_n +
                   f.external.force_body_n;
  EXPECT_LT((sum - f.total_force_body_n).norm(), 1e-12);
  EXPECT_LT(f.total_force_body_n.norm(), 1e-6 * p.mass_kg);
  // AND the main rotor carries the weight plus the small downwash loads, the tail rotor pushes
  // right (+y) and cancels the nose-right main-rotor torque
  EXPECT_NEAR(f.main_rotor_thrust_n, p.mass_kg * p.gravity_mps2, 0.05 * p.mass_kg * 9.81);
  EXPECT_GT(f.tail_rotor_thrust_n, 0.0);
  EXPECT_GT(f.main_rotor.moment_body_nm.z(), 0.0);
  EXPECT_NEAR(f.tail_rotor.moment_body_nm.z(), -p.tail_rotor.arm_m * f.tail_rotor_thrust_n, 1e-12);
  // AND the fuselage in the downwash is pushed down
  EXPECT_GT(f.fuselage.force_body_n.z(), 0.0);
}

TEST(Forces, GivenForwardSpeed_WhenComputed_ThenFuselageDragOpposesMotion) {
  // GIVEN 10 m/s forward at the hover controls
  const HelicopterParams p = xcell60_params();
  StateVector x = trim_hover(p).state;
  set_attitude(x, Quat::Identity());  // level and north-facing: body x = north
  set_velocity_body(x, Vec3(10.0, 0.0, 0.0));
  // WHEN computed THEN the fuselage X force is negative
  EXPECT_LT(compute_forces_moments(p, x, Environment{}).fuselage.force_body_n.x(), 0.0);
  // AND a tail wind of the same speed gives zero relative air speed: no x drag
  Environment env;
  env.wind_ned_mps = Vec3(10.0, 0.0, 0.0);
  EXPECT_NEAR(compute_forces_moments(p, x, env).fuselage.force_body_n.x(), 0.0, 1e-12);
}

TEST(Forces, GivenYawRate_WhenComputed_ThenFinAndTailRotorDampIt) {
  // GIVEN hover with a nose-right yaw rate
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  StateVector x = t.state;
  set_rates(x, Vec3(0.0, 0.0, 1.0));
  // WHEN computed THEN the tail rotor and the fin produce nose-left (negative) moment changes
  const ForcesMoments f0 = compute_forces_moments(p, t.state, Environment{});
  const ForcesMoments f1 = compute_forces_moments(p, x, Environment{});
  EXPECT_LT(f1.tail_rotor.moment_body_nm.z() - f0.tail_rotor.moment_body_nm.z(), 0.0);
  EXPECT_LT(f1.fin.moment_body_nm.z(), 0.0);
}

TEST(Forces, GivenAeroDisabled_WhenComputed_ThenOnlyGravityAndExternal) {
  // GIVEN aerodynamics off and an external torque
  HelicopterParams p = xcell60_params();
  p.aero_enabled = false;
  Environment env;
  env.torque_body_nm = Vec3(1.0, 2.0, 3.0);
  // WHEN computed at hover controls
  const ForcesMoments f = compute_forces_moments(p, trim_hover(xcell60_params()).state, env);
  // THEN the moment is the external torque and no rotor thrust exists
  EXPECT_LT((f.total_moment_body_nm - env.torque_body_nm).norm(), 1e-15);
  EXPECT_EQ(f.main_rotor_thrust_n, 0.0);
  EXPECT_NEAR(f.total_force_body_n.norm(), p.mass_kg * p.gravity_mps2, 1e-9);
}

}  // namespace
}  // namespace heli::model
