// One SISO ADRC channel (paper eq 23) on y'' = U + w with an unknown constant disturbance w.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>
#include <string>

#include "double_integrator.hpp"
#include "heli/control/adrc_channel.hpp"
#include "heli/control/presets.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;
constexpr double kDisturbance = -4.0;  // [rad/s^2], unknown to the controller

// y'' = U + kDisturbance from rest at 0.
testing::DoubleIntegrator make_plant() {
  return {kH, kDisturbance, 0.0, 0.0};
}

struct StepResult {
  double y_final{0.0};
  double y_max{0.0};
  double z3_final{0.0};
};

StepResult run_step(const ChannelParams& p, double step_rad) {
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  testing::DoubleIntegrator plant = make_plant();
  StepResult out;
  for (int k = 0; k < 4000; ++k) {
    plant.step(ch.update(step_rad, plant.y, kH));
    out.y_max = std::max(out.y_max, plant.y);
  }
  out.y_final = plant.y;
  out.z3_final = ch.telemetry().disturbance_est;
  return out;
}

TEST(AdrcChannel, GivenLinearChannelWithFeedforward_WhenStepped_ThenTracksWithoutOvershoot) {
  // GIVEN wc = 8, omega0 = 60, TD r = 10, TD-acceleration feed-forward, on y'' = U - 4
  const ChannelParams p = linear_channel(kH, 8.0, 60.0, 10.0, 200.0, true);
  // WHEN the reference steps to 0.2 rad for 4 s
  const StepResult r = run_step(p, 0.2);
  // THEN y settles at the reference, z3 cancels the disturbance, overshoot < 2 %
  EXPECT_NEAR(r.y_final, 0.2, 1e-4);
  EXPECT_NEAR(r.z3_final, kDisturbance, 1e-2);
  EXPECT_LT(r.y_max, 0.2 * 1.02);
  RecordProperty("overshoot_pct_ff", std::to_string(100.0 * (r.y_max - 0.2) / 0.2));
}

TEST(AdrcChannel, GivenLinearChannelWithoutFeedforward_WhenStepped_ThenLagsTdAndOvershoots) {
  // GIVEN the same channel as eq 23 writes it (no feed-forward)
  const ChannelParams p = linear_channel(kH, 8.0, 60.0, 10.0, 200.0, false);
  // WHEN stepped  THEN it still converges, but the PD lags the TD's bang-bang profile and
  //      overshoots by the order of r / wc^2 = 10 / 64 ~ 0.16 rad scaled by the profile (~0.02)
  const StepResult r = run_step(p, 0.2);
  EXPECT_NEAR(r.y_final, 0.2, 1e-4);
  EXPECT_GT(r.y_max - 0.2, 0.01);
  EXPECT_LT(r.y_max - 0.2, 10.0 / 64.0);
}

TEST(AdrcChannel, GivenPaperChannel_WhenStepped_ThenStaysBoundedButDoesNotSettle) {
  // GIVEN the paper's channel (NLESO + fhan with the corrected sign) at 1 kHz
  AdrcChannel ch;
  ch.configure(paper_preset(kH).roll, kH);
  ch.reset(0.0);
  testing::DoubleIntegrator plant = make_plant();
  double late_err = 0.0;
  // WHEN the reference steps to 0.2 rad for 4 s
  for (int k = 0; k < 4000; ++k) {
    plant.step(ch.update(0.2, plant.y, kH));
    if (k >= 3000) late_err = std::max(late_err, std::fabs(plant.y - 0.2));
  }
  // THEN the loop does not blow up (corrected sign), but it does not settle either: the NLESO's
  // limit cycle keeps the error above 2 % of the step (measured 0.094 rad)
  EXPECT_TRUE(std::isfinite(plant.y));
  EXPECT_LT(std::fabs(plant.y), 10.0);
  EXPECT_GT(late_err, 0.02 * 0.2);
  RecordProperty("paper_channel_late_abs_err_rad", std::to_string(late_err));
}

