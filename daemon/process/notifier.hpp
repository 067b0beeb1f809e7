// The service manager's side channel (sd_notify(3)): READY=1 once the daemon serves, STATUS= one line for
// `systemctl status`, WATCHDOG=1 keep-alives and STOPPING=1 at shutdown. When NOTIFY_SOCKET is unset (run
// from a shell, or Type=simple) every call is a successful no-op, so the daemon has one code path.
//
// Thread context: main thread only. sd_notify itself is thread-safe, but the protocol is "the main loop
// speaks for the daemon": READY and WATCHDOG must mean that every part is alive, which only the main loop
// (through the Supervisor) knows.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc::daemon {

class Notifier {
 public:
  // True when NOTIFY_SOCKET is set, i.e. a service manager listens.
  bool enabled() const;

  Status ready();
  // One line; newlines are replaced by spaces (a newline would start a new assignment).
  Status status(std::string_view text);
  Status watchdog();
  Status stopping();

 private:
  Status send(std::string_view assignments);
};

// The watchdog interval systemd asked for (WatchdogSec=, from WATCHDOG_USEC for this pid) in nanoseconds, or
// nothing when the watchdog is off. A malformed WATCHDOG_USEC is an error.
Result<std::optional<int64_t>> watchdog_interval_ns();

}  // namespace lineloc::daemon
