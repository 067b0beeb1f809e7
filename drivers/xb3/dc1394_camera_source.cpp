#include "drivers/xb3/dc1394_camera_source.hpp"

#include <poll.h>
#include <time.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

namespace lineloc::drivers {
namespace {

constexpr int64_t kMinBackoffNs = 100'000'000;
constexpr int64_t kMaxBackoffNs = 5'000'000'000;
// Without a frame for this many periods the camera is taken as lost (a stalled ISO stream does not always
// raise POLLERR).
constexpr int64_t kStallPeriods = 30;

int64_t realtime_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleep_until(int64_t t_ns) {
  const timespec ts{static_cast<time_t>(t_ns / 1'000'000'000), static_cast<long>(t_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace

Dc1394CameraSource::~Dc1394CameraSource() { do_stop(); }

Status Dc1394CameraSource::do_configure(const CameraConfig& config) {
  if (!context_) context_.reset(dc1394_new());
  if (!context_) return Error{"libdc1394: cannot start (no IEEE-1394 or USB IIDC support on this machine)"};
  layout_ = config.layout;
  return ok_status();
}

Status Dc1394CameraSource::open_camera() {
  auto camera = find_xb3(context_.get(), guid_);
  if (!camera) return camera.error();
  if (Status s = configure_format7(camera->get(), layout_); !s) return s;
  auto registers = read_xb3_registers(camera->get());
  if (!registers) return registers.error();
  auto capture = start_capture(camera->get());
  if (!capture) return capture.error();
  guid_ = (*camera)->guid;
  registers_ = std::move(*registers);
  camera_ = std::move(*camera);
  capture_ = std::move(*capture);
  last_frame_ns_ = monotonic_ns();
  return ok_status();
}

Status Dc1394CameraSource::do_start() {
  Status s = open_camera();
  if (s) return s;
  // Start-up recovery: a previous process may have left the bus with ISO resources allocated.
  if (auto camera = find_xb3(context_.get(), guid_); camera) dc1394_reset_bus(camera->get());
  return open_camera();
}

void Dc1394CameraSource::do_stop() {
  capture_.reset();
  camera_.reset();
}

void Dc1394CameraSource::lose_camera(const char* why) {
  set_error(std::string("dc1394: ") + why + (guid_ ? "; reconnecting" : ""));
  capture_.reset();
  if (camera_) dc1394_reset_bus(camera_.get());
  camera_.reset();
  set_health(Health::kDown);
  backoff_ns_ = std::clamp(backoff_ns_ * 2, kMinBackoffNs, kMaxBackoffNs);
  reconnect_at_ns_ = monotonic_ns() + backoff_ns_;
}

FrameStatus Dc1394CameraSource::try_reconnect(int64_t deadline_ns) {
  if (reconnect_at_ns_ > deadline_ns) {
    sleep_until(deadline_ns);
    return FrameStatus::kTimeout;
  }
  sleep_until(reconnect_at_ns_);
  if (Status s = open_camera(); !s) {
    set_error(s.error().message);
    backoff_ns_ = std::clamp(backoff_ns_ * 2, kMinBackoffNs, kMaxBackoffNs);
    reconnect_at_ns_ = monotonic_ns() + backoff_ns_;
    return FrameStatus::kTimeout;
  }
  backoff_ns_ = 0;
  mutable_stats().driver.reconnects.fetch_add(1, std::memory_order_relaxed);
  set_health(Health::kOk);
  return FrameStatus::kTimeout;  // the stream has only just started; the next call waits for a frame
}

FrameStatus Dc1394CameraSource::do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer,
                                              DeviceFrame& frame) {
  if (!capture_) return try_reconnect(deadline_ns);
  const int64_t period_ns = static_cast<int64_t>(1e9 / config().rate_hz);
  pollfd pfd{dc1394_capture_get_fileno(camera_.get()), POLLIN, 0};
  while (true) {
    const int64_t now = monotonic_ns();
    if (now - last_frame_ns_ > kStallPeriods * period_ns) {
      lose_camera("no frame for 30 periods");
      return FrameStatus::kDeviceError;
    }
    const int64_t wait_ns = std::max<int64_t>(0, deadline_ns - now);
    const int n = poll(&pfd, 1, static_cast<int>((wait_ns + 999'999) / 1'000'000));
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      lose_camera(std::strerror(errno));
      return FrameStatus::kDeviceError;
    }
    if (n == 0) {
      if (monotonic_ns() - last_frame_ns_ > 2 * period_ns) set_health(Health::kDegraded);
      return FrameStatus::kTimeout;
    }
    if (pfd.revents & (POLLERR | POLLHUP | POLLNVAL)) {
      lose_camera("capture fd reported an error or hang-up");
      return FrameStatus::kDeviceError;
    }
    const FrameStatus status = dequeue_into(buffer, frame);
    if (status != FrameStatus::kTimeout) return status;  // kTimeout here = woken with nothing queued
  }
}

FrameStatus Dc1394CameraSource::dequeue_into(std::span<uint8_t> buffer, DeviceFrame& frame) {
  dc1394video_frame_t* dma = nullptr;
  if (dc1394_capture_dequeue(camera_.get(), DC1394_CAPTURE_POLICY_POLL, &dma) != DC1394_SUCCESS) {
    lose_camera("dequeue failed");
    return FrameStatus::kDeviceError;
  }
  if (dma == nullptr) return FrameStatus::kTimeout;
  const int64_t receipt = monotonic_ns();
  auto& stats = mutable_stats();
  if (dma->frames_behind > stats.max_frames_behind.load(std::memory_order_relaxed)) {
    stats.max_frames_behind.store(dma->frames_behind, std::memory_order_relaxed);
  }
  const bool short_frame = dma->image_bytes < buffer.size();
  frame.corrupt = short_frame || dc1394_capture_is_frame_corrupt(camera_.get(), dma) == DC1394_TRUE;
  if (!short_frame) std::memcpy(buffer.data(), dma->image, buffer.size());
  // libdc1394 stamps frames in microseconds of wall-clock time; move them onto the monotonic clock with the
  // offset between the two clocks now. 0 means this stack gives no stamp: the base uses the receipt time.
  frame.timestamp_ns =
      dma->timestamp == 0 ? 0 : static_cast<int64_t>(dma->timestamp) * 1000 + (receipt - realtime_ns());
  if (dc1394_capture_enqueue(camera_.get(), dma) != DC1394_SUCCESS) {
    lose_camera("enqueue failed");
    return FrameStatus::kDeviceError;
  }
  last_frame_ns_ = receipt;
  set_health(Health::kOk);
  return FrameStatus::kOk;
}

}  // namespace lineloc::drivers
