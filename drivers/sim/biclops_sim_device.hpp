// The simulated Biclops controller without I/O: bytes in, reply packets out, using the driver's own codec
// (CommandParser, encode_reply), and two BiclopsSimAxis. The pty shell (biclops_sim.hpp) owns one and feeds
// it.
#pragma once

#include <array>
#include <cstdint>

#include "drivers/biclops/command_parser.hpp"
#include "drivers/biclops/packet.hpp"
#include "drivers/sim/biclops_sim_axis.hpp"

namespace lineloc::drivers::sim {

struct SimHeadSpec {
  SimAxisSpec pan{0, -185, 185, 30};
  SimAxisSpec tilt{0, -65, 65, 30};
  uint32_t version = 0x00020A01;  // what GetVersion answers
};

class BiclopsSimDevice {
 public:
  explicit BiclopsSimDevice(const SimHeadSpec& spec);

  // Feeds one byte from the host. True when it completed a packet that gets an answer, written to *reply.
  bool receive(uint8_t byte, biclops::ReplyPacket* reply);
  void step(double dt);

  const BiclopsSimAxis& axis(biclops::Axis a) const { return axes_[static_cast<int>(a)]; }
  uint64_t commands() const { return commands_; }
  uint64_t checksum_errors() const { return checksum_errors_; }

 private:
  biclops::ReplyPacket execute(const biclops::Command& c);

  SimHeadSpec spec_;
  std::array<BiclopsSimAxis, biclops::kAxisCount> axes_;
  biclops::CommandParser parser_;
  uint64_t commands_ = 0, checksum_errors_ = 0;
};

}  // namespace lineloc::drivers::sim
