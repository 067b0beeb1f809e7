// The bounded lock-free hand-over of odometry increments from the CAN thread to their consumer
// (DESIGN.md §2): boost's single-producer single-consumer ring, allocation-free after construction. A full
// queue refuses the increment (the driver counts it as a drop) rather than blocking the driver thread.
#pragma once

#include <boost/lockfree/spsc_queue.hpp>

#include "drivers/can_odometry/tick_integrator.hpp"

namespace lineloc::drivers {

class OdometryQueue {
 public:
  static constexpr std::size_t kCapacity = 1024;  // ~10 s at 100 Hz: a stalled consumer, not jitter

  // Producer thread only. False when full.
  bool push(const OdometryIncrement& increment) { return queue_.push(increment); }
  // Consumer thread only. False when empty.
  bool pop(OdometryIncrement& increment) { return queue_.pop(increment); }

 private:
  boost::lockfree::spsc_queue<OdometryIncrement, boost::lockfree::capacity<kCapacity>> queue_;
};

}  // namespace lineloc::drivers
