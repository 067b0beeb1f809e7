// What every driver reports (DESIGN.md §1, issue 4): a lifecycle state, a health state and counters. The
// counters are atomics so that a supervisor thread may read them while the driver thread writes; the driver
// is their only writer.
#pragma once

#include <atomic>
#include <cstdint>
#include <string>

namespace lineloc::drivers {

enum class Lifecycle { kUnconfigured, kConfigured, kRunning, kStopped };
enum class Health { kOk, kDegraded, kDown };

const char* to_string(Lifecycle state);
const char* to_string(Health health);

// Monotonic nanoseconds (CLOCK_MONOTONIC): the one clock every device timestamp is put on.
int64_t monotonic_ns();
// Sleeps `seconds` on that clock (restarting after signals); <= 0 returns at once. Does not allocate.
void sleep_for_s(double seconds);

struct DriverCounters {
  std::atomic<uint64_t> frames{0};       // units of data delivered (frames, replies, CAN frames)
  std::atomic<uint64_t> errors{0};       // protocol or I/O errors seen
  std::atomic<uint64_t> retries{0};      // requests sent again
  std::atomic<uint64_t> drops{0};        // data known to be lost (queue full, frames behind, overflow)
  std::atomic<uint64_t> reconnects{0};   // successful reopenings after a loss of the device
  std::atomic<int64_t> last_data_ns{0};  // monotonic_ns() of the last data delivered; 0 = never

  // Plain copy for reporting.
  struct Snapshot {
    uint64_t frames, errors, retries, drops, reconnects;
    int64_t last_data_ns;
    // Seconds since the last data at `now_ns`; negative when there has been none.
    double last_data_age_s(int64_t now_ns) const;
  };
  Snapshot snapshot() const;
  void note_data(int64_t now_ns) {
    frames.fetch_add(1, std::memory_order_relaxed);
    last_data_ns.store(now_ns, std::memory_order_relaxed);
  }
};

// One JSON object (no trailing newline) with the health, lifecycle and counters, for `lineloc` diagnostics
// and the daemon's STATUS.
std::string health_json(const char* driver, Lifecycle lifecycle, Health health, const DriverCounters& c,
                        int64_t now_ns);

}  // namespace lineloc::drivers
