#include "daemon/process/signals.hpp"

#include <poll.h>
#include <pthread.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace lineloc::daemon {
namespace {

sigset_t termination_signals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGHUP);
  return set;
}

std::string failure(const char* what, int error) {
  return std::string("signals: ") + what + ": " + std::strerror(error);
}

}  // namespace

Result<SignalSet> SignalSet::install() {
  const sigset_t set = termination_signals();
  sigset_t previous_mask;
  if (const int e = pthread_sigmask(SIG_BLOCK, &set, &previous_mask); e != 0) {
    return Error{failure("cannot block SIGTERM, SIGINT and SIGHUP", e)};
  }
  struct sigaction ignore {};
  ignore.sa_handler = SIG_IGN;
  sigemptyset(&ignore.sa_mask);
  struct sigaction previous_sigpipe {};
  if (sigaction(SIGPIPE, &ignore, &previous_sigpipe) != 0) {
    const int e = errno;
    pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
    return Error{failure("cannot ignore SIGPIPE", e)};
  }
  const int fd = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd < 0) {
    const int e = errno;
    sigaction(SIGPIPE, &previous_sigpipe, nullptr);
    pthread_sigmask(SIG_SETMASK, &previous_mask, nullptr);
    return Error{failure("cannot open a signalfd", e)};
  }
  return SignalSet(fd, previous_mask, previous_sigpipe);
}

SignalSet::SignalSet(int fd, const sigset_t& previous_mask, const struct sigaction& previous_sigpipe)
    : fd_(fd), previous_mask_(previous_mask), previous_sigpipe_(previous_sigpipe) {}

SignalSet::SignalSet(SignalSet&& other) noexcept
    : fd_(other.fd_), previous_mask_(other.previous_mask_), previous_sigpipe_(other.previous_sigpipe_) {
  other.fd_ = -1;
}

SignalSet::~SignalSet() {
  if (fd_ < 0) return;
  // Unblocking a signal that is still pending would deliver it with its default action (termination).
  signalfd_siginfo info;
  while (::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info)) {
  }
  ::close(fd_);
  sigaction(SIGPIPE, &previous_sigpipe_, nullptr);
  pthread_sigmask(SIG_SETMASK, &previous_mask_, nullptr);
}

Result<std::optional<int>> SignalSet::wait(int timeout_ms) {
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready < 0) {
    if (errno == EINTR) return std::optional<int>{};
    return Error{failure("poll on the signalfd failed", errno)};
  }
  if (ready == 0) return std::optional<int>{};
  signalfd_siginfo info;
  const ssize_t n = ::read(fd_, &info, sizeof info);
  if (n < 0) {
    if (errno == EAGAIN || errno == EINTR) return std::optional<int>{};
    return Error{failure("read from the signalfd failed", errno)};
  }
  if (n != static_cast<ssize_t>(sizeof info)) return Error{"signals: short read from the signalfd"};
  return std::optional<int>{static_cast<int>(info.ssi_signo)};
}

std::string signal_name(int signal_number) {
  switch (signal_number) {
    case SIGTERM:
      return "SIGTERM";
    case SIGINT:
      return "SIGINT";
    case SIGHUP:
      return "SIGHUP";
    default:
      return "signal " + std::to_string(signal_number);
  }
}

}  // namespace lineloc::daemon
