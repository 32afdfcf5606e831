#pragma once
// Replaces the global operator new and delete of a test binary with counting ones (for tests that a
// hot loop does not allocate). They only count, then call malloc/free, so other tests of the binary are
// unaffected. Include this in exactly ONE translation unit per test binary: the replacements are
// ordinary (non-inline) definitions, as the standard requires.
//
// Every form is replaced (plain, array, nothrow, aligned), so whichever form allocates, its memory is
// freed by the matching replacement: with only some replaced, a nothrow buffer (std::stable_sort's) came
// from the sanitizer's own new and went to this free, which AddressSanitizer reports as a mismatch.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace test_support {

inline std::atomic<long> g_allocation_count{0};

/// Allocations made by this binary so far (any thread, any form of new).
inline long allocationCount() { return g_allocation_count.load(std::memory_order_relaxed); }

inline void* countedAllocation(std::size_t size, std::size_t align) noexcept {
  g_allocation_count.fetch_add(1, std::memory_order_relaxed);
  if (size == 0) size = 1;
  if (align <= alignof(std::max_align_t)) return std::malloc(size);
  return std::aligned_alloc(align, (size + align - 1) / align * align);
}

inline void* countedOrThrow(std::size_t size, std::size_t align) {
  if (void* p = countedAllocation(size, align)) return p;
  throw std::bad_alloc();
}

}  // namespace test_support

void* operator new(std::size_t size) { return test_support::countedOrThrow(size, 0); }
void* operator new[](std::size_t size) { return test_support::countedOrThrow(size, 0); }
void* operator new(std::size_t size, const std::nothrow_t&) noexcept { return test_support::countedAllocation(size, 0); }
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  return test_support::countedAllocation(size, 0);
}
void* operator new(std::size_t size, std::align_val_t align) {
  return test_support::countedOrThrow(size, static_cast<std::size_t>(align));
}
void* operator new[](std::size_t size, std::align_val_t align) {
  return test_support::countedOrThrow(size, static_cast<std::size_t>(align));
}
// GCC pairs operator new with operator delete and flags the free() inside these deletes once they are
// inlined; here free() is right: it matches the malloc() of the replaced news above.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete(void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { std::free(p); }
void operator delete(void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
