// Counts frames lost between two received ones from their device time stamps: a camera running at a fixed
// rate stamps frames one period apart, so a gap of k periods means k - 1 frames never arrived (the DMA ring
// overran, the bus dropped packets, or a frame was never completed). Pure; shared by every camera source.
#pragma once

#include <cstdint>

namespace lineloc::drivers {

class FrameGapDetector {
 public:
  // `period_ns` <= 0 disables detection (sources without a fixed rate, e.g. replayed scans).
  explicit FrameGapDetector(int64_t period_ns = 0) : period_ns_(period_ns) {}

  // Frames lost before the frame stamped `timestamp_ns`. Gaps under 1.5 periods are jitter, not a loss; a
  // time stamp that goes backwards (clock reset, reconnect) restarts the reference and counts nothing.
  uint64_t on_frame(int64_t timestamp_ns);
  void reset() { last_ns_ = 0; }

 private:
  int64_t period_ns_;
  int64_t last_ns_ = 0;
};

}  // namespace lineloc::drivers
