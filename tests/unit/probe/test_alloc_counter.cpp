// unit.probe.alloc_counter: every replaced form of operator new is counted, and what it returns
// goes back through the matching delete (under AddressSanitizer a form left to the runtime shows
// up as alloc-dealloc-mismatch, the defect this file guards against).
#include <gtest/gtest.h>

#include <cstdint>
#include <memory>
#include <new>
#include <thread>

#include "heli/probe/alloc_counter.hpp"

namespace {

using heli::probe::process_allocation_count;
using heli::probe::thread_allocation_count;

/// A type whose alignment exceeds the default new alignment, so `new` takes the align_val_t form.
struct alignas(64) CacheLine {
  std::uint8_t bytes[64];
};

/// Hands a pointer to the optimiser as escaping, so a new/delete pair cannot be elided
/// ([expr.new] allows that for pairs the compiler can see).
template <typename T>
T* escape(T* p) {
  asm volatile("" : : "g"(p) : "memory");
  return p;
}

/// One plain new / delete pair that really reaches the allocator.
void allocate_once() {
  delete escape(new int(7));
}

TEST(AllocCounter, GivenPlainNew_WhenCalled_ThenProcessAndThreadCountsRiseByOne) {
  // GIVEN the counts before
  const auto process_before = process_allocation_count();
  const auto thread_before = thread_allocation_count();
  // WHEN one object is allocated with plain new and freed
  allocate_once();
  const auto process_delta = process_allocation_count() - process_before;
  const auto thread_delta = thread_allocation_count() - thread_before;
  // THEN both counters rose by exactly one
  EXPECT_EQ(process_delta, 1);
  EXPECT_EQ(thread_delta, 1);
}

TEST(AllocCounter, GivenNothrowNew_WhenCalled_ThenCountedAndReturnsUsableMemory) {
  // GIVEN the count before
  const auto before = thread_allocation_count();
  // WHEN a scalar and an array are allocated with new (std::nothrow) and deleted
  int* scalar = escape(new (std::nothrow) int(3));
  int* array = escape(new (std::nothrow) int[16]);
  const auto delta = thread_allocation_count() - before;
  ASSERT_NE(scalar, nullptr);
  ASSERT_NE(array, nullptr);
  array[15] = *scalar;
  EXPECT_EQ(array[15], 3);
  delete scalar;
  delete[] array;
  // THEN both went through the counting allocator
  EXPECT_EQ(delta, 2);
}

TEST(AllocCounter, GivenOverAlignedType_WhenNewed_ThenCountedAndAligned) {
  // GIVEN the count before
  const auto before = thread_allocation_count();
  // WHEN an over-aligned object and array are allocated (align_val_t forms) and freed
  auto* one = escape(new CacheLine{});
  auto* many = escape(new CacheLine[3]);
  auto* nothrow_one = escape(new (std::nothrow) CacheLine{});
  const auto delta = thread_allocation_count() - before;
  // THEN each address honours the type's alignment and each call was counted
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(one) % alignof(CacheLine), 0u);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(many) % alignof(CacheLine), 0u);
  ASSERT_NE(nothrow_one, nullptr);
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(nothrow_one) % alignof(CacheLine), 0u);
  delete one;
  delete[] many;
  delete nothrow_one;
  EXPECT_EQ(delta, 3);
}

TEST(AllocCounter, GivenAnotherThreadAllocates_WhenCountsRead_ThenOnlyProcessCountSeesIt) {
  // GIVEN this thread's count before
  const auto thread_before = thread_allocation_count();
  const auto process_before = process_allocation_count();
  // WHEN a second thread allocates ten times (std::thread itself allocates its state here too)
  std::thread worker([] {
    for (int i = 0; i < 10; ++i) allocate_once();
  });
  worker.join();
  // THEN the process count includes the worker's ten; this thread's count moved only by what
  // starting the thread allocated on it (its shared state), never by the worker's ten
  const auto process_delta = process_allocation_count() - process_before;
  const auto thread_delta = thread_allocation_count() - thread_before;
  EXPECT_GE(process_delta, 10);
  EXPECT_LT(thread_delta, 10);
}

}  // namespace
