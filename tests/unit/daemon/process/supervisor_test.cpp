#include "daemon/process/supervisor.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tests/unit/daemon/process/notify_socket.hpp"
#include "tests/unit/support/clock.hpp"

namespace lineloc::daemon {
namespace {

using ::lineloc::testing::kSecond;
using SupervisorMessages = std::vector<std::string>;

TEST(Supervisor, SendsTheKeepAliveAtHalfTheIntervalWhileEveryThreadBeats) {
  testing::NotifySocket socket;
  ASSERT_TRUE(socket.ok());
  Notifier notifier;
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", kSecond, 0);
  ASSERT_TRUE(camera.ok());
  Supervisor supervisor(notifier, heartbeats, 2 * kSecond);
  EXPECT_EQ(supervisor.tick_period_ns(), kSecond);

  SupervisorTick first = supervisor.tick(0);
  EXPECT_TRUE(first.watchdog_sent);
  EXPECT_TRUE(first.notify.ok()) << first.notify.error().message;
  EXPECT_EQ(socket.take(), SupervisorMessages{"WATCHDOG=1"});

  camera->beat(kSecond / 2);
  EXPECT_FALSE(supervisor.tick(kSecond / 2).watchdog_sent) << "not due before half the interval";
  EXPECT_TRUE(socket.take().empty());

  camera->beat(kSecond);
  EXPECT_TRUE(supervisor.tick(kSecond).watchdog_sent);
  EXPECT_EQ(socket.take(), SupervisorMessages{"WATCHDOG=1"});
}

TEST(Supervisor, WithholdsTheKeepAliveWhileAThreadIsStale) {
  testing::NotifySocket socket;
  ASSERT_TRUE(socket.ok());
  Notifier notifier;
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", kSecond, 0);
  auto odometry = heartbeats.add("odometry", kSecond, 0);
  ASSERT_TRUE(camera.ok() && odometry.ok());
  Supervisor supervisor(notifier, heartbeats, 2 * kSecond);
  ASSERT_TRUE(supervisor.tick(0).watchdog_sent);
  socket.take();

  // The camera thread hangs; odometry keeps beating.
  odometry->beat(2 * kSecond);
  SupervisorTick hung = supervisor.tick(2 * kSecond);
  EXPECT_FALSE(hung.watchdog_sent);
  EXPECT_TRUE(hung.stale_changed);
  ASSERT_EQ(hung.stale.size(), 1u);
  EXPECT_EQ(hung.stale[0].name, "camera");
  EXPECT_TRUE(socket.take().empty()) << "no WATCHDOG=1 while the camera thread is stale";

  odometry->beat(3 * kSecond);
  SupervisorTick still = supervisor.tick(3 * kSecond);
  EXPECT_FALSE(still.watchdog_sent);
  EXPECT_FALSE(still.stale_changed) << "the same thread is still stale: nothing new to log";
  EXPECT_TRUE(socket.take().empty());

  // It recovers: the keep-alive is due at once.
  camera->beat(3 * kSecond + 1);
  SupervisorTick recovered = supervisor.tick(3 * kSecond + 1);
  EXPECT_TRUE(recovered.watchdog_sent);
  EXPECT_TRUE(recovered.stale_changed);
  EXPECT_TRUE(recovered.stale.empty());
  EXPECT_EQ(socket.take(), SupervisorMessages{"WATCHDOG=1"});
}

TEST(Supervisor, ARetiredThreadDoesNotHoldTheWatchdogBack) {
  testing::NotifySocket socket;
  ASSERT_TRUE(socket.ok());
  Notifier notifier;
  Heartbeats heartbeats;
  auto camera = heartbeats.add("camera", kSecond, 0);
  ASSERT_TRUE(camera.ok());
  camera->retire();
  Supervisor supervisor(notifier, heartbeats, 2 * kSecond);
  EXPECT_TRUE(supervisor.tick(10 * kSecond).watchdog_sent);
  EXPECT_EQ(socket.take(), SupervisorMessages{"WATCHDOG=1"});
}

TEST(Supervisor, WithoutAWatchdogItOnlyReportsStaleThreads) {
  testing::NotifySocket socket;
  ASSERT_TRUE(socket.ok());
  Notifier notifier;
  Heartbeats heartbeats;
  ASSERT_TRUE(heartbeats.add("camera", kSecond, 0).ok());
  Supervisor supervisor(notifier, heartbeats, std::nullopt);
  EXPECT_FALSE(supervisor.tick_period_ns().has_value());
  EXPECT_FALSE(supervisor.tick(0).watchdog_sent);
  SupervisorTick stale = supervisor.tick(5 * kSecond);
  EXPECT_FALSE(stale.watchdog_sent);
  ASSERT_EQ(stale.stale.size(), 1u);
  EXPECT_TRUE(stale.stale_changed);
  EXPECT_TRUE(socket.take().empty());
}

}  // namespace
}  // namespace lineloc::daemon
