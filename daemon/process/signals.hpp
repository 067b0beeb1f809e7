// Termination signals for linelocd, delivered to the main loop as readable data instead of handlers.
//
// SignalSet::install() blocks SIGTERM, SIGINT and SIGHUP in the calling thread and ignores SIGPIPE (a client
// that hangs up must not kill the daemon; the write returns EPIPE instead). Call it on the main thread BEFORE
// any other thread starts: threads inherit the mask, so none of them can be picked to run a default handler
// and the signals can only be read from the signalfd. The main loop polls fd() (or calls wait()); nothing
// runs in signal context, so there is nothing async-signal-safe to get wrong.
//
// Thread context: install(), wait() and the destructor on the main thread only.
#pragma once

#include <csignal>
#include <optional>
#include <string>

#include "core/common/result.hpp"

namespace lineloc::daemon {

class SignalSet {
 public:
  // Blocks the termination signals, ignores SIGPIPE and opens the signalfd.
  static Result<SignalSet> install();

  SignalSet(SignalSet&& other) noexcept;
  SignalSet& operator=(SignalSet&&) = delete;
  SignalSet(const SignalSet&) = delete;
  SignalSet& operator=(const SignalSet&) = delete;
  // Discards the signals still pending, then restores the previous mask and SIGPIPE disposition (so a test,
  // or a daemon that re-executes itself, leaves the process as it found it).
  ~SignalSet();

  // The signalfd (non-blocking, close-on-exec), for the main loop's poll/epoll set.
  int fd() const { return fd_; }

  // Waits up to `timeout_ms` (0: just look; negative: forever) and returns the signal received (SIGTERM,
  // SIGINT or SIGHUP), or nothing on timeout or when the wait was interrupted.
  Result<std::optional<int>> wait(int timeout_ms);

 private:
  SignalSet(int fd, const sigset_t& previous_mask, const struct sigaction& previous_sigpipe);
  int fd_ = -1;
  sigset_t previous_mask_{};
  struct sigaction previous_sigpipe_ {};
};

// "SIGTERM", "SIGINT", "SIGHUP", else "signal N".
std::string signal_name(int signal_number);

}  // namespace lineloc::daemon
