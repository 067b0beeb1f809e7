#include "drivers/can_odometry/can_frame_layout.hpp"

#include <string>

namespace lineloc::drivers {
namespace {

Status check_field(const char* name, const CounterField& f) {
  const std::string key = std::string("odometry.can.") + name;
  if (f.bytes < 1 || f.bytes > 4)
    return Error{key + ".bytes: must be 1..4 (got " + std::to_string(f.bytes) + ")"};
  if (f.offset < 0 || f.offset + f.bytes > CAN_MAX_DLEN) {
    return Error{key + ".offset: the field (bytes " + std::to_string(f.offset) + ".." +
                 std::to_string(f.offset + f.bytes - 1) + ") must lie within the 8-byte payload"};
  }
  return ok_status();
}

uint64_t width_mask(int bytes) { return (uint64_t{1} << (8 * bytes)) - 1; }

int64_t extract_counter(const uint8_t* data, const CounterField& f) {
  uint64_t raw = 0;
  for (int i = 0; i < f.bytes; ++i) {
    const int byte = f.order == ByteOrder::kLittle ? f.offset + f.bytes - 1 - i : f.offset + i;
    raw = (raw << 8) | data[byte];
  }
  if (f.is_signed && (raw >> (8 * f.bytes - 1)) != 0) raw |= ~width_mask(f.bytes);  // sign-extend
  return static_cast<int64_t>(raw);
}

void write_field(uint8_t* data, const CounterField& f, int64_t value) {
  uint64_t raw = static_cast<uint64_t>(value);
  for (int i = 0; i < f.bytes; ++i) {
    const int byte = f.order == ByteOrder::kLittle ? f.offset + i : f.offset + f.bytes - 1 - i;
    data[byte] = static_cast<uint8_t>(raw & 0xFF);
    raw >>= 8;
  }
}

}  // namespace

Status check_layout(const CanFrameLayout& layout) {
  const uint32_t id = layout.frame_id;
  if ((id & (CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0) {
    return Error{"odometry.can.frame_id: must not carry the RTR or error flag"};
  }
  if ((id & CAN_EFF_FLAG) == 0 && id > CAN_SFF_MASK) {
    return Error{
        "odometry.can.frame_id: a standard id is 11 bits (<= 0x7FF); extended ids are 0x80000000 | id"};
  }
  if (Status s = check_field("left", layout.left); !s) return s;
  return check_field("right", layout.right);
}

int required_dlc(const CanFrameLayout& layout) {
  const int l = layout.left.offset + layout.left.bytes;
  const int r = layout.right.offset + layout.right.bytes;
  return l > r ? l : r;
}

const char* to_string(DecodeStatus status) {
  switch (status) {
    case DecodeStatus::kOk:
      return "ok";
    case DecodeStatus::kErrorFrame:
      return "error frame";
    case DecodeStatus::kRemoteFrame:
      return "remote frame";
    case DecodeStatus::kWrongId:
      return "wrong id";
    case DecodeStatus::kShortFrame:
      return "short frame";
  }
  return "unknown";
}

DecodeStatus decode_ticks(const CanFrameLayout& layout, const can_frame& frame, TickCounts& out) {
  if ((frame.can_id & CAN_ERR_FLAG) != 0) return DecodeStatus::kErrorFrame;
  if ((frame.can_id & CAN_RTR_FLAG) != 0) return DecodeStatus::kRemoteFrame;
  const uint32_t mask = (frame.can_id & CAN_EFF_FLAG) != 0 ? (CAN_EFF_FLAG | CAN_EFF_MASK) : CAN_SFF_MASK;
  if ((frame.can_id & mask) != layout.frame_id) return DecodeStatus::kWrongId;
  if (frame.len < required_dlc(layout) || frame.len > CAN_MAX_DLEN) return DecodeStatus::kShortFrame;
  out.left = extract_counter(frame.data, layout.left);
  out.right = extract_counter(frame.data, layout.right);
  return DecodeStatus::kOk;
}

can_frame encode_ticks(const CanFrameLayout& layout, int64_t left, int64_t right) {
  can_frame frame{};
  frame.can_id = layout.frame_id;
  frame.len = static_cast<uint8_t>(required_dlc(layout));
  write_field(frame.data, layout.left, left);
  write_field(frame.data, layout.right, right);
  return frame;
}

int64_t counter_delta(int64_t previous, int64_t current, const CounterField& field) {
  const int bits = 8 * field.bytes;
  const uint64_t diff =
      (static_cast<uint64_t>(current) - static_cast<uint64_t>(previous)) & width_mask(field.bytes);
  const uint64_t half = uint64_t{1} << (bits - 1);
  return diff >= half ? static_cast<int64_t>(diff) - static_cast<int64_t>(uint64_t{1} << bits)
                      : static_cast<int64_t>(diff);
}

}  // namespace lineloc::drivers
