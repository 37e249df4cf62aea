// Extended state observers on a known double integrator y'' = w + u (w constant, u known).
// Includes the test that documents defect 2 of the project notes: the paper's NLESO, run
// exactly as eq 23, self-oscillates.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "double_integrator.hpp"
#include "heli/control/eso.hpp"
#include "heli/control/presets.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;
constexpr double kDisturbance = 3.0;  // w [rad/s^2]

struct EsoRun {
  double max_err_z1_late{0.0};     // max |z1 - y| over [t_end - 0.5 s, t_end]
  double max_err_z1_after1s{0.0};  // max |z1 - y| over [1 s, t_end]
  double final_z3{0.0};
};

// y'' = kDisturbance + u from y = 0.1 at rest.
testing::DoubleIntegrator make_plant() {
  return {kH, kDisturbance, 0.1, 0.0};
}

// Simulates y'' = w + u with u(t) = sin(2t) (known to the observer), exact zero-order hold.
EsoRun run_eso(const EsoParams& p, double t_end_s) {
  ExtendedStateObserver eso;
  eso.configure(p);
  testing::DoubleIntegrator plant = make_plant();
  eso.reset(0.0);  // start with a 0.1 error in z1
  EsoRun out;
  const int n = static_cast<int>(std::lround(t_end_s / kH));
  for (int k = 0; k < n; ++k) {
    const double t = k * kH;
    const double u = std::sin(2.0 * t);
    eso.update(plant.y, u, kH);
    plant.step(u);
    const double t_next = t + kH;
    const double err = std::fabs(eso.z1() - plant.y);
    if (t_next >= 1.0) out.max_err_z1_after1s = std::max(out.max_err_z1_after1s, err);
    if (t_next >= t_end_s - 0.5) out.max_err_z1_late = std::max(out.max_err_z1_late, err);
  }
  out.final_z3 = eso.z3();
  return out;
}

