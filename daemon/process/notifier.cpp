#include "daemon/process/notifier.hpp"

#include <systemd/sd-daemon.h>

#include <cstdlib>
#include <cstring>
#include <string>

namespace lineloc::daemon {

bool Notifier::enabled() const { return std::getenv("NOTIFY_SOCKET") != nullptr; }

Status Notifier::ready() { return send("READY=1"); }

Status Notifier::status(std::string_view text) {
  std::string line = "STATUS=";
  line.append(text);
  for (char& c : line) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return send(line);
}

Status Notifier::watchdog() { return send("WATCHDOG=1"); }

Status Notifier::stopping() { return send("STOPPING=1"); }

Status Notifier::send(std::string_view assignments) {
  const char* socket = std::getenv("NOTIFY_SOCKET");
  if (socket == nullptr) return ok_status();
  const std::string message(assignments);
  const int r = sd_notify(0, message.c_str());
  if (r < 0) {
    return Error{"sd_notify(" + message.substr(0, message.find('=')) + ") to NOTIFY_SOCKET " +
                 std::getenv("NOTIFY_SOCKET") + " failed: " + std::strerror(-r)};
  }
  return ok_status();
}

Result<std::optional<int64_t>> watchdog_interval_ns() {
  uint64_t usec = 0;
  const int r = sd_watchdog_enabled(0, &usec);
  if (r < 0) {
    const char* value = std::getenv("WATCHDOG_USEC");
    return Error{std::string("WATCHDOG_USEC=") + (value ? value : "") +
                 " is not a watchdog interval: " + std::strerror(-r)};
  }
  if (r == 0) return std::optional<int64_t>{};
  return std::optional<int64_t>{static_cast<int64_t>(usec) * 1000};
}

}  // namespace lineloc::daemon
