// Simulated wheel odometry: true wheel travel corrupted the way real encoders and tyres corrupt it, then
// dead-reckoned with the exact arc model like the CAN driver does. Errors: a common scale error (tyre
// radius), a left/right scale difference (the main source of heading drift on straight runs), a wrong
// track width (turns are over- or under-counted) and random per-wheel noise growing with distance.
#pragma once

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "sim/common/random_streams.hpp"

namespace lineloc::sim {

struct OdometryOptions {
  double track_width = 0.56;          // metres between the wheel contact points (the true robot)
  double scale_error = 0.015;         // common wheel scale error, uniform in [-e, e]
  double differential_error = 0.004;  // right minus left scale error, uniform in [-e, e]
  double track_error = 0.015;         // relative error of the track width the odometry assumes, [-e, e]
  double noise = 0.002;               // per-wheel random travel error, metres per sqrt(metre) rolled
};

Status check_odometry_options(const OdometryOptions& options);

class WheelOdometry {
 public:
  // Draws the systematic errors from `rng`, which it keeps for the per-step noise.
  WheelOdometry(const OdometryOptions& options, Rng rng);

  // One small step (a few centiseconds) of true wheel travel, metres; returns the odometry pose (odom frame,
  // identity at the start).
  const Pose2& step(double true_left, double true_right);
  const Pose2& pose() const { return pose_; }
  // The wheel travel the encoders measured in the last step (scale errors and noise applied): what a CAN
  // odometry device counts in ticks.
  struct Travel {
    double left = 0;
    double right = 0;
  };
  const Travel& last_measured() const { return last_measured_; }

  double left_scale() const { return left_scale_; }
  double right_scale() const { return right_scale_; }
  double assumed_track_width() const { return assumed_track_; }

 private:
  OdometryOptions options_;
  Rng rng_;
  double left_scale_ = 1;
  double right_scale_ = 1;
  double assumed_track_ = 0;
  Pose2 pose_;
  Travel last_measured_;
};

// Wheel travel of a differential-drive base moving at (v, w) for dt seconds.
struct WheelTravel {
  double left = 0;
  double right = 0;
};
WheelTravel wheel_travel(double v, double w, double dt, double track_width);

}  // namespace lineloc::sim