// Runs a saturated step; `report_applied` chooses whether the ESO hears the clamped U.
double run_saturated(bool report_applied, double* z3_err_during_sat) {
  constexpr double kActuatorLimit = 6.0;  // [rad/s^2], tighter than the channel's u_limit
  AdrcChannel ch;
  ch.configure(linear_channel(kH, 8.0, 60.0, 1000.0, 200.0, true), kH);
  ch.reset(0.0);
  testing::DoubleIntegrator plant = make_plant();
  double y_max = 0.0;
  *z3_err_during_sat = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double u_cmd = ch.update(1.0, plant.y, kH);
    const double u = std::clamp(u_cmd, -kActuatorLimit, kActuatorLimit);
    if (report_applied) ch.observe_applied(u);
    if (u != u_cmd && k > 200) {
      *z3_err_during_sat =
          std::max(*z3_err_during_sat, std::fabs(ch.telemetry().disturbance_est - kDisturbance));
    }
    plant.step(u);
    y_max = std::max(y_max, plant.y);
  }
  if (report_applied) {
    EXPECT_NEAR(plant.y, 1.0, 1e-3);
  }
  return y_max - 1.0;
}

TEST(AdrcChannel, GivenActuatorSaturation_WhenAppliedUObserved_ThenZ3DoesNotWindUp) {
  // GIVEN a 1 rad step with only +-6 rad/s^2 of authority (4 of it eaten by the disturbance)
  double z3_err_applied = 0.0;
  double z3_err_commanded = 0.0;
  // WHEN the ESO is fed the applied U, and (for contrast) the commanded U
  const double overshoot_applied = run_saturated(true, &z3_err_applied);
  const double overshoot_commanded = run_saturated(false, &z3_err_commanded);
  // THEN with the applied U, z3 keeps estimating the true disturbance while clamped and the
  //      release overshoot stays small; fed the commanded U, z3 winds up
  EXPECT_LT(z3_err_applied, 0.5);
  EXPECT_GT(z3_err_commanded, 5.0);
  EXPECT_LT(overshoot_applied, 0.05);
  EXPECT_GT(overshoot_commanded, overshoot_applied);
  RecordProperty("overshoot_applied", std::to_string(overshoot_applied));
  RecordProperty("overshoot_commanded", std::to_string(overshoot_commanded));
}

TEST(AdrcChannel, GivenULimit_WhenLargeErrorCommanded_ThenOutputClamped) {
  // GIVEN u_limit = 2 rad/s^2  WHEN a 1 rad error is commanded  THEN |U| <= 2
  AdrcChannel ch;
  ch.configure(linear_channel(kH, 8.0, 60.0, 1e4, 2.0), kH);
  ch.reset(0.0);
  double u_max = 0.0;
  for (int k = 0; k < 100; ++k) u_max = std::max(u_max, std::fabs(ch.update(1.0, 0.0, kH)));
  EXPECT_DOUBLE_EQ(u_max, 2.0);
}

TEST(AdrcChannel, GivenInvalidParams_WhenConfigured_ThenThrowsNamingField) {
  ChannelParams p = linear_channel(kH, 8.0, 60.0, 10.0, 200.0);
  p.u_limit = -1.0;
  AdrcChannel ch;
  try {
    ch.configure(p, kH);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("channel.u_limit: got -1"), std::string::npos) << e.what();
  }
}

// ---- input_lag_s: ESO behind a first-order actuator lag, error against a reference model ----

constexpr double kLagTauS = 0.125;   // [s] tuned.yaml roll: rotor tau_e 0.1 + servo 0.025
constexpr double kLagStepRad = 0.2;  // [rad]
constexpr double kLagSettleS = 2.0;  // [s] at reference 0 first, so z3 has learnt the disturbance
constexpr double kLagRunS = 4.0;     // [s] after the step

// x'' = lag_tau(U) + d: the acceleration follows U through tau a' = U - a (forward Euler at kH),
// the constant disturbance d enters after the lag, as a wind moment would.
struct LagPlant {
  double tau_s{kLagTauS};
  double y{0.0};
  double ydot{0.0};
  double a_lag{0.0};  // lagged U [rad/s^2]
  double acceleration() const { return a_lag + kDisturbance; }
  void step(double u) {
    const double a = acceleration();
    y += kH * ydot + 0.5 * kH * kH * a;
    ydot += kH * a;
    a_lag += kH * (u - a_lag) / tau_s;
  }
};

