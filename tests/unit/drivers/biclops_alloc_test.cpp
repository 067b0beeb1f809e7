// The Biclops steady-state request loop (moves and readbacks after homing) does not allocate. A counting
// global operator new, inert unless the current thread turned counting on: the unit tests are one binary,
// and the simulator's thread may allocate as it likes.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/unit/drivers/biclops_sim_rig.hpp"

namespace {
thread_local bool t_counting = false;
std::atomic<uint64_t> g_allocations{0};
}  // namespace

// noinline: inlined into a caller, GCC pairs malloc with the caller's delete and warns of a mismatch.
[[gnu::noinline]] void* operator new(std::size_t n) {
  if (t_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
[[gnu::noinline]] void* operator new[](std::size_t n) { return operator new(n); }
[[gnu::noinline]] void operator delete(void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete(void* p, std::size_t) noexcept { std::free(p); }
[[gnu::noinline]] void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace lineloc::drivers::biclops {
namespace {

// Counts allocations made on this thread while alive.
class AllocationScope {
 public:
  AllocationScope() : start_(g_allocations.load()) { t_counting = true; }
  ~AllocationScope() { t_counting = false; }
  uint64_t count() const { return g_allocations.load() - start_; }

 private:
  uint64_t start_;
};

TEST(BiclopsAllocation, TheCounterSeesAnAllocation) {
  AllocationScope scope;
  // A direct call: a new-expression may legally be optimized away.
  void* p = ::operator new(16);
  const uint64_t n = scope.count();
  ::operator delete(p);
  t_counting = false;
  EXPECT_EQ(n, 1u);
}

TEST(BiclopsAllocation, MovesAndReadbacksAfterHomingDoNotAllocate) {
  BiclopsSimRig rig(21);
  ASSERT_TRUE(rig.started);
  std::string why;
  ASSERT_TRUE(rig.start_driver(&why)) << why;
  ASSERT_TRUE(rig.driver.home());
  ASSERT_TRUE(rig.driver.move_to({30, 10}));  // warm-up outside the scope
  uint64_t allocations = 0;
  int ok = 0;
  {
    AllocationScope scope;
    for (int i = 0; i < 4; ++i) {
      ok += rig.driver.move_to({i % 2 ? 30.0 : -30.0, 10}).ok();
      ok += rig.driver.position().ok();
    }
    allocations = scope.count();
  }
  EXPECT_EQ(ok, 8);
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(rig.driver.counters().snapshot().frames, 40u);
}

}  // namespace
}  // namespace lineloc::drivers::biclops
