// unit.runtime.loop_stats: loop period statistics (nearest-rank percentiles over a ring of the
// newest periods). No timing: the periods are given, not measured.
#include <gtest/gtest.h>

#include <stdexcept>

#include "heli/runtime/loop_stats.hpp"

namespace heli::runtime {
namespace {

TEST(LoopStats, GivenPeriods1To100us_WhenSummarised_ThenNearestRankPercentilesAndMax) {
  // GIVEN periods of 1, 2, ..., 100 us
  LoopStats s(128, 95'000);
  for (int i = 1; i <= 100; ++i) s.add_period_ns(i * 1000);
  // WHEN summarised
  const PeriodSummary r = s.summary();
  // THEN p50 = 50 us, p99 = 99 us, max = 100 us, 100 periods, 5 above the 95 us threshold
  EXPECT_DOUBLE_EQ(r.p50_us, 50.0);
  EXPECT_DOUBLE_EQ(r.p99_us, 99.0);
  EXPECT_DOUBLE_EQ(r.max_us, 100.0);
  EXPECT_EQ(r.count, 100U);
  EXPECT_EQ(r.overruns, 5U);
}

TEST(LoopStats, GivenFullRing_WhenMorePeriodsArrive_ThenOnlyTheNewestWindowCounts) {
  // GIVEN a window of 4 periods
  LoopStats s(4);
  // WHEN 10, 20, ..., 100 us arrive
  for (int i = 1; i <= 10; ++i) s.add_period_ns(i * 10'000);
  // THEN the summary covers 70..100 us only (median rank 2 of 4 -> 80 us)
  const PeriodSummary r = s.summary();
  EXPECT_DOUBLE_EQ(r.max_us, 100.0);
  EXPECT_DOUBLE_EQ(r.p50_us, 80.0);
  EXPECT_EQ(r.count, 10U);
}

TEST(LoopStats, GivenTicks_WhenStampsGoBackwards_ThenNoNegativePeriod) {
  // GIVEN ticks at 0, 1000, 500 (backwards), 3000 ns
  LoopStats s(8);
  s.tick(0);
  s.tick(1000);
  s.tick(500);
  s.tick(3000);
  // WHEN summarised THEN the periods are 1000 and 2000 ns only
  const PeriodSummary r = s.summary();
  EXPECT_EQ(r.count, 2U);
  EXPECT_DOUBLE_EQ(r.max_us, 2.0);
  EXPECT_DOUBLE_EQ(r.p50_us, 1.0);
}

TEST(LoopStats, GivenZeroCapacity_WhenConstructed_ThenThrows) {
  // GIVEN / WHEN / THEN a window of 0 periods is refused
  EXPECT_THROW(LoopStats(0), std::invalid_argument);
  EXPECT_THROW(LoopStats(4, -1), std::invalid_argument);
}

}  // namespace
}  // namespace heli::runtime