// The tuned.yaml roll channel: TD r = 20, linear ESO omega0 = 200, kp = 25, kd = 12,
// feed-forward, with the given assumed lag.
ChannelParams lag_channel(double input_lag_s) {
  ChannelParams p = linear_channel(kH, 5.0, 200.0, 20.0, 200.0, true);
  p.nlsef.kp = 25.0;
  p.nlsef.kd = 12.0;
  p.input_lag_s = input_lag_s;
  return p;
}

struct LagStepResult {
  double overshoot_frac{0.0};    // (y_max - step) / step after the step
  double late_abs_err_rad{0.0};  // max |y - step| from 1.0 s after the step on
  double y_final{0.0};
  double z3_final{0.0};
  double acc_est_final{0.0};     // acceleration_estimate() at the end [rad/s^2]
  double max_acc_est_err{0.0};   // max |acceleration_estimate() - true acceleration| after the step
  double max_unlagged_err{0.0};  // the same for z3 + b0 U (what ignoring the lag would give)
  double max_true_acc{0.0};      // max |true acceleration| after the step
};

LagStepResult run_lag_step(const ChannelParams& p, double plant_tau_s) {
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  LagPlant plant;
  plant.tau_s = plant_tau_s;
  const int settle_steps = static_cast<int>(kLagSettleS / kH);
  const int run_steps = static_cast<int>(kLagRunS / kH);
  const int late_steps = static_cast<int>(1.0 / kH);
  LagStepResult out;
  double y_max = 0.0;
  for (int k = 0; k < settle_steps + run_steps; ++k) {
    const bool stepped = k >= settle_steps;
    const double u = ch.update(stepped ? kLagStepRad : 0.0, plant.y, kH);
    if (stepped) {
      // Both sides describe step k: the ESO's z3(k) and lagged U(k), the plant's a_lag(k).
      const double acc_true = plant.acceleration();
      const double b0 = p.eso.b0;
      out.max_acc_est_err =
          std::max(out.max_acc_est_err, std::fabs(ch.acceleration_estimate() - acc_true));
      out.max_unlagged_err =
          std::max(out.max_unlagged_err, std::fabs(ch.eso().z3() + b0 * u - acc_true));
      out.max_true_acc = std::max(out.max_true_acc, std::fabs(acc_true));
    }
    plant.step(u);
    if (stepped) {
      y_max = std::max(y_max, plant.y);
      if (k - settle_steps >= late_steps) {
        out.late_abs_err_rad = std::max(out.late_abs_err_rad, std::fabs(plant.y - kLagStepRad));
      }
    }
  }
  out.overshoot_frac = (y_max - kLagStepRad) / kLagStepRad;
  out.y_final = plant.y;
  out.z3_final = ch.eso().z3();
  out.acc_est_final = ch.acceleration_estimate();
  return out;
}

TEST(AdrcChannel, GivenLaggedPlantAndMatchingInputLag_WhenStepped_ThenNoOvershootAndSettledIn1s) {
  // GIVEN x'' = lag_0.125(U) - 4 and the channel told input_lag_s = 0.125, with feed-forward
  const ChannelParams p = lag_channel(kLagTauS);
  // WHEN the reference steps by 0.2 rad (after 2 s at 0 with the disturbance acting)
  const LagStepResult r = run_lag_step(p, kLagTauS);
  // THEN overshoot < 2 %, within 2 % of the step from 1.0 s on, settled at the end
  EXPECT_LT(r.overshoot_frac, 0.02);
  EXPECT_LT(r.late_abs_err_rad, 0.02 * kLagStepRad);
  EXPECT_NEAR(r.y_final, kLagStepRad, 1e-4);
  RecordProperty("overshoot_pct_lag_model", std::to_string(100.0 * r.overshoot_frac));
  RecordProperty("late_abs_err_rad_lag_model", std::to_string(r.late_abs_err_rad));
}

