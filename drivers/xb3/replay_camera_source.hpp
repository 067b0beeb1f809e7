// Recorded raw frames played back through the camera interface: a folder with frames.txt and the frame files
// it names (DESIGN.md §5, the session's frames/ layout; FrameRecorder writes it). Time stamps are the
// recorded ones. Paced, frames come at their recorded intervals; otherwise as fast as they are asked for.
#pragma once

#include <filesystem>
#include <vector>

#include "core/session/session.hpp"
#include "drivers/xb3/camera_source.hpp"

namespace lineloc::drivers {

class ReplayCameraSource : public CameraSource {
 public:
  explicit ReplayCameraSource(std::filesystem::path dir, bool paced = false)
      : dir_(std::move(dir)), paced_(paced) {}
  const char* kind() const override { return "replay"; }
  const std::vector<FrameEntry>& index() const { return frames_; }
  // The recorded frame the last delivered one came from (pan/tilt of its view), or nullptr before any.
  const FrameEntry* last_entry() const { return next_ == 0 ? nullptr : &frames_[next_ - 1]; }

 protected:
  Status do_configure(const CameraConfig& config) override;
  Status do_start() override;
  void do_stop() override {}
  FrameStatus do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer, DeviceFrame& frame) override;
  int64_t gap_period_ns() const override { return 0; }  // scans pause between sweeps: gaps are not losses

 private:
  std::filesystem::path dir_;
  bool paced_;
  std::vector<FrameEntry> frames_;
  RawFrameLayout layout_;
  std::size_t next_ = 0;
  int64_t start_ns_ = 0;
};

}  // namespace lineloc::drivers
