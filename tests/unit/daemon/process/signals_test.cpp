#include "daemon/process/signals.hpp"

#include <gtest/gtest.h>
#include <pthread.h>

#include <csignal>
#include <thread>

namespace lineloc::daemon {
namespace {

bool is_blocked(int signal_number) {
  sigset_t current;
  pthread_sigmask(SIG_BLOCK, nullptr, &current);
  return sigismember(&current, signal_number) == 1;
}

bool sigpipe_ignored() {
  struct sigaction current {};
  sigaction(SIGPIPE, nullptr, &current);
  return current.sa_handler == SIG_IGN;
}

TEST(SignalSet, ThreadsStartedAfterInstallInheritTheMask) {
  auto signals = SignalSet::install();
  ASSERT_TRUE(signals.ok()) << signals.error().message;
  bool term = false, intr = false, hup = false;
  std::thread worker([&] {
    term = is_blocked(SIGTERM);
    intr = is_blocked(SIGINT);
    hup = is_blocked(SIGHUP);
  });
  worker.join();
  EXPECT_TRUE(term);
  EXPECT_TRUE(intr);
  EXPECT_TRUE(hup);
  EXPECT_TRUE(sigpipe_ignored());
}

TEST(SignalSet, WaitReportsNothingWhenNoSignalIsPending) {
  auto signals = SignalSet::install();
  ASSERT_TRUE(signals.ok()) << signals.error().message;
  auto got = signals->wait(0);
  ASSERT_TRUE(got.ok()) << got.error().message;
  EXPECT_FALSE(got->has_value());
}

TEST(SignalSet, WaitReturnsTheSignalSentToTheMainThread) {
  auto signals = SignalSet::install();
  ASSERT_TRUE(signals.ok()) << signals.error().message;
  const pthread_t main_thread = pthread_self();
  std::thread sender([&] { pthread_kill(main_thread, SIGTERM); });
  sender.join();
  auto got = signals->wait(-1);
  ASSERT_TRUE(got.ok()) << got.error().message;
  ASSERT_TRUE(got->has_value());
  EXPECT_EQ(**got, SIGTERM);
  auto again = signals->wait(0);
  ASSERT_TRUE(again.ok());
  EXPECT_FALSE(again->has_value()) << "one signal is read once";
}

TEST(SignalSet, ReportsEachOfTheTerminationSignals) {
  auto signals = SignalSet::install();
  ASSERT_TRUE(signals.ok()) << signals.error().message;
  for (const int s : {SIGINT, SIGHUP}) {
    pthread_kill(pthread_self(), s);
    auto got = signals->wait(0);
    ASSERT_TRUE(got.ok()) << got.error().message;
    ASSERT_TRUE(got->has_value()) << signal_name(s);
    EXPECT_EQ(**got, s);
  }
}

TEST(SignalSet, DestructionDiscardsPendingSignalsAndRestoresTheProcess) {
  ASSERT_FALSE(is_blocked(SIGHUP));
  ASSERT_FALSE(sigpipe_ignored());
  {
    auto signals = SignalSet::install();
    ASSERT_TRUE(signals.ok()) << signals.error().message;
    pthread_kill(pthread_self(), SIGHUP);  // left unread: unblocking it would terminate the test
  }
  EXPECT_FALSE(is_blocked(SIGHUP));
  EXPECT_FALSE(sigpipe_ignored());
}

TEST(SignalName, NamesTheTerminationSignals) {
  EXPECT_EQ(signal_name(SIGTERM), "SIGTERM");
  EXPECT_EQ(signal_name(SIGINT), "SIGINT");
  EXPECT_EQ(signal_name(SIGHUP), "SIGHUP");
  EXPECT_EQ(signal_name(SIGUSR1), "signal " + std::to_string(SIGUSR1));
}

}  // namespace
}  // namespace lineloc::daemon
