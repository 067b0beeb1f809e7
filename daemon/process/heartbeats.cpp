#include "daemon/process/heartbeats.hpp"

#include <cstdio>

namespace lineloc::daemon {

Result<Heartbeat> Heartbeats::add(const std::string& name, int64_t max_age_ns, int64_t now_ns) {
  if (name.empty()) return Error{"heartbeat: a thread needs a name"};
  if (max_age_ns <= 0) {
    return Error{"heartbeat " + name + ": max age must be > 0 ns, got " + std::to_string(max_age_ns)};
  }
  std::lock_guard lock(mutex_);
  for (const HeartbeatSlot& slot : slots_) {
    if (slot.name == name && slot.active.load(std::memory_order_relaxed)) {
      return Error{"heartbeat " + name + ": a thread of that name is already registered"};
    }
  }
  HeartbeatSlot& slot = slots_.emplace_back();
  slot.name = name;
  slot.max_age_ns = max_age_ns;
  slot.last_ns.store(now_ns, std::memory_order_relaxed);
  return Heartbeat(&slot);
}

std::vector<StaleThread> Heartbeats::stale(int64_t now_ns) const {
  std::vector<StaleThread> out;
  std::lock_guard lock(mutex_);
  for (const HeartbeatSlot& slot : slots_) {
    if (!slot.active.load(std::memory_order_relaxed)) continue;
    const int64_t age_ns = now_ns - slot.last_ns.load(std::memory_order_relaxed);
    if (age_ns > slot.max_age_ns) out.push_back({slot.name, age_ns * 1e-9, slot.max_age_ns * 1e-9});
  }
  return out;
}

std::size_t Heartbeats::active() const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const HeartbeatSlot& slot : slots_) n += slot.active.load(std::memory_order_relaxed) ? 1 : 0;
  return n;
}

std::string describe_stale(const std::vector<StaleThread>& stale) {
  std::string out;
  char buffer[160];
  for (const StaleThread& s : stale) {
    std::snprintf(buffer, sizeof buffer, "%s %.1f s (max %.1f s)", s.name.c_str(), s.age_s, s.max_age_s);
    if (!out.empty()) out += ", ";
    out += buffer;
  }
  return out;
}

}  // namespace lineloc::daemon
