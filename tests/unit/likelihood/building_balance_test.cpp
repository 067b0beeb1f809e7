#include "core/likelihood/building_balance.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/likelihood/distance_field.hpp"
#include "core/likelihood/field_likelihood.hpp"

namespace lineloc {
namespace {

// The robot at the origin sees two walls that fix its y: a small building's wall 4 m away, in detail, and
// a big building's wall 15 m away on the other side, blurred by range. The small one is drawn 1.5 m off.
struct TwoBuildings {
  LineMap map;
  ScanSamples samples;
  TwoBuildings() {
    map.polygons.push_back({{{-6, 5.5}, {6, 5.5}, {6, 13.5}, {-6, 13.5}}, 10.0, "way/near"});
    map.polygons.push_back({{{-20, -25}, {20, -25}, {20, -15}, {-20, -15}}, 10.0, "way/far"});
    for (int i = 0; i < 200; ++i) add(-5.0f + 0.05f * static_cast<float>(i), 4.0f, 0.3f);
    for (int i = 0; i < 100; ++i) add(-10.0f + 0.2f * static_cast<float>(i), -15.0f, 0.9f);
    add(8.0f, -5.0f, 0.5f);  // a tree: near no wall
  }
  void add(float x, float y, float sigma) {
    samples.samples.push_back(
        {.x = x, .y = y, .weight = 1.0f, .range = std::hypot(x, y), .range_sigma = sigma});
    samples.total_weight += 1;
  }
};

double weight_where(const ScanSamples& s, bool (*pick)(const ScanSample&)) {
  double w = 0;
  for (const ScanSample& x : s.samples) w += pick(x) ? x.weight : 0.0;
  return w;
}

// The y offset of the pose that scores best, searched on a 5 cm grid.
double best_y(const FieldLikelihood& model, const ScanSamples& samples) {
  const PreparedScan scan = model.prepare(samples);
  double best = -1e9, at = 0;
  for (int k = -60; k <= 60; ++k) {
    const double y = 0.05 * k;
    const double s = model.score(scan, {0, y, 0});
    if (s > best) best = s, at = y;
  }
  return at;
}

TEST(BuildingBalance, MovesWeightFromTheBuildingSeenInDetailAndKeepsTheTotal) {
  TwoBuildings w;
  BuildingBalanceOptions o;
  o.enabled = true;
  auto balance = BuildingBalance::build(w.map, o);
  ASSERT_TRUE(balance.ok()) << balance.error().message;
  auto field = DistanceField::build(w.map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  const FieldLikelihood model(*field, FieldLikelihoodOptions{});
  ScanSamples balanced = w.samples;
  EXPECT_EQ(
      balance->apply(balanced, {0, 0, 0}, [&](const ScanSample& s) { return model.sigma_for_sample(s); }), 2);
  const auto near = [](const ScanSample& s) { return s.y > 0; };
  const auto far = [](const ScanSample& s) { return s.y < -10; };
  const auto tree = [](const ScanSample& s) { return s.y == -5.0f; };
  EXPECT_NEAR(weight_where(balanced, near) + weight_where(balanced, far), 300.0, 1e-3);
  EXPECT_LT(weight_where(balanced, near), 0.5 * weight_where(w.samples, near));
  EXPECT_GT(weight_where(balanced, far), 2.0 * weight_where(w.samples, far));
  EXPECT_FLOAT_EQ(static_cast<float>(weight_where(balanced, tree)), 1.0f);
  // Each building now carries about the same information (weight / sigma^2).
  const double info_near = weight_where(balanced, near) / (0.6 * 0.6);
  const double info_far = weight_where(balanced, far) / (1.2 * 1.2);
  EXPECT_NEAR(info_near / info_far, 1.0, 0.15);

  // The best pose: without the balance it follows the badly drawn near building most of its 1.5 m; with
  // it, it lies between the two buildings' answers.
  const double unbalanced = best_y(model, w.samples);
  const double with_balance = best_y(model, balanced);
  EXPECT_GT(unbalanced, 1.1);
  EXPECT_LT(with_balance, 1.0);
  EXPECT_GT(with_balance, 0.2);
}

TEST(BuildingBalance, DisabledOrUnmatchedLeavesTheSamplesAlone) {
  TwoBuildings w;
  auto off = BuildingBalance::build(w.map, BuildingBalanceOptions{});
  ASSERT_TRUE(off.ok());
  ScanSamples s = w.samples;
  EXPECT_EQ(off->apply(s, {0, 0, 0}, [](const ScanSample&) { return 1.0; }), 0);
  for (size_t i = 0; i < s.samples.size(); ++i) EXPECT_EQ(s.samples[i].weight, w.samples.samples[i].weight);
  BuildingBalanceOptions on;
  on.enabled = true;
  auto balance = BuildingBalance::build(w.map, on);
  ASSERT_TRUE(balance.ok());
  // Placed 100 m away every sample is near no wall: nothing to balance.
  EXPECT_EQ(balance->apply(s, {100, 100, 0}, [](const ScanSample&) { return 1.0; }), 0);
  for (size_t i = 0; i < s.samples.size(); ++i) EXPECT_EQ(s.samples[i].weight, w.samples.samples[i].weight);
}

TEST(BuildingBalance, BadOptionsAreRefused) {
  BuildingBalanceOptions o;
  o.building_sigma = 0;
  EXPECT_FALSE(validate(o).ok());
  EXPECT_FALSE(BuildingBalance::build(LineMap{}, o).ok());
  o = {};
  o.match_distance = std::nan("");
  EXPECT_FALSE(validate(o).ok());
  FieldLikelihoodOptions f;
  f.building_balance.match_distance = -1;
  ASSERT_FALSE(validate(f).ok());
  EXPECT_NE(validate(f).error().message.find("building_balance"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
