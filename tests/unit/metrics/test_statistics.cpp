// unit.metrics.statistics: rms, max_abs, mean, percentile.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include "heli/metrics/statistics.hpp"

namespace heli::metrics {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(Statistics, GivenSineOverWholePeriods_WhenRms_ThenAmplitudeOverSqrt2) {
  // GIVEN A sin(2 pi f t) with A = 3, 10 whole periods, 1000 samples per period
  constexpr double kAmplitude = 3.0;
  std::vector<double> x;
  for (int i = 0; i < 10000; ++i) x.push_back(kAmplitude * std::sin(2.0 * kPi * i / 1000.0));
  // WHEN rms and max_abs are computed
  // THEN rms = A / sqrt(2) and max_abs = A (to sampling accuracy)
  EXPECT_NEAR(rms(x), kAmplitude / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(max_abs(x), kAmplitude, 1e-9);
  EXPECT_NEAR(mean(x), 0.0, 1e-9);
}

TEST(Statistics, GivenOneToHundred_WhenPercentile_ThenLinearInterpolationBetweenOrderStats) {
  // GIVEN 1..100 in scrambled order
  std::vector<double> x;
  for (int i = 100; i >= 1; --i) x.push_back(static_cast<double>((i * 37) % 100 + 1));
  // WHEN percentiles are taken
  // THEN rank = p/100 * (n - 1): p0 = 1, p100 = 100, p50 = 50.5, p90 = 90.1, p25 = 25.75
  EXPECT_DOUBLE_EQ(percentile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(x, 100.0), 100.0);
  EXPECT_DOUBLE_EQ(percentile(x, 50.0), 50.5);
  EXPECT_DOUBLE_EQ(percentile(x, 90.0), 90.1);
  EXPECT_DOUBLE_EQ(percentile(x, 25.0), 25.75);
}

TEST(Statistics, GivenEmptyOrNaNInputs_WhenComputed_ThenNaNOrIgnored) {
  // GIVEN an empty vector and one with NaN entries
  const std::vector<double> empty;
  const std::vector<double> with_nan{1.0, std::numeric_limits<double>::quiet_NaN(), 3.0};
  // WHEN statistics are computed
  // THEN empty gives NaN, and percentile skips the NaN
  EXPECT_TRUE(std::isnan(rms(empty)));
  EXPECT_TRUE(std::isnan(max_abs(empty)));
  EXPECT_TRUE(std::isnan(mean(empty)));
  EXPECT_TRUE(std::isnan(percentile(empty, 50.0)));
  EXPECT_DOUBLE_EQ(percentile(with_nan, 50.0), 2.0);
  EXPECT_DOUBLE_EQ(percentile({7.0}, 95.0), 7.0);
}

TEST(Statistics, GivenPercentileOutOfRange_WhenCalled_ThenThrowsNamingP) {
  // GIVEN p = 101 WHEN percentile is called THEN invalid_argument naming p and the range
  try {
    percentile({1.0, 2.0}, 101.0);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("p: got 101, accepted: 0 to 100"), std::string::npos);
  }
  EXPECT_THROW(percentile({1.0}, -1.0), std::invalid_argument);
}

TEST(Statistics, GivenNegativeValues_WhenMaxAbs_ThenMagnitude) {
  // GIVEN values with the largest magnitude negative WHEN max_abs THEN its magnitude
  EXPECT_DOUBLE_EQ(max_abs({0.5, -4.0, 3.0}), 4.0);
  EXPECT_DOUBLE_EQ(rms({-2.0, 2.0}), 2.0);
}

}  // namespace
}  // namespace heli::metrics
