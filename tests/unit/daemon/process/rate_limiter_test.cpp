#include "daemon/process/rate_limiter.hpp"
#include "tests/unit/support/clock.hpp"

#include <gtest/gtest.h>
#include <spdlog/sinks/ostream_sink.h>

#include <sstream>
#include <thread>

namespace lineloc::daemon {
namespace {

using ::lineloc::testing::kSecond;

TEST(RateLimiter, LetsAKeyThroughOncePerIntervalAndCountsTheRest) {
  RateLimiter limiter(kSecond);
  EXPECT_EQ(limiter.admit("camera.timeout", 0), 0u);
  EXPECT_EQ(limiter.admit("camera.timeout", kSecond / 2), std::nullopt);
  EXPECT_EQ(limiter.admit("camera.timeout", kSecond - 1), std::nullopt);
  EXPECT_EQ(limiter.admit("camera.timeout", kSecond), 2u);
  EXPECT_EQ(limiter.admit("camera.timeout", 3 * kSecond), 0u) << "nothing suppressed since";
}

TEST(RateLimiter, KeysAreIndependent) {
  RateLimiter limiter(kSecond);
  EXPECT_EQ(limiter.admit("camera.timeout", 0), 0u);
  EXPECT_EQ(limiter.admit("can.silence", 1), 0u);
  EXPECT_EQ(limiter.admit("camera.timeout", 2), std::nullopt);
  EXPECT_EQ(limiter.admit("can.silence", 3), std::nullopt);
}

TEST(RateLimiter, KeysPastTheLimitShareOneEntry) {
  RateLimiter limiter(kSecond, 2);
  EXPECT_EQ(limiter.admit("a", 0), 0u);
  EXPECT_EQ(limiter.admit("b", 0), 0u);
  EXPECT_EQ(limiter.admit("c", 0), 0u);
  EXPECT_EQ(limiter.admit("d", 1), std::nullopt) << "c and d share the overflow entry";
  EXPECT_EQ(limiter.admit("e", kSecond), 1u);
}

TEST(RateLimiter, ThreadsShareOneLimiter) {
  RateLimiter limiter(kSecond);
  constexpr int kThreads = 4, kCalls = 1000;
  std::atomic<int> admitted{0};
  std::atomic<uint64_t> suppressed_reported{0};
  std::vector<std::thread> threads;
  for (int i = 0; i < kThreads; ++i) {
    threads.emplace_back([&] {
      for (int k = 0; k < kCalls; ++k) {
        if (auto n = limiter.admit("camera.timeout", 10)) {
          admitted.fetch_add(1);
          suppressed_reported.fetch_add(*n);
        }
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(admitted.load(), 1);
  EXPECT_EQ(suppressed_reported.load(), 0u);
  EXPECT_EQ(limiter.admit("camera.timeout", 10 + kSecond), uint64_t{kThreads * kCalls - 1});
}

TEST(LogLimited, AppendsTheSuppressedCountToTheNextMessage) {
  std::ostringstream out;
  auto sink = std::make_shared<spdlog::sinks::ostream_sink_mt>(out);
  sink->set_pattern("%l %v");
  spdlog::logger logger("test", sink);
  logger.set_level(spdlog::level::info);
  RateLimiter limiter(kSecond);
  for (int i = 0; i < 5; ++i) {
    log_limited(logger, limiter, spdlog::level::warn, "camera.timeout", i * kSecond / 10,
                "camera: timeout {}", i);
  }
  log_limited(logger, limiter, spdlog::level::warn, "camera.timeout", 2 * kSecond, "camera: timeout {}", 9);
  log_limited(logger, limiter, spdlog::level::debug, "camera.debug", 2 * kSecond, "not shown {}", 1);
  EXPECT_EQ(out.str(), "warning camera: timeout 0\nwarning camera: timeout 9 (4 more suppressed)\n");
}

}  // namespace
}  // namespace lineloc::daemon
