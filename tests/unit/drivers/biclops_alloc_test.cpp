// The Biclops steady-state request loop (moves and readbacks after homing) does not allocate, counted by the
// test binary's one counting operator new (tests/unit/support/allocation_counter.hpp), on this thread only:
// the simulator's thread may allocate as it likes.
#include <gtest/gtest.h>

#include "tests/unit/drivers/biclops_sim_rig.hpp"
#include "tests/unit/support/allocation_counter.hpp"

namespace lineloc::drivers::biclops {
namespace {

using lineloc::testing::AllocationScope;

TEST(BiclopsAllocation, TheCounterSeesAnAllocation) {
  AllocationScope scope;
  // A direct call: a new-expression may legally be optimized away.
  void* p = ::operator new(16);
  const uint64_t n = scope.count();
  ::operator delete(p);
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
