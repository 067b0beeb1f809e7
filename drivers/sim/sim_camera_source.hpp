// The simulated XB3: the test pattern at the configured rate, stamped one period apart as the camera's bus
// clock would, with injectable faults. Paced (the default) it sleeps to each frame's time and, like the real
// 4-buffer DMA ring, loses frames the consumer is more than 4 periods late for; unpaced it returns frames at
// once on a virtual clock, so fault tests need not wait.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "drivers/xb3/camera_source.hpp"

namespace lineloc::drivers {

struct SimCameraOptions {
  std::vector<uint64_t> drop_frames;     // device frame numbers (0-based) lost before delivery
  std::vector<uint64_t> corrupt_frames;  // device frame numbers delivered damaged and flagged corrupt
  double drop_rate = 0;                  // further random losses and corruptions, seeded
  double corrupt_rate = 0;
  uint32_t seed = 1;
  bool paced = true;
  int ring_buffers = 4;  // paced: how late (in periods) a frame may be fetched before it is lost
};

class SimCameraSource : public CameraSource {
 public:
  explicit SimCameraSource(SimCameraOptions options = {});
  const char* kind() const override { return "sim"; }
  // Device frame numbers the simulator generated so far (delivered, lost or corrupt).
  uint64_t frames_generated() const { return next_frame_; }

 protected:
  Status do_configure(const CameraConfig& config) override;
  Status do_start() override;
  void do_stop() override {}
  FrameStatus do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer, DeviceFrame& frame) override;

 private:
  bool listed(const std::vector<uint64_t>& frames, uint64_t k) const;

  SimCameraOptions options_;
  std::vector<uint8_t> pattern_;  // rendered once at configure; frames are copies of it
  int64_t period_ns_ = 0;
  int64_t t0_ns_ = 0;
  uint64_t next_frame_ = 0;
  std::mt19937 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
};

}  // namespace lineloc::drivers
