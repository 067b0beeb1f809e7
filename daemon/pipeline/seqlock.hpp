// A value published by one writer thread and read by any number of readers without locks and without
// tearing (DESIGN.md §2: the pose snapshot). The value is stored as relaxed atomic words between two
// sequence-counter updates; a reader retries when a write overlapped its copy. Only for trivially copyable
// values of modest size (a pose message, a motion state).
//
// Thread context: store() on the one writer thread; load() on any thread; never blocks the writer.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace lineloc::daemon {

template <typename T>
class SeqLock {
  static_assert(std::is_trivially_copyable_v<T>, "SeqLock holds trivially copyable values only");
  static constexpr std::size_t kWords = (sizeof(T) + 7) / 8;

 public:
  void store(const T& value) {
    std::array<uint64_t, kWords> words{};
    std::memcpy(words.data(), &value, sizeof(T));
    const uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);  // odd: a write is in progress
    // Release stores (no standalone fences: GCC's TSan rejects them): a reader that sees any new word also
    // sees the odd sequence stored before it, and so retries.
    for (std::size_t i = 0; i < kWords; ++i) words_[i].store(words[i], std::memory_order_release);
    seq_.store(s + 2, std::memory_order_release);
  }

  // False when nothing was ever stored.
  bool load(T& out) const {
    std::array<uint64_t, kWords> words{};
    uint64_t before = 0;
    for (;;) {
      before = seq_.load(std::memory_order_acquire);
      if (before == 0) return false;
      if (before & 1) continue;
      // Acquire loads keep the second sequence read after every word read.
      for (std::size_t i = 0; i < kWords; ++i) words[i] = words_[i].load(std::memory_order_acquire);
      if (seq_.load(std::memory_order_relaxed) == before) break;
    }
    std::memcpy(static_cast<void*>(&out), words.data(), sizeof(T));  // trivially copyable (asserted)
    return true;
  }

 private:
  std::atomic<uint64_t> seq_{0};
  std::array<std::atomic<uint64_t>, kWords> words_{};
};

}  // namespace lineloc::daemon
