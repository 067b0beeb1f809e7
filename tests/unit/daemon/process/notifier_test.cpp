#include "daemon/process/notifier.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <string>
#include <vector>

#include "tests/unit/daemon/process/notify_socket.hpp"

namespace lineloc::daemon {
namespace {

using Messages = std::vector<std::string>;

TEST(Notifier, IsANoOpWithoutNotifySocket) {
  ::unsetenv("NOTIFY_SOCKET");
  Notifier notifier;
  EXPECT_FALSE(notifier.enabled());
  EXPECT_TRUE(notifier.ready().ok());
  EXPECT_TRUE(notifier.status("anything").ok());
  EXPECT_TRUE(notifier.watchdog().ok());
  EXPECT_TRUE(notifier.stopping().ok());
}

TEST(Notifier, SendsEachAssignmentToTheServiceManager) {
  ::lineloc::testing::NotifySocket socket;
  ASSERT_TRUE(socket.ok());
  Notifier notifier;
  EXPECT_TRUE(notifier.enabled());
  ASSERT_TRUE(notifier.ready().ok());
  EXPECT_EQ(socket.take(), Messages{"READY=1"});
  ASSERT_TRUE(notifier.status("camera ok, pantilt degraded").ok());
  EXPECT_EQ(socket.take(), Messages{"STATUS=camera ok, pantilt degraded"});
  ASSERT_TRUE(notifier.watchdog().ok());
  EXPECT_EQ(socket.take(), Messages{"WATCHDOG=1"});
  ASSERT_TRUE(notifier.stopping().ok());
  EXPECT_EQ(socket.take(), Messages{"STOPPING=1"});
}

TEST(Notifier, StatusStaysOneLine) {
  ::lineloc::testing::NotifySocket socket;
  ASSERT_TRUE(socket.ok());
  Notifier notifier;
  ASSERT_TRUE(notifier.status("camera ok\nREADY=1\r\n").ok());
  EXPECT_EQ(socket.take(), Messages{"STATUS=camera ok READY=1  "});
}

TEST(Notifier, AnUnreachableSocketIsAnErrorNamingIt) {
  ::setenv("NOTIFY_SOCKET", "/nonexistent/lineloc/notify", 1);
  Notifier notifier;
  const Status sent = notifier.ready();
  ::unsetenv("NOTIFY_SOCKET");
  ASSERT_FALSE(sent.ok());
  EXPECT_NE(sent.error().message.find("READY"), std::string::npos) << sent.error().message;
  EXPECT_NE(sent.error().message.find("/nonexistent/lineloc/notify"), std::string::npos)
      << sent.error().message;
}

class WatchdogEnvironment : public ::testing::Test {
 protected:
  void TearDown() override {
    ::unsetenv("WATCHDOG_USEC");
    ::unsetenv("WATCHDOG_PID");
  }
};

TEST_F(WatchdogEnvironment, OffWhenUnset) {
  auto interval = watchdog_interval_ns();
  ASSERT_TRUE(interval.ok()) << interval.error().message;
  EXPECT_FALSE(interval->has_value());
}

TEST_F(WatchdogEnvironment, ReadsTheIntervalForThisProcess) {
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  auto interval = watchdog_interval_ns();
  ASSERT_TRUE(interval.ok()) << interval.error().message;
  ASSERT_TRUE(interval->has_value());
  EXPECT_EQ(**interval, 2'000'000'000);
}

TEST_F(WatchdogEnvironment, IgnoresAnIntervalMeantForAnotherProcess) {
  ::setenv("WATCHDOG_USEC", "2000000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid() + 1).c_str(), 1);
  auto interval = watchdog_interval_ns();
  ASSERT_TRUE(interval.ok()) << interval.error().message;
  EXPECT_FALSE(interval->has_value());
}

TEST_F(WatchdogEnvironment, AMalformedIntervalIsAnError) {
  ::setenv("WATCHDOG_USEC", "two seconds", 1);
  auto interval = watchdog_interval_ns();
  ASSERT_FALSE(interval.ok());
  EXPECT_NE(interval.error().message.find("WATCHDOG_USEC=two seconds"), std::string::npos)
      << interval.error().message;
}

}  // namespace
}  // namespace lineloc::daemon
