// RateMeter: events per second from a cumulative counter, for STATUS's per-driver rate_hz. STATUS is made on
// demand (a client's request, and the main thread's STATUS= line every 2 s), so the meter is sampled at
// irregular times; it keeps samples over a window and reports the mean rate across it, which is what an
// operator reading "camera 15.0 Hz" expects, rather than the rate between the last two requests.
// Thread context: any thread; the caller serializes (Linelocd holds a mutex).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>

namespace lineloc::daemon {

class RateMeter {
 public:
  explicit RateMeter(double window_s = 5.0) : window_ns_(static_cast<int64_t>(window_s * 1e9)) {}

  // Records `count` (a counter that only grows; a smaller value means it was reset and starts the meter
  // over) at `now_ns` and returns the mean rate over the window, or over what it has seen when that is
  // shorter; 0 until the samples span at least 0.2 s.
  double update(int64_t now_ns, uint64_t count) {
    if (!samples_.empty() && (count < samples_.back().count || now_ns < samples_.back().t_ns))
      samples_.clear();
    // One sample per 100 ms at most bounds the memory whatever the request rate.
    if (samples_.empty() || now_ns - samples_.back().t_ns >= kMinSpacingNs) {
      samples_.push_back({now_ns, count});
    }
    // Keep the newest sample that is at least a window old as the front: the rate then spans the window.
    while (samples_.size() > 2 && samples_[1].t_ns <= now_ns - window_ns_) samples_.pop_front();
    const Sample& first = samples_.front();
    const int64_t span = now_ns - first.t_ns;
    if (span < kMinSpanNs) return 0.0;
    return static_cast<double>(count - first.count) * 1e9 / static_cast<double>(span);
  }

  std::size_t samples() const { return samples_.size(); }

 private:
  struct Sample {
    int64_t t_ns;
    uint64_t count;
  };
  static constexpr int64_t kMinSpacingNs = 100'000'000;
  static constexpr int64_t kMinSpanNs = 200'000'000;
  int64_t window_ns_;
  std::deque<Sample> samples_;
};

}  // namespace lineloc::daemon