TEST(AdrcChannel, GivenLaggedPlantAndNoInputLag_WhenStepped_ThenOvershootsMoreThan10Percent) {
  // GIVEN the same plant and gains, but the channel assumes no lag (eq 23 as written)
  const ChannelParams p = lag_channel(0.0);
  // WHEN stepped
  const LagStepResult r = run_lag_step(p, kLagTauS);
  // THEN the delayed feed-forward and the feedback add up: overshoot > 10 % (why the feature
  //      exists); the loop still stays bounded
  EXPECT_GT(r.overshoot_frac, 0.10);
  EXPECT_TRUE(std::isfinite(r.y_final));
  EXPECT_LT(std::fabs(r.y_final), 1.0);
  RecordProperty("overshoot_pct_no_lag_model", std::to_string(100.0 * r.overshoot_frac));
}

TEST(AdrcChannel, GivenPlantLagLongerThanAssumed_WhenStepped_ThenOvershootBelow5Percent) {
  // GIVEN the plant's lag 0.15 s while the channel assumes 0.125 s (20 % mismatch)
  const ChannelParams p = lag_channel(kLagTauS);
  // WHEN stepped
  const LagStepResult r = run_lag_step(p, 0.15);
  // THEN the ESO absorbs the mismatch: overshoot < 5 %, and the step is still reached
  EXPECT_LT(r.overshoot_frac, 0.05);
  EXPECT_NEAR(r.y_final, kLagStepRad, 1e-3);
  RecordProperty("overshoot_pct_lag_mismatch", std::to_string(100.0 * r.overshoot_frac));
}

TEST(AdrcChannel,
     GivenInputLagAndConstantDisturbance_WhenSettled_ThenAccelerationEstimateZeroAndZ3EqualsD) {
  // GIVEN the lagged plant with d = -4 rad/s^2 and the matching channel
  const ChannelParams p = lag_channel(kLagTauS);
  // WHEN a step is tracked and held for 4 s
  const LagStepResult r = run_lag_step(p, kLagTauS);
  // THEN z3 -> d, and z3 + b0 * lagged U -> 0 (the plant is at rest, not accelerating)
  EXPECT_NEAR(r.z3_final, kDisturbance, 1e-2);
  EXPECT_NEAR(r.acc_est_final, 0.0, 1e-3);
  // AND during the transient the estimate follows the true acceleration, which z3 + b0 U
  //     (ignoring the lag) does not
  EXPECT_GT(r.max_true_acc, 1.0);
  EXPECT_LT(r.max_acc_est_err, 0.1 * r.max_true_acc);
  EXPECT_GT(r.max_unlagged_err, 3.0 * r.max_acc_est_err);
  RecordProperty("max_acc_est_err", std::to_string(r.max_acc_est_err));
  RecordProperty("max_unlagged_err", std::to_string(r.max_unlagged_err));
}

TEST(AdrcChannel,
     GivenNoInputLag_WhenAppliedUReported_ThenAccelerationEstimateIsZ3PlusB0TimesApplied) {
  // GIVEN a channel without lag and b0 = 2
  ChannelParams p = linear_channel(kH, 8.0, 60.0, 10.0, 200.0);
  p.eso = linear_eso_from_bandwidth(60.0, 2.0);
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  // WHEN nothing has run yet  THEN the estimate is 0
  EXPECT_DOUBLE_EQ(ch.acceleration_estimate(), 0.0);
  // WHEN a step is commanded (the TD needs a few steps to move off 0) and only part of U is
  //      reported as applied
  double u = 0.0;
  for (int k = 0; k < 5; ++k) u = ch.update(0.5, 0.0, kH);
  ASSERT_GT(std::fabs(u), 1e-3);
  EXPECT_DOUBLE_EQ(ch.acceleration_estimate(), ch.eso().z3() + 2.0 * u);
  ch.observe_applied(0.25 * u);
  // THEN the estimate uses the applied U, not the commanded one
  EXPECT_DOUBLE_EQ(ch.acceleration_estimate(), ch.eso().z3() + 2.0 * 0.25 * u);
  // AND after further steps it is still z3 + b0 * (last U)
  double u_k = 0.0;
  for (int k = 0; k < 20; ++k) u_k = ch.update(0.5, 0.001 * k, kH);
  EXPECT_NE(ch.eso().z3(), 0.0);
  EXPECT_DOUBLE_EQ(ch.acceleration_estimate(), ch.eso().z3() + 2.0 * u_k);
}

