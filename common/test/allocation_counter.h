#pragma once
// Counts heap allocations through the global operator new, for the tests that check that a
// stepping loop allocates nothing (CONVENTIONS: "the stepping loop allocates nothing; a test can
// count that"). It *replaces* operator new/delete for the whole test binary, so include it in
// exactly one source file of a test executable.

#include <atomic>
#include <cstdlib>
#include <new>

namespace awdsim::test {
inline std::atomic<long> g_allocations{0};
/// Allocations through operator new since the program started.
inline long AllocationCount() { return g_allocations.load(std::memory_order_relaxed); }
}  // namespace awdsim::test

void* operator new(std::size_t size) {
  awdsim::test::g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* ptr = std::malloc(size == 0 ? 1 : size)) return ptr;
  throw std::bad_alloc();
}
// out of line: inlined into a caller, GCC pairs the caller's `new` with this `free` and warns
// (-Wmismatched-new-delete), though the pair is consistent
[[gnu::noinline]] void operator delete(void* ptr) noexcept { std::free(ptr); }
[[gnu::noinline]] void operator delete(void* ptr, std::size_t /*size*/) noexcept { std::free(ptr); }
