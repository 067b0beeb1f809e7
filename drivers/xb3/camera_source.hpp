// The camera behind one interface (libcamera style, DESIGN.md §6): the real XB3 on libdc1394, a simulated
// camera and a replay of recorded frames swap by one configuration string (drivers/sim/camera_sources.hpp).
// No exceptions cross it: calls return a Status or a FrameStatus, and last_error() says why.
//
// Thread context: configure, start, stop and next_frame from one thread (the camera thread); lifecycle(),
// health() and stats() from any thread; a FrameLease may be released on any thread.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <string>

#include "core/camera/raw_frame_layout.hpp"
#include "core/common/result.hpp"
#include "drivers/common/health.hpp"
#include "drivers/xb3/frame_gap_detector.hpp"
#include "drivers/xb3/frame_pool.hpp"

namespace lineloc::drivers {

struct CameraConfig {
  RawFrameLayout layout;  // coding, ROI size and which byte is which sensor
  double rate_hz = 15.0;  // the camera's frame rate; time stamp gaps of 1.5 periods and more count as drops
  int pool_buffers = 4;   // frames that may be held by consumers at once (1..FramePool::kMaxBuffers)
};

enum class FrameStatus {
  kOk,             // `out` holds a frame
  kTimeout,        // no frame within the timeout (the device may be reconnecting: see health())
  kPoolExhausted,  // every pool buffer is leased; the consumer is behind
  kEnded,          // a finite source (replay) has no more frames
  kDeviceError,    // the device failed; the source recovers on later calls where it can
  kNotRunning,     // start() has not succeeded
};
const char* to_string(FrameStatus status);

// Counters beyond the common ones: corrupt frames are also counted as errors, pool exhaustion as nothing
// else (the frame it would have taken shows up later as a time stamp gap, i.e. a drop).
struct CameraStats {
  DriverCounters driver;
  std::atomic<uint64_t> corrupt{0};
  std::atomic<uint64_t> pool_exhausted{0};
  std::atomic<uint32_t> max_frames_behind{0};  // deepest backlog seen in the device's ring
};

class CameraSource {
 public:
  virtual ~CameraSource() = default;
  virtual const char* kind() const = 0;  // "dc1394", "sim", "replay"

  Status configure(const CameraConfig& config);
  Status start();
  void stop();  // idempotent; leases already out stay valid until released
  // Waits up to `timeout` for the next good frame. Corrupt frames are counted and skipped within the same
  // call. Allocation-free once started.
  FrameStatus next_frame(std::chrono::milliseconds timeout, FrameLease& out);

  Lifecycle lifecycle() const { return lifecycle_.load(std::memory_order_relaxed); }
  Health health() const { return health_.load(std::memory_order_relaxed); }
  const CameraStats& stats() const { return stats_; }
  const CameraConfig& config() const { return config_; }
  const std::string& last_error() const { return last_error_; }  // thread context: the camera thread
  std::string health_json() const;

 protected:
  // What an implementation reports for one received frame; it has written the bytes into `buffer`.
  struct DeviceFrame {
    int64_t timestamp_ns = 0;  // monotonic; 0 = the device gave none, use the time of receipt
    bool corrupt = false;
  };
  virtual Status do_configure(const CameraConfig& config) = 0;
  virtual Status do_start() = 0;
  virtual void do_stop() = 0;
  // Fills `buffer` (exactly expected_frame_bytes of the configured layout) with the next frame received
  // before `deadline_ns` (monotonic). Sets last_error_ when returning kDeviceError.
  virtual FrameStatus do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer, DeviceFrame& frame) = 0;
  // Period for drop detection; replay overrides it with 0 (recorded times are not a fixed rate).
  virtual int64_t gap_period_ns() const;

  void set_health(Health h) { health_.store(h, std::memory_order_relaxed); }
  void set_error(std::string message) { last_error_ = std::move(message); }
  CameraStats& mutable_stats() { return stats_; }

 private:
  CameraConfig config_;
  FramePool pool_;
  FrameGapDetector gaps_;
  uint64_t next_sequence_ = 0;
  std::atomic<Lifecycle> lifecycle_{Lifecycle::kUnconfigured};
  std::atomic<Health> health_{Health::kDown};
  CameraStats stats_;
  std::string last_error_;
};

}  // namespace lineloc::drivers
