#include "sim/odometry/wheel_odometry.hpp"

#include <cmath>

#include "core/geometry/arc_odometry.hpp"

namespace lineloc::sim {

Status check_odometry_options(const OdometryOptions& o) {
  if (!(o.track_width > 0)) return Error{"odometry: the track width must be > 0"};
  if (!(o.scale_error >= 0 && o.scale_error < 0.5)) return Error{"odometry: scale error must be in [0, 0.5)"};
  if (!(o.differential_error >= 0 && o.differential_error < 0.5)) {
    return Error{"odometry: differential scale error must be in [0, 0.5)"};
  }
  if (!(o.track_error >= 0 && o.track_error < 0.5)) return Error{"odometry: track error must be in [0, 0.5)"};
  if (!(o.noise >= 0)) return Error{"odometry: noise must be >= 0"};
  return ok_status();
}

WheelOdometry::WheelOdometry(const OdometryOptions& options, Rng rng)
    : options_(options), rng_(std::move(rng)) {
  const double common = uniform(rng_, -options.scale_error, options.scale_error);
  const double differential = uniform(rng_, -options.differential_error, options.differential_error);
  left_scale_ = 1.0 + common - 0.5 * differential;
  right_scale_ = 1.0 + common + 0.5 * differential;
  assumed_track_ = options.track_width * (1.0 + uniform(rng_, -options.track_error, options.track_error));
}

const Pose2& WheelOdometry::step(double true_left, double true_right) {
  // Noise variance proportional to the distance rolled: independent of the step size, zero at rest.
  const double left =
      left_scale_ * true_left + gaussian(rng_, options_.noise * std::sqrt(std::abs(true_left)));
  const double right =
      right_scale_ * true_right + gaussian(rng_, options_.noise * std::sqrt(std::abs(true_right)));
  last_measured_ = {left, right};
  pose_ = integrate_arc(pose_, left, right, assumed_track_);
  return pose_;
}

WheelTravel wheel_travel(double v, double w, double dt, double track_width) {
  return {(v - 0.5 * w * track_width) * dt, (v + 0.5 * w * track_width) * dt};
}

}  // namespace lineloc::sim
