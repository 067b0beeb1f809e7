// The systemd watchdog, driven by the main loop: tick(now_ns) sends WATCHDOG=1 every half watchdog interval,
// but ONLY while every registered thread's heartbeat is younger than its allowed age. When a thread is stale
// the keep-alive is withheld, so systemd restarts a daemon whose camera or localization thread hung even
// though its main loop still runs. tick() also says which threads are stale and whether that set changed,
// so the main loop logs a transition once and puts it in STATUS, instead of logging every tick.
//
// Thread context: main thread only. Time is passed in (CLOCK_MONOTONIC ns), so tests need no sleeps.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "daemon/process/heartbeats.hpp"
#include "daemon/process/notifier.hpp"

namespace lineloc::daemon {

struct SupervisorTick {
  bool watchdog_sent = false;
  std::vector<StaleThread> stale;  // empty while all threads are alive
  bool stale_changed = false;      // the set of stale thread names differs from the previous tick's
  Status notify = ok_status();     // the sd_notify outcome when a keep-alive was sent
};

class Supervisor {
 public:
  // `watchdog_interval_ns`: from watchdog_interval_ns(); nothing = no watchdog (stale threads are still
  // reported). Both references must outlive the Supervisor.
  Supervisor(Notifier& notifier, const Heartbeats& heartbeats, std::optional<int64_t> watchdog_interval_ns);

  SupervisorTick tick(int64_t now_ns);

  // The longest the main loop may sleep between ticks without missing a keep-alive (half the interval, or
  // nothing without a watchdog).
  std::optional<int64_t> tick_period_ns() const;

 private:
  Notifier& notifier_;
  const Heartbeats& heartbeats_;
  std::optional<int64_t> interval_ns_;
  std::optional<int64_t> last_sent_ns_;
  std::vector<std::string> last_stale_names_;
};

}  // namespace lineloc::daemon
