#include "daemon/process/heartbeats.hpp"

#include <gtest/gtest.h>

#include <thread>

#include "tests/unit/support/allocation_counter.hpp"
#include "tests/unit/support/clock.hpp"

namespace lineloc::daemon {
namespace {

using ::lineloc::testing::kSecond;

TEST(Heartbeats, AThreadIsStaleOnlyPastItsMaxAge) {
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", 2 * kSecond, 0);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  EXPECT_TRUE(heartbeats.stale(2 * kSecond).empty()) << "registration counts as a beat";
  auto stale = heartbeats.stale(2 * kSecond + 1);
  ASSERT_EQ(stale.size(), 1u);
  EXPECT_EQ(stale[0].name, "camera");
  EXPECT_DOUBLE_EQ(stale[0].max_age_s, 2.0);
  camera->beat(3 * kSecond);
  EXPECT_TRUE(heartbeats.stale(4 * kSecond).empty());
}

TEST(Heartbeats, ReportsEveryStaleThreadInRegistrationOrder) {
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", kSecond, 0);
  auto odometry = heartbeats.add("odometry", kSecond / 2, 0);
  auto localization = heartbeats.add("localization", 10 * kSecond, 0);
  ASSERT_TRUE(camera.ok() && odometry.ok() && localization.ok());
  localization->beat(kSecond);
  const auto stale = heartbeats.stale(3 * kSecond);
  ASSERT_EQ(stale.size(), 2u);
  EXPECT_EQ(stale[0].name, "camera");
  EXPECT_EQ(stale[1].name, "odometry");
  EXPECT_EQ(describe_stale(stale), "camera 3.0 s (max 1.0 s), odometry 3.0 s (max 0.5 s)");
  EXPECT_EQ(describe_stale({}), "");
}

TEST(Heartbeats, ARetiredThreadNoLongerCountsAndItsNameIsFree) {
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", kSecond, 0);
  ASSERT_TRUE(camera.ok());
  EXPECT_EQ(heartbeats.active(), 1u);
  camera->retire();
  EXPECT_EQ(heartbeats.active(), 0u);
  EXPECT_TRUE(heartbeats.stale(100 * kSecond).empty());
  auto again = heartbeats.add("camera", kSecond, 100 * kSecond);
  ASSERT_TRUE(again.ok()) << again.error().message;
  EXPECT_EQ(heartbeats.active(), 1u);
}

TEST(Heartbeats, RejectsBadRegistrations) {
  Heartbeats heartbeats;
  ASSERT_TRUE(heartbeats.add("camera", kSecond, 0).ok());
  auto duplicate = heartbeats.add("camera", kSecond, 0);
  ASSERT_FALSE(duplicate.ok());
  EXPECT_EQ(duplicate.error().message, "heartbeat camera: a thread of that name is already registered");
  auto no_name = heartbeats.add("", kSecond, 0);
  ASSERT_FALSE(no_name.ok());
  EXPECT_EQ(no_name.error().message, "heartbeat: a thread needs a name");
  auto no_age = heartbeats.add("odometry", 0, 0);
  ASSERT_FALSE(no_age.ok());
  EXPECT_EQ(no_age.error().message, "heartbeat odometry: max age must be > 0 ns, got 0");
}

TEST(Heartbeats, BeatDoesNotAllocate) {
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", kSecond, 0);
  ASSERT_TRUE(camera.ok());
  Heartbeat beat = *camera;
  ::lineloc::testing::AllocationScope scope;
  for (int64_t t = 0; t < 1000; ++t) beat.beat(t);
  scope.stop();
  EXPECT_EQ(scope.count(), 0u);
}

// Worker threads beat while the main thread reads (run under TSan in CI).
TEST(Heartbeats, ThreadsBeatWhileTheSupervisorReads) {
  Heartbeats heartbeats;
  constexpr int64_t kLast = 20000;
  std::vector<std::thread> workers;
  for (const char* name : {"camera", "pantilt", "odometry"}) {
    auto beat = heartbeats.add(name, kSecond, 0);
    ASSERT_TRUE(beat.ok());
    workers.emplace_back([h = *beat]() mutable {
      for (int64_t t = 1; t <= kLast; ++t) h.beat(t * 1000);
    });
  }
  for (int i = 0; i < 200; ++i) (void)heartbeats.stale(kLast * 1000);  // concurrent reads, for TSan
  for (std::thread& w : workers) w.join();
  EXPECT_TRUE(heartbeats.stale(kLast * 1000 + kSecond).empty());
  EXPECT_EQ(heartbeats.stale(kLast * 1000 + kSecond + 1).size(), 3u);
}

}  // namespace
}  // namespace lineloc::daemon
