// A fixed set of raw frame buffers allocated once at configure time. The camera thread acquires a free
// buffer, fills it and hands it out as a FrameLease; whoever holds the lease (another thread, through a queue
// of leases) gives it back by destroying it. No allocation after allocate().
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "core/camera/raw_frame_layout.hpp"

namespace lineloc::drivers {

// What a delivered frame is. `sequence` counts frames the camera sent, so a gap between two delivered frames
// is the frames lost on the way (counted as drops) or discarded as corrupt.
struct RawFrame {
  uint64_t sequence = 0;
  int64_t timestamp_ns = 0;  // CLOCK_MONOTONIC, from the device's own time stamp where it has one
  RawFrameLayout layout;
  std::span<const uint8_t> bytes;  // exactly expected_frame_bytes(layout)
};

class FramePool {
 public:
  static constexpr int kMaxBuffers = 32;  // the free set is one 32-bit mask

  // Thread context: the owner, with no lease outstanding.
  void allocate(int buffers, std::size_t bytes_each);
  int size() const { return static_cast<int>(buffers_.size()); }
  std::size_t buffer_bytes() const { return bytes_each_; }
  int in_use() const;

  // Thread context: the producer. Returns -1 when every buffer is leased.
  int acquire();
  std::span<uint8_t> buffer(int index) { return {buffers_[index].data(), bytes_each_}; }
  // Thread context: any (the lease's holder).
  void release(int index);

 private:
  std::vector<std::vector<uint8_t>> buffers_;
  std::size_t bytes_each_ = 0;
  std::atomic<uint32_t> used_{0};
};

// Move-only ownership of one pool buffer and the frame in it; returns the buffer when destroyed or reset.
// Must not outlive the CameraSource that issued it.
class FrameLease {
 public:
  FrameLease() = default;
  FrameLease(FramePool* pool, int index, const RawFrame& frame) : pool_(pool), index_(index), frame_(frame) {}
  FrameLease(FrameLease&& other) noexcept { *this = std::move(other); }
  FrameLease& operator=(FrameLease&& other) noexcept;
  FrameLease(const FrameLease&) = delete;
  FrameLease& operator=(const FrameLease&) = delete;
  ~FrameLease() { reset(); }

  explicit operator bool() const { return pool_ != nullptr; }
  const RawFrame& frame() const { return frame_; }
  void reset();

 private:
  FramePool* pool_ = nullptr;
  int index_ = -1;
  RawFrame frame_;
};

}  // namespace lineloc::drivers
