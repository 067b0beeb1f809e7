#include "drivers/biclops/reply_parser.hpp"

namespace lineloc::drivers::biclops {

void ReplyParser::expect(int data_words) {
  expected_words_ = data_words < 0 ? 0 : (data_words > kMaxDataWords ? kMaxDataWords : data_words);
  size_ = 0;
}

std::size_t ReplyParser::candidate_length() const {
  return buf_[0] == status::kOk ? 2 + 2 * static_cast<std::size_t>(expected_words_) : 2;
}

void ReplyParser::drop_front(std::size_t n) {
  for (std::size_t i = n; i < size_; ++i) buf_[i - n] = buf_[i];
  size_ -= n;
}

ReplyParser::Step ReplyParser::push(uint8_t byte) {
  // Between calls the buffer holds at most kMaxReplyBytes - 1 bytes (the loop below leaves no complete
  // candidate of the longest length), so there is room for this one.
  buf_[size_++] = byte;
  while (size_ > 0) {
    const std::size_t need = candidate_length();
    if (size_ < need) return Step::kNeedMore;
    if (checksum_ok({buf_.data(), need})) {
      reply_.status = buf_[0];
      reply_.word_count = static_cast<uint8_t>((need - 2) / 2);
      reply_.words = {};
      for (std::size_t w = 0; w < reply_.word_count; ++w)
        reply_.words[w] = static_cast<uint16_t>((buf_[2 + 2 * w] << 8) | buf_[3 + 2 * w]);
      drop_front(need);
      return Step::kReply;
    }
    drop_front(1);
    ++discarded_;
  }
  return Step::kNeedMore;
}

std::size_t ReplyParser::push(std::span<const uint8_t> bytes, Step* step) {
  *step = Step::kNeedMore;
  for (std::size_t i = 0; i < bytes.size(); ++i) {
    if (push(bytes[i]) == Step::kReply) {
      *step = Step::kReply;
      return i + 1;
    }
  }
  return bytes.size();
}

}  // namespace lineloc::drivers::biclops
