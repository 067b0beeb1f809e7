// The hand-over between two daemon threads (DESIGN.md §2): a bounded lock-free single-producer
// single-consumer queue (boost::lockfree::spsc_queue), allocation-free after construction, with an eventfd
// the consumer waits on (poll/epoll) and the counters STATUS reports (high-water mark, refused pushes).
// Values are moved through a ring of slots, so move-only values (frame leases) travel too; the queue itself
// carries only slot numbers.
//
// Thread context: push() on the one producer thread, pop()/wait()/fd() on the one consumer thread,
// status() on any thread. A full channel refuses (returns false and counts it); it never blocks.
#pragma once

#include <sys/eventfd.h>
#include <unistd.h>

#include <poll.h>
#include <array>
#include <atomic>
#include <boost/lockfree/spsc_queue.hpp>
#include <cstdint>
#include <string>
#include <utility>

#include "core/protocol/messages.hpp"

namespace lineloc::daemon {

template <typename T, std::size_t N>
class Channel {
 public:
  explicit Channel(std::string name)
      : name_(std::move(name)), fd_(::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}
  ~Channel() {
    if (fd_ >= 0) ::close(fd_);
  }
  Channel(const Channel&) = delete;
  Channel& operator=(const Channel&) = delete;

  bool valid() const { return fd_ >= 0; }

  // Producer. The slot written here is free: at most N values are queued and the consumer moves a value
  // out right after popping its slot number, and the ring has 2N slots.
  bool push(T value) {
    const uint32_t slot = static_cast<uint32_t>(next_slot_ % kSlots);
    if (queue_.write_available() == 0) {
      full_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[slot] = std::move(value);
    queue_.push(slot);
    ++next_slot_;
    // The depth as the producer sees it, at most N: a count kept beside the queue (incremented here,
    // decremented after the consumer's pop) read N + 1 when this push landed between a pop and its
    // decrement.
    const uint64_t depth = N - queue_.write_available();
    uint64_t high = high_water_.load(std::memory_order_relaxed);
    while (depth > high && !high_water_.compare_exchange_weak(high, depth, std::memory_order_relaxed)) {
    }
    const uint64_t one = 1;
    [[maybe_unused]] ssize_t n = ::write(fd_, &one, sizeof one);  // EAGAIN only when the counter is huge
    return true;
  }

  // Consumer.
  bool pop(T& out) {
    uint32_t slot = 0;
    if (!queue_.pop(slot)) return false;
    out = std::move(slots_[slot]);
    slots_[slot] = T{};  // drop what the moved-from value still holds (a lease goes back to its pool)
    return true;
  }

  // Consumer: the fd becomes readable when something was pushed; drain() resets it. Pop until empty after
  // draining, so no wake-up is lost.
  int fd() const { return fd_; }
  void drain() {
    uint64_t v = 0;
    [[maybe_unused]] ssize_t n = ::read(fd_, &v, sizeof v);
  }
  // Consumer: waits up to timeout_ms for a push; true when woken.
  bool wait(int timeout_ms) {
    pollfd p{fd_, POLLIN, 0};
    const bool woke = ::poll(&p, 1, timeout_ms) > 0;
    if (woke) drain();
    return woke;
  }

  protocol::QueueStatus status() const {
    return {name_, N, high_water_.load(std::memory_order_relaxed), full_.load(std::memory_order_relaxed)};
  }

 private:
  static constexpr std::size_t kSlots = 2 * N;
  std::string name_;
  int fd_;
  boost::lockfree::spsc_queue<uint32_t, boost::lockfree::capacity<N>> queue_;
  std::array<T, kSlots> slots_{};
  uint64_t next_slot_ = 0;  // producer only
  std::atomic<uint64_t> high_water_{0};
  std::atomic<uint64_t> full_{0};
};

}  // namespace lineloc::daemon
