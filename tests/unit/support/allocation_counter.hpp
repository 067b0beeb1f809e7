// One counting global operator new for the whole unit-test binary (several tests show that a driver's
// steady-state loop does not allocate, DESIGN.md §1). It only counts on a thread that armed it, and only
// while armed, so every other test and every other thread (simulated devices) is unaffected.
#pragma once

#include <cstdint>

namespace lineloc::testing {

// Counts allocations made on the constructing thread while alive.
class AllocationScope {
 public:
  AllocationScope();
  ~AllocationScope();
  AllocationScope(const AllocationScope&) = delete;
  AllocationScope& operator=(const AllocationScope&) = delete;
  uint64_t count() const;
  // Stops counting early (e.g. before the assertions, which may allocate).
  void stop();

 private:
  uint64_t start_;
  bool active_ = true;
  uint64_t stopped_at_ = 0;
};

}  // namespace lineloc::testing
