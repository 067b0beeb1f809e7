// Owning handles for libdc1394 objects, so that every exit path (error returns included) gives back what it
// took: ISO channel and bandwidth (transmission and capture), the camera, the library context.
#pragma once

#include <dc1394/dc1394.h>

#include <memory>

namespace lineloc::drivers {

struct Dc1394ContextDeleter {
  void operator()(dc1394_t* d) const { dc1394_free(d); }
};
struct Dc1394CameraDeleter {
  void operator()(dc1394camera_t* c) const { dc1394_camera_free(c); }
};
struct Dc1394ListDeleter {
  void operator()(dc1394camera_list_t* l) const { dc1394_camera_free_list(l); }
};
using Dc1394Context = std::unique_ptr<dc1394_t, Dc1394ContextDeleter>;
using Dc1394Camera = std::unique_ptr<dc1394camera_t, Dc1394CameraDeleter>;
using Dc1394CameraList = std::unique_ptr<dc1394camera_list_t, Dc1394ListDeleter>;

// A running capture: DMA buffers set up and transmission on. Destruction switches transmission off, then
// stops the capture, which releases the ISO channel and bandwidth.
class Dc1394Capture {
 public:
  explicit Dc1394Capture(dc1394camera_t* camera) : camera_(camera) {}
  Dc1394Capture(const Dc1394Capture&) = delete;
  Dc1394Capture& operator=(const Dc1394Capture&) = delete;
  ~Dc1394Capture() {
    dc1394_video_set_transmission(camera_, DC1394_OFF);
    dc1394_capture_stop(camera_);
  }
  dc1394camera_t* camera() const { return camera_; }

 private:
  dc1394camera_t* camera_;
};

}  // namespace lineloc::drivers
