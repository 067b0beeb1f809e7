// The real Bumblebee XB3 on libdc1394. Each frame is waited for with poll() on the capture fd (never a
// blocking dequeue), copied from its DMA buffer into the pool and the DMA buffer given straight back, so
// consumers holding frames never starve the camera's 4-buffer ring. On a device error the capture is torn
// down, the bus reset, and the camera found again by GUID with exponential backoff (0.1 s doubling to 5 s);
// meanwhile next_frame reports kTimeout and health() is down.
#pragma once

#include <memory>
#include <optional>

#include "drivers/xb3/camera_source.hpp"
#include "drivers/xb3/dc1394_xb3.hpp"

namespace lineloc::drivers {

class Dc1394CameraSource : public CameraSource {
 public:
  // `guid` picks one camera; without it the first "Bumblebee XB3" found, whose GUID is then kept so a
  // reconnect comes back to the same camera.
  explicit Dc1394CameraSource(std::optional<uint64_t> guid = std::nullopt) : guid_(guid) {}
  ~Dc1394CameraSource() override;
  const char* kind() const override { return "dc1394"; }

  std::optional<uint64_t> guid() const { return guid_; }
  const Xb3Registers& registers() const { return registers_; }

 protected:
  Status do_configure(const CameraConfig& config) override;
  Status do_start() override;
  void do_stop() override;
  FrameStatus do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer, DeviceFrame& frame) override;

 private:
  Status open_camera();               // find, configure, read registers, start capture
  void lose_camera(const char* why);  // tear down, reset the bus, schedule a reconnect
  FrameStatus try_reconnect(int64_t deadline_ns);
  FrameStatus dequeue_into(std::span<uint8_t> buffer, DeviceFrame& frame);

  std::optional<uint64_t> guid_;
  RawFrameLayout layout_;
  Xb3Registers registers_;
  // Declared so that destruction runs capture, camera, context: transmission off before the camera goes.
  Dc1394Context context_;
  Dc1394Camera camera_;
  std::unique_ptr<Dc1394Capture> capture_;
  int64_t reconnect_at_ns_ = 0;
  int64_t backoff_ns_ = 0;
  int64_t last_frame_ns_ = 0;
};

}  // namespace lineloc::drivers
