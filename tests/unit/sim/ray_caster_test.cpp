#include "sim/world/ray_caster.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace lineloc::sim {
namespace {

Eigen::Vector3d unit(double x, double y, double z) { return Eigen::Vector3d(x, y, z).normalized(); }

World one_building() {
  World w;
  w.buildings.push_back({{{10, -5}, {20, -5}, {20, 5}, {10, 5}}, 10.0, "b"});
  w.extent.extend(Vec2(-30, -30));
  w.extent.extend(Vec2(30, 30));
  return w;
}

const Eigen::Vector3d kCamera(0, 0, 1.2);

TEST(RayCaster, HitsTheFacingWall) {
  const RayCaster caster(one_building());
  const WorldHit hit = caster.cast(kCamera, unit(1, 0, 0), 40);
  EXPECT_EQ(hit.surface, Surface::kWall);
  EXPECT_EQ(hit.object, 0);
  EXPECT_NEAR(hit.range, 10.0, 1e-9);
}

TEST(RayCaster, RangeLimitMakesFarWallsSky) {
  const RayCaster caster(one_building());
  EXPECT_EQ(caster.cast(kCamera, unit(1, 0, 0), 8).surface, Surface::kSky);
}

TEST(RayCaster, GroundAndSky) {
  const RayCaster caster(one_building());
  const WorldHit down = caster.cast(kCamera, unit(-1, 0, -1), 40);
  EXPECT_EQ(down.surface, Surface::kGround);
  EXPECT_NEAR(down.range, 1.2 * std::sqrt(2.0), 1e-9);
  EXPECT_EQ(caster.cast(kCamera, unit(-1, 0, 1), 40).surface, Surface::kSky);
  // Up towards the building but above its 10 m top at x = 10 (z = 1.2 + 10 * 1 = 11.2): sky.
  EXPECT_EQ(caster.cast(kCamera, unit(1, 0, 1), 40).surface, Surface::kSky);
}

TEST(RayCaster, PassesOverALowWallToATallerOneBehind) {
  World w = one_building();
  w.free_walls.push_back({{{5, -5}, {5, 5}}, 1.0});
  const RayCaster caster(w);
  const WorldHit level = caster.cast(kCamera, unit(1, 0, 0), 40);  // z = 1.2 at the low wall: over it
  EXPECT_EQ(level.surface, Surface::kWall);
  EXPECT_EQ(level.object, 0);
  EXPECT_NEAR(level.range, 10.0, 1e-9);
  const WorldHit low = caster.cast(kCamera, unit(1, 0, -0.1), 40);  // z = 0.7 at x = 5: the low wall
  EXPECT_EQ(low.surface, Surface::kWall);
  EXPECT_EQ(low.object, -1);
  EXPECT_NEAR(low.range * unit(1, 0, -0.1).x(), 5.0, 1e-9);
}

TEST(RayCaster, TrunkAndCrown) {
  World w = one_building();
  Tree t;
  t.position = {5, 0};
  t.trunk_radius = 0.2;
  t.trunk_height = 3;
  t.crown_radius = 2;
  t.crown_half_height = 1.5;
  t.crown_centre_z = 5;
  w.trees.push_back(t);
  const RayCaster caster(w);
  const WorldHit trunk = caster.cast(kCamera, unit(1, 0, 0), 40);
  EXPECT_EQ(trunk.surface, Surface::kTrunk);
  EXPECT_NEAR(trunk.range, 4.8, 1e-9);

  const Eigen::Vector3d d = unit(5, 0.3, 5 - 1.2);
  const WorldHit crown = caster.cast(kCamera, d, 40);
  ASSERT_EQ(crown.surface, Surface::kCrown);
  const Eigen::Vector3d p = kCamera + crown.range * d;
  const double e = std::pow((p.x() - 5) / 2, 2) + std::pow(p.y() / 2, 2) + std::pow((p.z() - 5) / 1.5, 2);
  EXPECT_NEAR(e, 1.0, 1e-9);
  // Just beside the crown: on to the building (x = 10 at y = 4.4, z = 8.8).
  const WorldHit beside = caster.cast(kCamera, unit(5, 2.2, 5 - 1.2), 40);
  EXPECT_EQ(beside.surface, Surface::kWall);
  EXPECT_EQ(beside.object, 0);
}

// The acceleration grid must not change any answer: compare with one cell holding everything.
TEST(RayCaster, GridAgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> pos(-60, 60), height(0.5, 20), unit_interval(0, 1);
  World w;
  w.extent.extend(Vec2(-60, -60));
  w.extent.extend(Vec2(60, 60));
  for (int i = 0; i < 300; ++i) {
    const Vec2 a(pos(rng), pos(rng));
    const Vec2 b = a + Vec2(pos(rng), pos(rng)) * 0.3;
    w.free_walls.push_back({{a, b}, height(rng)});
  }
  for (int i = 0; i < 40; ++i) {
    Tree t;
    t.position = {pos(rng), pos(rng)};
    t.crown_radius = 1.5 + 2 * unit_interval(rng);
    t.crown_half_height = t.crown_radius;
    t.crown_centre_z = t.trunk_height + t.crown_half_height;
    w.trees.push_back(t);
  }
  const RayCaster grid(w, 3.0), brute(w, 1e5);
  int hits = 0;
  for (int i = 0; i < 5000; ++i) {
    const Eigen::Vector3d o(pos(rng) * 0.5, pos(rng) * 0.5, 1.2);
    const double az = unit_interval(rng) * 2 * std::numbers::pi, el = (unit_interval(rng) - 0.6) * 1.2;
    const Eigen::Vector3d d(std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el));
    const WorldHit a = grid.cast(o, d, 50), b = brute.cast(o, d, 50);
    ASSERT_EQ(a.surface, b.surface) << i;
    ASSERT_NEAR(a.range, b.range, 1e-9) << i;
    ASSERT_EQ(a.object, b.object) << i;
    hits += a.surface == Surface::kWall;
  }
  EXPECT_GT(hits, 1000);  // the comparison must mostly be about walls, not sky
}

}  // namespace
}  // namespace lineloc::sim
