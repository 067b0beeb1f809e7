#include "core/classifier/platt_scaling.hpp"

#include <gtest/gtest.h>

#include <random>

namespace lineloc {
namespace {

TEST(ClassifierPlattTest, RecoversTheSigmoidThatGeneratedTheLabels) {
  // Labels drawn with P(y = 1 | f) = 1 / (1 + exp(-2 f + 0.5)).
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> uniform(0, 1), decision(-3, 3);
  std::vector<double> f;
  std::vector<bool> y;
  for (int i = 0; i < 20000; ++i) {
    f.push_back(decision(rng));
    y.push_back(uniform(rng) < 1 / (1 + std::exp(-2 * f.back() + 0.5)));
  }
  auto s = fit_platt_sigmoid(f, y);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_NEAR(s->a, -2.0, 0.1);
  EXPECT_NEAR(s->b, 0.5, 0.1);
  EXPECT_LT(s->probability(-2), s->probability(0));
  EXPECT_LT(s->probability(0), s->probability(2));
}

TEST(ClassifierPlattTest, SeparableDataStaysFiniteAndExtremeInputsDoNotOverflow) {
  const std::vector<double> f = {-2, -1.5, -1, 1, 1.5, 2};
  const std::vector<bool> y = {false, false, false, true, true, true};
  auto s = fit_platt_sigmoid(f, y);
  ASSERT_TRUE(s.ok());
  EXPECT_TRUE(std::isfinite(s->a) && std::isfinite(s->b));
  EXPECT_GT(s->probability(2), 0.7);
  EXPECT_LT(s->probability(-2), 0.3);
  EXPECT_GE(s->probability(1e6), 0.0);
  EXPECT_LE(s->probability(-1e6), 1.0);
}

TEST(ClassifierPlattTest, NeedsBothClasses) {
  EXPECT_FALSE(fit_platt_sigmoid({1, 2}, {true, true}).ok());
  EXPECT_FALSE(fit_platt_sigmoid({}, {}).ok());
}

}  // namespace
}  // namespace lineloc
