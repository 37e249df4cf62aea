// unit.metrics.step_metrics: step-response metrics against closed-form answers.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "heli/metrics/step_metrics.hpp"

namespace heli::metrics {
namespace {

constexpr double kDt_s = 1e-4;

struct Series {
  std::vector<double> t_s;
  std::vector<double> y;
};

// y0 + (y1 - y0) * shape(t - t_step) for t >= t_step, y0 before.
template <typename Shape>
Series make_step(double t_step_s, double t_end_s, double y0, double y1, Shape shape) {
  Series s;
  const int n = static_cast<int>(std::lround(t_end_s / kDt_s));
  for (int i = 0; i <= n; ++i) {
    const double t = i * kDt_s;
    s.t_s.push_back(t);
    s.y.push_back(t < t_step_s ? y0 : y0 + (y1 - y0) * shape(t - t_step_s));
  }
  return s;
}

double first_order(double tau_s, double t) {
  return 1.0 - std::exp(-t / tau_s);
}

// Unit-step response of wn^2 / (s^2 + 2 zeta wn s + wn^2), 0 < zeta < 1.
double second_order(double zeta, double wn, double t) {
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  const double phi = std::acos(zeta);
  return 1.0 - std::exp(-zeta * wn * t) / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t + phi);
}

TEST(StepMetrics, GivenFirstOrderStep_WhenMeasured_ThenRiseTauLn9SettlingTauLn50NoOvershoot) {
  // GIVEN y = 1 - exp(-t/tau), tau = 0.2 s, step at 1 s, segment to 4 s
  constexpr double kTau = 0.2;
  const Series s = make_step(1.0, 4.0, 0.0, 1.0, [](double t) { return first_order(kTau, t); });
  // WHEN step metrics are computed with a 2 % band
  const StepMetrics m = step_metrics(s.t_s, s.y, 1.0, 0.0, 1.0, 4.0);
  // THEN the closed-form values are recovered to well within one sample
  EXPECT_NEAR(m.rise_time_s, kTau * std::log(9.0), 1e-6);
  EXPECT_NEAR(m.settling_time_s, kTau * std::log(50.0), 1e-6);
  EXPECT_EQ(m.overshoot_pct, 0.0);
  EXPECT_TRUE(m.settled);
  // AND the steady-state error is mean |exp(-t/tau)| over the last 0.5 s (~ tiny)
  EXPECT_LT(m.steady_state_error, 1e-5);
  EXPECT_GT(m.steady_state_error, 0.0);
}

TEST(StepMetrics, GivenUnderdampedSecondOrder_WhenMeasured_ThenOvershootMatchesFormula) {
  // GIVEN zeta = 0.5, wn = 10 rad/s, step at 0 to 3 s
  constexpr double kZeta = 0.5;
  constexpr double kWn = 10.0;
  const Series s =
      make_step(0.0, 3.0, 0.0, 1.0, [](double t) { return second_order(kZeta, kWn, t); });
  // WHEN measured
  const StepMetrics m = step_metrics(s.t_s, s.y, 0.0, 0.0, 1.0, 3.0);
  // THEN overshoot = exp(-pi zeta / sqrt(1 - zeta^2)) = 16.3 %
  const double expected =
      100.0 * std::exp(-3.14159265358979 * kZeta / std::sqrt(1 - kZeta * kZeta));
  EXPECT_NEAR(expected, 16.3, 0.05);
  EXPECT_NEAR(m.overshoot_pct, expected, 1e-3);
  // AND the 2 % settling time is just inside the envelope bound
  // ln(1 / (0.02 sqrt(1 - zeta^2))) / (zeta wn) = 0.811 s (a dense-sampling reference gives
  // 0.80763 s), and the 10-90 % rise time is 0.16376 s (same reference, wn*tr = 1.64)
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.settling_time_s, 0.80763, 1e-4);
  EXPECT_LT(m.settling_time_s,
            std::log(1.0 / (0.02 * std::sqrt(1.0 - kZeta * kZeta))) / (kZeta * kWn));
  EXPECT_NEAR(m.rise_time_s, 0.16376, 1e-4);
}

