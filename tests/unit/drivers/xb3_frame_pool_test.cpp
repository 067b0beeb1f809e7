#include <gtest/gtest.h>

#include "drivers/xb3/frame_gap_detector.hpp"
#include "drivers/xb3/frame_pool.hpp"

namespace lineloc::drivers {
namespace {

TEST(Xb3FramePool, LeasesReturnTheirBufferWhenDestroyedOrMoved) {
  FramePool pool;
  pool.allocate(2, 16);
  const int a = pool.acquire(), b = pool.acquire();
  EXPECT_NE(a, b);
  EXPECT_EQ(pool.acquire(), -1);  // exhausted
  {
    FrameLease first(&pool, a, RawFrame{});
    FrameLease moved = std::move(first);
    EXPECT_FALSE(first);  // NOLINT(bugprone-use-after-move): the moved-from lease is empty by contract
    EXPECT_TRUE(moved);
    EXPECT_EQ(pool.in_use(), 2);
  }
  EXPECT_EQ(pool.in_use(), 1);
  EXPECT_EQ(pool.acquire(), a);
  pool.release(a);
  pool.release(b);
  EXPECT_EQ(pool.in_use(), 0);
}

TEST(Xb3FrameGapDetector, CountsWholeMissingPeriods) {
  FrameGapDetector gaps(100);
  EXPECT_EQ(gaps.on_frame(1000), 0u);
  EXPECT_EQ(gaps.on_frame(1100), 0u);
  EXPECT_EQ(gaps.on_frame(1240), 0u);  // 1.4 periods: jitter
  EXPECT_EQ(gaps.on_frame(1400), 1u);  // 1.6 periods: one frame lost
  EXPECT_EQ(gaps.on_frame(1700), 2u);
  EXPECT_EQ(gaps.on_frame(500), 0u);  // clock went back (reconnect): no loss invented
  EXPECT_EQ(gaps.on_frame(600), 0u);
  FrameGapDetector off(0);
  EXPECT_EQ(off.on_frame(1), 0u);
  EXPECT_EQ(off.on_frame(1'000'000), 0u);
}

}  // namespace
}  // namespace lineloc::drivers
