#include "drivers/sim/rendered_camera_source.hpp"
#include "drivers/sim/sleep_until.hpp"

#include <time.h>

#include <string>

namespace lineloc::drivers::sim {
namespace {

constexpr const char* kRenderedCameraWhere = "sim-render camera";

}  // namespace

Status check_rendered_camera_options(const RenderedCameraOptions& o) {
  if (!o.world) return Error{std::string(kRenderedCameraWhere) + ": no world to render"};
  if (!o.true_pose || !o.true_head) {
    return Error{std::string(kRenderedCameraWhere) +
                 ": the true-pose and true-head callbacks are both required"};
  }
  if (o.frames_per_light < 1)
    return Error{std::string(kRenderedCameraWhere) + ": frames_per_light must be >= 1"};
  if (Status s = lineloc::sim::check_render_options(o.render); !s) {
    return Error{std::string(kRenderedCameraWhere) + ": " + s.error().message};
  }
  return lineloc::sim::check_renderable(o.camera, std::string(kRenderedCameraWhere) + ": camera");
}

RenderedCameraSource::RenderedCameraSource(RenderedCameraOptions options) : options_(std::move(options)) {}

Status RenderedCameraSource::do_configure(const CameraConfig& config) {
  if (Status s = check_rendered_camera_options(options_); !s) return s;
  const RawFrameLayout& l = config.layout;
  if (l.coding != ColourCoding::kRgb8) {
    return Error{std::string(kRenderedCameraWhere) + ": coding " + to_string(l.coding) +
                 " is not rendered (the renderer draws all three sensors: use RGB8)"};
  }
  const cv::Size size = options_.camera.image_size;
  if (l.width != size.width || l.height != size.height) {
    return Error{std::string(kRenderedCameraWhere) + ": layout " + std::to_string(l.width) + "x" +
                 std::to_string(l.height) + " differs from the camera description's image_size " +
                 std::to_string(size.width) + "x" + std::to_string(size.height)};
  }
  // The configured byte -> sensor map decides where each sensor's bytes go, as on the real camera.
  CameraDescription camera = options_.camera;
  camera.sensor_bytes.assign(l.sensors.byte_to_sensor.begin(), l.sensors.byte_to_sensor.end());
  auto renderer = lineloc::sim::WorldRenderer::create(*options_.world, camera, options_.render, options_.seed,
                                                      std::string(kRenderedCameraWhere) + ": camera");
  if (!renderer) return renderer.error();
  renderer_ = std::move(*renderer);
  period_ns_ = static_cast<int64_t>(1e9 / config.rate_hz + 0.5);
  return ok_status();
}

Status RenderedCameraSource::do_start() {
  if (!renderer_) return Error{std::string(kRenderedCameraWhere) + ": start before configure"};
  last_exposure_ns_ = 0;
  return ok_status();
}

FrameStatus RenderedCameraSource::do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer,
                                                DeviceFrame& frame) {
  const int64_t now = monotonic_ns();
  const int64_t exposure = last_exposure_ns_ == 0 ? now : std::max(now, last_exposure_ns_ + period_ns_);
  if (exposure > deadline_ns) {
    sleep_until(deadline_ns);
    return FrameStatus::kTimeout;
  }
  if (exposure > now) sleep_until(exposure);
  for (uint32_t pending = drops_pending_.load(std::memory_order_relaxed); pending > 0;) {
    if (drops_pending_.compare_exchange_weak(pending, pending - 1, std::memory_order_relaxed)) {
      last_exposure_ns_ = exposure;  // the frame existed; it just never arrived
      mutable_stats().driver.drops.fetch_add(1, std::memory_order_relaxed);
      return FrameStatus::kTimeout;
    }
  }
  const HeadAngles head = options_.true_head(exposure);
  lineloc::sim::ViewRequest request;
  request.pose = options_.true_pose(exposure);
  request.pan = head.pan;
  request.tilt = head.tilt;
  request.scan = frames_ / static_cast<uint64_t>(options_.frames_per_light);
  request.view = static_cast<int>(frames_ % static_cast<uint64_t>(options_.frames_per_light));
  renderer_->render_raw(request, buffer);
  ++frames_;
  last_exposure_ns_ = exposure;
  frame.timestamp_ns = exposure;
  frame.corrupt = false;
  return FrameStatus::kOk;
}

}  // namespace lineloc::drivers::sim
