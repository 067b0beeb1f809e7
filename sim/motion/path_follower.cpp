#include "sim/motion/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace lineloc::sim {
namespace {

constexpr double kArrived = 0.05;  // metres from the path's end

double approach(double value, double target, double max_step) {
  return value + std::clamp(target - value, -max_step, max_step);
}

}  // namespace

PathFollower::PathFollower(std::vector<Vec2> path, const MotionOptions& options)
    : path_(std::move(path)), options_(options) {
  cumulative_.push_back(0);
  for (std::size_t i = 1; i < path_.size(); ++i)
    cumulative_.push_back(cumulative_.back() + (path_[i] - path_[i - 1]).norm());
  total_ = cumulative_.back();
  finished_ = path_.size() < 2 || total_ < kArrived;
}

Vec2 PathFollower::point_at(double s) const {
  s = std::clamp(s, 0.0, total_);
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i =
      std::min<std::size_t>(path_.size() - 1, std::max<std::ptrdiff_t>(1, it - cumulative_.begin()));
  const double len = cumulative_[i] - cumulative_[i - 1];
  const double f = len > 0 ? (s - cumulative_[i - 1]) / len : 0.0;
  return path_[i - 1] + f * (path_[i] - path_[i - 1]);
}

void PathFollower::update_progress(const Vec2& p) {
  // The nearest path point a little behind to a few metres ahead of the current progress: progress never
  // jumps to a later pass of a path that comes back near itself.
  const double lo = std::max(0.0, progress_ - 0.5), hi = std::min(total_, progress_ + 3.0);
  double best_s = progress_, best_d = (point_at(progress_) - p).squaredNorm();
  for (std::size_t i = 1; i < path_.size(); ++i) {
    if (cumulative_[i] < lo || cumulative_[i - 1] > hi) continue;
    const Vec2 a = path_[i - 1], e = path_[i] - path_[i - 1];
    const double len2 = e.squaredNorm();
    const double f = len2 > 0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
    const double s = std::clamp(cumulative_[i - 1] + f * std::sqrt(len2), lo, hi);
    const double d = (point_at(s) - p).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best_s = s;
    }
  }
  progress_ = std::max(progress_, best_s);
}

Velocity PathFollower::command(const Pose2& pose, const Velocity& current, double stop_in, double dt) {
  update_progress(pose.translation());
  if (remaining() < kArrived) finished_ = true;
  const double dv = options_.acceleration * dt, dw = options_.turn_acceleration * dt;
  const double stop = std::min(stop_in, finished_ ? 0.0 : remaining());
  auto limited = [&](double v, double w) { return Velocity{std::clamp(v, 0.0, stop / dt), w}; };
  if (finished_) return limited(approach(current.v, 0, dv), approach(current.w, 0, dw));

  const Vec2 target = point_at(progress_ + options_.lookahead);
  const Vec2 local = pose.inverse().apply(target);
  const double heading_error = std::atan2(local.y(), local.x());
  const bool standing = current.v == 0;
  if (std::abs(heading_error) > deg2rad(options_.turn_in_place_deg) ||
      (standing && std::abs(heading_error) > 0.3)) {
    // Brake while already turning towards the path (so braking does not carry the robot straight on),
    // then turn on the spot.
    const double w =
        std::copysign(std::min(options_.max_turn_rate, 2.0 * std::abs(heading_error)), heading_error);
    return limited(approach(current.v, 0, dv), approach(current.w, w, dw));
  }
  // Pure pursuit: the arc through the lookahead point, curvature 2 y / D^2.
  const double d2 = std::max(local.squaredNorm(), 0.09);
  const double curvature = 2.0 * local.y() / d2;
  double v = std::min({options_.speed, std::sqrt(2.0 * options_.acceleration * stop),
                       options_.max_turn_rate / std::max(std::abs(curvature), 1e-9)});
  const Velocity out = limited(approach(current.v, v, dv), 0);
  return {out.v, out.v * curvature};
}

}  // namespace lineloc::sim
