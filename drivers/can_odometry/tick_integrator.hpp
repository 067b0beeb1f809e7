// Turns successive tick-counter readings into odometry: per-wheel travel from the modular counter
// differences, then the exact arc model (core/geometry/arc_odometry.hpp), the same the simulator uses.
// Pure and allocation-free.
#pragma once

#include <cstdint>

#include "core/geometry/types.hpp"
#include "drivers/can_odometry/can_odometry_config.hpp"

namespace lineloc::drivers {

// The motion between two wheel-tick frames. `delta` is expressed in the frame of the pose at the previous
// reading (compose it onto that pose); `t_ns` is the device timestamp of the newer frame (monotonic).
struct OdometryIncrement {
  int64_t t_ns = 0;
  Pose2 delta;
  double d_left = 0;  // metres
  double d_right = 0;
  int64_t d_left_ticks = 0;
  int64_t d_right_ticks = 0;
  // Unix time the data belongs to when it is not now: a replayed session's own clock (its POSEs then carry
  // the session's times, comparable with its ground truth). 0: at t_ns on this machine's clock.
  double t_unix = 0;
};

class TickIntegrator {
 public:
  explicit TickIntegrator(const CanOdometryConfig& config) : config_(config) {}

  // The first reading only sets the reference and returns false; later ones fill `out` and return true.
  bool update(const TickCounts& counts, int64_t t_ns, OdometryIncrement& out);

  // The integrated pose in the odom frame (identity at the first reading).
  const Pose2& pose() const { return pose_; }
  bool has_reference() const { return has_reference_; }

 private:
  CanOdometryConfig config_;
  bool has_reference_ = false;
  TickCounts last_;
  Pose2 pose_;
};

}  // namespace lineloc::drivers
