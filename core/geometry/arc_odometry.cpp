#include "core/geometry/arc_odometry.hpp"

#include <cmath>

namespace lineloc {
namespace {

// sin(h) / h without the cancellation near 0 (the straight-line limit of the arc).
double sinc(double h) {
  if (std::abs(h) < 1e-4) return 1.0 - h * h / 6.0;
  return std::sin(h) / h;
}

}  // namespace

Pose2 integrate_arc(const Pose2& pose, double d_left, double d_right, double track_width) {
  const double distance = 0.5 * (d_left + d_right);
  const double turn = (d_right - d_left) / track_width;
  // The arc's chord has length 2 R sin(turn / 2) = distance * sinc(turn / 2) and points along the mean
  // heading; this form stays exact and stable for straight motion (turn -> 0) and in-place turns
  // (distance = 0), where the radius form R = distance / turn breaks down.
  const double chord = distance * sinc(0.5 * turn);
  const double mid_heading = pose.theta + 0.5 * turn;
  return {pose.x + chord * std::cos(mid_heading), pose.y + chord * std::sin(mid_heading),
          wrap_angle(pose.theta + turn)};
}

}  // namespace lineloc
