#include "core/likelihood/field_likelihood.hpp"

#include <gtest/gtest.h>

#include "tests/unit/mcl/synthetic_world.hpp"

namespace lineloc {
namespace {

TEST(DistanceField, MeasuresDistanceToNearestWallAndInsides) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 10.0, ""});
  auto f = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(f.ok()) << f.error().message;
  EXPECT_NEAR(f->distance_at(5.0, -3.0), 3.0, 0.25);
  EXPECT_NEAR(f->distance_at(13.0, 5.0), 3.0, 0.25);
  EXPECT_LT(f->distance_at(0.05, 5.0), 0.25);
  EXPECT_TRUE(f->deep_inside(5.0, 5.0));
  EXPECT_FALSE(f->deep_inside(-5.0, 5.0));
  EXPECT_FALSE(f->deep_inside(0.5, 5.0));  // inside but within inside_margin of a wall
  EXPECT_EQ(f->quantized_at(1e6, 1e6), DistanceField::kOutsideField);
  EXPECT_FALSE(f->deep_inside(1e6, 1e6));
}

TEST(DistanceField, CourtyardsOfInnerRingsAreNotInside) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {30, 0}, {30, 30}, {0, 30}}, 10.0, "way/1"});
  map.polygons.push_back({{{10, 10}, {20, 10}, {20, 20}, {10, 20}}, 10.0, "way/1/inner/0"});
  auto f = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(f.ok());
  EXPECT_TRUE(f->deep_inside(5.0, 5.0));
  EXPECT_FALSE(f->deep_inside(15.0, 15.0));
}

TEST(FieldLikelihood, SamplesDeepInsideABuildingCostThePenalty) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 10.0, ""});
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  FieldLikelihoodOptions o;
  FieldLikelihood lik(*field, o);
  ScanSamples one;
  one.samples.push_back({5.0f, 0.0f, 1.0f, 5.0f});  // 5 m ahead of the robot
  one.total_weight = 1;
  const PreparedScan scan = lik.prepare(one);
  // Both put the sample 5 m from the nearest wall: once in the street, once inside the building.
  const double outside = lik.score(scan, Pose2{5.0, -5.0, -M_PI / 2});
  const double inside = lik.score(scan, Pose2{5.0, 0.0, M_PI / 2});
  EXPECT_NEAR(outside - inside, o.inside_penalty, 0.05);
  o.inside_penalty = 0;
  FieldLikelihood plain(*field, o);
  const PreparedScan plain_scan = plain.prepare(one);
  EXPECT_NEAR(plain.score(plain_scan, Pose2{5.0, -5.0, -M_PI / 2}),
              plain.score(plain_scan, Pose2{5.0, 0.0, M_PI / 2}), 0.05);
}

TEST(DistanceField, RejectsEmptyAndHugeMaps) {
  EXPECT_FALSE(DistanceField::build(LineMap{}, DistanceFieldOptions{}).ok());
  LineMap huge;
  huge.segments.push_back({{0, 0}, {1e6, 1e6}});
  auto r = DistanceField::build(huge, DistanceFieldOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("max_cells"), std::string::npos);
}

TEST(FieldLikelihood, PeaksAtTheTruePose) {
  const LineMap map = testing::synthetic_city();
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  FieldLikelihood lik(*field, FieldLikelihoodOptions{});
  const Pose2 truth{70.0, 70.0, 0.4};
  const ScanSamples samples = make_scan_samples(testing::ideal_scan(map, truth), ScanSampleOptions{});
  ASSERT_GT(samples.samples.size(), 100u);
  const PreparedScan scan = lik.prepare(samples);
  const double at_truth = lik.score(scan, truth);
  EXPECT_GT(at_truth, -0.1);
  for (const Pose2& off : {Pose2{71.0, 70.0, 0.4}, Pose2{70.0, 69.0, 0.4}, Pose2{70.0, 70.0, 0.45}}) {
    EXPECT_LT(lik.score(scan, off), at_truth - 0.02);
  }
  // score_all through an executor equals the serial score.
  std::vector<Pose2> poses{truth, {71.0, 70.0, 0.4}};
  std::vector<double> out(2);
  lik.score_all(scan, poses, out, OpenCvExecutor(1));
  EXPECT_DOUBLE_EQ(out[0], at_truth);
}

TEST(ScanSamples, HeightBandVoxelsAndNoClassifier) {
  OmniScan scan;
  scan.points = {{5.0f, 0.0f, 0.05f, 0.9f},
                 {5.0f, 0.0f, 2.0f, 0.8f},
                 {5.05f, 0.05f, 3.0f, 0.6f},
                 {0.2f, 0.0f, 2.0f, 1.0f},
                 {10.0f, 0.0f, 2.0f, 0.0f}};
  ScanSampleOptions o;
  const ScanSamples s = make_scan_samples(scan, o);
  // Ground and too-close points removed; the two wall points merge; the zero-probability point dropped.
  ASSERT_EQ(s.samples.size(), 1u);
  EXPECT_NEAR(s.samples[0].weight, 0.7, 1e-6);
  o.use_building = false;
  EXPECT_EQ(make_scan_samples(scan, o).samples.size(), 2u);
}

}  // namespace
}  // namespace lineloc
