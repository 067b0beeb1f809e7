// Helpers shared by the CAN driver tests: a sequence-numbered frame source and a bounded spin loop.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include <unistd.h>

#include "drivers/can_odometry/can_odometry_driver.hpp"
#include "drivers/sim/can_frame_source.hpp"

namespace lineloc::drivers::testing {

// Frame k carries left = k, right = 3 k (4-byte little-endian signed counters, the default layout), so
// every increment must be exactly (1, 3) ticks: a lost, repeated or reordered frame shows as another delta.
// Every `foreign_every`-th frame (0 = never) is an unrelated id that the driver must ignore.
class SequenceSource : public sim::CanFrameSource {
 public:
  explicit SequenceSource(uint64_t count, uint64_t foreign_every = 0)
      : count_(count), foreign_every_(foreign_every) {}
  bool next(can_frame& frame) override {
    if (count_ != 0 && k_ >= count_) return false;
    if (foreign_every_ != 0 && ++emitted_ % foreign_every_ == 0) {
      frame = can_frame{};
      frame.can_id = 0x7E0;
      frame.len = 8;
      return true;
    }
    frame = encode_ticks(CanFrameLayout{}, static_cast<int64_t>(k_), static_cast<int64_t>(3 * k_));
    ++k_;
    return true;
  }

 private:
  uint64_t count_;  // 0 = endless
  uint64_t foreign_every_;
  uint64_t k_ = 0;
  uint64_t emitted_ = 0;
};

// Spins `driver` until `done()` or `seconds` pass; returns done().
inline bool spin_until(CanOdometryDriver& driver, const std::function<bool()>& done, double seconds) {
  const int64_t deadline = monotonic_ns() + static_cast<int64_t>(seconds * 1e9);
  while (!done()) {
    if (monotonic_ns() > deadline) return false;
    driver.spin_once(10);
  }
  return true;
}

// A fresh folder for sockets, removed by the destructor.
struct TempSocketDir {
  std::filesystem::path path;
  TempSocketDir() {
    char pattern[] = "/tmp/lineloc-can-test-XXXXXX";
    path = mkdtemp(pattern);
  }
  ~TempSocketDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::string socket() const { return (path / "bus.sock").string(); }
};

}  // namespace lineloc::drivers::testing
