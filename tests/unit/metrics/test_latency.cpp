// unit.metrics.latency: percentiles and histogram of latency samples.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "heli/metrics/latency.hpp"

namespace heli::metrics {
namespace {

std::uint64_t total(const LatencySummary& s) {
  std::uint64_t n = 0;
  for (const LatencyBin& b : s.histogram) n += b.count;
  return n;
}

TEST(Latency, GivenOneToThousand_WhenSummarised_ThenPercentilesByLinearInterpolation) {
  // GIVEN 1, 2, ..., 1000 us in shuffled order
  std::vector<double> v(1000);
  std::iota(v.begin(), v.end(), 1.0);
  std::reverse(v.begin(), v.end());
  // WHEN summarised
  const LatencySummary s = summarise_latency(v);
  // THEN rank p/100 * 999 interpolated: p50 = 500.5, p90 = 900.1, p99 = 990.01, p99.9 = 999.001
  EXPECT_EQ(s.count, 1000U);
  EXPECT_DOUBLE_EQ(s.min_us, 1.0);
  EXPECT_DOUBLE_EQ(s.p50_us, 500.5);
  EXPECT_NEAR(s.p90_us, 900.1, 1e-9);
  EXPECT_NEAR(s.p99_us, 990.01, 1e-9);
  EXPECT_NEAR(s.p999_us, 999.001, 1e-9);
  EXPECT_DOUBLE_EQ(s.max_us, 1000.0);
  EXPECT_DOUBLE_EQ(s.mean_us, 500.5);
  // ... ordered, and every sample in exactly one bin of increasing, contiguous edges
  EXPECT_LE(s.p50_us, s.p90_us);
  EXPECT_LE(s.p99_us, s.p999_us);
  EXPECT_EQ(total(s), 1000U);
  for (std::size_t i = 1; i < s.histogram.size(); ++i) {
    EXPECT_NEAR(s.histogram[i].lo_us, s.histogram[i - 1].hi_us, 1e-9);
  }
  EXPECT_LE(s.histogram.front().lo_us, 1.0);
  EXPECT_GT(s.histogram.back().hi_us, 1000.0);
}

TEST(Latency, GivenKnownValues_WhenBinned_ThenEachLandsInItsLogBin) {
  // GIVEN 10 us three times and 100 us once (10 bins per decade)
  const LatencySummary s = summarise_latency({10.0, 10.0, 10.0, 100.0});
  // THEN the first bin [10, 12.6) holds three, the last [100, 126) one, the rest none
  ASSERT_EQ(s.histogram.size(), 11U);
  EXPECT_NEAR(s.histogram.front().lo_us, 10.0, 1e-9);
  EXPECT_EQ(s.histogram.front().count, 3U);
  EXPECT_EQ(s.histogram.back().count, 1U);
  EXPECT_EQ(total(s), 4U);
}

TEST(Latency, GivenNonFiniteZeroAndEmpty_WhenSummarised_ThenIgnoredFlooredOrZero) {
  // GIVEN NaN and Inf among the samples  THEN they are not counted
  const LatencySummary s = summarise_latency({std::nan(""), 5.0, INFINITY, 0.0});
  EXPECT_EQ(s.count, 2U);
  EXPECT_DOUBLE_EQ(s.min_us, 0.0);
  // ... and a zero sample (clock granularity) still lands in the lowest bin
  EXPECT_EQ(total(s), 2U);
  // GIVEN nothing  THEN count 0 and no histogram
  const LatencySummary e = summarise_latency({});
  EXPECT_EQ(e.count, 0U);
  EXPECT_TRUE(e.histogram.empty());
}

}  // namespace
}  // namespace heli::metrics
