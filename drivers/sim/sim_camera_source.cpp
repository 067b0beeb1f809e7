#include "drivers/sim/sim_camera_source.hpp"

#include <time.h>

#include <algorithm>
#include <cstring>

#include "drivers/sim/sleep_until.hpp"
#include "drivers/sim/xb3_test_pattern.hpp"

namespace lineloc::drivers {

using sim::sleep_until;

SimCameraSource::SimCameraSource(SimCameraOptions options)
    : options_(std::move(options)), rng_(options_.seed) {
  std::sort(options_.drop_frames.begin(), options_.drop_frames.end());
  std::sort(options_.corrupt_frames.begin(), options_.corrupt_frames.end());
}

bool SimCameraSource::listed(const std::vector<uint64_t>& frames, uint64_t k) const {
  return std::binary_search(frames.begin(), frames.end(), k);
}

Status SimCameraSource::do_configure(const CameraConfig& config) {
  pattern_.resize(expected_frame_bytes(config.layout));
  render_test_pattern(config.layout, pattern_);
  period_ns_ = static_cast<int64_t>(1e9 / config.rate_hz + 0.5);
  return ok_status();
}

Status SimCameraSource::do_start() {
  next_frame_ = 0;
  rng_.seed(options_.seed);
  t0_ns_ = monotonic_ns() + period_ns_;  // the first exposure ends one period after start
  return ok_status();
}

FrameStatus SimCameraSource::do_next_frame(int64_t deadline_ns, std::span<uint8_t> buffer,
                                           DeviceFrame& frame) {
  while (true) {
    const uint64_t k = next_frame_;
    const int64_t stamp = t0_ns_ + static_cast<int64_t>(k) * period_ns_;
    if (options_.paced) {
      const int64_t now = monotonic_ns();
      if (stamp < now - options_.ring_buffers * period_ns_) {
        ++next_frame_;  // overwritten in the ring before anyone fetched it
        continue;
      }
      if (stamp > deadline_ns) {
        sleep_until(deadline_ns);
        return FrameStatus::kTimeout;
      }
      sleep_until(stamp);
    }
    ++next_frame_;
    // Draw both numbers for every frame so the random faults of frame k do not depend on the lists.
    const bool random_drop = uniform_(rng_) < options_.drop_rate;
    const bool random_corrupt = uniform_(rng_) < options_.corrupt_rate;
    if (listed(options_.drop_frames, k) || random_drop) continue;
    std::memcpy(buffer.data(), pattern_.data(), std::min(buffer.size(), pattern_.size()));
    frame.timestamp_ns = stamp;
    frame.corrupt = listed(options_.corrupt_frames, k) || random_corrupt;
    if (frame.corrupt)
      std::memset(buffer.data() + buffer.size() / 2, 0, std::min<std::size_t>(4096, buffer.size() / 2));
    return FrameStatus::kOk;
  }
}

}  // namespace lineloc::drivers
