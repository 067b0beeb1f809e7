#include "core/mcl/map_correction.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/mcl/localizer.hpp"
#include "tests/unit/mcl/synthetic_world.hpp"

namespace lineloc {
namespace {

MapPolygon rectangle(double x0, double y0, double x1, double y1, const std::string& id) {
  return {{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 10.0, id};
}

// Four buildings around the robot at the origin, as they stand in the world; the map draws the first
// one `shift` off.
struct Street {
  LineMap world, map;
  explicit Street(const Vec2& shift) {
    world.polygons = {rectangle(-12, 6, -2, 16, "way/0"), rectangle(3, 6, 14, 18, "way/1"),
                      rectangle(-14, -18, -3, -6, "way/2"), rectangle(4, -16, 15, -7, "way/3")};
    map = world;
    for (Vec2& p : map.polygons[0].points) p += shift;
  }
};

// Samples every 0.25 m along the walls the robot at `at` faces (the sides of each building towards it).
ScanSamples samples_of(const LineMap& world, const Vec2& at) {
  ScanSamples s;
  for (const MapPolygon& poly : world.polygons) {
    const std::size_t n = poly.points.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 a = poly.points[i], b = poly.points[(i + 1) % n];
      const Vec2 mid = 0.5 * (a + b);
      const Vec2 outward = Vec2((b - a).y(), -(b - a).x()).normalized();  // rings are counter-clockwise
      if (outward.dot(at - mid) <= 0) continue;                           // the wall faces away
      const int steps = static_cast<int>((b - a).norm() / 0.25);
      for (int k = 0; k <= steps; ++k) {
        const Vec2 p = a + (b - a) * (static_cast<double>(k) / steps) - at;
        s.samples.push_back({.x = static_cast<float>(p.x()),
                             .y = static_cast<float>(p.y()),
                             .weight = 1.0f,
                             .range = static_cast<float>(p.norm()),
                             .range_sigma = 0.2f});
        s.total_weight += 1;
      }
    }
  }
  return s;
}

double sigma_of(const ScanSample& s) { return s.range_sigma; }

MapCorrectionOptions on() {
  MapCorrectionOptions o;
  o.enabled = true;
  return o;
}

TEST(MapCorrection, LearnsTheOffsetOfABadlyDrawnBuildingAndMovesIt) {
  const Street street(Vec2(1.2, -0.8));
  auto correction = MapCorrection::build(street.map, on());
  ASSERT_TRUE(correction.ok());
  const Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * 0.01;
  std::vector<Box2> moved;
  for (int scan = 0; scan < 6; ++scan) {
    const Vec2 at(0.5 * scan - 1.5, 0.0);
    const auto boxes =
        correction->learn(samples_of(street.world, at), Pose2(at.x(), at.y(), 0.0), cov, sigma_of);
    moved.insert(moved.end(), boxes.begin(), boxes.end());
  }
  // The map draws building 0 at +shift: the world is at -shift from it. The pose prior is wide (the
  // estimate is what badly drawn buildings bias), so a little of the offset leaks into the pose and from
  // there into the well drawn buildings.
  EXPECT_NEAR(correction->learnt(0).x(), -1.2, 0.2);
  EXPECT_NEAR(correction->learnt(0).y(), 0.8, 0.2);
  for (std::size_t k = 1; k < 4; ++k) EXPECT_LT(correction->learnt(k).norm(), 0.15) << k;
  EXPECT_GE(correction->buildings_moved(), 1);
  ASSERT_FALSE(moved.empty());
  EXPECT_TRUE(moved.front().contains(Vec2(-11, 7)));  // the box covers the building where it was drawn
  const Vec2 corner = correction->corrected().polygons[0].points[0];
  EXPECT_LT((corner - street.world.polygons[0].points[0]).norm(), 0.25);  // the map had it 1.44 m off
  const Vec2 other = correction->corrected().polygons[1].points[0];
  EXPECT_LT((other - street.map.polygons[1].points[0]).norm(), 0.15);
}

TEST(MapCorrection, RevertTakesBackWhatWasLearntSinceTheMark) {
  const Street street(Vec2(1.2, -0.8));
  auto correction = MapCorrection::build(street.map, on());
  ASSERT_TRUE(correction.ok());
  const Eigen::Matrix2d cov = Eigen::Matrix2d::Identity() * 0.01;
  for (int scan = 0; scan < 4; ++scan) {
    correction->learn(samples_of(street.world, Vec2::Zero()), Pose2(0, 0, 0), cov, sigma_of);
  }
  correction->mark();
  const Vec2 kept = correction->learnt(0);
  const LineMap before = correction->corrected();
  // A track on the wrong place (the scans placed 1.5 m and 10 degrees off) teaches the map nonsense...
  for (int scan = 0; scan < 3; ++scan) {
    correction->learn(samples_of(street.world, Vec2::Zero()), Pose2(1.5, 0.3, 0.17), cov, sigma_of);
  }
  EXPECT_GT((correction->learnt(0) - kept).norm(), 0.1);
  // ...which revert() takes back, returning where the buildings moved.
  EXPECT_FALSE(correction->revert().empty());
  EXPECT_EQ(correction->learnt(0), kept);
  for (std::size_t k = 0; k < 4; ++k)
    EXPECT_EQ(correction->corrected().polygons[k].points, before.polygons[k].points);
  EXPECT_TRUE(correction->revert().empty());  // nothing learnt since
}

TEST(MapCorrection, AWallOnlyTellsItsNormal) {
  // Only the south wall of a long building is in view: its offset along the wall cannot be known.
  LineMap world;
  world.polygons = {rectangle(-30, 5, 30, 15, "way/long"), rectangle(-10, -20, 10, -6, "way/other")};
  LineMap map = world;
  for (Vec2& p : map.polygons[0].points) p += Vec2(1.5, 0.7);
  auto correction = MapCorrection::build(map, on());
  ASSERT_TRUE(correction.ok());
  ScanSamples s;
  for (float x = -8; x <= 8; x += 0.25f) {
    s.samples.push_back({.x = x, .y = 5.0f, .weight = 1.0f, .range = 5.0f, .range_sigma = 0.2f});
    s.samples.push_back({.x = x, .y = -6.0f, .weight = 1.0f, .range = 6.0f, .range_sigma = 0.2f});
  }
  for (int scan = 0; scan < 5; ++scan) {
    correction->learn(s, Pose2(0, 0, 0), Eigen::Matrix2d::Identity() * 0.01, sigma_of);
  }
  // Two walls, one per building, and a wide pose prior: the offset is shared with the pose, but only
  // along the wall's normal.
  EXPECT_LT(correction->learnt(0).y(), -0.35);
  EXPECT_GT(correction->learnt(0).y(), -0.8);
  EXPECT_NEAR(correction->learnt(0).x(), 0.0, 1e-6);
}

TEST(MapCorrection, OffOrFarFromAnyWallLearnsNothing) {
  const Street street(Vec2(1.0, 0.0));
  MapCorrectionOptions disabled;
  disabled.enabled = false;
  auto off = MapCorrection::build(street.map, disabled);
  ASSERT_TRUE(off.ok());
  const ScanSamples s = samples_of(street.world, Vec2::Zero());
  EXPECT_TRUE(off->learn(s, Pose2(0, 0, 0), Eigen::Matrix2d::Identity() * 0.01, sigma_of).empty());
  EXPECT_EQ(off->learnt(0), Vec2::Zero());
  // Trees in the street, more than match_distance from every wall.
  auto correction = MapCorrection::build(street.map, on());
  ASSERT_TRUE(correction.ok());
  ScanSamples trees;
  for (int i = 0; i < 50; ++i) {
    trees.samples.push_back(
        {.x = 0.02f * i - 0.5f, .y = 0.5f, .weight = 1.0f, .range = 1, .range_sigma = 0.2f});
  }
  EXPECT_TRUE(correction->learn(trees, Pose2(0, 0, 0), Eigen::Matrix2d::Identity() * 0.01, sigma_of).empty());
  EXPECT_EQ(correction->learnt(0), Vec2::Zero());
}

// The localizer tracks down a street of the synthetic city whose map draws one building beside it 1.3 m
// off. With the correction on, it learns the offset from the scans and its field holds the building where
// the scans see it.
struct StreetRun {
  Vec2 learnt = Vec2::Zero();
  double wall_distance_before = 0, wall_distance_after = 0;  // the field at a wall as the world has it
  double error = 0;                                          // metres, at the last scan
  int moved = 0;
};

StreetRun track_past_a_badly_drawn_building(bool correct_map) {
  const LineMap world = testing::synthetic_city();
  LineMap map = world;
  const std::size_t beside = 7;  // the block at (25, 25), north of the street y = 20
  for (Vec2& p : map.polygons[beside].points) p += Vec2(0.5, 1.2);
  LocalizerOptions options;
  options.initial_particles = 3000;
  options.kld.max_particles = 5000;
  options.map_correction.enabled = correct_map;
  auto loc = Localizer::create(map, options, 3, serial_executor());
  EXPECT_TRUE(loc.ok());
  if (!loc.ok()) return {};
  StreetRun run;
  Pose2 truth{12.0, 20.0, 0.0};
  (*loc)->reset(InitialPose{12.5, 19.5, 1.0, 0.0, deg2rad(5.0)});
  const Vec2 wall = 0.5 * (world.polygons[beside].points[0] + world.polygons[beside].points[1]);
  run.wall_distance_before = (*loc)->field().distance_at(wall.x(), wall.y());
  CorrectionReport r = (*loc)->correct(testing::ideal_scan(world, truth));
  for (int k = 0; k < 10; ++k) {
    const Pose2 step{2.0, 0.0, 0.0};
    truth = truth.compose(step);
    (*loc)->predict(step);
    r = (*loc)->correct(testing::ideal_scan(world, truth));
  }
  if ((*loc)->map_correction() != nullptr) run.learnt = (*loc)->map_correction()->learnt(beside);
  run.wall_distance_after = (*loc)->field().distance_at(wall.x(), wall.y());
  run.error = (r.estimate.pose.translation() - truth.translation()).norm();
  run.moved = r.buildings_moved;
  return run;
}

TEST(MapCorrection, TheLocalizerLearnsABuildingBesideItsRouteAndMovesItInItsField) {
  const StreetRun on = track_past_a_badly_drawn_building(true);
  const StreetRun off = track_past_a_badly_drawn_building(false);
  EXPECT_NEAR(on.learnt.x(), -0.5, 0.3);
  EXPECT_NEAR(on.learnt.y(), -1.2, 0.3);
  EXPECT_GE(on.moved, 1);
  EXPECT_GT(on.wall_distance_before, 1.0);
  EXPECT_LT(on.wall_distance_after, 0.35);
  EXPECT_GT(off.wall_distance_after, 1.0);  // off, the field keeps the map
  EXPECT_LT(on.error, off.error);
}

TEST(MapCorrection, OptionsAreCheckedByName) {
  MapCorrectionOptions o;
  EXPECT_TRUE(validate(o).ok());
  o.prior_sigma = 0;
  EXPECT_NE(validate(o).error().message.find("map_correction.prior_sigma"), std::string::npos);
  o = MapCorrectionOptions{};
  o.apply_step = -1;
  EXPECT_NE(validate(o).error().message.find("map_correction.apply_step"), std::string::npos);
  o = MapCorrectionOptions{};
  o.match_distance = std::nan("");
  EXPECT_NE(validate(o).error().message.find("map_correction.match_distance"), std::string::npos);
}

}  // namespace
}  // namespace lineloc
