// libFuzzer target for the CAN wheel-tick codec: the first bytes choose a frame layout (id, offsets,
// widths, byte orders, signedness), the rest are 16-byte struct can_frame images fed to the decoder, the
// error-frame decoder and the integrator. Checks: no crash or UB; a layout that passes check_layout decodes
// what encode_ticks wrote; counter_delta stays within half the counter range.
#include <linux/can.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "drivers/can_odometry/can_error_frame.hpp"
#include "drivers/can_odometry/can_frame_layout.hpp"
#include "drivers/can_odometry/tick_integrator.hpp"

using namespace lineloc::drivers;

namespace {
CounterField field_from(uint8_t b) {
  return {b & 0x7, ((b >> 3) & 0x3) + 1, (b & 0x20) ? ByteOrder::kBig : ByteOrder::kLittle, (b & 0x40) != 0};
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 6) return 0;
  CanOdometryConfig config;
  std::memcpy(&config.layout.frame_id, data, 4);
  config.layout.left = field_from(data[4]);
  config.layout.right = field_from(data[5]);
  data += 6;
  size -= 6;
  if (!check_layout(config.layout)) return 0;
  TickIntegrator integrator(config);
  for (; size >= sizeof(can_frame); data += sizeof(can_frame), size -= sizeof(can_frame)) {
    can_frame frame;
    std::memcpy(&frame, data, sizeof frame);
    TickCounts counts;
    const DecodeStatus st = decode_ticks(config.layout, frame, counts);
    if (st == DecodeStatus::kErrorFrame) {
      (void)decode_error_frame(frame);
    } else if (st == DecodeStatus::kOk) {
      OdometryIncrement inc;
      if (integrator.update(counts, 0, inc)) {
        const int64_t half = int64_t{1} << (8 * config.layout.left.bytes - 1);
        if (inc.d_left_ticks < -half || inc.d_left_ticks >= half) std::abort();
      }
      // Round trip: what we decoded, encoded again, decodes to the same counters.
      TickCounts again;
      if (decode_ticks(config.layout, encode_ticks(config.layout, counts.left, counts.right), again) !=
          DecodeStatus::kOk) {
        std::abort();
      }
      // Overlapping fields make the second write win, so only compare disjoint layouts.
      const auto& l = config.layout.left;
      const auto& r = config.layout.right;
      const bool disjoint = l.offset + l.bytes <= r.offset || r.offset + r.bytes <= l.offset;
      if (disjoint && (again.left != counts.left || again.right != counts.right)) std::abort();
    }
  }
  return 0;
}
