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

TEST(SimOdometry, HeadingDriftOverARunIsWhatTheErrorsExplain) {
  // Over a 40-scan run the odometry's heading error is bounded by its systematic errors (scale difference
  // per metre, scale and track width per radian turned) plus a few sigma of noise, and is not zero.
  const LineMap map = make_block_map({});
  const World world = *build_world(map, {}, 4);
  const RoutePlanner planner = *RoutePlanner::create(world, {});
  const DriveOptions opts;
  auto run = drive_run(planner, opts, 4);
  ASSERT_TRUE(run);
  double turned = 0;
  for (std::size_t i = 1; i < run->groundtruth.size(); ++i) {
    turned += std::abs(wrap_angle(run->groundtruth[i].pose.theta - run->groundtruth[i - 1].pose.theta));
  }
  const OdometryErrors& e = run->odometry_errors;
  const OdometryOptions& o = opts.odometry;
  // Measured turn per step = ((r - l) d + (r + l) b theta / 2) / b_assumed for wheel scales l, r.
  const double rotation_gain = 0.5 * (e.left_scale + e.right_scale) * o.track_width / e.assumed_track_width;
  const double bound = run->route_length * std::abs(e.right_scale - e.left_scale) / e.assumed_track_width +
                       turned * std::abs(rotation_gain - 1.0) +
                       5.0 * std::sqrt(2.0 * run->route_length) * o.noise / e.assumed_track_width;
  const Pose2 end_odom = run->start.compose(run->odometry.back().pose);
  const double heading_error = std::abs(wrap_angle(end_odom.theta - run->groundtruth.back().pose.theta));
  EXPECT_LE(heading_error, bound);
  EXPECT_GT(heading_error, 1e-4);
  EXPECT_LE(bound, deg2rad(0.5) * run->route_length);  // at most half a degree per metre
}

}  // namespace
}  // namespace lineloc::sim
