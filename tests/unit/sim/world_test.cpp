#include "sim/world/world.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "sim/world/block_map.hpp"
#include "tests/unit/support/geometry_checks.hpp"

namespace lineloc::sim {
namespace {

using ::lineloc::testing::distance_to_segment;

using ::lineloc::testing::inside_ring;

TEST(SimWorld, HeightsComeFromTheMapOrAreDrawnInRange) {
  BlockMapSpec spec;
  LineMap map = make_block_map(spec);
  map.polygons[3].height = 42.0;
  auto world = build_world(map, {}, 5);
  ASSERT_TRUE(world) << world.error().message;
  ASSERT_EQ(world->buildings.size(), map.polygons.size());
  EXPECT_DOUBLE_EQ(world->buildings[3].height, 42.0);
  bool varied = false;
  for (std::size_t i = 0; i < world->buildings.size(); ++i) {
    if (i == 3) continue;
    EXPECT_GE(world->buildings[i].height, 6.0);
    EXPECT_LE(world->buildings[i].height, 25.0);
    varied |= std::abs(world->buildings[i].height - world->buildings[0].height) > 1.0;
  }
  EXPECT_TRUE(varied);
  ASSERT_EQ(world->free_walls.size(), 4u);
  EXPECT_DOUBLE_EQ(world->free_walls[0].height, 4.0);
  // A given height does not shift the drawn heights of the others.
  map.polygons[3].height.reset();
  auto again = build_world(map, {}, 5);
  ASSERT_TRUE(again);
  EXPECT_DOUBLE_EQ(again->buildings[5].height, world->buildings[5].height);
}

TEST(SimWorld, TreesStandInTheStreetsClearOfWalls) {
  const LineMap map = make_block_map({});
  auto world = build_world(map, {}, 11);
  ASSERT_TRUE(world) << world.error().message;
  ASSERT_GT(world->trees.size(), 20u);
  const std::vector<Segment> walls = map.walls();
  for (const Tree& t : world->trees) {
    EXPECT_TRUE(world->extent.contains(t.position));
    for (const MapPolygon& p : map.polygons) EXPECT_FALSE(inside_ring(t.position, p.points));
    double nearest = 1e9;
    for (const Segment& s : walls) nearest = std::min(nearest, distance_to_segment(t.position, s));
    EXPECT_GE(nearest - t.trunk_radius, 1.5) << t.position.transpose();
    EXPECT_GE(t.trunk_radius, 0.15);
    EXPECT_LE(t.trunk_radius, 0.3);
    EXPECT_GE(t.trunk_height, 2.0);
    EXPECT_LE(t.trunk_height, 4.0);
    EXPECT_GE(t.crown_radius, 1.5);
    EXPECT_LE(t.crown_radius, 4.0);
    EXPECT_GT(t.crown_centre_z - t.crown_half_height, 1.2);  // above the camera
  }
}

TEST(SimWorld, TreesAreSeededAndCanBeSwitchedOff) {
  const LineMap map = make_block_map({});
  auto a = build_world(map, {}, 3), b = build_world(map, {}, 3), c = build_world(map, {}, 4);
  ASSERT_TRUE(a && b && c);
  ASSERT_EQ(a->trees.size(), b->trees.size());
  for (std::size_t i = 0; i < a->trees.size(); ++i) EXPECT_EQ(a->trees[i].position, b->trees[i].position);
  EXPECT_TRUE(a->trees.size() != c->trees.size() || a->trees[0].position != c->trees[0].position);
  WorldOptions off;
  off.trees.enabled = false;
  auto none = build_world(map, off, 3);
  ASSERT_TRUE(none);
  EXPECT_TRUE(none->trees.empty());
  // Trees do not change the buildings.
  for (std::size_t i = 0; i < a->buildings.size(); ++i)
    EXPECT_EQ(a->buildings[i].height, none->buildings[i].height);
}

TEST(SimWorld, EmptyMapIsAnError) {
  auto world = build_world(LineMap{}, {}, 1);
  ASSERT_FALSE(world);
  EXPECT_NE(world.error().message.find("extent"), std::string::npos);
}

TEST(SimWorld, WorldAsMapKeepsBuildingsWithTheirHeights) {
  const LineMap map = make_block_map({});
  auto world = build_world(map, {}, 2);
  ASSERT_TRUE(world);
  const LineMap truth = world_as_map(*world);
  ASSERT_EQ(truth.polygons.size(), map.polygons.size());
  EXPECT_EQ(truth.segments.size(), map.segments.size());
  EXPECT_EQ(truth.polygons[0].points, map.polygons[0].points);
  EXPECT_EQ(*truth.polygons[0].height, world->buildings[0].height);
  EXPECT_EQ(truth.polygons[0].id, "block/0,0");
}

}  // namespace
}  // namespace lineloc::sim
