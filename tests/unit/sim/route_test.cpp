#include <gtest/gtest.h>

#include <cmath>

#include "sim/route/route_planner.hpp"
#include "sim/session/drive_run.hpp"
#include "sim/world/block_map.hpp"
#include "tests/unit/support/geometry_checks.hpp"

namespace lineloc::sim {
namespace {

using ::lineloc::testing::distance_to_segment;

using ::lineloc::testing::inside_ring;

struct Fixture {
  LineMap map = make_block_map({});
  World world;
  std::optional<RoutePlanner> planner;
  Fixture() {
    world = *build_world(map, {}, 21);
    planner.emplace(std::move(*RoutePlanner::create(world, {})));
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

DriveOptions drive_options(int scans) {
  DriveOptions o;
  o.scans = scans;
  return o;
}

TEST(SimRoute, StaysInTheStreetsClearOfWallsAndTrunks) {
  const Fixture& f = fixture();
  auto run = drive_run(*f.planner, drive_options(40), 9);
  ASSERT_TRUE(run) << run.error().message;
  const std::vector<Segment> walls = f.map.walls();
  double least_wall = 1e9, least_trunk = 1e9;
  for (const StampedPose& s : run->groundtruth) {
    const Vec2 p = s.pose.translation();
    ASSERT_TRUE(f.world.extent.contains(p));
    for (const MapPolygon& b : f.map.polygons) ASSERT_FALSE(inside_ring(p, b.points)) << p.transpose();
    for (const Segment& w : walls) least_wall = std::min(least_wall, distance_to_segment(p, w));
    for (const Tree& t : f.world.trees)
      least_trunk = std::min(least_trunk, (p - t.position).norm() - t.trunk_radius);
  }
  EXPECT_GE(least_wall, 0.6);
  EXPECT_GE(least_trunk, 0.5);
  EXPECT_GE(fixture().world.trees.size(), 10u);
}

TEST(SimRoute, ScansEverySpacingMetresWhileStanding) {
  const Fixture& f = fixture();
  DriveOptions o = drive_options(12);
  o.scan_spacing = 4.0;
  auto run = drive_run(*f.planner, o, 3);
  ASSERT_TRUE(run) << run.error().message;
  ASSERT_EQ(run->scans.size(), 12u);
  EXPECT_NEAR(run->route_length, 11 * 4.0, 0.05);
  // Distance driven between scans, summed over the 20 Hz ground truth.
  std::size_t k = 0;
  double driven = 0;
  for (std::size_t i = 1; i < run->groundtruth.size() && k + 1 < run->scans.size(); ++i) {
    driven += (run->groundtruth[i].pose.translation() - run->groundtruth[i - 1].pose.translation()).norm();
    if (run->groundtruth[i].t >= run->scans[k + 1].t - 1e-9) {
      EXPECT_NEAR(driven, 4.0, 0.05) << "between scans " << k << " and " << k + 1;
      driven = 0;
      ++k;
    }
  }
  EXPECT_EQ(k + 1, run->scans.size());
  // Standing still for 3 s either side of each scan stamp: ground truth and odometry do not move.
  for (const ScanStop& s : run->scans) {
    for (std::size_t i = 0; i < run->groundtruth.size(); ++i) {
      if (std::abs(run->groundtruth[i].t - s.t) > 2.99) continue;
      EXPECT_NEAR((run->groundtruth[i].pose.translation() - s.true_pose.translation()).norm(), 0, 1e-12);
    }
  }
}

TEST(SimRoute, StampsAreTwentyHertzFromAFixedStart) {
  auto run = drive_run(*fixture().planner, drive_options(3), 17);
  ASSERT_TRUE(run);
  ASSERT_EQ(run->odometry.size(), run->groundtruth.size());
  EXPECT_DOUBLE_EQ(run->odometry.front().t, 1.7e9 + 17);
  for (std::size_t i = 1; i < run->odometry.size(); ++i) {
    ASSERT_NEAR(run->odometry[i].t - run->odometry[i - 1].t, 0.05, 1e-6);
    ASSERT_EQ(run->odometry[i].t, run->groundtruth[i].t);
  }
  const Pose2& o0 = run->odometry.front().pose;
  EXPECT_EQ(o0.x, 0);
  EXPECT_EQ(o0.y, 0);
  EXPECT_EQ(o0.theta, 0);
  EXPECT_EQ(run->groundtruth.front().pose.x, run->start.x);
}

TEST(SimRoute, KidnapJumpsTheTruthNotTheOdometry) {
  const Fixture& f = fixture();
  DriveOptions plain = drive_options(8);
  DriveOptions kidnapped = plain;
  kidnapped.kidnap_before_scan = 4;
  auto a = drive_run(*f.planner, plain, 5);
  auto b = drive_run(*f.planner, kidnapped, 5);
  ASSERT_TRUE(a && b);
  ASSERT_TRUE(b->kidnap);
  const Kidnap& k = *b->kidnap;
  const double jump = (k.to.translation() - k.from.translation()).norm();
  EXPECT_GE(jump, 40.0 - 1.0);
  EXPECT_LE(jump, 60.0 + 1.0);
  // Identical before the kidnapping.
  for (std::size_t i = 0; i < b->groundtruth.size() && b->groundtruth[i].t < k.t; ++i) {
    ASSERT_EQ(a->groundtruth[i].pose.x, b->groundtruth[i].pose.x);
    ASSERT_EQ(a->odometry[i].pose.theta, b->odometry[i].pose.theta);
  }
  for (int s = 0; s < 4; ++s) EXPECT_EQ(a->scans[s].true_pose.x, b->scans[s].true_pose.x);
  // One ground-truth step of ~50 m, odometry never faster than the robot drives.
  double largest_gt = 0, largest_odom = 0;
  for (std::size_t i = 1; i < b->groundtruth.size(); ++i) {
    largest_gt = std::max(
        largest_gt, (b->groundtruth[i].pose.translation() - b->groundtruth[i - 1].pose.translation()).norm());
    largest_odom = std::max(
        largest_odom, (b->odometry[i].pose.translation() - b->odometry[i - 1].pose.translation()).norm());
  }
  EXPECT_NEAR(largest_gt, jump, 0.1);
  EXPECT_LT(largest_odom, 0.06);
  EXPECT_TRUE(f.planner->grid().clearance_at(k.to.translation()) >= 3.0);
  EXPECT_TRUE(f.planner->is_endpoint(k.to.translation()));
}

TEST(SimRoute, BadKidnapIndexIsRefused) {
  DriveOptions o = drive_options(5);
  o.kidnap_before_scan = 5;
  auto run = drive_run(*fixture().planner, o, 1);
  ASSERT_FALSE(run);
  EXPECT_NE(run.error().message.find("--kidnap"), std::string::npos);
}

TEST(SimRoute, MapWithoutStreetsIsRefused) {
  LineMap map;
  map.polygons.push_back({{{0, 0}, {50, 0}, {50, 50}, {0, 50}}, 10.0, "solid"});
  auto world = build_world(map, {}, 1);
  ASSERT_TRUE(world);
  auto planner = RoutePlanner::create(*world, {});
  ASSERT_FALSE(planner);
  EXPECT_NE(planner.error().message.find("clearance"), std::string::npos);
}

}  // namespace
}  // namespace lineloc::sim

namespace lineloc::sim {
namespace {

TEST(SimRoute, StartsAreNearBuildingsNotNearTheMapEdge) {
  // Two buildings in the middle of a wide empty extent: the extent's edge is no wall, so a start must be
  // within reach of a building, never in the open margin along the edge.
  LineMap map;
  map.polygons.push_back({{{0, 0}, {30, 0}, {30, 20}, {0, 20}}, 10.0, "a"});
  map.polygons.push_back({{{0, 40}, {30, 40}, {30, 60}, {0, 60}}, 10.0, "b"});
  map.polygons.push_back({{{-300, -300}, {-299, -300}, {-299, -299}}, 3.0, "corner_a"});
  map.polygons.push_back({{{300, 300}, {299, 300}, {299, 299}}, 3.0, "corner_b"});
  WorldOptions wo;
  wo.trees.enabled = false;
  auto world = build_world(map, wo, 1);
  ASSERT_TRUE(world) << world.error().message;
  RouteOptions ro;
  auto planner = RoutePlanner::create(*world, ro);
  ASSERT_TRUE(planner) << planner.error().message;
  const std::vector<Segment> walls = map.walls();
  for (int i = 0; i < 200; ++i) {
    Rng rng = make_stream(static_cast<uint64_t>(i), "start");
    const Pose2 start = planner->random_start(rng);
    double nearest = 1e9;
    for (const Segment& w : walls) nearest = std::min(nearest, distance_to_segment(start.translation(), w));
    ASSERT_LE(nearest, ro.endpoint_reach + 1.0) << start.x << " " << start.y;
  }
}

}  // namespace
}  // namespace lineloc::sim
