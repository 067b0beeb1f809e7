// Basic 2D geometry shared by every layer: points, segments, axis-aligned boxes and SE(2) poses.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

namespace lineloc {

using Vec2 = Eigen::Vector2d;

struct Segment {
  Vec2 a;
  Vec2 b;
  double length() const { return (b - a).norm(); }
};

// The z component of u x w: > 0 when w turns left from u.
inline double cross(const Vec2& u, const Vec2& w) { return u.x() * w.y() - u.y() * w.x(); }

struct Box2 {
  Vec2 min{Vec2::Constant(std::numeric_limits<double>::infinity())};
  Vec2 max{Vec2::Constant(-std::numeric_limits<double>::infinity())};
  bool empty() const { return !(min.x() <= max.x() && min.y() <= max.y()); }
  void extend(const Vec2& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  void extend(const Box2& o) {
    if (o.empty()) return;
    extend(o.min);
    extend(o.max);
  }
  Vec2 size() const { return max - min; }
  Vec2 centre() const { return 0.5 * (min + max); }
  bool contains(const Vec2& p) const {
    return p.x() >= min.x() && p.x() <= max.x() && p.y() >= min.y() && p.y() <= max.y();
  }
  bool intersects(const Box2& o) const {
    return !empty() && !o.empty() && min.x() <= o.max.x() && o.min.x() <= max.x() && min.y() <= o.max.y() &&
           o.min.y() <= max.y();
  }
  Box2 inflated(double margin) const {
    Box2 b = *this;
    b.min.array() -= margin;
    b.max.array() += margin;
    return b;
  }
};

inline double wrap_angle(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

inline double deg2rad(double d) { return d * std::numbers::pi / 180.0; }
inline double rad2deg(double r) { return r * 180.0 / std::numbers::pi; }

// A pose in the plane: the robot base frame (x forward, y left) expressed in a world frame.
struct Pose2 {
  double x = 0;
  double y = 0;
  double theta = 0;

  Vec2 translation() const { return {x, y}; }
  // Maps a point from this pose's frame into the parent frame.
  Vec2 apply(const Vec2& p) const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {x + c * p.x() - s * p.y(), y + s * p.x() + c * p.y()};
  }
  Pose2 compose(const Pose2& o) const {
    const Vec2 t = apply(o.translation());
    return {t.x(), t.y(), wrap_angle(theta + o.theta)};
  }
  Pose2 inverse() const {
    const double c = std::cos(theta), s = std::sin(theta);
    return {-c * x - s * y, s * x - c * y, wrap_angle(-theta)};
  }
  // The motion from this pose to `to`, in this pose's frame (what odometry reports between two stamps).
  Pose2 between(const Pose2& to) const { return inverse().compose(to); }
};

}  // namespace lineloc
