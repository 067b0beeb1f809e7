// The Biclops serial protocol (PMD Navigator motion processor), DESIGN.md §3: opcodes, event and signal bits,
// how many data words each command carries and each reply returns. Pure constants and lookups, no I/O.
#pragma once

#include <cstdint>

namespace lineloc::drivers::biclops {

enum class Opcode : uint8_t {
  kNoOp = 0x00,
  kSetPosition = 0x10,
  kSetVelocity = 0x11,
  kSetJerk = 0x13,
  kUpdate = 0x1A,
  kGetEventStatus = 0x31,
  kResetEventStatus = 0x34,
  kGetCaptureValue = 0x36,
  kGetActualPosition = 0x37,
  kReset = 0x39,
  kSetActualPosition = 0x4D,
  kMultiUpdate = 0x5B,
  kGetVersion = 0x8F,
  kSetAcceleration = 0x90,
  kSetDeceleration = 0x91,
  kSetProfileMode = 0xA0,
  kGetSignalStatus = 0xA4,
  kGetActivityStatus = 0xA6,
  kSetAutoStopMode = 0xD2,
  kSetCaptureSource = 0xD8,
  kSetMotorMode = 0xDC,
  kAdjustActualPosition = 0xF5,
};

// The head's two axes; the axis byte of a packet and the bit in a MultiUpdate mask.
enum class Axis : uint8_t { kPan = 0, kTilt = 1 };
constexpr int kAxisCount = 2;
constexpr uint16_t axis_mask(Axis a) { return static_cast<uint16_t>(1u << static_cast<unsigned>(a)); }

namespace event {
constexpr uint16_t kMotionComplete = 0x01;
constexpr uint16_t kCaptureReceived = 0x08;
constexpr uint16_t kMotionError = 0x10;
constexpr uint16_t kPositiveLimit = 0x20;
constexpr uint16_t kNegativeLimit = 0x40;
constexpr uint16_t kInstructionError = 0x80;
// The events that end a move badly: what the driver and the homing check after every motion.
constexpr uint16_t kFailures = kMotionError | kPositiveLimit | kNegativeLimit;
}  // namespace event

namespace signal {
constexpr uint16_t kHome = 0x0008;  // GetSignalStatus: the home switch is active
}

namespace activity {
constexpr uint16_t kInMotion = 0x0400;  // GetActivityStatus: a profile is running
}

// SetCaptureSource argument.
enum class CaptureSource : uint16_t { kIndex = 0, kHome = 1 };
// SetProfileMode argument: trapezoidal point-to-point is the only mode this driver uses.
constexpr uint16_t kProfileTrapezoidal = 0;

// Reply status byte. 0 is success; the chip answers a bad packet with an error status and no data.
namespace status {
constexpr uint8_t kOk = 0x00;
constexpr uint8_t kInvalidInstruction = 0x02;
constexpr uint8_t kInvalidAxis = 0x03;
constexpr uint8_t kBadChecksum = 0x09;
}  // namespace status

constexpr int kMaxDataWords = 2;
// Longest packets: a command header of 4 bytes plus 2 words, a reply header of 2 bytes plus 2 words.
constexpr int kMaxCommandBytes = 4 + 2 * kMaxDataWords;
constexpr int kMaxReplyBytes = 2 + 2 * kMaxDataWords;

// Data words a command carries, or -1 for an opcode this codec does not know (its length is unknowable).
int command_data_words(uint8_t opcode);
// Data words a successful reply to `opcode` returns, 0 for most commands; -1 for Reset, which gets no reply.
int reply_data_words(Opcode opcode);
// Human-readable opcode name for error messages ("GetEventStatus"), "unknown" otherwise.
const char* to_string(Opcode opcode);

}  // namespace lineloc::drivers::biclops
