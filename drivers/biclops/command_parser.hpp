// Streaming parser for the commands the device reads (the simulator uses it; a protocol sniffer could). Like
// the Navigator chip it frames by length: the opcode fixes the packet length, and a packet whose checksum
// fails is discarded whole and answered with a checksum-error status. That is why the host's resync (send
// 0x00 until a byte comes back) works: zeros complete whatever partial packet the chip holds.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/biclops/packet.hpp"

namespace lineloc::drivers::biclops {

class CommandParser {
 public:
  enum class Step { kNeedMore, kCommand, kBadChecksum };

  Step push(uint8_t byte);
  const Command& command() const { return command_; }
  std::size_t buffered() const { return size_; }
  void clear() { size_ = 0; }

 private:
  std::array<uint8_t, kMaxCommandBytes> buf_{};
  std::size_t size_ = 0;
  Command command_;
};

}  // namespace lineloc::drivers::biclops
