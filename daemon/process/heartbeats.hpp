// Liveness of the daemon's threads, for the systemd watchdog (DESIGN.md §2: WATCHDOG=1 only while every
// thread heartbeats). Each worker thread registers once by name with the age it may reach between two beats,
// then calls beat(now_ns) in its loop: one relaxed atomic store, no lock, no allocation, so it is safe on a
// SCHED_FIFO driver thread. The Supervisor (main thread) reads the ages.
//
// Thread context: add() and retire() from any thread (they take a mutex; call them at thread start and end,
// not in the loop); Heartbeat::beat() from the registered thread; stale() from the main thread (mutex).
// Slots live as long as the Heartbeats object, so a Heartbeat handle stays valid after retire().
#pragma once

#include <atomic>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc::daemon {

struct HeartbeatSlot {
  std::string name;
  int64_t max_age_ns = 0;
  std::atomic<int64_t> last_ns{0};
  std::atomic<bool> active{true};
};

class Heartbeat {
 public:
  Heartbeat() = default;  // unusable until assigned from Heartbeats::add()
  // `now_ns`: CLOCK_MONOTONIC nanoseconds (drivers/common/health.hpp: monotonic_ns()).
  void beat(int64_t now_ns) { slot_->last_ns.store(now_ns, std::memory_order_relaxed); }
  // The thread is ending on purpose (shutdown, a device switched off): it no longer holds the watchdog back.
  void retire() { slot_->active.store(false, std::memory_order_relaxed); }

 private:
  friend class Heartbeats;
  explicit Heartbeat(HeartbeatSlot* slot) : slot_(slot) {}
  HeartbeatSlot* slot_ = nullptr;
};

struct StaleThread {
  std::string name;
  double age_s = 0;
  double max_age_s = 0;
};

class Heartbeats {
 public:
  // Registers a thread; it counts as having beaten at `now_ns`. Errors: an empty or duplicate active name, a
  // max age <= 0.
  Result<Heartbeat> add(const std::string& name, int64_t max_age_ns, int64_t now_ns);
  // The active threads whose last beat is older than their max age at `now_ns`, in registration order.
  std::vector<StaleThread> stale(int64_t now_ns) const;
  // Number of active registered threads.
  std::size_t active() const;

 private:
  mutable std::mutex mutex_;
  std::deque<HeartbeatSlot> slots_;  // a deque never moves its elements: handles point into it
};

// "camera 3.2 s (max 2.0 s), odometry 5.0 s (max 1.0 s)"; empty for none.
std::string describe_stale(const std::vector<StaleThread>& stale);

}  // namespace lineloc::daemon
