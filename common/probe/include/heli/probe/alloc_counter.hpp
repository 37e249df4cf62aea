#pragma once
// Heap allocation counters of a program that links heli_alloc_counter (it replaces every form of
// the global operator new / new[] and delete: plain, nothrow, over-aligned): one for the whole
// process and one per thread, so a service can tell allocations on its own loop thread from those
// of the middleware's threads. Counts operator new only; direct malloc() calls (some C
// libraries) are not seen.
#include <cstdint>

namespace heli::probe {

/// operator new / new[] calls (any form) in this process so far [-].
std::int64_t process_allocation_count() noexcept;
/// operator new / new[] calls (any form) made by the calling thread so far [-].
std::int64_t thread_allocation_count() noexcept;

}  // namespace heli::probe
