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

TEST(DistanceField, AWallBetweenTwoTouchingBuildingsIsNotInTheField) {
  // Two houses sharing the wall x = 10, 0 <= y <= 10.
  LineMap map;
  map.polygons.push_back({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 10.0, "way/1"});
  map.polygons.push_back({{{10, 0}, {20, 0}, {20, 10}, {10, 10}}, 10.0, "way/2"});
  auto hidden = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(hidden.ok()) << hidden.error().message;
  // The shared wall is gone: its middle is 5 m from the nearest facade, and deep inside.
  EXPECT_NEAR(hidden->distance_at(10.0, 5.0), 5.0, 0.25);
  EXPECT_TRUE(hidden->deep_inside(10.0, 5.0));
  // Where it meets the street it is still part of the facade, and the facades are untouched.
  EXPECT_LT(hidden->distance_at(10.0, -0.05), 0.25);
  EXPECT_NEAR(hidden->distance_at(10.0, -3.0), 3.0, 0.25);
  EXPECT_NEAR(hidden->distance_at(5.0, 12.0), 2.0, 0.25);
  DistanceFieldOptions all;
  all.hide_interior_walls = false;
  auto shown = DistanceField::build(map, all);
  ASSERT_TRUE(shown.ok());
  EXPECT_LT(shown->distance_at(10.0, 5.0), 0.25);
  EXPECT_FALSE(shown->deep_inside(10.0, 5.0));
}

