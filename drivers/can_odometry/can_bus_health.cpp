#include "drivers/can_odometry/can_bus_health.hpp"

namespace lineloc::drivers {
namespace {
constexpr auto kRelaxed = std::memory_order_relaxed;
}  // namespace

void CanBusHealth::on_link_up(int64_t now_ns) {
  link_up_.store(true, kRelaxed);
  bus_off_.store(false, kRelaxed);
  fresh_since_ns_.store(now_ns, kRelaxed);
}

void CanBusHealth::on_link_down() { link_up_.store(false, kRelaxed); }

void CanBusHealth::on_data(int64_t now_ns) {
  // Traffic proves the controller is on the bus even if its restart notice was filtered or lost.
  bus_off_.store(false, kRelaxed);
  fresh_since_ns_.store(now_ns, kRelaxed);
}

void CanBusHealth::on_error_frame(const CanErrorInfo& info, int64_t now_ns) {
  error_frames_.fetch_add(1, kRelaxed);
  if (info.bus_off) {
    bus_off_.store(true, kRelaxed);
    bus_off_events_.fetch_add(1, kRelaxed);
  }
  if (info.restarted) {
    bus_off_.store(false, kRelaxed);
    restarts_.fetch_add(1, kRelaxed);
    fresh_since_ns_.store(now_ns, kRelaxed);  // give the wheels `timeout` to speak again
  }
  if (info.controller_problem) {
    controller_problem_ns_.store(now_ns, kRelaxed);
    controller_problems_.fetch_add(1, kRelaxed);
  } else if (info.error_active) {
    controller_problem_ns_.store(0, kRelaxed);
  }
}

Health CanBusHealth::health(int64_t now_ns) const {
  if (!link_up_.load(kRelaxed) || bus_off_.load(kRelaxed)) return Health::kDown;
  if (now_ns - fresh_since_ns_.load(kRelaxed) > data_timeout_ns_.load(kRelaxed)) return Health::kDegraded;
  const int64_t problem = controller_problem_ns_.load(kRelaxed);
  if (problem != 0 && now_ns - problem < controller_hold_ns_.load(kRelaxed)) return Health::kDegraded;
  return Health::kOk;
}

CanBusCounters CanBusHealth::counters() const {
  return {error_frames_.load(kRelaxed), bus_off_events_.load(kRelaxed), restarts_.load(kRelaxed),
          controller_problems_.load(kRelaxed)};
}

}  // namespace lineloc::drivers
