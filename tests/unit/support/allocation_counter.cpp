#include "tests/unit/support/allocation_counter.hpp"

#include <cstdlib>
#include <new>

namespace {
thread_local bool t_counting = false;
thread_local uint64_t t_allocations = 0;

// noinline: inlined into a caller, GCC pairs malloc with the caller's delete and warns of a mismatch.
[[gnu::noinline]] void* counted_alloc(std::size_t size) {
  if (t_counting) ++t_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
}  // namespace

[[gnu::noinline]] void* operator new(std::size_t size) { return counted_alloc(size); }
[[gnu::noinline]] void* operator new[](std::size_t size) { return counted_alloc(size); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
// The nothrow forms too (std::get_temporary_buffer, behind std::stable_sort, uses them): left to the runtime,
// its nothrow new would be paired with the free() above, which ASan reports as a mismatch.
[[gnu::noinline]] void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  if (t_counting) ++t_allocations;
  return std::malloc(size == 0 ? 1 : size);
}
[[gnu::noinline]] void* operator new[](std::size_t size, const std::nothrow_t& tag) noexcept {
  return operator new(size, tag);
}
[[gnu::noinline]] void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

namespace lineloc::testing {

AllocationScope::AllocationScope() : start_(t_allocations) { t_counting = true; }
AllocationScope::~AllocationScope() { stop(); }
void AllocationScope::stop() {
  if (!active_) return;
  stopped_at_ = t_allocations;
  active_ = false;
  t_counting = false;
}
uint64_t AllocationScope::count() const { return (active_ ? t_allocations : stopped_at_) - start_; }

}  // namespace lineloc::testing
