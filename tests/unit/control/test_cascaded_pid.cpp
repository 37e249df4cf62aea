// Cascaded PID baseline (angle P -> body-rate PID + FF): hand-computed steps of the rate PID,
// its integrator limit and anti-windup, and the three-axis controller's mapping, guards and
// closed loop on an exactly-known plant [phi'', theta'', psi''] = G (u - u_trim) + d.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/control/cascaded_pid.hpp"
#include "heli/probe/alloc_counter.hpp"
#include "nominal_fixture.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;

RatePidParams rate_params(double kp, double ki, double kd, double kff) {
  RatePidParams p;
  p.kp = kp;
  p.ki = ki;
  p.kd = kd;
  p.kff = kff;
  p.d_cutoff_hz = 20.0;
  p.i_limit_rad = 0.05;
  return p;
}

// The shared fixture with the yaw moment falling with pedal (negative entry), as on a helicopter
// whose tail rotor pushes to the left, so the PID's actuator sign is exercised.
NominalModel test_model() {
  NominalModel m = testing::test_model();
  m.control_moment_nm_per_rad(2, 0) = -25.0;
  return m;
}

using testing::wide_limits;

CascadedPidParams test_params() {
  CascadedPidParams p;
  p.preset_name = "test";
  p.h_s = kH;
  for (AxisPidParams* a : {&p.roll, &p.pitch, &p.yaw}) {
    a->angle_p = 4.0;
    a->rate_limit_radps = 3.0;
    a->rate = rate_params(0.01, 0.02, 0.0002, 0.0);
  }
  p.yaw.rate = rate_params(0.2, 0.3, 0.0, 0.0);
  p.yaw.rate.i_limit_rad = 0.3;
  return p;
}

ControllerInput input(const Euler& ref, const Euler& measured, const Vec3& rates) {
  ControllerInput in;
  in.reference = ref;
  in.measured = measured;
  in.measured_rates_radps = rates;
  in.dt_s = kH;
  return in;
}

struct Plant {
  NominalModel model;
  Vec3 d{Vec3(1.5, -2.0, 0.7)};  // [rad/s^2] disturbance unknown to the controller
  Vec3 angle{Vec3::Zero()};      // [phi, theta, psi] [rad]
  Vec3 body_rate{Vec3::Zero()};  // [p, q, r] [rad/s]
  void step(const Vec3& u) {
    // Body-axis acceleration from the nominal moments; the angles integrate W omega (eqs 8-10).
    const Vec3 acc = model.inertia_kgm2.cwiseInverse().asDiagonal() *
                         model.control_moment_nm_per_rad * (u - model.trim_input_rad) +
                     d;
    body_rate += kH * acc;
    angle += kH * heli::math::euler_rate_matrix(angle(0), angle(1)) * body_rate;
  }
  Euler measured() const { return Euler{angle(0), angle(1), angle(2)}; }
};

TEST(RatePid, GivenProportionalAndFeedForward_WhenOneStep_ThenOutputIsHandComputed) {
  // GIVEN kp = 0.01, kff = 0.02, no I or D, at rest
  RatePid pid;
  pid.configure(rate_params(0.01, 0.0, 0.0, 0.02), kH);
  pid.reset(0.0);
  // WHEN a setpoint of 2 rad/s meets a measured 0.5 rad/s
  const double out = pid.update(2.0, 0.5, kH, 0);
  // THEN out = kp (2 - 0.5) + kff 2
  EXPECT_NEAR(out, 0.01 * 1.5 + 0.02 * 2.0, 1e-15);
}

TEST(RatePid, GivenIntegralOnly_WhenConstantError_ThenIntegratesKiErrorDt) {
  // GIVEN ki = 0.5 and a constant error of 0.2 rad/s
  RatePid pid;
  pid.configure(rate_params(0.0, 0.5, 0.0, 0.0), kH);
  pid.reset(0.0);
  double out = 0.0;
  // WHEN 100 steps run
  for (int k = 0; k < 100; ++k) out = pid.update(0.2, 0.0, kH, 0);
  // THEN the integrator holds ki * e * 100 h and is the whole output
  EXPECT_NEAR(pid.integrator_rad(), 0.5 * 0.2 * 100 * kH, 1e-12);
  EXPECT_DOUBLE_EQ(out, pid.integrator_rad());
}

