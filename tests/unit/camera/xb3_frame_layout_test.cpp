#include <gtest/gtest.h>

#include <vector>

#include "core/camera/deinterleave.hpp"

namespace lineloc {
namespace {

// A raw frame whose byte b of pixel p is (p * 7 + b * 50) mod 256, so every plane and position differs.
std::vector<uint8_t> numbered_frame(int width, int height, int bytes_per_pixel) {
  std::vector<uint8_t> raw(static_cast<std::size_t>(width) * height * bytes_per_pixel);
  for (std::size_t p = 0; p < raw.size() / bytes_per_pixel; ++p) {
    for (int b = 0; b < bytes_per_pixel; ++b)
      raw[p * bytes_per_pixel + b] = static_cast<uint8_t>(p * 7 + b * 50);
  }
  return raw;
}

TEST(Xb3FrameLayout, Rgb8SplitsIntoThreeVendorOrderedPlanes) {
  const RawFrameLayout layout{ColourCoding::kRgb8, 8, 4, default_sensor_map(ColourCoding::kRgb8)};
  const auto raw = numbered_frame(8, 4, 3);
  BayerPlanes planes;
  ASSERT_TRUE(deinterleave_frame(raw, layout, planes).ok());
  EXPECT_EQ(planes.count, 3);
  EXPECT_EQ(planes.width, 8);
  EXPECT_EQ(planes.height, 4);
  // Vendor order: byte 0 (red) = right, 1 (green) = middle, 2 (blue) = left.
  const auto right = planes.of(Sensor::kRight), middle = planes.of(Sensor::kMiddle),
             left = planes.of(Sensor::kLeft);
  ASSERT_EQ(right.size(), 32u);
  for (std::size_t p = 0; p < 32; ++p) {
    EXPECT_EQ(right[p], raw[p * 3 + 0]);
    EXPECT_EQ(middle[p], raw[p * 3 + 1]);
    EXPECT_EQ(left[p], raw[p * 3 + 2]);
  }
}

TEST(Xb3FrameLayout, Raw16SplitsIntoTwoPlanesAndHasNoMiddle) {
  const RawFrameLayout layout{ColourCoding::kRaw16, 6, 2, default_sensor_map(ColourCoding::kRaw16)};
  const auto raw = numbered_frame(6, 2, 2);
  BayerPlanes planes;
  ASSERT_TRUE(deinterleave_frame(raw, layout, planes).ok());
  EXPECT_EQ(planes.count, 2);
  EXPECT_TRUE(planes.of(Sensor::kMiddle).empty());
  const auto right = planes.of(Sensor::kRight), left = planes.of(Sensor::kLeft);
  for (std::size_t p = 0; p < 12; ++p) {
    EXPECT_EQ(right[p], raw[p * 2]);
    EXPECT_EQ(left[p], raw[p * 2 + 1]);
  }
}

TEST(Xb3FrameLayout, SensorMapFromConfigurationIsHonoured) {
  // Open drivers disagree on left/right: with the map reversed the bytes land in the other planes.
  RawFrameLayout layout{ColourCoding::kRgb8, 4, 2,
                        SensorMap{{Sensor::kLeft, Sensor::kMiddle, Sensor::kRight}}};
  const auto raw = numbered_frame(4, 2, 3);
  BayerPlanes planes;
  ASSERT_TRUE(deinterleave_frame(raw, layout, planes).ok());
  EXPECT_EQ(planes.of(Sensor::kLeft)[5], raw[5 * 3 + 0]);
  EXPECT_EQ(planes.of(Sensor::kRight)[5], raw[5 * 3 + 2]);
  EXPECT_EQ(planes.sensor[0], Sensor::kLeft);
}

TEST(Xb3FrameLayout, WrongSizeIsRefusedWithWhatWasExpected) {
  const RawFrameLayout layout{ColourCoding::kRgb8, 1280, 960, default_sensor_map(ColourCoding::kRgb8)};
  std::vector<uint8_t> raw(1280 * 960 * 2);  // a 16-bit frame's size
  BayerPlanes planes;
  const Status s = deinterleave_frame(raw, layout, planes);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("needs 3686400 bytes"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("buffer has 2457600"), std::string::npos) << s.error().message;
  EXPECT_EQ(planes.count, 0);  // untouched
}

TEST(Xb3FrameLayout, PacketPaddingAfterTheImageIsIgnored) {
  const RawFrameLayout layout{ColourCoding::kRaw16, 4, 2, default_sensor_map(ColourCoding::kRaw16)};
  auto raw = numbered_frame(4, 2, 2);
  raw.resize(raw.size() + 100, 0xEE);
  BayerPlanes planes;
  ASSERT_TRUE(deinterleave_frame(raw, layout, planes).ok());
  EXPECT_EQ(planes.of(Sensor::kLeft)[7], raw[15]);
}

TEST(Xb3FrameLayout, BadLayoutsAreRefused) {
  RawFrameLayout twice{ColourCoding::kRgb8, 4, 2, SensorMap{{Sensor::kLeft, Sensor::kLeft, Sensor::kRight}}};
  const Status dup = validate_layout(twice);
  ASSERT_FALSE(dup.ok());
  EXPECT_NE(dup.error().message.find("both name the left sensor"), std::string::npos);
  // In 16-bit modes the unused third entry may repeat one of the two.
  RawFrameLayout sixteen{ColourCoding::kMono16, 4, 2,
                         SensorMap{{Sensor::kRight, Sensor::kLeft, Sensor::kLeft}}};
  EXPECT_TRUE(validate_layout(sixteen).ok());
  RawFrameLayout odd{ColourCoding::kRgb8, 5, 2, default_sensor_map(ColourCoding::kRgb8)};
  EXPECT_FALSE(validate_layout(odd).ok());
}

TEST(Xb3FrameLayout, CodingAndSensorNamesRoundTrip) {
  for (ColourCoding c : {ColourCoding::kRgb8, ColourCoding::kRaw16, ColourCoding::kMono16}) {
    EXPECT_EQ(parse_colour_coding(to_string(c)), c);
  }
  for (Sensor s : {Sensor::kRight, Sensor::kMiddle, Sensor::kLeft}) EXPECT_EQ(parse_sensor(to_string(s)), s);
  EXPECT_FALSE(parse_colour_coding("YUV422").has_value());
  EXPECT_EQ(sensors_in(ColourCoding::kMono16), 2);
}

}  // namespace
}  // namespace lineloc
