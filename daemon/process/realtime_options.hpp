// What a daemon thread asks of the scheduler (DESIGN.md §2): a SCHED_FIFO priority and a set of CPUs. Plain
// data read from the configuration; validate_realtime_options() is the one place that checks it, a pure
// function (no system calls), so a bad configuration fails at `linelocd --check`, not when the thread starts.
// What the kernel refuses at run time (permissions, a CPU this machine lacks) is not a validation error:
// realtime.hpp reports it as a note and the thread keeps running.
//
// Thread context: any (pure).
#pragma once

#include <string_view>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc::daemon {

inline constexpr int kMaxFifoPriority = 99;  // Linux SCHED_FIFO priorities are 1..99
inline constexpr int kMaxCpuIndex = 1023;    // CPU_SETSIZE - 1 with glibc's cpu_set_t

struct RealtimeOptions {
  int priority = 0;       // 0 = leave the thread SCHED_OTHER; 1..99 = SCHED_FIFO at that priority
  std::vector<int> cpus;  // CPUs the thread may run on; empty = any
};

// `where` names the options in the error, e.g. "threads.camera": "threads.camera.priority: 120 is out of
// range (0 leaves SCHED_OTHER, 1..99 is SCHED_FIFO)".
Status validate_realtime_options(const RealtimeOptions& options, std::string_view where);

}  // namespace lineloc::daemon
