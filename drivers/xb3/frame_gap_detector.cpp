#include "drivers/xb3/frame_gap_detector.hpp"

namespace lineloc::drivers {

uint64_t FrameGapDetector::on_frame(int64_t timestamp_ns) {
  const int64_t last = last_ns_;
  last_ns_ = timestamp_ns;
  if (period_ns_ <= 0 || last == 0 || timestamp_ns <= last) return 0;
  const int64_t gap = timestamp_ns - last;
  if (2 * gap < 3 * period_ns_) return 0;
  // Round to whole periods: k periods apart = k - 1 frames missing.
  const int64_t periods = (gap + period_ns_ / 2) / period_ns_;
  return static_cast<uint64_t>(periods - 1);
}

}  // namespace lineloc::drivers
