// The CAN wheel-odometry driver: reads wheel-tick frames from a CanChannel, integrates them and hands each
// odometry increment to a sink (a callback, typically OdometryQueue::push). Lifecycle configure -> start ->
// stop; health from CanBusHealth; counters per drivers/common/health.hpp. When the link is lost (interface
// down, simulated bus gone) it reopens with exponential backoff, without blocking longer than asked.
// Frames lost in between cost nothing: the counters are cumulative, so the next frame carries the travel.
//
// Thread context: configure/start/spin_once/stop on the driver's thread; health(), lifecycle(),
// counters(), bus_counters(), health_json() and request_reconnect() from any thread. Never throws, never
// exits; the steady-state path (spin_once with frames flowing) does not allocate.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>

#include "drivers/can_odometry/can_bus_health.hpp"
#include "drivers/can_odometry/can_channel.hpp"
#include "drivers/can_odometry/can_odometry_config.hpp"
#include "drivers/can_odometry/tick_integrator.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::drivers {

// Returns false when it could not take the increment (e.g. a full queue): counted as a drop.
using OdometrySink = std::function<bool(const OdometryIncrement&)>;

struct ReconnectBackoff {
  int64_t initial_ns = 50'000'000;  // first retry after 50 ms...
  int64_t max_ns = 2'000'000'000;   // ...doubling up to 2 s
};

class CanOdometryDriver {
 public:
  Status configure(const CanOdometryConfig& config, OdometrySink sink, ReconnectBackoff backoff = {});
  // Opens the interface. On failure the driver stays configured and the error says why.
  Status start();
  void stop();

  // Waits at most `timeout_ms` for frames and processes those available (a bounded batch, so it returns
  // promptly under load); reconnects when it is time. Returns the number of increments delivered.
  int spin_once(int timeout_ms);
  // Close and reopen the interface at the start of the next spin_once, skipping any reconnect backoff
  // (any thread; e.g. the USB hotplug monitor when the USB-CAN adapter arrives or leaves). Noticed within
  // one spin_once timeout; a successful reopening counts in counters().reconnects.
  void request_reconnect() { reconnect_requested_.store(true, std::memory_order_release); }

  Lifecycle lifecycle() const { return lifecycle_.load(std::memory_order_relaxed); }
  Health health(int64_t now_ns) const;
  const DriverCounters& counters() const { return counters_; }
  CanBusCounters bus_counters() const;
  std::string health_json(int64_t now_ns) const;

  // Driver thread only.
  const Pose2& pose() const { return integrator_.pose(); }
  const std::string& last_error() const { return last_error_; }

 private:
  void handle_frame(const can_frame& frame, int64_t t_ns, int& delivered);
  void link_lost(int64_t now_ns);
  void try_reconnect(int64_t now_ns);

  CanOdometryConfig config_;
  OdometrySink sink_;
  ReconnectBackoff backoff_;
  CanChannel channel_;
  CanBusHealth bus_health_;
  TickIntegrator integrator_{CanOdometryConfig{}};
  DriverCounters counters_;
  std::atomic<Lifecycle> lifecycle_{Lifecycle::kUnconfigured};
  std::atomic<bool> reconnect_requested_{false};
  std::atomic<uint64_t> ignored_{0};  // other ids and remote frames (a unix: bus carries everything)
  uint64_t kernel_drops_seen_ = 0;
  int64_t retry_delay_ns_ = 0;
  int64_t next_retry_ns_ = 0;
  std::string last_error_;
};

}  // namespace lineloc::drivers
