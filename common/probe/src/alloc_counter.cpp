// Kept in its own translation unit: inlined into a test body, GCC 12 at -O3 pairs the free()
// below with the replaced operator new and reports a false -Wmismatched-new-delete.
//
// Every replaceable form of operator new and delete is replaced, not just the plain ones: a
// form left out keeps the runtime's own version, and then memory from the runtime's
// operator new (nothrow) reaches our free(). AddressSanitizer reports that pairing as
// alloc-dealloc-mismatch; Fast DDS 2.9 allocates its payload nodes with new (std::nothrow).
#include "heli/probe/alloc_counter.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {

std::atomic<std::int64_t> g_process_allocations{0};
thread_local std::int64_t t_thread_allocations = 0;

/// malloc() that counts the call; nullptr when the heap is exhausted.
void* counted_malloc_or_null(std::size_t size) noexcept {
  g_process_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_thread_allocations;
  return std::malloc(size == 0 ? 1 : size);
}

/// posix_memalign() that counts the call; nullptr when the heap is exhausted. free() releases it.
void* counted_aligned_or_null(std::size_t size, std::align_val_t alignment) noexcept {
  g_process_allocations.fetch_add(1, std::memory_order_relaxed);
  ++t_thread_allocations;
  auto align = static_cast<std::size_t>(alignment);
  if (align < sizeof(void*)) align = sizeof(void*);
  void* p = nullptr;
  if (posix_memalign(&p, align, size == 0 ? 1 : size) != 0) return nullptr;
  return p;
}

void* counted_malloc(std::size_t size) {
  if (void* p = counted_malloc_or_null(size)) return p;
  throw std::bad_alloc();
}

void* counted_aligned(std::size_t size, std::align_val_t alignment) {
  if (void* p = counted_aligned_or_null(size, alignment)) return p;
  throw std::bad_alloc();
}

}  // namespace

std::int64_t heli::probe::process_allocation_count() noexcept {
  return g_process_allocations.load(std::memory_order_relaxed);
}

std::int64_t heli::probe::thread_allocation_count() noexcept {
  return t_thread_allocations;
}

// --- plain ---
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

// --- nothrow ---
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc_or_null(size);
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return counted_malloc_or_null(size);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
  std::free(p);
}

// --- over-aligned (alignof > __STDCPP_DEFAULT_NEW_ALIGNMENT__) ---
void* operator new(std::size_t size, std::align_val_t alignment) {
  return counted_aligned(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return counted_aligned(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted_aligned_or_null(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  return counted_aligned_or_null(size, alignment);
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t, const std::nothrow_t&) noexcept {
  std::free(p);
}
