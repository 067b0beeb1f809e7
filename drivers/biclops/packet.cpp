#include "drivers/biclops/packet.hpp"

namespace lineloc::drivers::biclops {

uint8_t checksum_for(std::span<const uint8_t> bytes) {
  unsigned sum = 0;
  for (uint8_t b : bytes) sum += b;
  return static_cast<uint8_t>(0x100 - (sum & 0xFF));
}

bool checksum_ok(std::span<const uint8_t> bytes) {
  unsigned sum = 0;
  for (uint8_t b : bytes) sum += b;
  return (sum & 0xFF) == 0;
}

namespace {

// Writes the words big-endian from `at`; returns the index after them.
uint8_t put_words(uint8_t* out, uint8_t at, std::span<const uint16_t> words) {
  for (uint16_t w : words) {
    out[at++] = static_cast<uint8_t>(w >> 8);
    out[at++] = static_cast<uint8_t>(w & 0xFF);
  }
  return at;
}

}  // namespace

CommandPacket encode_command(uint8_t address, Axis axis, Opcode op, std::span<const uint16_t> words) {
  CommandPacket p;
  if (command_data_words(static_cast<uint8_t>(op)) != static_cast<int>(words.size())) return p;
  p.bytes[0] = static_cast<uint8_t>(address & 0x1F);
  p.bytes[2] = static_cast<uint8_t>(axis);
  p.bytes[3] = static_cast<uint8_t>(op);
  p.size = put_words(p.bytes.data(), 4, words);
  p.bytes[1] = 0;
  p.bytes[1] = checksum_for(p.view());
  return p;
}

ReplyPacket encode_reply(uint8_t status, std::span<const uint16_t> words) {
  ReplyPacket p;
  p.bytes[0] = status;
  p.size =
      put_words(p.bytes.data(), 2, words.first(words.size() < kMaxDataWords ? words.size() : kMaxDataWords));
  p.bytes[1] = 0;
  p.bytes[1] = checksum_for(p.view());
  return p;
}

}  // namespace lineloc::drivers::biclops
