#include "daemon/pipeline/channel.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <thread>

#include "daemon/pipeline/seqlock.hpp"

namespace lineloc::daemon {
namespace {

TEST(Channel, RefusesWhenFullAndCountsIt) {
  Channel<int, 4> c("test");
  ASSERT_TRUE(c.valid());
  for (int i = 0; i < 4; ++i) EXPECT_TRUE(c.push(i));
  EXPECT_FALSE(c.push(99));
  EXPECT_EQ(c.status().full, 1u);
  EXPECT_EQ(c.status().high_water, 4u);
  EXPECT_EQ(c.status().capacity, 4u);
  int v = -1;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(c.pop(v));
    EXPECT_EQ(v, i);
  }
  EXPECT_FALSE(c.pop(v));
}

TEST(Channel, MovesMoveOnlyValuesAndReleasesThem) {
  Channel<std::unique_ptr<int>, 2> c("moves");
  auto p = std::make_unique<int>(7);
  EXPECT_TRUE(c.push(std::move(p)));
  std::unique_ptr<int> out;
  ASSERT_TRUE(c.pop(out));
  ASSERT_TRUE(out);
  EXPECT_EQ(*out, 7);
}

TEST(Channel, WakesTheConsumerAndKeepsOrderAcrossThreads) {
  Channel<uint64_t, 64> c("threads");
  constexpr uint64_t kCount = 20000;
  std::thread producer([&] {
    for (uint64_t i = 0; i < kCount; ++i) {
      while (!c.push(i)) std::this_thread::yield();
    }
  });
  uint64_t expected = 0;
  while (expected < kCount) {
    c.wait(1000);
    uint64_t v = 0;
    while (c.pop(v)) {
      ASSERT_EQ(v, expected);
      ++expected;
    }
  }
  producer.join();
  EXPECT_LE(c.status().high_water, 64u);
}

struct Wide {
  uint64_t a = 0, b = 0, c = 0, d = 0, e = 0;
};

TEST(SeqLock, ReadersNeverSeeATornValue) {
  SeqLock<Wide> lock;
  Wide w;
  EXPECT_FALSE(lock.load(w));
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (uint64_t i = 1; i <= 50000; ++i) lock.store(Wide{i, i, i, i, i});
    done = true;
  });
  uint64_t reads = 0;
  while (!done || reads == 0) {
    if (lock.load(w)) {
      ++reads;
      ASSERT_EQ(w.a, w.b);
      ASSERT_EQ(w.a, w.c);
      ASSERT_EQ(w.a, w.d);
      ASSERT_EQ(w.a, w.e);
    }
  }
  writer.join();
  ASSERT_TRUE(lock.load(w));
  EXPECT_EQ(w.e, 50000u);
}

}  // namespace
}  // namespace lineloc::daemon
