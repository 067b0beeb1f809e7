// Streaming parser for the replies the host reads. The host knows what it asked, so it tells the parser how
// many data words a good reply has; an error reply (status != 0) is the 2-byte header alone. Bytes arrive in
// any chunking, possibly with garbage before, inside or after a reply: a window that fails its checksum loses
// its first byte and the parser tries again from the next (resync), so one bad byte costs one reply at most.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "drivers/biclops/packet.hpp"

namespace lineloc::drivers::biclops {

class ReplyParser {
 public:
  enum class Step { kNeedMore, kReply };

  // Start waiting for a reply with `data_words` words (0..kMaxDataWords); drops whatever was buffered.
  void expect(int data_words);
  // Feeds one byte. kReply: reply() holds a checksum-valid reply (later bytes stay buffered).
  Step push(uint8_t byte);
  // Feeds bytes until a reply completes; returns how many were consumed (all of them when none completed).
  std::size_t push(std::span<const uint8_t> bytes, Step* step);

  const Reply& reply() const { return reply_; }
  // Bytes thrown away because no checksum-valid reply started at them, since construction.
  uint64_t bytes_discarded() const { return discarded_; }
  std::size_t buffered() const { return size_; }

 private:
  // Length of the reply that would start at buf_[0] (needs size_ >= 1).
  std::size_t candidate_length() const;
  void drop_front(std::size_t n);

  std::array<uint8_t, kMaxReplyBytes> buf_{};
  std::size_t size_ = 0;
  int expected_words_ = 0;
  Reply reply_;
  uint64_t discarded_ = 0;
};

}  // namespace lineloc::drivers::biclops
