// Han 2009's fhan (paper eq 12) and fal: hand-computed values in every branch, symmetry,
// continuity, and fhan's defining property (time-optimal, overshoot-free double integrator).
#include <gtest/gtest.h>

#include <cmath>

#include "heli/control/han.hpp"

namespace heli::control {
namespace {

// Common case for the branch tests: r = 10, h = 0.01 -> d = r h = 0.1, d0 = h d = 0.001.
constexpr double kR = 10.0;
constexpr double kH = 0.01;

TEST(Fhan, GivenFarFromOrigin_WhenEvaluated_ThenFullAccelerationTowardsZero) {
  // GIVEN x1 = 1, x2 = 0: y = 1 > d0; a0 = sqrt(0.01 + 8*10*1) = sqrt(80.01) = 8.94483;
  //       a = 0 + (8.94483 - 0.1)/2 = 4.42 > d = 0.1
  // WHEN fhan is evaluated  THEN it returns -r sign(a) = -10
  EXPECT_DOUBLE_EQ(fhan(1.0, 0.0, kR, kH), -10.0);
}

TEST(Fhan, GivenInsideOneStepZone_WhenEvaluated_ThenLinearBranch) {
  // GIVEN x1 = 0.0005, x2 = 0: y = 0.0005 <= d0 = 0.001 -> a = x2 + y/h = 0.05 <= d = 0.1
  // WHEN evaluated  THEN -r a / d = -10 * 0.05 / 0.1 = -5
  EXPECT_NEAR(fhan(0.0005, 0.0, kR, kH), -5.0, 1e-12);
}

TEST(Fhan, GivenNearSwitchingCurve_WhenEvaluated_ThenLinearZoneOfA) {
  // GIVEN x1 = 0.0135, x2 = -0.35: y = 0.0135 - 0.0035 = 0.01 > d0;
  //       a0 = sqrt(0.01 + 8*10*0.01) = sqrt(0.81) = 0.9; a = -0.35 + (0.9 - 0.1)/2 = 0.05 <= d
  // WHEN evaluated  THEN -r a / d = -10 * 0.05 / 0.1 = -5
  EXPECT_NEAR(fhan(0.0135, -0.35, kR, kH), -5.0, 1e-9);
}

TEST(Fhan, GivenSmallYButLargeVelocity_WhenEvaluated_ThenSaturatedBranch) {
  // GIVEN x1 = 0, x2 = 0.08: y = 0.0008 <= d0 -> a = 0.08 + 0.0008/0.01 = 0.16 > d = 0.1
  // WHEN evaluated  THEN -r sign(a) = -10
  EXPECT_DOUBLE_EQ(fhan(0.0, 0.08, kR, kH), -10.0);
}

TEST(Fhan, GivenMirroredStates_WhenEvaluated_ThenOddSymmetric) {
  // GIVEN a grid of states  WHEN mirrored  THEN fhan(-x) = -fhan(x) and |fhan| <= r
  for (double x1 = -2.0; x1 <= 2.0; x1 += 0.0137) {
    for (double x2 = -3.0; x2 <= 3.0; x2 += 0.0731) {
      const double f = fhan(x1, x2, kR, kH);
      EXPECT_DOUBLE_EQ(fhan(-x1, -x2, kR, kH), -f);
      EXPECT_LE(std::fabs(f), kR + 1e-12);
    }
  }
  EXPECT_DOUBLE_EQ(fhan(0.0, 0.0, kR, kH), 0.0);
}

TEST(Fhan,
     GivenDoubleIntegrator_WhenDrivenByFhan_ThenReachesOriginInTimeOptimalTimeWithoutOvershoot) {
  // GIVEN x'' = fhan(x, x', r, h), forward Euler with step h, x0 = 1, r = 10:
  //       bang-bang time 2 sqrt(|x0| / r) = 2 sqrt(0.1) = 0.6325 s
  const double r = 10.0;
  const double h = 0.01;
  const double x0 = 1.0;
  const double t_opt = 2.0 * std::sqrt(x0 / r);
  double x = x0;
  double v = 0.0;
  double t_reach = -1.0;
  double x_min = x0;
  // WHEN simulated for 3 s
  for (int k = 1; k <= 300; ++k) {
    const double a = fhan(x, v, r, h);
    x += h * v;
    v += h * a;
    x_min = std::min(x_min, x);
    if (t_reach < 0.0 && std::fabs(x) < 1e-6 && std::fabs(v) < 1e-6) t_reach = k * h;
  }
  // THEN it arrives (to 1e-6) within the optimal time plus a few steps, and the overshoot is
  //      below a few h*r*h = 1e-3 (the discretisation scale)
  ASSERT_GT(t_reach, 0.0);
  EXPECT_LT(t_reach, t_opt + 4.0 * h);
  EXPECT_GT(t_reach, t_opt - 4.0 * h);
  EXPECT_GT(x_min, -3.0 * h * r * h);
  EXPECT_NEAR(x, 0.0, 1e-9);
}

TEST(Fal, GivenErrorsInBothZones_WhenEvaluated_ThenHandComputedValues) {
  // GIVEN alpha = 0.5, delta = 0.01
  // WHEN |e| > delta: fal(0.25) = 0.25^0.5 = 0.5; fal(-0.25) = -0.5
  EXPECT_DOUBLE_EQ(fal(0.25, 0.5, 0.01), 0.5);
  EXPECT_DOUBLE_EQ(fal(-0.25, 0.5, 0.01), -0.5);
  // WHEN |e| <= delta: fal(0.005) = 0.005 / 0.01^(1 - 0.5) = 0.005 / 0.1 = 0.05
  EXPECT_NEAR(fal(0.005, 0.5, 0.01), 0.05, 1e-15);
  // alpha = 0.25, delta = 1e-4, e = 1e-4 (boundary, linear branch): 1e-4 / 1e-4^0.75 = 1e-4^0.25 =
  // 0.1
  EXPECT_NEAR(fal(1e-4, 0.25, 1e-4), 0.1, 1e-12);
  // THEN alpha = 1 is the identity in both zones
  EXPECT_DOUBLE_EQ(fal(0.3, 1.0, 0.01), 0.3);
  EXPECT_DOUBLE_EQ(fal(0.003, 1.0, 0.01), 0.003);
}

TEST(Fal, GivenBoundaryOfLinearZone_WhenApproachedFromBothSides_ThenContinuousAndOdd) {
  for (double alpha : {0.25, 0.5, 0.75, 1.5}) {
    for (double delta : {1e-4, 0.01, 0.3}) {
      // GIVEN |e| = delta  WHEN evaluated just inside and just outside
      const double inside = fal(delta * (1.0 - 1e-9), alpha, delta);
      const double outside = fal(delta * (1.0 + 1e-9), alpha, delta);
      // THEN both sides meet delta^alpha, and fal is odd
      EXPECT_NEAR(inside, std::pow(delta, alpha), 1e-8 * std::pow(delta, alpha));
      EXPECT_NEAR(outside, std::pow(delta, alpha), 1e-8 * std::pow(delta, alpha));
      EXPECT_DOUBLE_EQ(fal(-0.7 * delta, alpha, delta), -fal(0.7 * delta, alpha, delta));
      EXPECT_DOUBLE_EQ(fal(-3.0 * delta, alpha, delta), -fal(3.0 * delta, alpha, delta));
    }
  }
}

}  // namespace
}  // namespace heli::control
