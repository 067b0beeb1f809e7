// Applying RealtimeOptions (realtime_options.hpp) and mlockall, the way DESIGN.md §2 asks: when the kernel or
// the limits refuse (EPERM without CAP_SYS_NICE and RLIMIT_RTPRIO, EINVAL, a CPU this machine does not have),
// the daemon logs it once, reports it in STATUS and keeps running. So these functions return notes, one
// human-readable line per refusal, e.g. "SCHED_FIFO 40 refused for camera: Operation not permitted
// (RLIMIT_RTPRIO 0)", instead of failing; an empty list means everything was applied.
//
// Thread context: apply_thread_options() on the thread being configured, at its start (it sets the calling
// thread's name, affinity and policy). lock_all_memory() on the main thread, before the worker threads start
// (it is process-wide). RealtimeReport from any thread (a mutex; called a handful of times per run).
#pragma once

#include <cstddef>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/process/realtime_options.hpp"

namespace lineloc::daemon {

// Names the calling thread (pthread_setname_np; cut to the kernel's 15 characters), then sets its CPU
// affinity and scheduling policy from `options`, which must have passed validate_realtime_options().
std::vector<std::string> apply_thread_options(std::string_view thread_name, const RealtimeOptions& options);

// mlockall(MCL_CURRENT | MCL_FUTURE): no page faults to disk on the real-time paths. A note when refused.
std::optional<std::string> lock_all_memory();

// The notes collected from every thread, each kept once: the main loop logs the new ones and puts them all in
// STATUS.
class RealtimeReport {
 public:
  void add(const std::vector<std::string>& notes);
  void add(const std::optional<std::string>& note);
  // The notes added since the last call (to log each once).
  std::vector<std::string> take_unlogged();
  // Every note so far, joined with "; " (for STATUS); empty when nothing was refused.
  std::string summary() const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> notes_;
  std::size_t logged_ = 0;
};

// "0-3,6,8-9" for a sorted list of CPU numbers (used in the notes).
std::string describe_cpus(const std::vector<int>& cpus);

}  // namespace lineloc::daemon
