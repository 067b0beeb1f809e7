// Pose of a stamped trajectory at an arbitrary time: used to read odometry at scan stamps and to associate
// estimates with ground truth.
#include <algorithm>
#include <string>

#include "core/session/session.hpp"

namespace lineloc {

Result<Pose2> interpolate_pose(const std::vector<StampedPose>& poses, double t) {
  if (poses.empty()) return Error{"interpolate_pose: the trajectory is empty"};
  if (!(t >= poses.front().t && t <= poses.back().t)) {
    return Error{"interpolate_pose: t = " + std::to_string(t) + " is outside the trajectory [" +
                 std::to_string(poses.front().t) + ", " + std::to_string(poses.back().t) + "]"};
  }
  // First pose strictly after t; the one before it is at or before t. At the last stamp there is none after.
  const auto after = std::upper_bound(poses.begin(), poses.end(), t,
                                      [](double value, const StampedPose& p) { return value < p.t; });
  if (after == poses.end()) return poses.back().pose;
  const StampedPose& b = *after;
  const StampedPose& a = *(after - 1);
  const double span = b.t - a.t;  // > 0: a.t <= t < b.t
  const double s = (t - a.t) / span;
  const double dtheta = wrap_angle(b.pose.theta - a.pose.theta);  // shortest arc, also across +-pi
  return Pose2{a.pose.x + s * (b.pose.x - a.pose.x), a.pose.y + s * (b.pose.y - a.pose.y),
               wrap_angle(a.pose.theta + s * dtheta)};
}

}  // namespace lineloc
