#include "sim/odometry/wheel_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "core/geometry/arc_odometry.hpp"
#include "sim/route/route_planner.hpp"
#include "sim/session/drive_run.hpp"
#include "sim/world/block_map.hpp"

namespace lineloc::sim {
namespace {

OdometryOptions perfect() {
  OdometryOptions o;
  o.scale_error = o.differential_error = o.track_error = o.noise = 0;
  return o;
}

TEST(SimOdometry, PerfectWheelsIntegrateTheTruthExactly) {
  WheelOdometry odo(perfect(), make_stream(1, "odometry"));
  Pose2 truth;
  for (int i = 0; i < 500; ++i) {
    const WheelTravel t = wheel_travel(0.8, 0.3 * std::sin(i * 0.05), 0.01, 0.56);
    truth = integrate_arc(truth, t.left, t.right, 0.56);
    odo.step(t.left, t.right);
  }
  EXPECT_NEAR(odo.pose().x, truth.x, 1e-12);
  EXPECT_NEAR(odo.pose().y, truth.y, 1e-12);
  EXPECT_NEAR(odo.pose().theta, truth.theta, 1e-12);
}

TEST(SimOdometry, SystematicErrorsStayWithinTheirBounds) {
  OdometryOptions o;
  for (std::uint64_t seed = 0; seed < 50; ++seed) {
    WheelOdometry odo(o, make_stream(seed, "odometry"));
    const double common = 0.5 * (odo.left_scale() + odo.right_scale()) - 1.0;
    EXPECT_LE(std::abs(common), o.scale_error + 1e-12);
    EXPECT_LE(std::abs(odo.right_scale() - odo.left_scale()), o.differential_error + 1e-12);
    EXPECT_LE(std::abs(odo.assumed_track_width() / o.track_width - 1.0), o.track_error + 1e-12);
  }
}

TEST(SimOdometry, WheelsAtRestReportNoMotion) {
  WheelOdometry odo({}, make_stream(2, "odometry"));
  for (int i = 0; i < 1000; ++i) odo.step(0, 0);
  EXPECT_EQ(odo.pose().x, 0);
  EXPECT_EQ(odo.pose().y, 0);
  EXPECT_EQ(odo.pose().theta, 0);
}

TEST(SimOdometry, StraightDriveDriftsInHeadingByTheScaleDifference) {
  // Noise off: on a straight line the heading error is exactly distance * (right - left scale) / track.
  OdometryOptions o = perfect();
  o.differential_error = 0.004;
  o.scale_error = 0.01;
  WheelOdometry odo(o, make_stream(3, "odometry"));
  for (int i = 0; i < 10000; ++i) odo.step(0.01, 0.01);  // 100 m
  const double expected = 100.0 * (odo.right_scale() - odo.left_scale()) / odo.assumed_track_width();
  EXPECT_NEAR(odo.pose().theta, expected, 1e-9);
  EXPECT_GT(std::abs(expected), 0.0);
}

TEST(SimOdometry, DriftOverARunIsRealisticallySmall) {
  // Over a 40-scan run the odometry, mapped into the world at the start, ends within a few percent of
  // the distance driven from the truth, and not on it.
  const LineMap map = make_block_map({});
  const World world = *build_world(map, {}, 4);
  const RoutePlanner planner = *RoutePlanner::create(world, {});
  DriveOptions opts;
  auto run = drive_run(planner, opts, 4);
  ASSERT_TRUE(run);
  const Pose2 end_odom = run->start.compose(run->odometry.back().pose);
  const Pose2& end_truth = run->groundtruth.back().pose;
  const double error = (end_odom.translation() - end_truth.translation()).norm();
  EXPECT_GT(error, 0.05);
  EXPECT_LT(error, 0.15 * run->route_length);
  EXPECT_LT(std::abs(wrap_angle(end_odom.theta - end_truth.theta)), deg2rad(1.5) * run->route_length);
}

}  // namespace
}  // namespace lineloc::sim