TEST(AdrcChannel, GivenNegativeOrNanInputLag_WhenConfigured_ThenThrowsNamingInputLag) {
  // GIVEN input_lag_s = -0.1, then NaN  WHEN configured  THEN invalid_argument naming the field
  for (double lag : {-0.1, std::nan("")}) {
    ChannelParams p = lag_channel(lag);
    AdrcChannel ch;
    try {
      ch.configure(p, kH);
      ADD_FAILURE() << "expected a throw for input_lag_s = " << lag;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("channel.input_lag_s: got"), std::string::npos)
          << e.what();
    }
  }
  // AND 0 (no lag, the paper) is accepted
  AdrcChannel ch;
  EXPECT_NO_THROW(ch.configure(lag_channel(0.0), kH));
}

// --- Measurement delay compensation ------------------------------------------------------------

constexpr int kDelaySteps = 10;  // 10 ms at 1 kHz

struct DelayedRun {
  double max_abs_y{0.0};  // over the whole run [rad]
  double y_final{0.0};    // [rad]
};

/// The channel on y'' = U - 4, seeing y only kDelaySteps late, told that age when `tell_age`.
DelayedRun run_delayed(const ChannelParams& p, bool tell_age) {
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  testing::DoubleIntegrator plant = make_plant();
  std::deque<double> line(kDelaySteps, 0.0);  // measurements in flight, oldest first
  DelayedRun out;
  for (int k = 0; k < 4000; ++k) {
    line.push_back(plant.y);
    const double measured = line.front();
    line.pop_front();
    plant.step(ch.update(0.2, measured, kH, 0.0, tell_age ? kDelaySteps : 0));
    out.max_abs_y = std::max(out.max_abs_y, std::fabs(plant.y));
    if (!std::isfinite(plant.y) || out.max_abs_y > 100.0) break;
  }
  out.y_final = plant.y;
  return out;
}

/// wc = 8, omega0 = 400 with the current-measurement ESO (b0 = 1, the plant's gain): fast
/// enough that 10 ms of measurement delay (omega0 d = 4) breaks the observer's loop.
ChannelParams fast_current_channel() {
  ChannelParams p = linear_channel(kH, 8.0, 400.0, 10.0, 200.0, true);
  p.eso.current_measurement = true;
  return p;
}

TEST(AdrcChannel, GivenDelayCompensationAndTheAge_WhenStepped_ThenSettlesWithoutOvershoot) {
  // GIVEN the fast channel compensating the delay, told the measurement is 10 steps old
  ChannelParams p = fast_current_channel();
  p.delay_compensation = true;
  // WHEN the reference steps to 0.2 rad and is held for 4 s on y'' = U - 4
  const DelayedRun r = run_delayed(p, true);
  // THEN y settles at the reference without overshooting 5 %
  EXPECT_NEAR(r.y_final, 0.2, 1e-3);
  EXPECT_LT(r.max_abs_y, 0.21);
}

TEST(AdrcChannel,
     GivenDelayCompensationAndTheAge_WhenRampingWithDelay_ThenEstimateLeadsMeasurement) {
  // GIVEN the compensating channel on a plant pushed at a constant rate: y = 0.5 t, measured
  //       10 steps (5 mrad) late
  ChannelParams p = fast_current_channel();
  p.delay_compensation = true;
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  std::deque<double> line(kDelaySteps, 0.0);
  double y = 0.0;
  double err_now = 0.0;
  double err_measured = 0.0;
  for (int k = 0; k < 3000; ++k) {
    line.push_back(y);
    const double measured = line.front();
    line.pop_front();
    // WHEN the channel is told each measurement's age and the applied U is zero
    ch.update(0.0, measured, kH, 0.0, kDelaySteps);
    ch.observe_applied(0.0);
    if (k >= 2000) {
      err_now = std::max(err_now, std::fabs(ch.telemetry().angle_est - y));
      err_measured = std::max(err_measured, std::fabs(measured - y));
    }
    y += 0.5 * kH;
  }
  // THEN its estimate is the present angle (the measurement lags it by 0.5 * 0.01 = 5 mrad)
  EXPECT_NEAR(err_measured, 0.005, 1e-9);
  EXPECT_LT(err_now, 1e-4);
}

