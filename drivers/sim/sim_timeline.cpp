#include "drivers/sim/sim_timeline.hpp"

#include <algorithm>

namespace lineloc::drivers::sim {

SimTimeline::SimTimeline(int64_t epoch_ns, int64_t step_ns, const Pose2& start, std::vector<Pose2> after_step)
    : epoch_ns_(epoch_ns),
      step_ns_(std::max<int64_t>(1, step_ns)),
      start_(start),
      after_step_(std::move(after_step)) {}

int64_t SimTimeline::step_at(int64_t t_ns) const {
  if (t_ns <= epoch_ns_) return 0;
  return std::min((t_ns - epoch_ns_) / step_ns_, steps());
}

const Pose2& SimTimeline::pose_after_steps(int64_t k) const {
  if (k <= 0 || after_step_.empty()) return start_;
  return after_step_[static_cast<std::size_t>(std::min(k, steps()) - 1)];
}

}  // namespace lineloc::drivers::sim
