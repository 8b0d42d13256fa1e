#pragma once
// The global operator new and delete of one test program, replaced by malloc / free with a count
// of the allocations, for the "hot paths allocate nothing" tests and the benchmarks' `allocs`
// (DESIGN.md). Include it in exactly one source of a program (they are definitions); read the
// count with acyclic::test::heapAllocations(). It only counts: behaviour is unchanged for the
// program's other tests.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace acyclic::test {
inline std::atomic<long long> gHeapAllocations{0};
/// Calls of operator new (plain or nothrow; arrays go through them) since the program started.
inline long long heapAllocations() { return gHeapAllocations.load(std::memory_order_relaxed); }
}  // namespace acyclic::test

// gcc 12 reports the free() of a replacement operator delete as a mismatch with operator new
// (-Wmismatched-new-delete), which cannot tell that this operator new is malloc: a false positive.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t n) {
  acyclic::test::gHeapAllocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
// The nothrow form too (std::stable_sort's temporary buffer uses it): every new of the program
// must come from malloc, since the deletes below free (AddressSanitizer reports a mismatch).
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  acyclic::test::gHeapAllocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
