// The daemon's two clocks: CLOCK_MONOTONIC (drivers/common/health.hpp: every device time stamp) and unix
// time (what POSE `t`, sessions and the ground truth carry). One conversion, used by every thread.
#pragma once

#include <cstdint>
#include <ctime>

#include "drivers/common/health.hpp"

namespace lineloc::daemon {

inline double unix_now() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The unix time of a monotonic instant: now in unix time minus how long ago the instant was.
inline double unix_at(int64_t mono_ns) {
  return unix_now() - 1e-9 * static_cast<double>(drivers::monotonic_ns() - mono_ns);
}

}  // namespace lineloc::daemon
