#include "core/geometry/arc_odometry.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace lineloc {
namespace {

constexpr double kPiArc = std::numbers::pi;

TEST(ArcOdometry, StraightMotionMovesAlongTheHeading) {
  const Pose2 p = integrate_arc({1.0, 2.0, 0.3}, 1.5, 1.5, 0.56);
  EXPECT_NEAR(p.x, 1.0 + 1.5 * std::cos(0.3), 1e-12);
  EXPECT_NEAR(p.y, 2.0 + 1.5 * std::sin(0.3), 1e-12);
  EXPECT_NEAR(p.theta, 0.3, 1e-12);
}

TEST(ArcOdometry, OppositeWheelTravelTurnsInPlace) {
  const Pose2 p = integrate_arc({1.0, 2.0, 0.3}, -0.1, 0.1, 0.5);
  EXPECT_NEAR(p.x, 1.0, 1e-12);
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.theta, 0.3 + 0.4, 1e-12);
}

TEST(ArcOdometry, OneStepLandsExactlyOnTheCircle) {
  // A quarter circle of radius R around (0, R), started at the origin heading +x, ends at (R, R).
  const double R = 3.0, b = 0.56, phi = kPiArc / 2;
  const Pose2 p = integrate_arc({0, 0, 0}, (R - b / 2) * phi, (R + b / 2) * phi, b);
  EXPECT_NEAR(p.x, R, 1e-12);
  EXPECT_NEAR(p.y, R, 1e-12);
  EXPECT_NEAR(p.theta, phi, 1e-12);
}

TEST(ArcOdometry, StepSizeDoesNotMatterOnAnArc) {
  // Constant wheel speeds: one big step and 1000 small ones give the same pose (not just approximately).
  const double b = 0.56, dl = 4.0, dr = 5.5;
  const Pose2 one = integrate_arc({2, -1, 1.0}, dl, dr, b);
  Pose2 many{2, -1, 1.0};
  for (int i = 0; i < 1000; ++i) many = integrate_arc(many, dl / 1000, dr / 1000, b);
  EXPECT_NEAR(one.x, many.x, 1e-9);
  EXPECT_NEAR(one.y, many.y, 1e-9);
  EXPECT_NEAR(wrap_angle(one.theta - many.theta), 0, 1e-9);
}

TEST(ArcOdometry, FullCircleReturnsToTheStart) {
  const double R = 2.0, b = 0.5;
  Pose2 p{5, 5, -0.7};
  const int n = 37;  // uneven steps on purpose
  const double dphi = 2 * kPiArc / n;
  for (int i = 0; i < n; ++i) p = integrate_arc(p, (R - b / 2) * dphi, (R + b / 2) * dphi, b);
  EXPECT_NEAR(p.x, 5, 1e-9);
  EXPECT_NEAR(p.y, 5, 1e-9);
  EXPECT_NEAR(wrap_angle(p.theta + 0.7), 0, 1e-9);
}

TEST(ArcOdometry, NearlyStraightMatchesTheRadiusFormula) {
  // Either side of the small-angle series' threshold, against R sin(turn), R (1 - cos(turn)) = 2 R sin^2(turn
  // / 2) in long double.
  const double b = 0.56;
  for (const double turn : {1.9e-4, 2.1e-4, 1e-9, 0.05}) {
    const double dl = 1.0, dr = 1.0 + turn * b;
    const Pose2 p = integrate_arc({0, 0, 0}, dl, dr, b);
    const long double t = (static_cast<long double>(dr) - dl) / b;
    const long double radius = 0.5L * (static_cast<long double>(dl) + dr) / t;
    EXPECT_NEAR(p.x, static_cast<double>(radius * std::sin(t)), 1e-12) << turn;
    EXPECT_NEAR(p.y, static_cast<double>(2.0L * radius * std::sin(t / 2) * std::sin(t / 2)), 1e-12) << turn;
  }
}

}  // namespace
}  // namespace lineloc
