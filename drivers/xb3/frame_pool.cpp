#include "drivers/xb3/frame_pool.hpp"

#include <bit>

namespace lineloc::drivers {

void FramePool::allocate(int buffers, std::size_t bytes_each) {
  if (buffers < 1) buffers = 1;
  if (buffers > kMaxBuffers) buffers = kMaxBuffers;
  bytes_each_ = bytes_each;
  buffers_.assign(static_cast<std::size_t>(buffers), std::vector<uint8_t>(bytes_each));
  used_.store(0, std::memory_order_release);
}

int FramePool::in_use() const { return std::popcount(used_.load(std::memory_order_acquire)); }

int FramePool::acquire() {
  const uint32_t all = size() == 32 ? ~0u : ((1u << size()) - 1u);
  uint32_t used = used_.load(std::memory_order_acquire);
  while (true) {
    const uint32_t free = ~used & all;
    if (free == 0) return -1;
    const int index = std::countr_zero(free);
    // acquire ordering: the previous holder's reads of the buffer happen before our writes to it.
    if (used_.compare_exchange_weak(used, used | (1u << index), std::memory_order_acq_rel)) return index;
  }
}

void FramePool::release(int index) { used_.fetch_and(~(1u << index), std::memory_order_release); }

FrameLease& FrameLease::operator=(FrameLease&& other) noexcept {
  if (this != &other) {
    reset();
    pool_ = other.pool_;
    index_ = other.index_;
    frame_ = other.frame_;
    other.pool_ = nullptr;
    other.index_ = -1;
  }
  return *this;
}

void FrameLease::reset() {
  if (pool_ != nullptr) pool_->release(index_);
  pool_ = nullptr;
  index_ = -1;
}

}  // namespace lineloc::drivers
