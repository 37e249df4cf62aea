// unit.metrics.disturbance_metrics: disturbance recovery and integrated absolute error.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "heli/metrics/step_metrics.hpp"

namespace heli::metrics {
namespace {

constexpr double kDt_s = 1e-4;

TEST(DisturbanceMetrics, GivenDecayingError_WhenMeasured_ThenPeakAndRecoveryTimeMatch) {
  // GIVEN err = 0.2 exp(-(t - 1)/0.1) after a disturbance at 1 s (0 before), up to 3 s
  std::vector<double> t;
  std::vector<double> e;
  for (int i = 0; i <= 30000; ++i) {
    const double ti = i * kDt_s;
    t.push_back(ti);
    e.push_back(ti < 1.0 ? 0.0 : -0.2 * std::exp(-(ti - 1.0) / 0.1));
  }
  // WHEN measured with a tolerance of 0.01
  const DisturbanceMetrics m = disturbance_metrics(t, e, 1.0, 3.0, 0.01);
  // THEN peak |err| = 0.2 at 0 s after the disturbance; recovery at 0.1 ln(20)
  EXPECT_NEAR(m.peak_deviation, 0.2, 1e-12);
  EXPECT_NEAR(m.peak_time_s, 0.0, 1e-12);
  EXPECT_TRUE(m.recovered);
  EXPECT_NEAR(m.recovery_time_s, 0.1 * std::log(20.0), 1e-6);
}

TEST(DisturbanceMetrics, GivenErrorThatStaysOut_WhenMeasured_ThenNotRecoveredNaN) {
  // GIVEN an error ramp that ends outside tolerance
  const std::vector<double> t{0.0, 1.0, 2.0};
  const std::vector<double> e{0.0, 0.5, 1.0};
  // WHEN measured THEN not recovered, recovery NaN, peak 1 at 2 s
  const DisturbanceMetrics m = disturbance_metrics(t, e, 0.0, 2.0, 0.1);
  EXPECT_FALSE(m.recovered);
  EXPECT_TRUE(std::isnan(m.recovery_time_s));
  EXPECT_DOUBLE_EQ(m.peak_deviation, 1.0);
  EXPECT_DOUBLE_EQ(m.peak_time_s, 2.0);
}

TEST(DisturbanceMetrics, GivenErrorAlwaysWithinTolerance_WhenMeasured_ThenRecoveryZero) {
  // GIVEN |err| <= 0.05 throughout WHEN measured with tolerance 0.1 THEN recovered at once
  const DisturbanceMetrics m =
      disturbance_metrics({0.0, 0.5, 1.0}, {0.05, -0.05, 0.0}, 0.0, 1.0, 0.1);
  EXPECT_TRUE(m.recovered);
  EXPECT_EQ(m.recovery_time_s, 0.0);
  EXPECT_DOUBLE_EQ(m.peak_deviation, 0.05);
}

TEST(DisturbanceMetrics, GivenBadTolerance_WhenMeasured_ThenThrows) {
  // GIVEN tolerance 0 WHEN measured THEN invalid_argument; empty input gives NaN
  EXPECT_THROW(disturbance_metrics({0.0}, {0.0}, 0.0, 1.0, 0.0), std::invalid_argument);
  const DisturbanceMetrics m = disturbance_metrics({}, {}, 0.0, 1.0, 0.1);
  EXPECT_FALSE(m.recovered);
  EXPECT_TRUE(std::isnan(m.peak_deviation));
}

TEST(IntegratedAbsoluteError, GivenSignChangingLinearError_WhenIntegrated_ThenTrianglesExact) {
  // GIVEN err linear from -1 at t = 0 to +1 at t = 2 (zero crossing inside a single segment)
  const std::vector<double> t{0.0, 2.0};
  const std::vector<double> e{-1.0, 1.0};
  // WHEN |err| is integrated over [0, 2] and over the clipped window [0.5, 2]
  // THEN two triangles of area 0.5 each = 1; clipped: 0.5*0.5*0.5 + 0.5 = 0.625
  EXPECT_DOUBLE_EQ(integrated_absolute_error(t, e, 0.0, 2.0), 1.0);
  EXPECT_DOUBLE_EQ(integrated_absolute_error(t, e, 0.5, 2.0), 0.625);
  EXPECT_EQ(integrated_absolute_error(t, e, 2.0, 1.0), 0.0);
}

TEST(IntegratedAbsoluteError, GivenSine_WhenIntegratedOverPeriod_ThenFourAOverOmega) {
  // GIVEN err = sin(2 pi t) on [0, 1] sampled at 10 kHz
  std::vector<double> t;
  std::vector<double> e;
  for (int i = 0; i <= 10000; ++i) {
    t.push_back(i * kDt_s);
    e.push_back(std::sin(2.0 * 3.14159265358979323846 * i * kDt_s));
  }
  // WHEN integrated THEN the integral of |sin| over one period is 2/pi
  EXPECT_NEAR(integrated_absolute_error(t, e, 0.0, 1.0), 2.0 / 3.14159265358979323846, 1e-6);
}

}  // namespace
}  // namespace heli::metrics
