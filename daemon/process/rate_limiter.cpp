#include "daemon/process/rate_limiter.hpp"

namespace lineloc::daemon {

RateLimiter::RateLimiter(int64_t interval_ns, std::size_t max_keys)
    : interval_ns_(interval_ns), max_keys_(max_keys) {}

std::optional<uint64_t> RateLimiter::admit(std::string_view key, int64_t now_ns) {
  std::lock_guard lock(mutex_);
  Entry* entry = nullptr;
  if (auto it = entries_.find(key); it != entries_.end()) {
    entry = &it->second;
  } else if (entries_.size() < max_keys_) {
    entries_.emplace(std::string(key), Entry{true, now_ns, 0});
    return 0;
  } else {
    entry = &overflow_;
  }
  if (entry->admitted_before && now_ns - entry->last_admitted_ns < interval_ns_) {
    ++entry->suppressed;
    return std::nullopt;
  }
  const uint64_t suppressed = entry->suppressed;
  entry->admitted_before = true;
  entry->last_admitted_ns = now_ns;
  entry->suppressed = 0;
  return suppressed;
}

}  // namespace lineloc::daemon