// validate()'s message for parameters it must refuse at step kH; fails the test if accepted.
std::string rejection(const EsoParams& p, const char* path) {
  try {
    validate(p, kH, path);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected validate() to refuse " << path;
  return "";
}

TEST(ExtendedStateObserver, GivenLinearEsoOmega50_WhenObservingDoubleIntegrator_ThenConverges) {
  // GIVEN a linear ESO with omega0 = 50 rad/s, h = 1 ms (omega0 h = 0.05)
  const EsoParams p = linear_eso_from_bandwidth(50.0);
  validate(p, kH);
  // WHEN it observes y'' = 3 + sin(2t) for 3 s
  const EsoRun r = run_eso(p, 3.0);
  // THEN |z1 - y| < 1e-4 after 1 s and z3 -> the constant disturbance
  EXPECT_LT(r.max_err_z1_after1s, 1e-4);
  EXPECT_NEAR(r.final_z3, kDisturbance, 1e-3);
}

TEST(ExtendedStateObserver, GivenPaperNleso_WhenObservingDoubleIntegrator_ThenLimitCycleDefect2) {
  // GIVEN the paper's NLESO (section 4.1: beta = 1/h, 1/(3h^2), 1/(32h^3), delta = 1e-4)
  const EsoParams p = paper_preset(kH).roll.eso;
  ASSERT_EQ(p.type, EsoType::kNonlinear);
  validate(p, kH);  // accepted: the paper preset is implemented exactly
  // WHEN it observes the same plant for 5 s
  const EsoRun r = run_eso(p, 5.0);
  // THEN it does NOT converge: |z1 - y| keeps oscillating (defect 2; the notes measured ~0.16)
  EXPECT_GT(r.max_err_z1_late, 0.05);
  RecordProperty("paper_nleso_max_err_last_0_5s", std::to_string(r.max_err_z1_late));
}

TEST(ExtendedStateObserver, GivenTunedRangeLinearEso_WhenObservingDoubleIntegrator_ThenConverges) {
  // GIVEN linear ESOs across the tuned preset's range, omega0 = 40..80 rad/s
  //       (the preset rule; deploy/config/controller/tuned.yaml itself ships 200 and 120, which
  //       unit.config.control_yaml loads)
  for (double omega0 : {40.0, 60.0, 80.0}) {
    const EsoParams p = linear_eso_from_bandwidth(omega0);
    validate(p, kH);
    // WHEN observing for 3 s  THEN it converges (no limit cycle)
    const EsoRun r = run_eso(p, 3.0);
    EXPECT_LT(r.max_err_z1_late, 1e-6) << "omega0 " << omega0;
    EXPECT_NEAR(r.final_z3, kDisturbance, 1e-3) << "omega0 " << omega0;
  }
}

TEST(ExtendedStateObserver, GivenBandwidthGains_WhenPoleRadiusComputed_ThenEqualsOneMinusOmegaH) {
  // GIVEN beta = 3w, 3w^2, w^3  WHEN the forward-Euler error poles are computed
  // THEN the radius is |1 - w h| (triple pole: the eigen solver resolves it to ~eps^(1/3))
  for (double wh : {0.05, 0.5, 1.5}) {
    const EsoParams p = linear_eso_from_bandwidth(wh / kH);
    EXPECT_NEAR(linear_eso_pole_radius(p.beta1, p.beta2, p.beta3, kH), std::fabs(1.0 - wh), 1e-4);
  }
}

TEST(ExtendedStateObserver, GivenCurrentForm_WhenOneStep_ThenPredictedThenCorrectedByY) {
  // GIVEN z = (0, 1, 2), beta = (3, 3, 1), b0 = 1, h = 0.1
  EsoParams p = linear_eso_from_bandwidth(1.0);
  p.current_measurement = true;
  ExtendedStateObserver eso;
  eso.configure(p);
  eso.reset(0.0, 1.0, 2.0);
  // WHEN U(k-1) = 1 and y(k) = 0.5 arrive
  eso.predict_correct(0.5, 1.0, 0.1);
  // THEN prediction z1 = 0.1, z2 = 1 + 0.1 (2 + 1) = 1.3, z3 = 2; error 0.1 - 0.5 = -0.4;
  //      corrected by h beta e: z1 = 0.1 + 0.12, z2 = 1.3 + 0.12, z3 = 2 + 0.04
  EXPECT_NEAR(eso.z1(), 0.22, 1e-12);
  EXPECT_NEAR(eso.z2(), 1.42, 1e-12);
  EXPECT_NEAR(eso.z3(), 2.04, 1e-12);
}

TEST(ExtendedStateObserver, GivenCurrentForm_WhenObservingDoubleIntegrator_ThenConverges) {
  // GIVEN the current-measurement form at omega0 h = 0.2 (the tuned preset's roll and pitch)
  EsoParams p = linear_eso_from_bandwidth(200.0);
  p.current_measurement = true;
  validate(p, kH);
  ExtendedStateObserver eso;
  eso.configure(p);
  testing::DoubleIntegrator plant = make_plant();
  eso.reset(0.0);
  // WHEN it observes y'' = 3 + sin(2t) for 2 s, each step corrected with the new y
  double max_err_late = 0.0;
  for (int k = 0; k < 2000; ++k) {
    const double u = std::sin(2.0 * k * kH);
    plant.step(u);
    eso.predict_correct(plant.y, u, kH);
    if (k >= 1500) max_err_late = std::max(max_err_late, std::fabs(eso.z1() - plant.y));
  }
  // THEN z1 tracks y and z3 -> the constant disturbance
  EXPECT_LT(max_err_late, 1e-6);
  EXPECT_NEAR(eso.z3(), kDisturbance, 1e-3);
}

TEST(ExtendedStateObserver, GivenCurrentFormBandwidthGains_WhenPoleRadiusComputed_ThenItsOwnLimit) {
  // GIVEN bandwidth gains  WHEN the current form's error poles are computed
  // THEN radius 0.8886 at omega0 h = 0.2 (numpy on (I - L C) P, independently), above 1 past
  //      4 - 2 sqrt(3) = 0.536 where the eq 23 form would still converge
  const EsoParams p = linear_eso_from_bandwidth(200.0);
  EXPECT_NEAR(linear_eso_pole_radius(p.beta1, p.beta2, p.beta3, kH, true), 0.8886358, 1e-6);
  const EsoParams fast = linear_eso_from_bandwidth(600.0);
  EXPECT_LT(linear_eso_pole_radius(fast.beta1, fast.beta2, fast.beta3, kH, false), 1.0);
  EXPECT_GT(linear_eso_pole_radius(fast.beta1, fast.beta2, fast.beta3, kH, true), 1.0);
  EsoParams rejected = fast;
  rejected.current_measurement = true;
  try {
    validate(rejected, kH, "roll.eso");
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("4 - 2 sqrt(3) = 0.536"), std::string::npos) << e.what();
  }
}

TEST(ExtendedStateObserver, GivenRateAided_WhenOneStep_ThenRatePairCorrectedByRateAndZ1ByAngle) {
  // GIVEN z = (0, 1, 2), angle gain 3, rate omega0 1 (beta2 = 2, beta3 = 1), b0 = 1, h = 0.1
  const EsoParams p = rate_aided_eso(1.0, 3.0);
  EXPECT_DOUBLE_EQ(p.beta1, 3.0);
  EXPECT_DOUBLE_EQ(p.beta2, 2.0);
  EXPECT_DOUBLE_EQ(p.beta3, 1.0);
  ExtendedStateObserver eso;
  eso.configure(p);
  eso.reset(0.0, 1.0, 2.0);
  // WHEN U(k-1) = 1, then y(k) = 0.5 and y'(k) = 0.8 arrive
  eso.predict_correct(0.5, 0.8, 1.0, 0.1);
  // THEN prediction (0.1, 1.3, 2); rate error 1.3 - 0.8 = 0.5, angle error 0.1 - 0.5 = -0.4:
  //      z1 = 0.1 + 0.1 * 3 * 0.4, z2 = 1.3 - 0.1 * 2 * 0.5, z3 = 2 - 0.1 * 1 * 0.5
  EXPECT_NEAR(eso.z1(), 0.22, 1e-12);
  EXPECT_NEAR(eso.z2(), 1.2, 1e-12);
  EXPECT_NEAR(eso.z3(), 1.95, 1e-12);
}

