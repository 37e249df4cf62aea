// One SISO ADRC channel (paper eq 23) on y'' = U + w with an unknown constant disturbance w.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/control/adrc_channel.hpp"
#include "heli/control/presets.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;
constexpr double kDisturbance = -4.0;  // [rad/s^2], unknown to the controller

struct Plant {
  double y{0.0};
  double ydot{0.0};
  void step(double u) {
    const double a = u + kDisturbance;
    y += kH * ydot + 0.5 * kH * kH * a;
    ydot += kH * a;
  }
};

struct StepResult {
  double y_final{0.0};
  double y_max{0.0};
  double z3_final{0.0};
};

StepResult run_step(const ChannelParams& p, double step_rad) {
  AdrcChannel ch;
  ch.configure(p, kH);
  ch.reset(0.0);
  Plant plant;
  StepResult out;
  for (int k = 0; k < 4000; ++k) {
    plant.step(ch.update(step_rad, plant.y, kH));
    out.y_max = std::max(out.y_max, plant.y);
  }
  out.y_final = plant.y;
  out.z3_final = ch.telemetry().z3;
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
  Plant plant;
  double late_err = 0.0;
  // WHEN the reference steps to 0.2 rad for 4 s
  for (int k = 0; k < 4000; ++k) {
    plant.step(ch.update(0.2, plant.y, kH));
    if (k >= 3000) late_err = std::max(late_err, std::fabs(plant.y - 0.2));
  }
  // THEN the loop does not blow up (corrected sign) — the residual is recorded for the report
  EXPECT_TRUE(std::isfinite(plant.y));
  EXPECT_LT(std::fabs(plant.y), 10.0);
  RecordProperty("paper_channel_late_abs_err_rad", std::to_string(late_err));
}

// Runs a saturated step; `report_applied` chooses whether the ESO hears the clamped U.
double run_saturated(bool report_applied, double* z3_err_during_sat) {
  constexpr double kActuatorLimit = 6.0;  // [rad/s^2], tighter than the channel's u_limit
  AdrcChannel ch;
  ch.configure(linear_channel(kH, 8.0, 60.0, 1000.0, 200.0, true), kH);
  ch.reset(0.0);
  Plant plant;
  double y_max = 0.0;
  *z3_err_during_sat = 0.0;
  for (int k = 0; k < 6000; ++k) {
    const double u_cmd = ch.update(1.0, plant.y, kH);
    const double u = std::clamp(u_cmd, -kActuatorLimit, kActuatorLimit);
    if (report_applied) ch.observe_applied(u);
    if (u != u_cmd && k > 200) {
      *z3_err_during_sat = std::max(*z3_err_during_sat, std::fabs(ch.telemetry().z3 - kDisturbance));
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

}  // namespace
}  // namespace heli::control
