// What the simulated CAN bus puts on the wire, one frame at a time: wheel ticks along a simulated route
// (RouteTickSource), or anything a test wants (sequence-numbered payloads).
#pragma once

#include <linux/can.h>

namespace lineloc::drivers::sim {

class CanFrameSource {
 public:
  virtual ~CanFrameSource() = default;
  // The next frame; false when the source is exhausted (the bus then falls silent).
  virtual bool next(can_frame& frame) = 0;
};

}  // namespace lineloc::drivers::sim
