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
  explicit FrameRecorder(std::filesystem::path dir) : dir_(std::move(dir)) {}

  // Appends one frame; `t` is its time stamp in seconds (RawFrame::timestamp_ns * 1e-9 by default).
  Status record(const RawFrame& frame, int scan = 0, int view = 0, double pan_deg = 0, double tilt_deg = 0);
  // Writes frames.txt (again) with every frame recorded so far.
  Status finish();
  std::size_t frames() const { return entries_.size(); }

 private:
  std::filesystem::path dir_;
  std::vector<FrameEntry> entries_;
};

}  // namespace lineloc::drivers