TEST(RatePid, GivenDerivative_WhenRateJumps_ThenFilteredDerivativeOnMeasurementOpposes) {
  // GIVEN kd = 0.001 with the 20 Hz filter, at rest at 0 rad/s
  RatePid pid;
  pid.configure(rate_params(0.0, 0.0, 0.001, 0.0), kH);
  pid.reset(0.0);
  // WHEN the measured rate jumps to 0.1 rad/s (setpoint unchanged) and then holds
  const double out1 = pid.update(0.0, 0.1, kH, 0);
  const double out2 = pid.update(0.0, 0.1, kH, 0);
  // THEN the first derivative is alpha * raw with alpha = h / (h + 1 / (2 pi 20)), opposing
  const double tau = 1.0 / (2.0 * heli::math::kPi * 20.0);
  const double alpha = kH / (kH + tau);
  EXPECT_NEAR(pid.filtered_derivative(), (1.0 - alpha) * alpha * 100.0, 1e-9);
  EXPECT_NEAR(out1, -0.001 * alpha * 100.0, 1e-12);
  // and it decays once the rate holds: no setpoint kick, no step in the output
  EXPECT_LT(std::fabs(out2), std::fabs(out1));
  EXPECT_LT(out2, 0.0);
}

TEST(RatePid, GivenLongError_WhenIntegrated_ThenClampedToILimit) {
  // GIVEN i_limit 0.05 rad and a large constant error
  RatePid pid;
  pid.configure(rate_params(0.0, 1.0, 0.0, 0.0), kH);
  pid.reset(0.0);
  // WHEN integrated for 10 s in both directions
  for (int k = 0; k < 10000; ++k) pid.update(1.0, 0.0, kH, 0);
  const double high = pid.integrator_rad();
  for (int k = 0; k < 20000; ++k) pid.update(-1.0, 0.0, kH, 0);
  // THEN the integrator sits at +-i_limit
  EXPECT_DOUBLE_EQ(high, 0.05);
  EXPECT_DOUBLE_EQ(pid.integrator_rad(), -0.05);
}

TEST(RatePid, GivenSaturation_WhenErrorPushesIntoLimit_ThenIntegratorFrozenElseIntegrates) {
  RatePid pid;
  pid.configure(rate_params(0.0, 1.0, 0.0, 0.0), kH);
  pid.reset(0.0);
  pid.update(0.01, 0.0, kH, 0);
  const double i0 = pid.integrator_rad();
  // GIVEN the actuator held at the upper limit (+1)
  // WHEN a positive error pushes further up
  for (int k = 0; k < 100; ++k) pid.update(0.01, 0.0, kH, +1);
  // THEN the integrator is unchanged
  EXPECT_DOUBLE_EQ(pid.integrator_rad(), i0);
  // WHEN the error reverses (away from the limit)
  pid.update(-0.01, 0.0, kH, +1);
  // THEN it integrates again; the lower limit freezes the negative direction alike
  EXPECT_NEAR(pid.integrator_rad(), i0 - 0.01 * kH, 1e-15);
  const double i1 = pid.integrator_rad();
  pid.update(-0.01, 0.0, kH, -1);
  EXPECT_DOUBLE_EQ(pid.integrator_rad(), i1);
}

TEST(RatePid, GivenState_WhenReset_ThenIntegratorAndDerivativeCleared) {
  // GIVEN a PID with integrated error and a derivative in its filter
  RatePid pid;
  pid.configure(rate_params(0.01, 1.0, 0.001, 0.0), kH);
  pid.reset(0.0);
  for (int k = 0; k < 50; ++k) pid.update(1.0, 0.02 * k, kH, 0);
  ASSERT_NE(pid.integrator_rad(), 0.0);
  ASSERT_NE(pid.filtered_derivative(), 0.0);
  // WHEN reset at a measured 0.3 rad/s
  pid.reset(0.3);
  // THEN both are zero, and holding 0.3 rad/s gives no derivative kick
  EXPECT_EQ(pid.integrator_rad(), 0.0);
  EXPECT_EQ(pid.filtered_derivative(), 0.0);
  EXPECT_DOUBLE_EQ(pid.update(0.3, 0.3, kH, 0), 0.0);
}

