// Kept in its own translation unit: inlined into a test body, GCC 12 at -O3 pairs the free()
// below with the replaced operator new and reports a false -Wmismatched-new-delete.
#include "heli/probe/alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::int64_t> g_process_allocations{0};
thread_local std::int64_t t_thread_allocations = 0;

void* counted_malloc(std::size_t size) {
  g_process_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_thread_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

std::int64_t heli::probe::process_allocation_count() noexcept {
  return g_process_allocations.load(std::memory_order_relaxed);
}

std::int64_t heli::probe::thread_allocation_count() noexcept {
  return t_thread_allocations;
}

void* operator new(std::size_t size) {
  return counted_malloc(size);
}
void* operator new[](std::size_t size) {
  return counted_malloc(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}
