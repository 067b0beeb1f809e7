#include "daemon/pipeline/rate_meter.hpp"
#include "tests/unit/support/clock.hpp"

#include <gtest/gtest.h>

namespace lineloc::daemon {
namespace {

using ::lineloc::testing::kSecond;

TEST(RateMeter, ZeroUntilTheSamplesSpanLongEnough) {
  RateMeter meter;
  EXPECT_EQ(meter.update(0, 0), 0.0);
  EXPECT_EQ(meter.update(kSecond / 10, 10), 0.0);  // 100 ms: too short to say
  EXPECT_NEAR(meter.update(kSecond, 100), 100.0, 1e-9);
}

TEST(RateMeter, ReportsTheMeanOverTheWindowNotTheLastInterval) {
  RateMeter meter(5.0);
  uint64_t count = 0;
  // 20 Hz for 10 s, sampled every 2 s (as the main thread's STATUS line is).
  for (int64_t t = 0; t <= 10 * kSecond; t += 2 * kSecond, count += 40) meter.update(t, count);
  // Then the counter stops: a burst of requests 0.5 s later sees the rate fall, not jump to zero.
  const double rate = meter.update(10 * kSecond + kSecond / 2, count - 40);
  EXPECT_GT(rate, 10.0);
  EXPECT_LT(rate, 20.0);
}

TEST(RateMeter, ForgetsWhatIsOlderThanTheWindow) {
  RateMeter meter(5.0);
  uint64_t count = 0;
  for (int64_t t = 0; t <= 20 * kSecond; t += kSecond / 2, count += 50) meter.update(t, count);  // 100 Hz
  double rate = 0;
  for (int64_t t = 20 * kSecond + kSecond / 2; t <= 40 * kSecond; t += kSecond / 2) {
    count += 5;  // then 10 Hz
    rate = meter.update(t, count);
  }
  EXPECT_NEAR(rate, 10.0, 0.5);
}

TEST(RateMeter, ACounterThatGoesBackStartsOver) {
  RateMeter meter;
  meter.update(0, 1000);
  meter.update(kSecond, 2000);
  EXPECT_EQ(meter.update(2 * kSecond, 5), 0.0);  // reset (a driver object replaced): no negative rate
  EXPECT_NEAR(meter.update(3 * kSecond, 25), 20.0, 1e-9);
}

TEST(RateMeter, ManyRequestsKeepFewSamples) {
  RateMeter meter(1.0);
  uint64_t count = 0;
  // 10 kHz of requests over 3 s: the rate is right and the meter did not grow with the requests.
  double rate = 0;
  for (int64_t t = 0; t <= 3 * kSecond; t += kSecond / 10'000) rate = meter.update(t, count += 1);
  EXPECT_NEAR(rate, 10'000.0, 50.0);
  EXPECT_LE(meter.samples(), 12u);  // one per 100 ms over the 1 s window, and the one before it
}

}  // namespace
}  // namespace lineloc::daemon