TEST(RatePid, GivenZeroOrNonFiniteStep_WhenUpdated_ThenLastOutputHeldAndStateUntouched) {
  // GIVEN a PID with some integrated error
  RatePid pid;
  pid.configure(rate_params(0.01, 1.0, 0.001, 0.0), kH);
  pid.reset(0.0);
  double last = 0.0;
  for (int k = 0; k < 10; ++k) last = pid.update(1.0, 0.01 * k, kH, 0);
  const double integrator = pid.integrator_rad();
  // WHEN dt 0, a negative dt, a NaN rate and an infinite setpoint arrive
  // THEN each returns the last output and leaves the state as it was
  EXPECT_EQ(pid.update(1.0, 0.1, 0.0, 0), last);
  EXPECT_EQ(pid.update(1.0, 0.1, -kH, 0), last);
  EXPECT_EQ(pid.update(1.0, std::nan(""), kH, 0), last);
  EXPECT_EQ(pid.update(INFINITY, 0.1, kH, 0), last);
  EXPECT_EQ(pid.integrator_rad(), integrator);
  EXPECT_TRUE(std::isfinite(pid.update(1.0, 0.1, kH, 0)));
}

TEST(RatePid, GivenBadParameters_WhenConfigured_ThenThrowsNamingField) {
  RatePid pid;
  RatePidParams p = rate_params(0.01, 0.0, 0.0, 0.0);
  p.kp = -1.0;
  EXPECT_THROW(
      {
        try {
          pid.configure(p, kH, "roll.rate");
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("roll.rate.kp"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  p = rate_params(0.01, 0.0, 0.0, 0.0);
  p.d_cutoff_hz = 600.0;  // above the 500 Hz Nyquist rate at 1 kHz
  try {
    pid.configure(p, kH, "roll.rate");
    ADD_FAILURE() << "accepted a D filter above Nyquist";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("d_cutoff_hz"), std::string::npos) << e.what();
  }
}

TEST(CascadedPid, GivenLevelAttitude_WhenRollErrorStep_ThenLateralCyclicIsHandComputed) {
  // GIVEN the controller at level attitude, at rest
  CascadedPid pid;
  pid.configure(test_params(), test_model(), wide_limits());
  pid.reset(Euler{});
  // WHEN the reference asks for 0.1 rad of roll
  const ControllerOutput out = pid.update(input(Euler{0.1, 0.0, 0.0}, Euler{}, Vec3::Zero()));
  // THEN rate setpoint = angle_p 0.1 = 0.4 rad/s (E = I at level), and the lateral cyclic moves
  // by kp 0.4 + ki 0.4 h about trim, in the direction of +B(roll, lat); the others stay at trim
  const double expected = 0.01 * 0.4 + 0.02 * 0.4 * kH;
  EXPECT_TRUE(out.input_valid);
  EXPECT_NEAR(out.u_rad(2), test_model().trim_input_rad(2) + expected, 1e-15);
  EXPECT_DOUBLE_EQ(out.u_rad(1), test_model().trim_input_rad(1));
  EXPECT_DOUBLE_EQ(out.u_rad(0), test_model().trim_input_rad(0));
  EXPECT_DOUBLE_EQ(out.channel[0].ref_shaped_rate, 0.4);
  EXPECT_DOUBLE_EQ(out.channel[0].disturbance_est, 0.0);
  EXPECT_DOUBLE_EQ(out.collective_rad, 0.09);
}

TEST(CascadedPid, GivenBankedAttitude_WhenYawErrorOnly_ThenBodyRateSetpointIsEOfEulerRate) {
  // GIVEN 30 deg roll and 20 deg pitch, a yaw error only, rate limits out of the way
  CascadedPidParams p = test_params();
  for (AxisPidParams* a : {&p.roll, &p.pitch, &p.yaw}) a->rate = rate_params(0.0, 0.0, 0.0, 1.0);
  CascadedPid pid;
  pid.configure(p, test_model(), wide_limits());
  const double deg = heli::math::kRadPerDeg;
  const Euler att{30.0 * deg, 20.0 * deg, 0.0};
  pid.reset(att);
  // WHEN a 5 deg yaw error is seen (psi_dot_sp = 4 * 5 deg = 0.349 rad/s)
  const ControllerOutput out =
      pid.update(input(Euler{att.roll_rad, att.pitch_rad, 5.0 * deg}, att, Vec3::Zero()));
  // THEN the body-rate setpoint is E (0, 0, psi_dot_sp), E = W^-1 of eqs 8-10: with kff = 1
  // and no other term, each axis's deflection about trim is its body-rate setpoint
  Mat3 w;
  Mat3 e;
  heli::math::euler_rate_matrices(att.roll_rad, att.pitch_rad, w, e);
  const Vec3 body_sp = e * Vec3(0.0, 0.0, 4.0 * 5.0 * deg);
  const Vec3 du = out.u_rad - test_model().trim_input_rad;
  EXPECT_NEAR(du(2), body_sp(0), 1e-12);   // roll -> lat, B(roll, lat) > 0
  EXPECT_NEAR(du(1), body_sp(1), 1e-12);   // pitch -> lon, B(pitch, lon) > 0
  EXPECT_NEAR(du(0), -body_sp(2), 1e-12);  // yaw -> pedal, B(yaw, pedal) < 0
  EXPECT_GT(std::fabs(body_sp(0)), 0.1);   // not the level-attitude identity
}

TEST(CascadedPid, GivenLargeAngleError_WhenUpdated_ThenBodyRateSetpointClampedToRateLimit) {
  // GIVEN rate limit 3 rad/s, angle_p 4 and feed-forward only
  CascadedPidParams p = test_params();
  p.roll.rate = rate_params(0.0, 0.0, 0.0, 0.01);
  CascadedPid pid;
  pid.configure(p, test_model(), wide_limits());
  pid.reset(Euler{});
  // WHEN a 1.5 rad roll error asks for 6 rad/s
  const ControllerOutput out = pid.update(input(Euler{1.5, 0.0, 0.0}, Euler{}, Vec3::Zero()));
  // THEN the rate setpoint is held at 3 rad/s: the lateral cyclic moves by kff * 3
  EXPECT_NEAR(out.u_rad(2) - test_model().trim_input_rad(2), 0.01 * 3.0, 1e-15);
  EXPECT_DOUBLE_EQ(out.channel[0].ref_shaped_rate, 6.0);  // the Euler-rate demand before the clamp
}

TEST(CascadedPid, GivenNegativeYawMomentPerPedal_WhenYawErrorPositive_ThenPedalDecreases) {
  // GIVEN B(yaw, pedal) < 0
  CascadedPid pid;
  pid.configure(test_params(), test_model(), wide_limits());
  pid.reset(Euler{});
  // WHEN a positive yaw error is seen
  const ControllerOutput out = pid.update(input(Euler{0.0, 0.0, 0.2}, Euler{}, Vec3::Zero()));
  // THEN the pedal moves below trim, so the yaw moment is positive
  EXPECT_LT(out.u_rad(0), test_model().trim_input_rad(0));
  EXPECT_GT(out.channel[2].u0, 0.0);
}

TEST(CascadedPid, GivenYawAcrossPi_WhenErrorComputed_ThenShortWayRound) {
  // GIVEN a reference at +179 deg and a measurement at -179 deg (2 deg apart the short way)
  CascadedPid pid;
  pid.configure(test_params(), test_model(), wide_limits());
  const double deg = heli::math::kRadPerDeg;
  pid.reset(Euler{0.0, 0.0, -179.0 * deg});
  // WHEN updated
  const ControllerOutput out =
      pid.update(input(Euler{0.0, 0.0, 179.0 * deg}, Euler{0.0, 0.0, -179.0 * deg}, Vec3::Zero()));
  // THEN the Euler-rate setpoint is angle_p * (-2 deg), not +358 deg
  EXPECT_NEAR(out.channel[2].ref_shaped_rate, 4.0 * -2.0 * deg, 1e-9);
}

TEST(CascadedPid, GivenKnownPlantWithDisturbance_WhenSteppedOnAllAxes_ThenIntegratorRemovesIt) {
  // GIVEN the exactly-known plant with a constant acceleration disturbance on every axis
  CascadedPid pid;
  pid.configure(test_params(), test_model(), wide_limits());
  Plant plant;
  plant.model = test_model();
  pid.reset(plant.measured());
  const Euler ref{0.1, -0.05, 0.3};
  // WHEN flown for 15 s
  for (int k = 0; k < 15000; ++k) {
    const ControllerOutput out = pid.update(input(ref, plant.measured(), plant.body_rate));
    plant.step(out.u_rad);
  }
  // THEN every angle is at its reference (no steady error: the integrators hold the offset)
  EXPECT_NEAR(plant.angle(0), 0.1, 1e-3);
  EXPECT_NEAR(plant.angle(1), -0.05, 1e-3);
  EXPECT_NEAR(plant.angle(2), 0.3, 1e-3);
  EXPECT_LT(plant.body_rate.cwiseAbs().maxCoeff(), 1e-3);
}

TEST(CascadedPid, GivenTightLimits_WhenSaturatedLong_ThenNoWindUpAndSaturationFlagged) {
  // GIVEN lateral cyclic limits of trim +-0.005 rad and a large roll reference
  CascadedPid pid;
  InputLimits tight = wide_limits();
  tight.min_rad(2) = -0.025;
  tight.max_rad(2) = -0.015;
  CascadedPidParams p = test_params();
  p.roll.rate.i_limit_rad = 1.0;  // so only the anti-windup can keep the integrator small
  pid.configure(p, test_model(), tight);
  Plant plant;
  plant.model = test_model();
  plant.d.setZero();
  plant.d(0) = -30.0;  // a disturbance the saturated cyclic cannot overcome
  pid.reset(plant.measured());
  // WHEN held saturated for 2 s
  bool saturated = true;
  for (int k = 0; k < 2000; ++k) {
    const ControllerOutput out =
        pid.update(input(Euler{0.2, 0.0, 0.0}, plant.measured(), plant.body_rate));
    saturated = saturated && (k == 0 || out.saturated);
    plant.step(out.u_rad);
  }
  // THEN every step after the first reported saturation and the integrator stayed where the
  // first step left it (ki e h = 0.02 * 0.8 * 1e-3 = 1.6e-5 rad), not ki * integral of e
  // (> 0.03 rad over the 2 s)
  EXPECT_TRUE(saturated);
  EXPECT_LT(std::fabs(pid.rate_pid(0).integrator_rad()), 1e-4);
}

TEST(CascadedPid, GivenNegativePedalMomentAndTightPedal_WhenSaturated_ThenYawIntegratorFrozen) {
  // GIVEN B(yaw, pedal) < 0, pedal travel trim +-0.002 rad and a yaw disturbance it cannot hold
  InputLimits tight = wide_limits();
  tight.min_rad(0) = test_model().trim_input_rad(0) - 0.002;
  tight.max_rad(0) = test_model().trim_input_rad(0) + 0.002;
  CascadedPidParams p = test_params();
  p.yaw.rate.i_limit_rad = 1.0;
  CascadedPid pid;
  pid.configure(p, test_model(), tight);
  Plant plant;
  plant.model = test_model();
  plant.d.setZero();
  plant.d(2) = -5.0;
  pid.reset(plant.measured());
  // WHEN a positive yaw reference is held for 2 s: the PID pushes the pedal down to its minimum
  bool pedal_at_min = true;
  for (int k = 0; k < 2000; ++k) {
    const ControllerOutput out =
        pid.update(input(Euler{0.0, 0.0, 0.3}, plant.measured(), plant.body_rate));
    if (k > 0) pedal_at_min = pedal_at_min && out.u_rad(0) == tight.min_rad(0);
    plant.step(out.u_rad);
  }
  // THEN the pedal sat at its minimum, and the yaw integrator (positive error, positive output
  // direction) was frozen after the first step: ki e h = 0.3 * 1.2 * 1e-3, not ~0.7 rad
  EXPECT_TRUE(pedal_at_min);
  EXPECT_LT(std::fabs(pid.rate_pid(2).integrator_rad()), 1e-3);
}

TEST(CascadedPid, GivenBadInput_WhenUpdated_ThenHeldCountedAndStateUntouched) {
  // GIVEN a controller that has run a few steps
  CascadedPid pid;
  pid.configure(test_params(), test_model(), wide_limits());
  pid.reset(Euler{});
  ControllerOutput last;
  for (int k = 0; k < 10; ++k)
    last = pid.update(input(Euler{0.1, 0.0, 0.0}, Euler{}, Vec3::Zero()));
  const double integrator = pid.rate_pid(0).integrator_rad();
  // WHEN NaN angles, NaN rates, dt 0, dt doubled and pitch at 90 deg arrive
  ControllerInput nan_angle =
      input(Euler{0.1, 0.0, 0.0}, Euler{std::nan(""), 0.0, 0.0}, Vec3::Zero());
  ControllerInput nan_rate = input(Euler{0.1, 0.0, 0.0}, Euler{}, Vec3(0.0, INFINITY, 0.0));
  ControllerInput dt0 = input(Euler{0.1, 0.0, 0.0}, Euler{}, Vec3::Zero());
  dt0.dt_s = 0.0;
  ControllerInput dt2 = dt0;
  dt2.dt_s = 2.0 * kH;
  ControllerInput vertical =
      input(Euler{0.1, 0.0, 0.0}, Euler{0.0, 0.5 * 3.141592653589793, 0.0}, Vec3::Zero());
  // THEN each is rejected: the last output held, input_valid false, counted, no state change
  for (const ControllerInput& bad : {nan_angle, nan_rate, dt0, dt2, vertical}) {
    const ControllerOutput held = pid.update(bad);
    EXPECT_FALSE(held.input_valid);
    EXPECT_EQ(held.u_rad, last.u_rad);
  }
  EXPECT_EQ(pid.rejected_inputs(), 5u);
  EXPECT_DOUBLE_EQ(pid.rate_pid(0).integrator_rad(), integrator);
}

TEST(CascadedPid, GivenZeroPrimaryMoment_WhenConfigured_ThenThrowsNamingEntry) {
  // GIVEN a nominal B whose yaw-per-pedal entry is 0 (yet B is invertible)
  NominalModel m = test_model();
  m.control_moment_nm_per_rad(2, 0) = 0.0;
  m.control_moment_nm_per_rad(2, 1) = 20.0;
  CascadedPid pid;
  // WHEN configured THEN it refuses, naming the entry
  try {
    pid.configure(test_params(), m, wide_limits());
    ADD_FAILURE() << "accepted a yaw PID without pedal authority";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("control_moment_nm_per_rad(2,0)"), std::string::npos)
        << e.what();
  }
}

TEST(CascadedPid, GivenConfigured_WhenUpdated_ThenNoHeapAllocation) {
  // GIVEN a configured, reset controller on the known plant
  CascadedPid pid;
  pid.configure(test_params(), test_model(), wide_limits());
  Plant plant;
  plant.model = test_model();
  pid.reset(plant.measured());
  Euler bad;
  bad.roll_rad = std::nan("");
  // WHEN 2000 updates run (valid and rejected)
  const std::int64_t before = heli::probe::process_allocation_count();
  for (int k = 0; k < 2000; ++k) {
    const ControllerOutput out = pid.update(
        input(Euler{0.2, -0.1, 1.0}, k % 500 == 7 ? bad : plant.measured(), plant.body_rate));
    plant.step(out.u_rad);
  }
  // THEN nothing was allocated
  EXPECT_EQ(heli::probe::process_allocation_count() - before, 0);
  EXPECT_EQ(pid.rejected_inputs(), 4u);
}

}  // namespace
}  // namespace heli::control