TEST(ExtendedStateObserver, GivenRateAided_WhenObservingDoubleIntegrator_ThenZ3IsTheDisturbance) {
  // GIVEN a rate-aided ESO at omega0 h = 0.6, angle gain 10 1/s
  const EsoParams p = rate_aided_eso(600.0, 10.0);
  validate(p, kH);
  ExtendedStateObserver eso;
  eso.configure(p);
  testing::DoubleIntegrator plant = make_plant();
  eso.reset(0.0);
  // WHEN it observes y'' = 3 + sin(2t), angle and rate measured, for 2 s
  for (int k = 0; k < 2000; ++k) {
    const double u = std::sin(2.0 * k * kH);
    plant.step(u);
    eso.predict_correct(plant.y, plant.ydot, u, kH);
  }
  const double y = plant.y;
  const double ydot = plant.ydot;
  // THEN z1, z2 track the angle and rate, z3 the constant disturbance (z1 within the steady
  //      offset of integrating z2 by forward Euler against the exact y: ~h a / (2 gain) = 2e-4)
  EXPECT_NEAR(eso.z1(), y, 5e-4);
  EXPECT_NEAR(eso.z2(), ydot, 1e-6);
  EXPECT_NEAR(eso.z3(), kDisturbance, 1e-3);
}

TEST(ExtendedStateObserver,
     GivenRateAidedGains_WhenPoleRadiusComputed_ThenLimitAtTwoRootTwoMinusTwo) {
  // GIVEN rate-aided gains  WHEN the discrete error poles are computed
  // THEN 0.6942287 at omega0 h = 0.684 (numpy, independently; the angle pole |1 - 0.4| is
  //      inside it), the angle pole |1 - h beta1| when it is the larger, and past
  //      omega0 h = 2 sqrt 2 - 2 = 0.828 the pair is outside
  const EsoParams p = rate_aided_eso(684.0, 400.0);
  EXPECT_NEAR(rate_aided_pole_radius(p.beta1, p.beta2, p.beta3, kH), 0.6942287, 1e-6);
  const EsoParams slow_angle = rate_aided_eso(300.0, 1.0);
  EXPECT_NEAR(rate_aided_pole_radius(slow_angle.beta1, slow_angle.beta2, slow_angle.beta3, kH),
              0.999, 1e-12);
  const EsoParams inside = rate_aided_eso(820.0, 10.0);
  const EsoParams outside = rate_aided_eso(840.0, 10.0);
  EXPECT_LT(rate_aided_pole_radius(inside.beta1, inside.beta2, inside.beta3, kH), 1.0);
  EXPECT_GT(rate_aided_pole_radius(outside.beta1, outside.beta2, outside.beta3, kH), 1.0);
  const std::string msg = rejection(outside, "pitch.eso");
  EXPECT_NE(msg.find("pitch.eso.omega0: got omega0*h = 0.84"), std::string::npos) << msg;
  EXPECT_NE(msg.find("2 sqrt(2) - 2 = 0.828"), std::string::npos) << msg;
}

TEST(ExtendedStateObserver, GivenOmega0HTooLarge_WhenValidated_ThenRejectedWithRule) {
  // GIVEN omega0 h = 3 (pole radius 2)
  const EsoParams p = linear_eso_from_bandwidth(3000.0);
  // WHEN validated  THEN the message names the field and states the practical rule
  const std::string msg = rejection(p, "roll.eso");
  EXPECT_NE(msg.find("roll.eso.omega0: got omega0*h = 3"), std::string::npos) << msg;
  EXPECT_NE(msg.find("pole radius < 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("omega0*h <= ~0.5"), std::string::npos) << msg;
}

TEST(ExtendedStateObserver, GivenBadFields_WhenValidated_ThenMessageNamesField) {
  // GIVEN a nonlinear ESO with delta <= 0, a NaN beta, a bad step
  EsoParams nl = paper_preset(kH).roll.eso;
  nl.delta = 0.0;
  // WHEN validated  THEN each names its field
  try {
    validate(nl, kH);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("eso.delta: got 0"), std::string::npos) << e.what();
  }
  EsoParams lin = linear_eso_from_bandwidth(50.0);
  lin.beta2 = std::nan("");
  try {
    validate(lin, kH);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("eso.beta2: got nan"), std::string::npos) << e.what();
  }
  try {
    validate(linear_eso_from_bandwidth(50.0), -0.001);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("h_s: got -0.001"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace heli::control
