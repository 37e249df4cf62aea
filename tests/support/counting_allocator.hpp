#pragma once
// A test binary that links heli_test_counting_allocator replaces the global operator new and
// delete with counting versions, so a test can prove a loop allocates nothing.

namespace heli::test_support {

/// Number of operator new / new[] calls in this process so far.
long allocation_count() noexcept;

}  // namespace heli::test_support
