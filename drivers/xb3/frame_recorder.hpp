// Writes raw frames as the replay camera and sessions read them: DIR/frames/NNNNNN.ppm|pgm plus
// DIR/frames.txt. For tools and tests; it allocates and does file I/O, so it is not for the camera thread.
#pragma once

#include <filesystem>
#include <vector>

#include "core/common/result.hpp"
#include "core/session/session.hpp"
#include "drivers/xb3/frame_pool.hpp"

namespace lineloc::drivers {

class FrameRecorder {
 public:
  // `time_offset_s` is added to every frame's time stamp (RawFrame::timestamp_ns, CLOCK_MONOTONIC) in
  // frames.txt: a session's files share one clock, so a recorder that writes unix times elsewhere passes
  // unix minus monotonic time.
  explicit FrameRecorder(std::filesystem::path dir, double time_offset_s = 0)
      : dir_(std::move(dir)), time_offset_s_(time_offset_s) {}

  // Appends one frame, at RawFrame::timestamp_ns * 1e-9 + time_offset_s seconds.
  Status record(const RawFrame& frame, int scan = 0, int view = 0, double pan_deg = 0, double tilt_deg = 0);
  // Writes frames.txt (again) with every frame recorded so far.
  Status finish();
  std::size_t frames() const { return entries_.size(); }

 private:
  std::filesystem::path dir_;
  double time_offset_s_ = 0;
  std::vector<FrameEntry> entries_;
};

}  // namespace lineloc::drivers
