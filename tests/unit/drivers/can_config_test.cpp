// The `odometry:` section (DESIGN.md §5): the documented example parses to what it says, and mistakes are
// reported with the key path and the reason.
#include <gtest/gtest.h>

#include "drivers/can_odometry/can_odometry_config.hpp"

namespace lineloc::drivers {
namespace {

constexpr char kExample[] = R"(
odometry:
  can:
    interface: can0
    frame_id: 0x181
    left:  {offset: 0, bytes: 4, endian: little, signed: true}
    right: {offset: 4, bytes: 2, endian: big, signed: false}
  ticks_per_metre: {left: 40000.0, right: 39000.5}
  track_width: 0.56
  timeout: 0.5
)";

TEST(CanConfig, ParsesTheDesignExample) {
  auto c = parse_odometry_config_text(kExample, "odom.yaml");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->interface, "can0");
  EXPECT_EQ(c->layout.frame_id, 0x181u);
  EXPECT_EQ(c->layout.right.offset, 4);
  EXPECT_EQ(c->layout.right.bytes, 2);
  EXPECT_EQ(c->layout.right.order, ByteOrder::kBig);
  EXPECT_FALSE(c->layout.right.is_signed);
  EXPECT_DOUBLE_EQ(c->ticks_per_metre_right, 39000.5);
  EXPECT_DOUBLE_EQ(c->track_width, 0.56);
}

void expect_can_error(const std::string& yaml, const std::string& part) {
  auto c = parse_odometry_config_text(yaml, "odom.yaml");
  ASSERT_FALSE(c) << "accepted: " << yaml;
  EXPECT_NE(c.error().message.find(part), std::string::npos) << c.error().message;
  EXPECT_EQ(c.error().message.rfind("odom.yaml", 0), 0u) << c.error().message;
}

TEST(CanConfig, ErrorsNameTheKeyPathAndReason) {
  expect_can_error("other: 1\n", "no 'odometry:' section");
  expect_can_error("odometry:\n  can:\n    left: {bytes: 5}\n", "odometry.can.left.bytes: must be 1..4");
  expect_can_error("odometry:\n  can:\n    left: {endian: middle}\n", "odometry.can.left.endian");
  expect_can_error("odometry:\n  can:\n    right: {signed: maybe}\n", "odometry.can.right.signed");
  expect_can_error("odometry:\n  can:\n    frame_id: 0xZZ\n", "odometry.can.frame_id: expected an integer");
  expect_can_error("odometry:\n  can:\n    frame_id: 0x800\n", "odometry.can.frame_id");
  expect_can_error("odometry:\n  track_width: -1\n", "odometry.track_width: must be > 0");
  expect_can_error("odometry:\n  track_width: wide\n", "odometry.track_width: expected a number");
  expect_can_error("odometry:\n  ticks_per_metre: {left: 0}\n", "odometry.ticks_per_metre.left");
  expect_can_error("odometry:\n  trackwidth: 0.5\n", "odometry.trackwidth: unknown key");
  expect_can_error("odometry:\n  can:\n    right: {offset: 6, bytes: 4}\n", "odometry.can.right.offset");
  expect_can_error("odometry: [1, 2\n", "odom.yaml:");  // YAML syntax error, with a line
}

TEST(CanConfig, MissingFileIsAnError) {
  auto c = load_odometry_config("/nonexistent/odom.yaml");
  ASSERT_FALSE(c);
  EXPECT_NE(c.error().message.find("/nonexistent/odom.yaml"), std::string::npos);
}

}  // namespace
}  // namespace lineloc::drivers
