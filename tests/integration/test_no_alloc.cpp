// The loop allocates nothing after configure(): a counting global operator new proves it.
#include <gtest/gtest.h>

#include "heli/probe/alloc_counter.hpp"
#include "run_helpers.hpp"

namespace heli {
namespace {

TEST(NoAllocation, GivenConfiguredLoop_WhenEveryStepRuns_ThenZeroHeapAllocations) {
  // GIVEN the disturbance scenario (torque steps) configured: all allocation happens here
  sim::ClosedLoop loop;
  loop.configure(config::load_run_inputs(testing_support::scenario_path("disturbance")));
  // WHEN every step of the run executes
  const std::int64_t before = probe::process_allocation_count();
  std::uint64_t steps = 0;
  while (loop.step()) ++steps;
  const std::int64_t after = probe::process_allocation_count();
  // THEN the whole run made no heap allocation
  EXPECT_EQ(steps, loop.total_steps());
  EXPECT_EQ(after - before, 0);
  // and the counter works at all (so a zero above is meaningful)
  const std::int64_t before_probe = probe::process_allocation_count();
  auto* p = new int(3);
  EXPECT_EQ(probe::process_allocation_count(), before_probe + 1);
  delete p;
}

}  // namespace
}  // namespace heli
