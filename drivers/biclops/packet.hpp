// Biclops packets as bytes (DESIGN.md §3). Command: [addr & 0x1F][checksum][axis][opcode][words, big-endian];
// reply: [status][checksum][words]. The checksum byte makes every byte of a packet sum to 0 mod 256.
// Fixed-size buffers only, so building and parsing never allocate.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "drivers/biclops/protocol.hpp"

namespace lineloc::drivers::biclops {

struct CommandPacket {
  std::array<uint8_t, kMaxCommandBytes> bytes{};
  uint8_t size = 0;  // 0: not a valid command (wrong number of data words for the opcode)
  std::span<const uint8_t> view() const { return {bytes.data(), size}; }
};

struct ReplyPacket {
  std::array<uint8_t, kMaxReplyBytes> bytes{};
  uint8_t size = 0;
  std::span<const uint8_t> view() const { return {bytes.data(), size}; }
};

// A decoded command (what the device receives). `axis` is the raw byte: garbage may name any axis.
struct Command {
  uint8_t address = 0;
  uint8_t axis = 0;
  uint8_t opcode = 0;
  std::array<uint16_t, kMaxDataWords> words{};
  uint8_t word_count = 0;
  int32_t value32() const { return static_cast<int32_t>((uint32_t{words[0]} << 16) | words[1]); }
};

// A decoded reply (what the host receives). Error replies (status != 0) carry no data.
struct Reply {
  uint8_t status = status::kOk;
  std::array<uint16_t, kMaxDataWords> words{};
  uint8_t word_count = 0;
  uint16_t value16() const { return words[0]; }
  int32_t value32() const { return static_cast<int32_t>((uint32_t{words[0]} << 16) | words[1]); }
};

// A 32-bit value as two data words, high word first.
constexpr std::array<uint16_t, 2> split32(int32_t v) {
  const auto u = static_cast<uint32_t>(v);
  return {static_cast<uint16_t>(u >> 16), static_cast<uint16_t>(u & 0xFFFF)};
}

// The byte that makes `bytes` plus itself sum to 0 mod 256.
uint8_t checksum_for(std::span<const uint8_t> bytes);
// True when every byte sums to 0 mod 256.
bool checksum_ok(std::span<const uint8_t> bytes);

// `words.size()` must equal command_data_words(op); otherwise the packet has size 0.
CommandPacket encode_command(uint8_t address, Axis axis, Opcode op, std::span<const uint16_t> words = {});
// A reply with `words` (at most kMaxDataWords; extra words are not sent).
ReplyPacket encode_reply(uint8_t status, std::span<const uint16_t> words = {});

}  // namespace lineloc::drivers::biclops
