#include "drivers/xb3/camera_source.hpp"

#include <nlohmann/json.hpp>

namespace lineloc::drivers {

const char* to_string(FrameStatus status) {
  switch (status) {
    case FrameStatus::kOk:
      return "ok";
    case FrameStatus::kTimeout:
      return "timeout";
    case FrameStatus::kPoolExhausted:
      return "pool exhausted";
    case FrameStatus::kEnded:
      return "ended";
    case FrameStatus::kDeviceError:
      return "device error";
    case FrameStatus::kNotRunning:
      return "not running";
  }
  return "unknown";
}

Status CameraSource::configure(const CameraConfig& config) {
  if (lifecycle() == Lifecycle::kRunning) return Error{std::string(kind()) + ": configure while running"};
  if (Status s = validate_layout(config.layout); !s)
    return Error{std::string(kind()) + ": " + s.error().message};
  if (!(config.rate_hz > 0)) return Error{std::string(kind()) + ": rate must be > 0 Hz"};
  if (config.pool_buffers < 1 || config.pool_buffers > FramePool::kMaxBuffers) {
    return Error{std::string(kind()) + ": pool_buffers must be 1.." + std::to_string(FramePool::kMaxBuffers)};
  }
  if (pool_.in_use() > 0) return Error{std::string(kind()) + ": configure while frames are still leased"};
  if (Status s = do_configure(config); !s) return s;
  config_ = config;
  pool_.allocate(config.pool_buffers, expected_frame_bytes(config.layout));
  lifecycle_.store(Lifecycle::kConfigured, std::memory_order_relaxed);
  return ok_status();
}

Status CameraSource::start() {
  const Lifecycle now = lifecycle();
  if (now == Lifecycle::kRunning) return ok_status();
  if (now == Lifecycle::kUnconfigured) return Error{std::string(kind()) + ": start before configure"};
  gaps_ = FrameGapDetector(gap_period_ns());
  if (Status s = do_start(); !s) {
    set_health(Health::kDown);
    return s;
  }
  set_health(Health::kOk);
  lifecycle_.store(Lifecycle::kRunning, std::memory_order_relaxed);
  return ok_status();
}

void CameraSource::stop() {
  if (lifecycle() != Lifecycle::kRunning) return;
  do_stop();
  lifecycle_.store(Lifecycle::kStopped, std::memory_order_relaxed);
  set_health(Health::kDown);
}

int64_t CameraSource::gap_period_ns() const { return static_cast<int64_t>(1e9 / config_.rate_hz + 0.5); }

FrameStatus CameraSource::next_frame(std::chrono::milliseconds timeout, FrameLease& out) {
  out.reset();
  if (lifecycle() != Lifecycle::kRunning) return FrameStatus::kNotRunning;
  const int index = pool_.acquire();
  if (index < 0) {
    stats_.pool_exhausted.fetch_add(1, std::memory_order_relaxed);
    return FrameStatus::kPoolExhausted;
  }
  const int64_t deadline = monotonic_ns() + std::chrono::nanoseconds(timeout).count();
  while (true) {
    DeviceFrame device;
    const FrameStatus status = do_next_frame(deadline, pool_.buffer(index), device);
    if (status != FrameStatus::kOk) {
      pool_.release(index);
      if (status == FrameStatus::kDeviceError) stats_.driver.errors.fetch_add(1, std::memory_order_relaxed);
      return status;
    }
    const int64_t now = monotonic_ns();
    const int64_t stamp = device.timestamp_ns != 0 ? device.timestamp_ns : now;
    const uint64_t lost = gaps_.on_frame(stamp);
    stats_.driver.drops.fetch_add(lost, std::memory_order_relaxed);
    next_sequence_ += lost;
    const uint64_t sequence = next_sequence_++;
    if (device.corrupt) {
      stats_.corrupt.fetch_add(1, std::memory_order_relaxed);
      stats_.driver.errors.fetch_add(1, std::memory_order_relaxed);
      continue;  // same buffer, same deadline
    }
    stats_.driver.note_data(now);
    const std::span<uint8_t> bytes = pool_.buffer(index);
    out = FrameLease(&pool_, index, RawFrame{sequence, stamp, config_.layout, {bytes.data(), bytes.size()}});
    return FrameStatus::kOk;
  }
}

std::string CameraSource::health_json() const {
  nlohmann::json j = nlohmann::json::parse(
      drivers::health_json(kind(), lifecycle(), health(), stats_.driver, monotonic_ns()));
  j["corrupt"] = stats_.corrupt.load(std::memory_order_relaxed);
  j["pool_exhausted"] = stats_.pool_exhausted.load(std::memory_order_relaxed);
  j["max_frames_behind"] = stats_.max_frames_behind.load(std::memory_order_relaxed);
  return j.dump();
}

}  // namespace lineloc::drivers
