// unit.model.dynamics: x_dot = f(x, u): rigid-body invariants, symmetry, linearisation, servos.
#include <gtest/gtest.h>

#include <cmath>
#include <heli/math/rk4.hpp>

#include "heli/model/dynamics.hpp"
#include "heli/model/trim.hpp"

namespace heli::model {
namespace {

HelicopterParams free_body_params() {
  HelicopterParams p = xcell60_params();
  p.aero_enabled = false;
  p.gravity_enabled = false;
  return p;
}

TEST(Dynamics, GivenTorqueFreeTumbling_WhenIntegrated10sAt1ms_ThenEnergyMomentumAndNormConserved) {
  // GIVEN a free rigid body (no aerodynamics, no gravity) spinning about all three axes
  const HelicopterParams p = free_body_params();
  StateVector x = zero_state();
  set_rates(x, Vec3(2.0, -1.0, 3.0));
  const Vec3 inertia = p.inertia_kgm2;
  auto energy = [&](const StateVector& s) {
    return 0.5 * rates(s).dot(inertia.cwiseProduct(rates(s)));
  };
  // Angular momentum in the inertial frame is the conserved vector; its body magnitude too.
  auto momentum_ned = [&](const StateVector& s) {
    return Vec3(attitude(s) * Vec3(inertia.cwiseProduct(rates(s))));
  };
  const double e0 = energy(x);
  const Vec3 h0 = momentum_ned(x);
  // WHEN integrated with RK4 at 1 ms for 10 s (without renormalising the quaternion)
  auto f = [&](double, const StateVector& s) {
    return derivative(p, s, ActuatorCommand{}, Environment{});
  };
  double max_norm_err = 0.0;
  for (int i = 0; i < 10000; ++i) {
    x = math::rk4_step(f, 1e-3 * i, x, 1e-3);
    max_norm_err = std::max(max_norm_err, std::abs(x.segment<4>(kQuat).norm() - 1.0));
  }
  // THEN kinetic energy and |H| drift below 1e-6 relative, H keeps its direction, |q| stays 1
  EXPECT_LT(std::abs(energy(x) - e0) / e0, 1e-6);
  EXPECT_LT(std::abs(momentum_ned(x).norm() - h0.norm()) / h0.norm(), 1e-6);
  EXPECT_LT((momentum_ned(x) - h0).norm() / h0.norm(), 1e-6);
  EXPECT_LT(max_norm_err, 1e-6);
}

TEST(Dynamics, GivenFreeBodyConstantVelocity_WhenDerived_ThenPositionRateIsRotatedVelocity) {
  // GIVEN a yawed free body moving forward
  const HelicopterParams p = free_body_params();
  StateVector x = zero_state();
  set_attitude(x, math::quat_from_euler(math::Euler{0.0, 0.0, math::kPi / 2.0}));
  set_velocity_body(x, Vec3(3.0, 0.0, 0.0));
  // WHEN derived THEN it moves east at 3 m/s and does not accelerate
  const StateVector xd = derivative(p, x, ActuatorCommand{}, Environment{});
  EXPECT_LT((xd.segment<3>(kPos) - Vec3(0.0, 3.0, 0.0)).norm(), 1e-12);
  EXPECT_LT(xd.segment<3>(kVel).norm(), 1e-12);
}

TEST(Dynamics, GivenGravityOnly_WhenDerived_ThenFallsAtGAndAccelerometerReadsZero) {
  // GIVEN gravity on, aerodynamics off, pitched 30 deg
  HelicopterParams p = xcell60_params();
  p.aero_enabled = false;
  StateVector x = zero_state();
  set_attitude(x, math::quat_from_euler(math::Euler{0.0, math::deg_to_rad(30.0), 0.0}));
  // WHEN derived THEN the NED acceleration is (0, 0, g) and the specific force is zero
  const StateVector xd = derivative(p, x, ActuatorCommand{}, Environment{});
  const Vec3 acc_ned = attitude(x) * Vec3(xd.segment<3>(kVel));
  EXPECT_LT((acc_ned - Vec3(0.0, 0.0, p.gravity_mps2)).norm(), 1e-12);
  EXPECT_LT(specific_force_body(p, x, Environment{}).norm(), 1e-12);
}

TEST(Dynamics, GivenHoverTrim_WhenAccelerometerRead_ThenMinusGAlongBodyZ) {
  // GIVEN the trimmed hover WHEN the ideal accelerometer is read THEN |f| = g, mostly -z
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  const Vec3 f = specific_force_body(p, t.state, Environment{});
  EXPECT_NEAR(f.norm(), p.gravity_mps2, 1e-6);
  EXPECT_LT(f.z(), -0.99 * p.gravity_mps2);
}

TEST(Dynamics, GivenMirroredLateralCyclic_WhenDerived_ThenRollAccelerationFlipsSign) {
  // GIVEN trim and a lateral-cyclic step of +-0.01 rad applied to the servo state
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  ASSERT_TRUE(t.converged);
  const double delta = 0.01;
  auto roll_acc = [&](double d) {
    StateVector x = t.state;
    x(kServoLatCyclic) += d;
    ActuatorCommand u = t.command;
    u.lat_cyclic_rad += d;
    // Flapping at its new steady state: the quasi-steady control moment.
    const Eigen::Vector2d flap = steady_state_flapping(p, x, Environment{});
    set_flapping(x, flap.x(), flap.y());
    return derivative(p, x, u, Environment{})(kOmega);
  };
  // WHEN derived
  const double plus = roll_acc(delta);
  const double minus = roll_acc(-delta);
  // THEN roll acceleration is positive for right cyclic, negative for left, equal within 2 %
  EXPECT_GT(plus, 0.0);
  EXPECT_LT(minus, 0.0);
  EXPECT_NEAR(plus, -minus, 0.02 * plus);
}

TEST(Dynamics, GivenHover_WhenLinearised_ThenCyclicGainsMatchAnalyticFlappingModel) {
  // GIVEN the trimmed hover
  const HelicopterParams p = xcell60_params();
  const TrimResult t = trim_hover(p);
  ASSERT_TRUE(t.converged);
  const ForcesMoments f0 = compute_forces_moments(p, t.state, Environment{});
  const MainRotorParams& mr = p.main_rotor;
  const double k_eff = mr.hub_stiffness_nm_per_rad + f0.main_rotor_thrust_n * mr.hub_height_m;
  // WHEN d(p_dot)/d(lat) and d(q_dot)/d(lon) are taken numerically with steady flapping
  const double h = 1e-6;
  auto acc = [&](int servo, double d, int axis) {
    StateVector x = t.state;
    x(servo) += d;
    const Eigen::Vector2d flap = steady_state_flapping(p, x, Environment{});
    set_flapping(x, flap.x(), flap.y());
    ActuatorCommand u = servo_positions(x);
    return derivative(p, x, u, Environment{})(kOmega + axis);
  };
  const double dp_dlat = (acc(kServoLatCyclic, h, 0) - acc(kServoLatCyclic, -h, 0)) / (2 * h);
  const double dq_dlon = (acc(kServoLonCyclic, h, 1) - acc(kServoLonCyclic, -h, 1)) / (2 * h);
  // THEN they match (K_beta + T h_mr) B_lat / Ixx and (K_beta + T h_mr) A_lon / Iyy within 3 %
  const double dp_expected = k_eff * mr.b_lat_rad_per_rad / p.inertia_kgm2.x();
  const double dq_expected = k_eff * mr.a_lon_rad_per_rad / p.inertia_kgm2.y();
  EXPECT_NEAR(dp_dlat, dp_expected, 0.03 * dp_expected);
  EXPECT_NEAR(dq_dlon, dq_expected, 0.03 * dq_expected);
}

TEST(Dynamics, GivenPitchRate_WhenDerived_ThenFlappingLagsTheFuselage) {
  // GIVEN hover with a nose-up pitch rate
  const HelicopterParams p = xcell60_params();
  StateVector x = trim_hover(p).state;
  x(kOmega + 1) = 1.0;
  // WHEN derived THEN a1s_dot = -q + (steady - a1s)/tau = -q exactly at steady flapping
  const StateVector xd = derivative(p, x, servo_positions(x), Environment{});
  EXPECT_NEAR(xd(kA1s), -1.0, 1e-9);
}

TEST(Dynamics, GivenLargeServoError_WhenDerived_ThenRateLimitedAndCommandClamped) {
  // GIVEN servos at zero and a collective command far beyond the limit
  const HelicopterParams p = xcell60_params();
  const StateVector x = zero_state();
  ActuatorCommand u;
  u.collective_rad = 10.0;
  u.pedal_rad = 1e-4;
  // WHEN derived
  const StateVector xd = derivative(p, x, u, Environment{});
  // THEN the collective moves at the rate limit, the small pedal error by (cmd - x)/tau
  EXPECT_DOUBLE_EQ(xd(kServoCollective), p.servo.rate_limit_radps);
  EXPECT_NEAR(xd(kServoPedal), 1e-4 / p.servo.time_constant_s, 1e-15);
  // AND clamp_to_limits holds the command at the top of the range
  EXPECT_DOUBLE_EQ(clamp_to_limits(p, u).collective_rad, p.limits.collective.max_rad);
}

}  // namespace
}  // namespace heli::model
