// Keeps a repeated message from flooding the log (a camera that times out 30 times a second, a client that
// sends garbage in a loop): each key is let through at most once per interval; the calls in between are
// counted and the next message let through says "(N more suppressed)".
//
// Thread context: any thread (one mutex held for a hash lookup; lookups do not allocate, a new key allocates
// once). Time is passed in (CLOCK_MONOTONIC ns). Keys should be fixed strings ("camera.timeout"); past
// `max_keys` distinct keys the rest share one entry, so the table cannot grow without bound.
#pragma once

#include <spdlog/logger.h>

#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>

namespace lineloc::daemon {

class RateLimiter {
 public:
  // `interval_ns` <= 0 lets everything through.
  explicit RateLimiter(int64_t interval_ns, std::size_t max_keys = 1024);

  // Nothing when `key` was let through less than the interval before `now_ns` (this call is counted);
  // otherwise the number of calls suppressed since it was last let through (0 usually).
  std::optional<uint64_t> admit(std::string_view key, int64_t now_ns);

 private:
  struct Entry {
    bool admitted_before = false;
    int64_t last_admitted_ns = 0;
    uint64_t suppressed = 0;
  };
  struct Hash {
    using is_transparent = void;
    std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
  };
  int64_t interval_ns_;
  std::size_t max_keys_;
  std::mutex mutex_;
  std::unordered_map<std::string, Entry, Hash, std::equal_to<>> entries_;
  Entry overflow_;
};

// Logs through `limiter`: the message is formatted only when it is let through.
template <typename... Args>
void log_limited(spdlog::logger& logger, RateLimiter& limiter, spdlog::level::level_enum level,
                 std::string_view key, int64_t now_ns, fmt::format_string<Args...> format, Args&&... args) {
  if (!logger.should_log(level)) return;
  const std::optional<uint64_t> suppressed = limiter.admit(key, now_ns);
  if (!suppressed) return;
  if (*suppressed == 0) {
    logger.log(level, format, std::forward<Args>(args)...);
  } else {
    logger.log(level, "{} ({} more suppressed)", fmt::format(format, std::forward<Args>(args)...),
               *suppressed);
  }
}

}  // namespace lineloc::daemon
