// Tracking differentiator, paper eq 11.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "heli/control/td.hpp"

namespace heli::control {
namespace {

constexpr double kH = 0.001;

TEST(TrackingDifferentiator, GivenStep_WhenFiltered_ThenConvergesWithoutOvershoot) {
  // GIVEN r = 5 rad/s^2, h = 1 ms, a unit step from rest
  TdParams p{5.0, kH};
  validate(p);
  TrackingDifferentiator td;
  td.configure(p);
  td.reset(0.0);
  double v1_max = 0.0;
  double t_settle = -1.0;
  // WHEN filtered for 3 s
  for (int k = 1; k <= 3000; ++k) {
    td.update(1.0, kH);
    v1_max = std::max(v1_max, td.v1());
    if (t_settle < 0.0 && std::fabs(td.v1() - 1.0) < 1e-6 && std::fabs(td.v2()) < 1e-6) {
      t_settle = k * kH;
    }
  }
  // THEN no overshoot beyond 1e-6 relative, settles near the bang-bang time 2 sqrt(1/r) = 0.894 s
  EXPECT_LE(v1_max, 1.0 + 1e-6);
  ASSERT_GT(t_settle, 0.0);
  EXPECT_LT(t_settle, 0.95);
  EXPECT_NEAR(td.v1(), 1.0, 1e-9);
}

TEST(TrackingDifferentiator,
     GivenStepsOfAnySize_WhenFiltered_ThenOvershootBelowDiscretisationScale) {
  // GIVEN r in 1..100 rad/s^2 and steps of 0.1..10 rad
  // WHEN filtered  THEN v1 exceeds the step by at most 0.25 r h^2 (fhan's one-step zone is
  //      d0 = r h^2; the residual overshoot measured is <= 0.125 r h^2), and ends on it
  for (double r : {1.0, 5.0, 10.0, 20.0, 100.0}) {
    for (double step : {0.1, 1.0, 10.0}) {
      TrackingDifferentiator td;
      td.configure(TdParams{r, kH});
      td.reset(0.0);
      double v1_max = 0.0;
      for (int k = 0; k < 20000; ++k) {
        td.update(step, kH);
        v1_max = std::max(v1_max, td.v1());
      }
      EXPECT_LE(v1_max - step, 0.25 * r * kH * kH) << "r " << r << " step " << step;
      EXPECT_NEAR(td.v1(), step, 1e-9 * step);
    }
  }
}

TEST(TrackingDifferentiator, GivenSlowSine_WhenFiltered_ThenV2ApproximatesDerivative) {
  // GIVEN v0 = sin(0.5 t), r = 100 rad/s^2 (far above the sine's 0.25 rad/s^2 peak acceleration)
  TrackingDifferentiator td;
  td.configure(TdParams{100.0, kH});
  td.reset(0.0, 0.5);
  double max_err_v2 = 0.0;
  double max_err_v1 = 0.0;
  // WHEN filtered for 10 s
  for (int k = 0; k < 10000; ++k) {
    const double t = k * kH;
    td.update(std::sin(0.5 * t), kH);
    const double t_next = t + kH;
    if (t_next > 2.0) {
      max_err_v2 = std::max(max_err_v2, std::fabs(td.v2() - 0.5 * std::cos(0.5 * t_next)));
      max_err_v1 = std::max(max_err_v1, std::fabs(td.v1() - std::sin(0.5 * t_next)));
    }
  }
  // THEN v2 follows the derivative to 1 % of its amplitude, v1 the signal to 0.5 %
  EXPECT_LT(max_err_v2, 0.005);
  EXPECT_LT(max_err_v1, 0.005);
}

TEST(TrackingDifferentiator, GivenBadParameters_WhenValidated_ThenMessageNamesField) {
  // GIVEN r <= 0, h <= 0, NaN  WHEN validated  THEN std::invalid_argument naming the field
  try {
    validate(TdParams{-1.0, kH});
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("td.r: got -1"), std::string::npos) << e.what();
  }
  try {
    validate(TdParams{10.0, 0.0}, "roll.td");
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("roll.td.h_s: got 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(validate(TdParams{std::nan(""), kH}), std::invalid_argument);
}

}  // namespace
}  // namespace heli::control
