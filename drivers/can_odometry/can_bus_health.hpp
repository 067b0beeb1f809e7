// The health of the CAN odometry link, from what the driver observes: wheel-tick frames, error frames and
// the link going down or up. down = no link or bus-off; degraded = no data for `timeout`, or a controller
// problem (error warning/passive, overflow) in the last `controller_hold`; ok otherwise. A restart after
// bus-off, or data arriving, brings it back. Time is passed in (monotonic ns).
//
// Thread context: the driver thread writes, any thread may call health() and counters(): state is atomic.
#pragma once

#include <atomic>
#include <cstdint>

#include "drivers/can_odometry/can_error_frame.hpp"
#include "drivers/common/health.hpp"

namespace lineloc::drivers {

struct CanBusCounters {
  uint64_t error_frames, bus_off, restarts, controller_problems;
};

class CanBusHealth {
 public:
  CanBusHealth() = default;
  CanBusHealth(int64_t data_timeout_ns, int64_t controller_hold_ns) {
    set_limits(data_timeout_ns, controller_hold_ns);
  }

  void set_limits(int64_t data_timeout_ns, int64_t controller_hold_ns) {
    data_timeout_ns_.store(data_timeout_ns, std::memory_order_relaxed);
    controller_hold_ns_.store(controller_hold_ns, std::memory_order_relaxed);
  }

  void on_link_up(int64_t now_ns);
  void on_link_down();
  void on_data(int64_t now_ns);
  void on_error_frame(const CanErrorInfo& info, int64_t now_ns);

  Health health(int64_t now_ns) const;
  CanBusCounters counters() const;

 private:
  std::atomic<int64_t> data_timeout_ns_{500'000'000};
  std::atomic<int64_t> controller_hold_ns_{1'000'000'000};
  std::atomic<bool> link_up_{false};
  std::atomic<bool> bus_off_{false};
  std::atomic<int64_t> fresh_since_ns_{0};  // last data, or when the link (re)started
  std::atomic<int64_t> controller_problem_ns_{0};
  std::atomic<uint64_t> error_frames_{0}, bus_off_events_{0}, restarts_{0}, controller_problems_{0};
};

}  // namespace lineloc::drivers
