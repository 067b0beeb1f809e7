// The simulated robot's one clock: step k of the route (lineloc::sim::kSimStep, 100 Hz) happens at
// monotonic time epoch_ns + k * step_ns, the time the clocked simulated CAN bus (SimCanBus with epoch_ns)
// sends the frame carrying the wheel counters after step k. The truth follows this clock, not the frames
// actually sent: while the bus is silent, off or unheard the wheels keep turning. Pure and immutable after
// construction, so any thread may ask it.
#pragma once

#include <cstdint>
#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc::drivers::sim {

class SimTimeline {
 public:
  // `after_step[k]` is the true pose after step k + 1; before the first step the robot stands at `start`.
  SimTimeline(int64_t epoch_ns, int64_t step_ns, const Pose2& start, std::vector<Pose2> after_step);

  int64_t epoch_ns() const { return epoch_ns_; }
  int64_t step_ns() const { return step_ns_; }
  int64_t steps() const { return static_cast<int64_t>(after_step_.size()); }
  // The monotonic time of step k (0 = the start, `steps()` = the end of the route).
  int64_t time_of_step(int64_t k) const { return epoch_ns_ + k * step_ns_; }
  // The last step at or before t: 0 before the epoch, steps() once the route is over.
  int64_t step_at(int64_t t_ns) const;
  // The true pose after `step_at(t_ns)` steps: the pose the bus's frame of that step describes.
  const Pose2& pose_after_steps(int64_t k) const;
  const Pose2& pose_at(int64_t t_ns) const { return pose_after_steps(step_at(t_ns)); }
  bool finished(int64_t t_ns) const { return t_ns >= time_of_step(steps()); }

 private:
  int64_t epoch_ns_;
  int64_t step_ns_;
  Pose2 start_;
  std::vector<Pose2> after_step_;
};

}  // namespace lineloc::drivers::sim
