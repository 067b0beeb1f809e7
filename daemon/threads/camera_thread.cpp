// The camera thread: serves capture requests from the pan-tilt thread. For each it takes the first good frame
// stamped after the head settled, retrying failed captures (a dropped or corrupt frame, a timeout) up to
// camera.view_attempts times; the frame goes to the acquisition thread as a pooled lease, and the pan-tilt
// thread learns the stop is done either way.
#include <spdlog/spdlog.h>

#include <chrono>

#include "core/camera/camera_description.hpp"
#include "daemon/devices.hpp"
#include "daemon/linelocd.hpp"

namespace lineloc::daemon {

void Linelocd::camera_thread() {
  auto& camera = devices_->camera();
  drivers::CameraConfig cc;
  cc.layout = frame_layout_;
  cc.rate_hz = config_.camera.rate_hz;
  cc.pool_buffers = config_.camera.pool_buffers;
  bool reported = false;
  const auto timeout = std::chrono::milliseconds(static_cast<int>(config_.camera.frame_timeout * 1000));
  while (!stopping()) {
    beat(ThreadId::kCamera);
    if (camera.lifecycle() != drivers::Lifecycle::kRunning) {
      Status s = camera.lifecycle() == drivers::Lifecycle::kUnconfigured ? camera.configure(cc) : ok_status();
      if (s.ok()) s = camera.start();
      if (!s.ok()) {
        if (!reported) spdlog::warn("camera: {} (retrying)", s.error().message);
        reported = true;
        drivers::sleep_for_s(0.5);
        continue;
      }
      spdlog::info("camera: {} started", camera.kind());
    }
    if (!capture_requests_.wait(200)) continue;
    CaptureRequest req;
    while (capture_requests_.pop(req)) {
      CapturedView view;
      view.sweep = req.sweep;
      view.view = req.view;
      view.pan_deg = req.pan_deg;
      view.tilt_deg = req.tilt_deg;
      int attempts = 0;
      while (attempts < config_.camera.view_attempts && !stopping()) {
        beat(ThreadId::kCamera);
        drivers::FrameLease lease;
        const auto st = camera.next_frame(timeout, lease);
        if (st == drivers::FrameStatus::kOk) {
          if (lease.frame().timestamp_ns < req.after_ns) continue;  // taken before the head settled
          view.lease = std::move(lease);
          break;
        }
        ++attempts;
        counters_.view_retries.fetch_add(1, std::memory_order_relaxed);
        spdlog::warn("camera: view {} of sweep {}: {} (attempt {} of {})", req.view, req.sweep,
                     drivers::to_string(st), attempts, config_.camera.view_attempts);
      }
      const bool ok = static_cast<bool>(view.lease);
      if (ok && !views_.push(std::move(view))) {
        spdlog::error("camera: the acquisition is behind (views queue full); view {} dropped", req.view);
      }
      capture_done_.push(CaptureDone{req.sweep, req.view, ok});
    }
  }
  camera.stop();
}

}  // namespace lineloc::daemon
