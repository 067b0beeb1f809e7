#include "core/map/line_map.hpp"

#include <gtest/gtest.h>

namespace lineloc {
namespace {

TEST(LineMapTest, WallsAreSegmentsThenClosedPolygonEdges) {
  LineMap map;
  map.segments.push_back({{0, 0}, {1, 0}});
  map.polygons.push_back({{{10, 10}, {12, 10}, {12, 13}}, 5.0, "way/1"});
  const std::vector<Segment> walls = map.walls();
  ASSERT_EQ(walls.size(), 4u);
  EXPECT_EQ(walls[0].b, Vec2(1, 0));
  EXPECT_EQ(walls[1].a, Vec2(10, 10));
  EXPECT_EQ(walls[1].b, Vec2(12, 10));
  EXPECT_EQ(walls[3].a, Vec2(12, 13));  // the implicit closing edge
  EXPECT_EQ(walls[3].b, Vec2(10, 10));
}

TEST(LineMapTest, TwoPointPolygonIsOneWallNotTwo) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {3, 4}}, std::nullopt, ""});
  map.polygons.push_back({{{7, 7}}, std::nullopt, ""});
  const std::vector<Segment> walls = map.walls();
  ASSERT_EQ(walls.size(), 1u);
  EXPECT_DOUBLE_EQ(walls[0].length(), 5.0);
}

TEST(LineMapTest, ExtentCoversSegmentsAndPolygons) {
  LineMap map;
  EXPECT_TRUE(map.extent().empty());
  map.segments.push_back({{-5, 2}, {1, -3}});
  map.polygons.push_back({{{10, 10}, {12, 10}, {12, 13}}, std::nullopt, ""});
  const Box2 box = map.extent();
  EXPECT_EQ(box.min, Vec2(-5, -3));
  EXPECT_EQ(box.max, Vec2(12, 13));
}

}  // namespace
}  // namespace lineloc
