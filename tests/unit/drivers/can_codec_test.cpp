// The CAN wheel-tick codec on byte vectors: both byte orders, every width, signedness, wrap-around,
// negative ticks, foreign ids, short frames, error frames.
#include <linux/can/error.h>

#include <gtest/gtest.h>

#include <vector>

#include "drivers/can_odometry/can_error_frame.hpp"
#include "drivers/can_odometry/can_frame_layout.hpp"

namespace lineloc::drivers {
namespace {

can_frame frame_of(uint32_t id, const std::vector<uint8_t>& bytes) {
  can_frame f{};
  f.can_id = id;
  f.len = static_cast<uint8_t>(bytes.size());
  for (size_t i = 0; i < bytes.size(); ++i) f.data[i] = bytes[i];
  return f;
}

CanFrameLayout layout(int bytes, ByteOrder order, bool is_signed, int left_offset = 0, int right_offset = 4) {
  CanFrameLayout l;
  l.left = {left_offset, bytes, order, is_signed};
  l.right = {right_offset, bytes, order, is_signed};
  return l;
}

TEST(CanCodec, LittleEndianSignedFourBytes) {
  TickCounts t;
  const auto f = frame_of(0x181, {0x78, 0x56, 0x34, 0x12, 0xFE, 0xFF, 0xFF, 0xFF});
  ASSERT_EQ(decode_ticks(layout(4, ByteOrder::kLittle, true), f, t), DecodeStatus::kOk);
  EXPECT_EQ(t.left, 0x12345678);
  EXPECT_EQ(t.right, -2);
}

TEST(CanCodec, BigEndianUnsignedFourBytes) {
  TickCounts t;
  const auto f = frame_of(0x181, {0x12, 0x34, 0x56, 0x78, 0xFF, 0xFF, 0xFF, 0xFE});
  ASSERT_EQ(decode_ticks(layout(4, ByteOrder::kBig, false), f, t), DecodeStatus::kOk);
  EXPECT_EQ(t.left, 0x12345678);
  EXPECT_EQ(t.right, 0xFFFFFFFE);
}

TEST(CanCodec, EveryWidthAndOrder) {
  const std::vector<uint8_t> bytes = {0x81, 0x02, 0x03, 0x04, 0x85, 0x06, 0x07, 0x08};
  struct Case {
    int width;
    ByteOrder order;
    bool is_signed;
    int64_t left, right;  // right field at offset 4
  };
  const Case cases[] = {
      {1, ByteOrder::kLittle, false, 0x81, 0x85},
      {1, ByteOrder::kBig, true, -127, -123},
      {2, ByteOrder::kLittle, false, 0x0281, 0x0685},
      {2, ByteOrder::kBig, true, static_cast<int16_t>(0x8102), static_cast<int16_t>(0x8506)},
      {3, ByteOrder::kLittle, true, 0x030281, 0x070685},
      {3, ByteOrder::kBig, false, 0x810203, 0x850607},
      {4, ByteOrder::kBig, true, static_cast<int32_t>(0x81020304), static_cast<int32_t>(0x85060708)},
  };
  for (const Case& c : cases) {
    TickCounts t;
    ASSERT_EQ(decode_ticks(layout(c.width, c.order, c.is_signed), frame_of(0x181, bytes), t),
              DecodeStatus::kOk);
    EXPECT_EQ(t.left, c.left) << "width " << c.width;
    EXPECT_EQ(t.right, c.right) << "width " << c.width;
  }
}

TEST(CanCodec, EncodeIsTheInverseOfDecode) {
  for (int width = 1; width <= 4; ++width) {
    for (ByteOrder order : {ByteOrder::kLittle, ByteOrder::kBig}) {
      // Unaligned offsets where the payload leaves room for them.
      const int first = width < 4 ? 1 : 0;
      const CanFrameLayout l = layout(width, order, true, first, first + width);
      ASSERT_TRUE(check_layout(l));
      const int64_t limit = int64_t{1} << (8 * width - 1);
      for (int64_t v : {int64_t{0}, int64_t{1}, int64_t{-1}, limit - 1, -limit}) {
        TickCounts t;
        ASSERT_EQ(decode_ticks(l, encode_ticks(l, v, -v - 1), t), DecodeStatus::kOk);
        EXPECT_EQ(t.left, v);
        EXPECT_EQ(t.right, -v - 1);
      }
    }
  }
}

TEST(CanCodec, WrapAroundIsAModularDifference) {
  const CounterField u8{0, 1, ByteOrder::kLittle, false};
  EXPECT_EQ(counter_delta(250, 4, u8), 10);   // forward across 255 -> 0
  EXPECT_EQ(counter_delta(4, 250, u8), -10);  // backward across 0 -> 255
  const CounterField s16{0, 2, ByteOrder::kLittle, true};
  EXPECT_EQ(counter_delta(32767, -32768, s16), 1);
  EXPECT_EQ(counter_delta(-32768, 32767, s16), -1);
  const CounterField s32{0, 4, ByteOrder::kBig, true};
  EXPECT_EQ(counter_delta(2147483600, -2147483600, s32), 96);
  const CounterField u32{0, 4, ByteOrder::kBig, false};
  EXPECT_EQ(counter_delta(0xFFFFFFF0LL, 0x10, u32), 32);
}

TEST(CanCodec, NegativeTicksWhenReversing) {
  const CounterField s32{0, 4, ByteOrder::kLittle, true};
  EXPECT_EQ(counter_delta(5, -3, s32), -8);
  const CounterField u24{0, 3, ByteOrder::kLittle, false};
  EXPECT_EQ(counter_delta(2, 0xFFFFFE, u24), -4);
}

TEST(CanCodec, RejectsOtherIdsFormatsAndShortFrames) {
  TickCounts t{7, 7};
  const CanFrameLayout l = layout(4, ByteOrder::kLittle, true);
  const std::vector<uint8_t> eight(8, 0);
  EXPECT_EQ(decode_ticks(l, frame_of(0x182, eight), t), DecodeStatus::kWrongId);
  // The same number as an extended id is another frame.
  EXPECT_EQ(decode_ticks(l, frame_of(CAN_EFF_FLAG | 0x181, eight), t), DecodeStatus::kWrongId);
  EXPECT_EQ(decode_ticks(l, frame_of(CAN_RTR_FLAG | 0x181, {}), t), DecodeStatus::kRemoteFrame);
  EXPECT_EQ(decode_ticks(l, frame_of(0x181, std::vector<uint8_t>(7, 0)), t), DecodeStatus::kShortFrame);
  can_frame bad_len = frame_of(0x181, eight);
  bad_len.len = 15;  // a corrupt length field must not read past the payload
  EXPECT_EQ(decode_ticks(l, bad_len, t), DecodeStatus::kShortFrame);
  EXPECT_EQ(decode_ticks(l, make_error_frame(CAN_ERR_BUSOFF), t), DecodeStatus::kErrorFrame);
  EXPECT_EQ(t.left, 7);  // untouched on failure

  CanFrameLayout extended = l;
  extended.frame_id = CAN_EFF_FLAG | 0x1ABCDEF;
  ASSERT_EQ(decode_ticks(extended, frame_of(CAN_EFF_FLAG | 0x1ABCDEF, eight), t), DecodeStatus::kOk);
  // A short layout is happy with a short frame.
  EXPECT_EQ(decode_ticks(layout(1, ByteOrder::kLittle, true, 0, 1), frame_of(0x181, {1, 2}), t),
            DecodeStatus::kOk);
}

TEST(CanCodec, LayoutChecksNameTheField) {
  CanFrameLayout l;
  l.right = {6, 4, ByteOrder::kLittle, true};
  ASSERT_FALSE(check_layout(l));
  EXPECT_NE(check_layout(l).error().message.find("odometry.can.right.offset"), std::string::npos);
  l = {};
  l.left.bytes = 5;
  EXPECT_NE(check_layout(l).error().message.find("odometry.can.left.bytes"), std::string::npos);
  l = {};
  l.frame_id = 0x800;  // 12 bits without the extended flag
  EXPECT_FALSE(check_layout(l));
  EXPECT_TRUE(check_layout(CanFrameLayout{}));
}

TEST(CanCodec, ErrorFramesDecodeToHealthEvents) {
  EXPECT_TRUE(decode_error_frame(make_error_frame(CAN_ERR_BUSOFF)).bus_off);
  EXPECT_TRUE(decode_error_frame(make_error_frame(CAN_ERR_RESTARTED)).restarted);
  const CanErrorInfo passive = decode_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE));
  EXPECT_TRUE(passive.controller_problem);
  EXPECT_FALSE(passive.bus_off);
  const CanErrorInfo active = decode_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE));
  EXPECT_TRUE(active.error_active);
  EXPECT_FALSE(active.controller_problem);
  EXPECT_TRUE(decode_error_frame(make_error_frame(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW)).rx_overflow);
  EXPECT_EQ(can_error_subscription_mask() & CAN_ERR_BUSERROR, 0u);  // bus errors would flood
  EXPECT_NE(can_error_subscription_mask() & CAN_ERR_BUSOFF, 0u);
}

}  // namespace
}  // namespace lineloc::drivers
