#include "core/likelihood/distance_field.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <random>

namespace lineloc {
namespace {

// A block of random rectangles and rotated quadrilaterals, two touching buildings (a party wall), one with
// a courtyard, and a free segment: every kind of thing the field rasterizes.
LineMap overlapping_blocks(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> pos(0, 120), size(4, 25), angle(0, 3.14159);
  LineMap map;
  for (int i = 0; i < 30; ++i) {
    const Vec2 c(pos(rng), pos(rng));
    const double a = angle(rng), w = size(rng), h = size(rng);
    const Vec2 u(std::cos(a), std::sin(a)), v(-std::sin(a), std::cos(a));
    map.polygons.push_back({{c - u * w - v * h, c + u * w - v * h, c + u * w + v * h, c - u * w + v * h},
                            std::nullopt,
                            "way/" + std::to_string(i)});
  }
  map.polygons.push_back({{{130, 10}, {150, 10}, {150, 30}, {130, 30}}, std::nullopt, "way/a"});
  map.polygons.push_back({{{150, 10}, {170, 10}, {170, 30}, {150, 30}}, std::nullopt, "way/b"});
  map.polygons.push_back({{{130, 50}, {170, 50}, {170, 90}, {130, 90}}, std::nullopt, "relation/7"});
  map.polygons.push_back({{{140, 60}, {160, 60}, {160, 80}, {140, 80}}, std::nullopt, "relation/7/inner/0"});
  map.segments.push_back({{-10, -5}, {60, -8}});
  // Two short walls far out fix the extent, so that moving a building keeps the field's grid.
  map.segments.push_back({{-40, -40}, {-39, -40}});
  map.segments.push_back({{220, 220}, {221, 220}});
  return map;
}

bool same_cells(const DistanceField& a, const DistanceField& b) {
  return a.width() == b.width() && a.height() == b.height() &&
         std::memcmp(a.cells(), b.cells(), static_cast<size_t>(a.width() * a.height())) == 0;
}

TEST(DistanceField, RebuildingARegionOfTheSameMapChangesNothing) {
  const LineMap map = overlapping_blocks(1);
  auto full = DistanceField::build(map, {});
  ASSERT_TRUE(full.ok());
  DistanceField patched = *full;
  // Regions of every size, cutting polygons anywhere (a clipped fill must not step an edge aside).
  for (const MapPolygon& p : map.polygons)
    for (double margin : {0.0, 3.0, 8.0, 12.0}) patched.rebuild_region(map, p.bounds().inflated(margin));
  patched.rebuild_region(map, map.extent().inflated(100));  // clipped to the field
  EXPECT_TRUE(same_cells(*full, patched));
}

// Moving buildings and rebuilding the boxes they cover before and after (inflated by the saturation
// distance and the interior reach) gives, byte for byte, the field of the moved map: what the map correction
// relies on.
TEST(DistanceField, RebuildingWhatMovedEqualsAFullBuildOfTheMovedMap) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const LineMap map = overlapping_blocks(seed);
    auto field = DistanceField::build(map, {});
    ASSERT_TRUE(field.ok());
    LineMap moved = map;
    std::mt19937_64 rng(seed * 77);
    std::uniform_real_distribution<double> shift(-2.5, 2.5);
    for (std::size_t k : {std::size_t{2}, std::size_t{11}, map.polygons.size() - 4}) {
      Box2 region = moved.polygons[k].bounds();
      const Vec2 d(shift(rng), shift(rng));
      for (Vec2& v : moved.polygons[k].points) v += d;
      region.extend(moved.polygons[k].bounds());
      field->rebuild_region(moved, region.inflated(field->saturation_distance() + 1.0));
    }
    auto expected = DistanceField::build(moved, {});
    ASSERT_TRUE(expected.ok());
    ASSERT_EQ(expected->origin(), field->origin()) << "seed " << seed;
    EXPECT_TRUE(same_cells(*expected, *field)) << "seed " << seed;
  }
}

}  // namespace
}  // namespace lineloc
