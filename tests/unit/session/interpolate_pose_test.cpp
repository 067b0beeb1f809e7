#include <gtest/gtest.h>

#include <numbers>

#include "core/session/session.hpp"

namespace lineloc {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(InterpolatePose, LinearInPositionAndExactAtStamps) {
  const std::vector<StampedPose> traj = {{0, {0, 0, 0}}, {2, {4, -2, 1.0}}, {3, {4, 0, 1.0}}};
  auto mid = interpolate_pose(traj, 0.5);
  ASSERT_TRUE(mid.ok());
  EXPECT_DOUBLE_EQ(mid->x, 1.0);
  EXPECT_DOUBLE_EQ(mid->y, -0.5);
  EXPECT_DOUBLE_EQ(mid->theta, 0.25);
  for (const StampedPose& p : traj) {
    auto at = interpolate_pose(traj, p.t);
    ASSERT_TRUE(at.ok());
    EXPECT_DOUBLE_EQ(at->x, p.pose.x);
    EXPECT_DOUBLE_EQ(at->y, p.pose.y);
    EXPECT_DOUBLE_EQ(at->theta, p.pose.theta);
  }
}

TEST(InterpolatePose, ShortestArcAcrossPi) {
  // 170 deg -> -170 deg is a 20 deg turn through 180, not a 340 deg turn through 0.
  const std::vector<StampedPose> traj = {{0, {0, 0, deg2rad(170)}}, {1, {0, 0, deg2rad(-170)}}};
  auto quarter = interpolate_pose(traj, 0.25);
  ASSERT_TRUE(quarter.ok());
  EXPECT_NEAR(quarter->theta, deg2rad(175), 1e-12);
  auto three_quarters = interpolate_pose(traj, 0.75);
  ASSERT_TRUE(three_quarters.ok());
  EXPECT_NEAR(three_quarters->theta, deg2rad(-175), 1e-12);
  auto half = interpolate_pose(traj, 0.5);
  ASSERT_TRUE(half.ok());
  EXPECT_NEAR(std::abs(half->theta), kPi, 1e-12);
}

TEST(InterpolatePose, OutsideOrEmptyIsAnError) {
  const std::vector<StampedPose> traj = {{1, {}}, {2, {}}};
  EXPECT_FALSE(interpolate_pose(traj, 0.999).ok());
  EXPECT_FALSE(interpolate_pose(traj, 2.001).ok());
  EXPECT_FALSE(interpolate_pose({}, 0).ok());
  auto single = interpolate_pose({{5, {1, 2, 3}}}, 5);
  ASSERT_TRUE(single.ok());
  EXPECT_DOUBLE_EQ(single->x, 1);
}

TEST(InterpolatePose, DuplicateStampTakesTheLaterPose) {
  // A jump (two poses at one time): just after it, interpolation starts from the second one.
  const std::vector<StampedPose> traj = {{0, {0, 0, 0}}, {1, {1, 0, 0}}, {1, {5, 0, 0}}, {2, {6, 0, 0}}};
  auto after = interpolate_pose(traj, 1.5);
  ASSERT_TRUE(after.ok());
  EXPECT_DOUBLE_EQ(after->x, 5.5);
  auto before = interpolate_pose(traj, 0.5);
  ASSERT_TRUE(before.ok());
  EXPECT_DOUBLE_EQ(before->x, 0.5);
}

}  // namespace
}  // namespace lineloc
