// Drives a differential-drive robot along a planned path like a real controller would: pure pursuit with a
// short lookahead (which rounds the path's corners), acceleration and turn-rate limits, turning in place
// when the path doubles back, and slowing down to stop exactly where it is told to (the next scan stop).
#pragma once

#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc::sim {

struct MotionOptions {
  double speed = 1.0;              // m/s cruise
  double acceleration = 0.5;       // m/s^2
  double max_turn_rate = 0.8;      // rad/s
  double turn_acceleration = 2.0;  // rad/s^2
  double lookahead = 1.2;          // metres
  double turn_in_place_deg = 60;   // heading error beyond which the robot stops and turns on the spot
};

struct Velocity {
  double v = 0;  // m/s
  double w = 0;  // rad/s
};

class PathFollower {
 public:
  PathFollower(std::vector<Vec2> path, const MotionOptions& options);

  // The command for the next `dt` seconds from `pose` at current velocity `current`; the robot covers at
  // most `stop_in` metres (it must stand there). Updates the progress along the path.
  Velocity command(const Pose2& pose, const Velocity& current, double stop_in, double dt);
  bool finished() const { return finished_; }
  double remaining() const { return total_ - progress_; }

 private:
  Vec2 point_at(double s) const;
  void update_progress(const Vec2& p);

  std::vector<Vec2> path_;
  std::vector<double> cumulative_;  // arc length at each vertex
  MotionOptions options_;
  double total_ = 0;
  double progress_ = 0;
  bool finished_ = false;
};

}  // namespace lineloc::sim