TEST(StepMetrics, GivenNegativeStep_WhenMeasured_ThenSameMetricsAsMirroredPositiveStep) {
  // GIVEN the same underdamped response stepping from 2 down to -1, and its mirror 0 -> 3
  const auto shape = [](double t) { return second_order(0.5, 10.0, t); };
  const Series down = make_step(0.5, 3.0, 2.0, -1.0, shape);
  const Series up = make_step(0.5, 3.0, 0.0, 3.0, shape);
  // WHEN both are measured
  const StepMetrics md = step_metrics(down.t_s, down.y, 0.5, 2.0, -1.0, 3.0);
  const StepMetrics mu = step_metrics(up.t_s, up.y, 0.5, 0.0, 3.0, 3.0);
  // THEN overshoot is measured in the step's direction (below -1), positive, and equal
  EXPECT_NEAR(md.overshoot_pct, 16.3, 0.05);
  EXPECT_NEAR(md.overshoot_pct, mu.overshoot_pct, 1e-9);
  EXPECT_NEAR(md.rise_time_s, mu.rise_time_s, 1e-9);
  EXPECT_NEAR(md.settling_time_s, mu.settling_time_s, 1e-9);
}

TEST(StepMetrics, GivenResponseThatNeverSettles_WhenMeasured_ThenNotSettledAndNaN) {
  // GIVEN a slow first-order response (tau = 2 s) cut off after 1 s
  const Series s = make_step(0.0, 1.0, 0.0, 1.0, [](double t) { return first_order(2.0, t); });
  // WHEN measured
  const StepMetrics m = step_metrics(s.t_s, s.y, 0.0, 0.0, 1.0, 1.0);
  // THEN settled is false, settling time and (90 % never reached) rise time are NaN
  EXPECT_FALSE(m.settled);
  EXPECT_TRUE(std::isnan(m.settling_time_s));
  EXPECT_TRUE(std::isnan(m.rise_time_s));
  EXPECT_NEAR(m.steady_state_error, std::exp(-0.75 / 2.0), 0.02);
}

TEST(StepMetrics, GivenZeroSizeStep_WhenMeasured_ThenNoBandNoRiseButSteadyErrorReported) {
  // GIVEN a constant 0.1 held around a target of 0 with an "initial" of 0
  const Series s = make_step(0.0, 1.0, 0.1, 0.1, [](double) { return 0.0; });
  // WHEN measured as a step from 0 to 0
  const StepMetrics m = step_metrics(s.t_s, s.y, 0.0, 0.0, 0.0, 1.0);
  // THEN overshoot 0, rise and settling NaN, not settled, steady error 0.1
  EXPECT_EQ(m.overshoot_pct, 0.0);
  EXPECT_TRUE(std::isnan(m.rise_time_s));
  EXPECT_TRUE(std::isnan(m.settling_time_s));
  EXPECT_FALSE(m.settled);
  EXPECT_NEAR(m.steady_state_error, 0.1, 1e-12);
}

TEST(StepMetrics, GivenSamplesOutsideSegment_WhenMeasured_ThenIgnored) {
  // GIVEN a first-order step at 1 s followed by a wild excursion after 3 s (the next step)
  Series s = make_step(1.0, 5.0, 0.0, 1.0, [](double t) { return first_order(0.2, t); });
  for (std::size_t i = 0; i < s.t_s.size(); ++i) {
    if (s.t_s[i] > 3.0) s.y[i] = 5.0;
  }
  // WHEN the segment [1, 3] is measured
  const StepMetrics m = step_metrics(s.t_s, s.y, 1.0, 0.0, 1.0, 3.0);
  // THEN the excursion does not count
  EXPECT_EQ(m.overshoot_pct, 0.0);
  EXPECT_TRUE(m.settled);
  EXPECT_NEAR(m.settling_time_s, 0.2 * std::log(50.0), 1e-6);
}

TEST(StepMetrics, GivenEmptyOrMismatchedInput_WhenMeasured_ThenNaNOrThrow) {
  // GIVEN empty series WHEN measured THEN all NaN / not settled
  const StepMetrics m = step_metrics({}, {}, 0.0, 0.0, 1.0, 1.0);
  EXPECT_FALSE(m.settled);
  EXPECT_TRUE(std::isnan(m.rise_time_s));
  EXPECT_TRUE(std::isnan(m.steady_state_error));
  // GIVEN mismatched lengths, decreasing time or a bad band THEN invalid_argument
  EXPECT_THROW(step_metrics({0.0, 1.0}, {0.0}, 0.0, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(step_metrics({1.0, 0.0}, {0.0, 1.0}, 0.0, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(step_metrics({0.0, 1.0}, {0.0, 1.0}, 0.0, 0.0, 1.0, 1.0, 0.0),
               std::invalid_argument);
}

}  // namespace
}  // namespace heli::metrics
