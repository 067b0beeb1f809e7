#include "drivers/common/health.hpp"

#include <time.h>

#include <cerrno>

#include <nlohmann/json.hpp>

namespace lineloc::drivers {

const char* to_string(Lifecycle state) {
  switch (state) {
    case Lifecycle::kUnconfigured:
      return "unconfigured";
    case Lifecycle::kConfigured:
      return "configured";
    case Lifecycle::kRunning:
      return "running";
    case Lifecycle::kStopped:
      return "stopped";
  }
  return "unknown";
}

const char* to_string(Health health) {
  switch (health) {
    case Health::kOk:
      return "ok";
    case Health::kDegraded:
      return "degraded";
    case Health::kDown:
      return "down";
  }
  return "unknown";
}

int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleep_for_s(double seconds) {
  if (!(seconds > 0)) return;
  timespec until{};
  clock_gettime(CLOCK_MONOTONIC, &until);
  const auto ns = static_cast<int64_t>(seconds * 1e9) + until.tv_nsec;
  until.tv_sec += static_cast<time_t>(ns / 1'000'000'000);
  until.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &until, nullptr) == EINTR) {
  }
}

double DriverCounters::Snapshot::last_data_age_s(int64_t now_ns) const {
  return last_data_ns == 0 ? -1.0 : static_cast<double>(now_ns - last_data_ns) * 1e-9;
}

DriverCounters::Snapshot DriverCounters::snapshot() const {
  return {frames.load(std::memory_order_relaxed),     errors.load(std::memory_order_relaxed),
          retries.load(std::memory_order_relaxed),    drops.load(std::memory_order_relaxed),
          reconnects.load(std::memory_order_relaxed), last_data_ns.load(std::memory_order_relaxed)};
}

std::string health_json(const char* driver, Lifecycle lifecycle, Health health, const DriverCounters& c,
                        int64_t now_ns) {
  const DriverCounters::Snapshot s = c.snapshot();
  nlohmann::json j = {{"driver", driver},
                      {"state", to_string(lifecycle)},
                      {"health", to_string(health)},
                      {"frames", s.frames},
                      {"errors", s.errors},
                      {"retries", s.retries},
                      {"drops", s.drops},
                      {"reconnects", s.reconnects},
                      {"last_data_age_s", s.last_data_age_s(now_ns)}};
  return j.dump();
}

}  // namespace lineloc::drivers
