// The wheel-tick frame as configuration (DESIGN.md §5 `odometry.can`): which CAN id carries the two
// cumulative tick counters, where each counter sits in the payload, how wide it is, its byte order and
// signedness. Pure: bytes in, integers out; no allocation, so it runs in the driver's steady-state loop.
#pragma once

#include <linux/can.h>

#include <cstdint>

#include "core/common/result.hpp"

namespace lineloc::drivers {

enum class ByteOrder { kLittle, kBig };

// One tick counter inside the 8-byte payload.
struct CounterField {
  int offset = 0;  // first byte, 0..7
  int bytes = 4;   // width, 1..4; the counter wraps at 2^(8 * bytes)
  ByteOrder order = ByteOrder::kLittle;
  bool is_signed = true;
};

struct CanFrameLayout {
  // Standard 11-bit id, or CAN_EFF_FLAG | 29-bit id for an extended frame (the SocketCAN convention).
  uint32_t frame_id = 0x181;
  CounterField left{0, 4, ByteOrder::kLittle, true};
  CounterField right{4, 4, ByteOrder::kLittle, true};
};

// Fields inside the payload, widths 1..4, the id a valid standard or extended id. Messages name the field.
Status check_layout(const CanFrameLayout& layout);

// The payload length a frame needs to carry both counters.
int required_dlc(const CanFrameLayout& layout);

// The raw counter values of one frame (sign-extended when the field is signed).
struct TickCounts {
  int64_t left = 0;
  int64_t right = 0;
};

enum class DecodeStatus {
  kOk,
  kErrorFrame,   // CAN_ERR_FLAG set: decode it with decode_error_frame()
  kRemoteFrame,  // RTR: no payload
  kWrongId,      // another frame on the bus (or the other frame format: standard vs extended)
  kShortFrame,   // DLC too small for the configured fields
};
const char* to_string(DecodeStatus status);

// Reads both counters of `frame` into `out` (untouched unless kOk). `layout` must pass check_layout.
DecodeStatus decode_ticks(const CanFrameLayout& layout, const can_frame& frame, TickCounts& out);

// The frame a device with counters `left`, `right` sends (each truncated to its field's width): the
// simulated bus's encoder and the decoder's inverse in tests.
can_frame encode_ticks(const CanFrameLayout& layout, int64_t left, int64_t right);

// The signed travel, in ticks, from counter value `previous` to `current` of `field`: the difference modulo
// 2^(8 * bytes), taken in [-2^(8 * bytes - 1), 2^(8 * bytes - 1)). Correct across wrap-around as long as a
// wheel turns less than half the counter range between two frames; frames lost in between do no harm
// because the counters are cumulative.
int64_t counter_delta(int64_t previous, int64_t current, const CounterField& field);

}  // namespace lineloc::drivers
