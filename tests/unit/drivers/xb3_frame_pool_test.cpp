#include <gtest/gtest.h>

#include <deque>
#include <mutex>
#include <thread>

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

TEST(Xb3FramePool, LeasesReleasedOnAnotherThreadAreReusedWithoutLoss) {
  // The daemon's shape: the camera thread fills buffers, a consumer thread holds and drops the leases.
  FramePool pool;
  pool.allocate(4, 64);
  std::mutex m;
  std::deque<FrameLease> queue;
  constexpr int kFrames = 2000;
  std::thread consumer([&] {
    for (int got = 0; got < kFrames;) {
      FrameLease lease;
      {
        std::lock_guard lock(m);
        if (!queue.empty()) {
          lease = std::move(queue.front());
          queue.pop_front();
        }
      }
      if (!lease) {
        std::this_thread::yield();
        continue;
      }
      EXPECT_EQ(lease.frame().bytes[0], static_cast<uint8_t>(lease.frame().sequence));  // not overwritten
      ++got;
    }
  });
  for (int sent = 0; sent < kFrames;) {
    const int index = pool.acquire();
    if (index < 0) {
      std::this_thread::yield();
      continue;
    }
    pool.buffer(index)[0] = static_cast<uint8_t>(sent);
    const auto bytes = pool.buffer(index);
    std::lock_guard lock(m);
    queue.emplace_back(&pool, index,
                       RawFrame{static_cast<uint64_t>(sent), 0, {}, {bytes.data(), bytes.size()}});
    ++sent;
  }
  consumer.join();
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