TEST(DistanceField, WallsAcrossANarrowGapStayInTheField) {
  // Two houses a metre apart: both walls of the gap face open ground.
  LineMap map;
  map.polygons.push_back({{{0, 0}, {10, 0}, {10, 10}, {0, 10}}, 10.0, "way/1"});
  map.polygons.push_back({{{11, 0}, {21, 0}, {21, 10}, {11, 10}}, 10.0, "way/2"});
  auto f = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(f.ok());
  EXPECT_LT(f->distance_at(10.0, 5.0), 0.25);
  EXPECT_LT(f->distance_at(11.0, 5.0), 0.25);
  EXPECT_NEAR(f->distance_at(10.5, 5.0), 0.5, 0.25);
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

TEST(FieldLikelihood, FloorOnlyInsidePenaltyKeepsTheGaussianOfASampleBehindAFarWall) {
  // A sample 40 m out whose range noise put it 1.5 m behind the wall it belongs to, inside the building.
  LineMap map;
  map.polygons.push_back({{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 10.0, ""});
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  ScanSamples one;
  one.samples.push_back({40.0f, 0.0f, 1.0f, 40.0f});
  one.total_weight = 1;
  const Pose2 behind{10.0, -38.5, M_PI / 2};  // the sample lands at (10, 1.5)
  const Pose2 deep{10.0, -30.0, M_PI / 2};    // ...at (10, 10), 10 m from every wall
  FieldLikelihoodOptions o;
  o.inside_floor_only = false;
  FieldLikelihood whole(*field, o);
  o.inside_floor_only = true;
  FieldLikelihood floor_only(*field, o);
  const PreparedScan a = whole.prepare(one), b = floor_only.prepare(one);
  const double sigma = whole.sigma_for_range(40.0);
  ASSERT_GT(sigma, 1.5);  // the far sample's sigma is wider than its error
  const double g = std::exp(-0.5 * 1.5 * 1.5 / (sigma * sigma));
  // Whole penalty: the Gaussian is charged too. Floor only: the Gaussian is kept, nearly all of it.
  EXPECT_NEAR(whole.score(a, behind), std::log(o.floor + (1 - o.floor) * g) - o.inside_penalty, 0.1);
  EXPECT_NEAR(floor_only.score(b, behind),
              std::log(o.floor * std::exp(-o.inside_penalty) + (1 - o.floor) * g), 0.1);
  EXPECT_GT(floor_only.score(b, behind), whole.score(a, behind) + 0.8 * o.inside_penalty);
  // Far from any wall both forms charge the same: the floor less the penalty.
  EXPECT_NEAR(floor_only.score(b, deep), whole.score(a, deep), 0.05);
  EXPECT_NEAR(whole.score(a, deep), std::log(o.floor) - o.inside_penalty, 0.05);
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
  // ideal_scan has no occlusion: it holds walls behind buildings, whose rays the see-through penalty
  // rightly charges. Here only the distance term is judged.
  FieldLikelihoodOptions o;
  o.see_through_penalty = 0;
  FieldLikelihood lik(*field, o);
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

TEST(ScanSamples, CarryTheRmsRangeSigmaOfTheirPoints) {
  OmniScan scan;
  // Two points in one voxel with sigmas 0.3 and 0.4 m; one in another voxel without a sigma.
  scan.points = {{8.0f, 0.0f, 2.0f, 1.0f, 0.3f}, {8.05f, 0.05f, 3.0f, 1.0f, 0.4f}, {-8.0f, 0.0f, 2.0f, 1.0f}};
  const ScanSamples s = make_scan_samples(scan, ScanSampleOptions{});
  ASSERT_EQ(s.samples.size(), 2u);
  EXPECT_NEAR(s.samples[0].range_sigma, std::sqrt((0.09 + 0.16) / 2), 1e-6);
  EXPECT_EQ(s.samples[1].range_sigma, 0.0f);  // unknown: the sensor model's range formula applies
  // A voxel mixing points with and without a sigma does not pretend to know it.
  scan.points.push_back({-8.05f, 0.05f, 3.0f, 1.0f, 0.5f});
  EXPECT_EQ(make_scan_samples(scan, ScanSampleOptions{}).samples[1].range_sigma, 0.0f);
}

TEST(ScanSamples, SpreadWeightingScalesSmearedSamplesDown) {
  EXPECT_DOUBLE_EQ(spread_weight(0.05, 0.25), 1.0);  // sharper than a voxel: full weight
  EXPECT_NEAR(spread_weight(1.0, 0.25), 0.25 / std::sqrt(2 * M_PI), 1e-12);
  OmniScan scan;
  // A near sample with a 0.05 m sigma, a far one with 1 m, one without a sigma at 30 m (range formula).
  scan.points = {
      {6.0f, 0.0f, 2.0f, 0.8f, 0.05f}, {0.0f, 25.0f, 2.0f, 0.8f, 1.0f}, {-30.0f, 0.0f, 2.0f, 0.8f}};
  ScanSampleOptions o;
  const ScanSamples s = make_scan_samples(scan, o);
  ASSERT_EQ(s.samples.size(), 3u);
  EXPECT_NEAR(s.samples[0].weight, 0.8, 1e-6);
  EXPECT_NEAR(s.samples[1].weight, 0.8 * spread_weight(1.0, o.voxel), 1e-6);
  EXPECT_NEAR(s.samples[1].spread, spread_weight(1.0, o.voxel), 1e-6);  // kept apart for the global search
  EXPECT_NEAR(s.samples[2].weight, 0.8 * spread_weight(o.shape.range_noise_per_m2 * 900.0, o.voxel), 1e-6);
  EXPECT_NEAR(s.total_weight, s.samples[0].weight + s.samples[1].weight + s.samples[2].weight, 1e-6);
  o.spread_weighting = false;
  for (const ScanSample& x : make_scan_samples(scan, o).samples) {
    EXPECT_NEAR(x.weight, 0.8, 1e-6);
    EXPECT_EQ(x.spread, 1.0f);
  }
}

TEST(FieldLikelihood, UsesTheSamplesOwnSigmaWhenItHasOne) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 10.0, ""});
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  const FieldLikelihoodOptions o;
  FieldLikelihood lik(*field, o);
  ScanSample known{25.0f, 0.0f, 1.0f, 25.0f, 2.0f};
  ScanSample unknown{25.0f, 0.0f, 1.0f, 25.0f, 0.0f};
  EXPECT_DOUBLE_EQ(lik.sigma_for_sample(known), 2.0 + o.map_sigma);
  EXPECT_DOUBLE_EQ(lik.sigma_for_sample(unknown), lik.sigma_for_range(25.0));
  known.range_sigma = 0.01f;  // never narrower than min_sigma
  EXPECT_DOUBLE_EQ(lik.sigma_for_sample(known), o.min_sigma + o.map_sigma);
  // In quadrature the map's error widens a far sample's Gaussian less than a near one's.
  FieldLikelihoodOptions q = o;
  q.quadrature_sigma = true;
  const FieldLikelihood quad(*field, q);
  EXPECT_DOUBLE_EQ(quad.sigma_for_sample(known), std::hypot(o.min_sigma, o.map_sigma));
  known.range_sigma = 2.0f;
  EXPECT_DOUBLE_EQ(quad.sigma_for_sample(known), std::hypot(2.0, o.map_sigma));
  EXPECT_DOUBLE_EQ(quad.sigma_for_range(25.0),
                   std::hypot(lik.sigma_for_range(25.0) - o.map_sigma, o.map_sigma));
  known.range_sigma = 0.01f;

  // A sample 25 m ahead that lands 1.5 m short of the wall: with a 2 m depth sigma it costs far less than
  // under the range formula of the 983 px pair (0.66 m); on the wall both score the same.
  auto score_at = [&](float sigma, double y) {
    ScanSamples one;
    one.samples.push_back({25.0f, 0.0f, 1.0f, 25.0f, sigma});
    one.total_weight = 1;
    return lik.score(lik.prepare(one), Pose2{10.0, y, -M_PI / 2});
  };
  // Pose (10, y) facing -y puts the sample at (10, y - 25), in the street 1.5 m short of the wall y = 20
  // for y = 46.5.
  EXPECT_GT(score_at(2.0f, 46.5), score_at(0.0f, 46.5) + 0.5);
  EXPECT_NEAR(score_at(2.0f, 45.0), score_at(0.0f, 45.0), 0.05);
}

