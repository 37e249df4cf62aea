// The loop allocates nothing after configure(): a counting global operator new proves it.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "run_helpers.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace heli {
namespace {

TEST(NoAllocation, GivenConfiguredLoop_WhenEveryStepRuns_ThenZeroHeapAllocations) {
  // GIVEN the disturbance scenario (torque steps) configured: all allocation happens here
  sim::ClosedLoop loop;
  loop.configure(config::load_run_inputs(testing_support::scenario_path("disturbance")));
  // WHEN every step of the run executes
  const long before = g_allocations.load();
  std::uint64_t steps = 0;
  while (loop.step()) ++steps;
  const long after = g_allocations.load();
  // THEN the whole run made no heap allocation
  EXPECT_EQ(steps, loop.total_steps());
  EXPECT_EQ(after - before, 0);
  // and the counter works at all (so a zero above is meaningful)
  const long probe = g_allocations.load();
  auto* p = new int(3);
  EXPECT_EQ(g_allocations.load(), probe + 1);
  delete p;
}

}  // namespace
}  // namespace heli
