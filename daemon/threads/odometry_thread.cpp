// The odometry thread: the CAN driver's loop. Increments go to the pose thread through a lock-free channel;
// a full channel is counted (odometry_lost), never waited on.
#include <spdlog/spdlog.h>

#include "daemon/devices.hpp"
#include "daemon/linelocd.hpp"

namespace lineloc::daemon {

void Linelocd::odometry_thread() {
  auto& driver = devices_->odometry();
  const auto sink = [this](const drivers::OdometryIncrement& inc) {
    if (!odometry_.push(inc)) {
      counters_.odometry_lost.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    counters_.odometry_increments.fetch_add(1, std::memory_order_relaxed);
    return true;
  };
  if (Status s = driver.configure(devices_->odometry_config(), sink); !s.ok()) {
    spdlog::error("odometry: {}", s.error().message);
    return;
  }
  // The bus may not be there yet (adapter unplugged, simulated bus starting): keep trying, reporting once.
  bool reported = false;
  while (!stopping()) {
    beat(ThreadId::kOdometry);
    if (driver.lifecycle() != drivers::Lifecycle::kRunning) {
      if (Status s = driver.start(); !s.ok()) {
        if (!reported) spdlog::warn("odometry: {} (retrying)", s.error().message);
        reported = true;
        drivers::sleep_for_s(0.2);
        continue;
      }
      spdlog::info("odometry: {} open", devices_->odometry_config().interface);
    }
    driver.spin_once(100);
  }
  driver.stop();
}

}  // namespace lineloc::daemon