TEST(FieldLikelihood, RaysThroughABuildingCostTheSeeThroughPenalty) {
  // A 20 x 20 m block; two samples 30 m ahead of the robot. Facing +x from (-5, 10) the rays cross the
  // block and end in the street beyond it, 5 m past its far wall (x = 25); facing -x from (55, 10) the
  // same samples end 5 m short of its near wall (x = 20), with the street all the way. Both poses put the
  // samples 5 m from the nearest wall, so only the rays tell them apart.
  LineMap map;
  map.polygons.push_back({{{0, 0}, {20, 0}, {20, 20}, {0, 20}}, 10.0, ""});
  auto field = DistanceField::build(map, DistanceFieldOptions{});
  ASSERT_TRUE(field.ok());
  ScanSamples two;
  two.samples.push_back({30.0f, 0.0f, 1.0f, 30.0f});
  two.samples.push_back({30.0f, 0.5f, 1.0f, 30.0f});
  two.total_weight = 2;
  FieldLikelihoodOptions o;
  o.free_ratio = 20;  // room for every free cell of the two rays
  FieldLikelihood lik(*field, o);
  const PreparedScan scan = lik.prepare(two);
  EXPECT_EQ(scan.samples, 2);
  ASSERT_GT(scan.size(), 20);  // one cell per metre along about 26 m
  const double through = lik.score(scan, Pose2{-5.0, 10.0, 0.0});
  const double short_of = lik.score(scan, Pose2{55.0, 10.0, M_PI});
  // The rays cross 18 m of the block's deep inside (1 m margins) in one row of cells: about 18 cells, each
  // costing see_through_penalty, over a total sample weight of 2.
  EXPECT_NEAR(short_of - through, 18.0 * o.see_through_penalty / 2.0, 1.5);
  o.see_through_penalty = 0;
  FieldLikelihood off(*field, o);
  const PreparedScan plain = off.prepare(two);
  EXPECT_EQ(plain.size(), 2);
  EXPECT_NEAR(off.score(plain, Pose2{-5.0, 10.0, 0.0}), off.score(plain, Pose2{55.0, 10.0, M_PI}), 0.05);
}

TEST(FieldLikelihood, SeeThroughOptionsAreValidated) {
  FieldLikelihoodOptions o;
  EXPECT_TRUE(validate(o).ok());
  o.free_cell = 0;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.see_through_penalty = -1;
  EXPECT_FALSE(validate(o).ok());
  o = {};
  o.free_ratio = -0.1;
  EXPECT_FALSE(validate(o).ok());
}

}  // namespace
}  // namespace lineloc
