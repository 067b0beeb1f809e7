#include "drivers/can_odometry/tick_integrator.hpp"

#include "core/geometry/arc_odometry.hpp"

namespace lineloc::drivers {

bool TickIntegrator::update(const TickCounts& counts, int64_t t_ns, OdometryIncrement& out) {
  if (!has_reference_) {
    has_reference_ = true;
    last_ = counts;
    return false;
  }
  out.t_ns = t_ns;
  out.d_left_ticks = counter_delta(last_.left, counts.left, config_.layout.left);
  out.d_right_ticks = counter_delta(last_.right, counts.right, config_.layout.right);
  out.d_left = static_cast<double>(out.d_left_ticks) / config_.ticks_per_metre_left;
  out.d_right = static_cast<double>(out.d_right_ticks) / config_.ticks_per_metre_right;
  out.delta = integrate_arc(Pose2{}, out.d_left, out.d_right, config_.track_width);
  // Integrate the pose from the wheel travels directly rather than composing `delta`: bit-identical to
  // what the simulator's odometry computes from the same travels.
  pose_ = integrate_arc(pose_, out.d_left, out.d_right, config_.track_width);
  last_ = counts;
  return true;
}

}  // namespace lineloc::drivers
