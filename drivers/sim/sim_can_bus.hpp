// A simulated CAN bus for the odometry driver: serves a SOCK_SEQPACKET unix socket (the driver opens it as
// `unix:PATH`) and sends 16-byte struct can_frame datagrams from a CanFrameSource at a configured rate, with
// faults on demand: random drops (seeded), error frames, bus-off (an error frame, silence, then a restart
// notice), silence, and hanging up. One client at a time; after a hang-up it waits for the next one.
//
// Thread context: the bus runs its own thread between start() and stop(); the fault and counter methods
// may be called from any thread.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>

#include "core/common/result.hpp"
#include "drivers/sim/can_frame_source.hpp"

namespace lineloc::drivers::sim {

struct SimCanBusOptions {
  std::string socket_path;      // created (a stale socket file is replaced) and removed on stop
  double rate_hz = 100.0;       // frames per second; 0 = as fast as the client reads (no loss, backpressure)
  double drop_probability = 0;  // each source frame is lost with this probability...
  uint64_t seed = 1;            // ...drawn from this seed
  // 0: frames go out from when a client connects, one period apart, and a stalled bus does not catch up.
  // Otherwise (monotonic ns; needs rate_hz > 0) the bus is clocked like the wheels: source frame k belongs
  // to epoch_ns + k / rate_hz whether or not anyone listens. Frames due while no client is connected (or
  // the bus is silent or off) are taken from the source and lost, and a bus thread that falls behind sends
  // its backlog at once, so the frame sent at time t always carries the wheels' state at step
  // floor((t - epoch_ns) * rate_hz) or earlier (drivers/sim/sim_robot.hpp keeps its truth on this clock).
  int64_t epoch_ns = 0;
};

class SimCanBus {
 public:
  static Result<std::unique_ptr<SimCanBus>> start(const SimCanBusOptions& options,
                                                  std::unique_ptr<CanFrameSource> source);
  SimCanBus(const SimCanBus&) = delete;
  SimCanBus& operator=(const SimCanBus&) = delete;
  ~SimCanBus() { stop(); }
  void stop();  // joins the thread; idempotent

  // Faults, applied before the next frame.
  void inject_error_frame(uint32_t error_class, uint8_t controller_detail = 0);
  void bus_off(double seconds);  // CAN_ERR_BUSOFF, `seconds` without frames, then CAN_ERR_RESTARTED
  void silence(double seconds);  // no frames for `seconds` (the wheels keep turning: the source advances)
  void hang_up();                // close the client's connection

  uint64_t frames_sent() const { return sent_.load(std::memory_order_relaxed); }
  uint64_t frames_dropped() const { return dropped_.load(std::memory_order_relaxed); }
  uint64_t error_frames_sent() const { return error_frames_.load(std::memory_order_relaxed); }
  uint64_t connections() const { return connections_.load(std::memory_order_relaxed); }
  bool source_exhausted() const { return exhausted_.load(std::memory_order_relaxed); }
  // Source frames taken so far (sent, lost or waiting to be sent): on a clocked bus, frame k is source
  // frame k of its timeline.
  uint64_t frames_taken() const { return taken_.load(std::memory_order_relaxed); }
  const std::string& socket_path() const { return options_.socket_path; }

 private:
  SimCanBus(const SimCanBusOptions& options, std::unique_ptr<CanFrameSource> source, int listen_fd);
  void run();

  SimCanBusOptions options_;
  std::unique_ptr<CanFrameSource> source_;
  int listen_fd_;
  std::thread thread_;
  std::atomic<bool> stop_{false};
  std::atomic<uint64_t> pending_error_{0};  // error class << 8 | controller detail, 0 = none
  std::atomic<int64_t> bus_off_request_ns_{0};
  std::atomic<int64_t> silence_until_ns_{0};
  std::atomic<bool> hang_up_{false};
  std::atomic<uint64_t> sent_{0}, dropped_{0}, error_frames_{0}, connections_{0};
  std::atomic<bool> exhausted_{false};
  std::atomic<uint64_t> taken_{0};
};

}  // namespace lineloc::drivers::sim
