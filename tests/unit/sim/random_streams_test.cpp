#include "sim/common/random_streams.hpp"

#include <gtest/gtest.h>

namespace lineloc::sim {
namespace {

TEST(SimRandomStreams, SameSeedAndNameGiveTheSameStream) {
  Rng a = make_stream(42, "route"), b = make_stream(42, "route");
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a(), b());
}

TEST(SimRandomStreams, NamesIndicesAndSeedsGiveDifferentStreams) {
  const auto first = [](Rng r) { return r(); };
  EXPECT_NE(first(make_stream(42, "route")), first(make_stream(42, "odometry")));
  EXPECT_NE(first(make_stream(42, "scan/noise", 0)), first(make_stream(42, "scan/noise", 1)));
  EXPECT_NE(first(make_stream(1, "route")), first(make_stream(2, "route")));
}

TEST(SimRandomStreams, DrawsDoNotDependOnTheirParameters) {
  // gaussian(0) and bernoulli(0) consume the stream like any other value, so a zero noise level does
  // not shift the draws after it.
  Rng a = make_stream(1, "x"), b = make_stream(1, "x");
  EXPECT_EQ(gaussian(a, 0.0), 0.0);
  gaussian(b, 3.0);
  EXPECT_FALSE(bernoulli(a, 0.0));
  bernoulli(b, 0.7);
  EXPECT_EQ(a(), b());
}

TEST(SimRandomStreams, BetaHasTheRightMean) {
  Rng r = make_stream(3, "beta");
  double sum = 0;
  for (int i = 0; i < 20000; ++i) {
    const double v = sample_beta(r, 9, 2);
    ASSERT_GE(v, 0.0);
    ASSERT_LE(v, 1.0);
    sum += v;
  }
  EXPECT_NEAR(sum / 20000, 9.0 / 11.0, 0.01);
}

}  // namespace
}  // namespace lineloc::sim
