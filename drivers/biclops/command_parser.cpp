#include "drivers/biclops/command_parser.hpp"

namespace lineloc::drivers::biclops {

CommandParser::Step CommandParser::push(uint8_t byte) {
  buf_[size_++] = byte;
  if (size_ < 4) return Step::kNeedMore;
  // An unknown opcode has no known length: treat it as header-only, the chip then rejects it.
  const int words = command_data_words(buf_[3]);
  const std::size_t need = 4 + 2 * static_cast<std::size_t>(words < 0 ? 0 : words);
  if (size_ < need) return Step::kNeedMore;
  size_ = 0;
  if (!checksum_ok({buf_.data(), need})) return Step::kBadChecksum;
  command_.address = buf_[0];
  command_.axis = buf_[2];
  command_.opcode = buf_[3];
  command_.word_count = static_cast<uint8_t>(words < 0 ? 0 : words);
  command_.words = {};
  for (std::size_t w = 0; w < command_.word_count; ++w)
    command_.words[w] = static_cast<uint16_t>((buf_[4 + 2 * w] << 8) | buf_[5 + 2 * w]);
  return Step::kCommand;
}

}  // namespace lineloc::drivers::biclops
