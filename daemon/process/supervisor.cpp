#include "daemon/process/supervisor.hpp"

#include <utility>

namespace lineloc::daemon {

Supervisor::Supervisor(Notifier& notifier, const Heartbeats& heartbeats,
                       std::optional<int64_t> watchdog_interval_ns)
    : notifier_(notifier), heartbeats_(heartbeats), interval_ns_(watchdog_interval_ns) {}

std::optional<int64_t> Supervisor::tick_period_ns() const {
  if (!interval_ns_) return std::nullopt;
  return *interval_ns_ / 2;
}

SupervisorTick Supervisor::tick(int64_t now_ns) {
  SupervisorTick out;
  out.stale = heartbeats_.stale(now_ns);

  std::vector<std::string> names;
  names.reserve(out.stale.size());
  for (const StaleThread& s : out.stale) names.push_back(s.name);
  out.stale_changed = names != last_stale_names_;
  last_stale_names_ = std::move(names);

  if (!interval_ns_ || !out.stale.empty()) return out;
  if (!last_sent_ns_ || now_ns - *last_sent_ns_ >= *interval_ns_ / 2) {
    out.notify = notifier_.watchdog();
    out.watchdog_sent = true;
    last_sent_ns_ = now_ns;
  }
  return out;
}

}  // namespace lineloc::daemon
