// The pan-tilt thread: starts and homes the Biclops (retrying while the head is absent), then runs each
// requested sweep: at every stop, once the head has settled, it asks the camera thread for a frame and waits
// for it before moving on. A stop whose capture failed, a move that failed or a head that hung up ends the
// sweep as failed, with the reason, so the acquisition thread can try again once the head is back.
#include <spdlog/spdlog.h>

#include <cstdio>

#include "daemon/devices.hpp"
#include "daemon/linelocd.hpp"

namespace lineloc::daemon {

namespace {

void set_reason(SweepDone& done, const std::string& why) {
  std::snprintf(done.reason.data(), done.reason.size(), "%s", why.c_str());
}

}  // namespace

void Linelocd::pantilt_thread() {
  auto& head = devices_->pantilt();
  if (Status s = head.configure(devices_->pantilt_options()); !s.ok()) {
    spdlog::error("pantilt: {}", s.error().message);
    return;
  }
  bool reported = false;
  // How long a stop may wait for its frame: every attempt's timeout, plus slack for the handover.
  const double capture_wait_s = config_.camera.frame_timeout * config_.camera.view_attempts + 2.0;
  while (!stopping()) {
    beat(ThreadId::kPanTilt);
    if (head.lifecycle() != drivers::Lifecycle::kRunning || !head.homed()) {
      Status s = head.lifecycle() == drivers::Lifecycle::kRunning ? ok_status() : head.start();
      if (s.ok()) {
        auto homed = head.home();
        if (!homed.ok()) s = homed.error();
      }
      if (!s.ok()) {
        if (!reported) spdlog::warn("pantilt: {} (retrying)", s.error().message);
        reported = true;
        if (head.lifecycle() == drivers::Lifecycle::kRunning) head.stop();
        drivers::sleep_for_s(0.5);
        continue;
      }
      reported = false;
      spdlog::info("pantilt: homed");
    }
    if (!sweep_requests_.wait(200)) continue;
    SweepRequest req;
    while (sweep_requests_.pop(req)) {
      SweepDone done;
      done.sweep = req.sweep;
      bool captures_ok = true;
      std::string capture_error;
      const auto at_stop = [&](int stop, const drivers::biclops::PanTilt& actual) {
        beat(ThreadId::kPanTilt);
        if (!captures_ok) return;  // the sweep has failed already; let the head finish its travel
        CaptureRequest c{req.sweep, stop, actual.pan_deg, actual.tilt_deg, drivers::monotonic_ns()};
        if (!capture_requests_.push(c)) {
          captures_ok = false;
          capture_error = "capture request queue full";
          return;
        }
        const int64_t deadline = drivers::monotonic_ns() + static_cast<int64_t>(capture_wait_s * 1e9);
        for (;;) {
          CaptureDone d;
          bool got = false;
          while (capture_done_.pop(d)) {
            if (d.sweep == req.sweep && d.view == stop) got = true;
            if (got) break;
          }
          if (got) {
            if (!d.ok) {
              captures_ok = false;
              capture_error = "no frame at stop " + std::to_string(stop);
            }
            return;
          }
          if (stopping() || drivers::monotonic_ns() > deadline) {
            captures_ok = false;
            capture_error = "the camera did not answer at stop " + std::to_string(stop);
            return;
          }
          beat(ThreadId::kPanTilt);
          capture_done_.wait(100);
        }
      };
      auto swept = head.sweep(at_stop);
      if (!swept.ok()) {
        set_reason(done, "pan-tilt: " + swept.error().message);
      } else if (!captures_ok) {
        set_reason(done, "camera: " + capture_error);
      } else {
        done.ok = true;
      }
      if (!done.ok) spdlog::warn("sweep {} failed: {}", req.sweep, done.reason.data());
      sweep_done_.push(done);
      if (!swept.ok() && head.health() == drivers::Health::kDown) {
        // The head went away (hang-up): the link reconnects by itself; re-home only if the reply says so.
        drivers::sleep_for_s(0.2);
      }
    }
  }
  head.stop();
}

}  // namespace lineloc::daemon