TEST(AdrcChannel, GivenDelayCompensationAndLowB0_WhenStepped_ThenTelemetryReportsTheZ3OfTheLaw) {
  // GIVEN the compensating channel with b0 half the plant's gain (z3 then carries half of the
  //       input's effect, which the prediction moves over the 10-step delay)
  ChannelParams p = fast_current_channel();
  p.delay_compensation = true;
  p.eso.b0 = 0.5;
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  testing::DoubleIntegrator plant = make_plant();
  std::deque<double> line(kDelaySteps, 0.0);
  double moved = 0.0;  // largest |z3 now - z3 at the measurement's time| seen [rad/s^2]
  for (int k = 0; k < 1500; ++k) {
    line.push_back(plant.y);
    const double measured = line.front();
    line.pop_front();
    // WHEN it steps to 0.2 rad, told each measurement's age
    const double u = ch.update(0.2, measured, kH, 0.0, kDelaySteps);
    const ChannelTelemetry t = ch.telemetry();
    // THEN the z3 it reports is the one its command was computed from,
    ASSERT_NEAR(u, std::clamp((t.u0 - t.disturbance_est) / p.eso.b0, -p.u_limit, p.u_limit), 1e-9)
        << "step " << k;
    // AND its acceleration estimate (the rate lead's) stays at the measurement's time, as old
    // as the measured rate it extrapolates
    ASSERT_NEAR(ch.acceleration_estimate(), ch.eso().z3() + p.eso.b0 * u, 1e-9) << "step " << k;
    moved = std::max(moved, std::fabs(t.disturbance_est - ch.eso().z3()));
    plant.step(u);
    ch.observe_applied(u);
  }
  // AND the case is one where the two z3 differ (else the checks above prove nothing)
  EXPECT_GT(moved, 0.1);
}

TEST(AdrcChannel, GivenTheSameDelayUncompensated_WhenStepped_ThenDoesNotSettle) {
  // GIVEN the same fast channel without compensation, on the same 10-step-late measurement
  const ChannelParams p = fast_current_channel();
  // WHEN stepped  THEN it does not settle within 4 s (the observer's loop holds the delay)
  const DelayedRun r = run_delayed(p, false);
  EXPECT_TRUE(!std::isfinite(r.y_final) || std::fabs(r.y_final - 0.2) > 0.02 || r.max_abs_y > 0.3)
      << "y_final " << r.y_final << ", max |y| " << r.max_abs_y;
}

TEST(AdrcChannel, GivenDelayCompensationAndAgeZero_WhenRun_ThenSameOutputsAsWithout) {
  // GIVEN two rate-aided channels, one with delay_compensation, both fed fresh measurements
  ChannelParams p = linear_channel(kH, 8.0, 60.0, 10.0, 200.0, true);
  p.eso = rate_aided_eso(300.0, 6.0, 0.5);
  ChannelParams q = p;
  q.delay_compensation = true;
  AdrcChannel a;
  AdrcChannel b;
  a.configure(p, kH);
  b.configure(q, kH);
  a.reset(0.0);
  b.reset(0.0);
  testing::DoubleIntegrator plant = make_plant();
  // WHEN both run the same step, told the measurements are 0 steps old
  for (int k = 0; k < 2000; ++k) {
    const double ua = a.update(0.2, plant.y, kH, plant.ydot, 0);
    const double ub = b.update(0.2, plant.y, kH, plant.ydot, 0);
    // THEN every output is bit-identical
    ASSERT_EQ(ua, ub) << "step " << k;
    ASSERT_EQ(a.telemetry().angle_est, b.telemetry().angle_est) << "step " << k;
    plant.step(ua);
  }
}

TEST(AdrcChannel, GivenDelayCompensationWithEq23Eso_WhenConfigured_ThenThrowsNamingIt) {
  // GIVEN an ESO corrected with the previous measurement (eq 23) and delay_compensation
  ChannelParams p = linear_channel(kH, 8.0, 60.0, 10.0, 200.0, true);
  p.delay_compensation = true;
  AdrcChannel ch;
  // WHEN configured  THEN invalid_argument naming the field and what is accepted
  try {
    ch.configure(p, kH);
    ADD_FAILURE() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("channel.delay_compensation: got true"), std::string::npos) << what;
    EXPECT_NE(what.find("rate_aided"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace heli::control
