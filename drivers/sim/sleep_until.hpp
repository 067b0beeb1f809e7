// Sleeps until CLOCK_MONOTONIC reaches t_ns: the simulated devices pace their output on the clock the
// frames are stamped with. Signals do not cut the sleep short.
#pragma once

#include <time.h>

#include <cstdint>

namespace lineloc::drivers::sim {

inline void sleep_until(int64_t t_ns) {
  timespec ts{static_cast<time_t>(t_ns / 1'000'000'000), static_cast<long>(t_ns % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

}  // namespace lineloc::drivers::sim
