#include "core/camera/debayer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace lineloc {
namespace {

// A mosaic of a uniform colour (b, g, r) with the given tile: every sample holds its channel's value.
std::vector<uint8_t> uniform_mosaic(int w, int h, BayerTile tile, cv::Vec3b bgr) {
  // Channel (0 = B, 1 = G, 2 = R) of each tile position, first row then second row.
  int channel[4] = {1, 0, 2, 1};  // GBRG
  switch (tile) {
    case BayerTile::kGBRG:
      channel[0] = 1, channel[1] = 0, channel[2] = 2, channel[3] = 1;
      break;
    case BayerTile::kGRBG:
      channel[0] = 1, channel[1] = 2, channel[2] = 0, channel[3] = 1;
      break;
    case BayerTile::kRGGB:
      channel[0] = 2, channel[1] = 1, channel[2] = 1, channel[3] = 0;
      break;
    case BayerTile::kBGGR:
      channel[0] = 0, channel[1] = 1, channel[2] = 1, channel[3] = 2;
      break;
  }
  std::vector<uint8_t> m(static_cast<size_t>(w * h));
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) m[static_cast<size_t>(y * w + x)] = bgr[channel[(y % 2) * 2 + x % 2]];
  }
  return m;
}

class DebayerColours : public ::testing::TestWithParam<std::tuple<BayerTile, DebayerResolution>> {};

TEST_P(DebayerColours, UniformColourComesBackInEveryChannel) {
  const auto [tile, resolution] = GetParam();
  const cv::Vec3b colour(30, 140, 220);  // B, G, R all different: a swap shows
  const auto mosaic = uniform_mosaic(64, 48, tile, colour);
  cv::Mat bgr, scratch;
  ASSERT_TRUE(debayer_mosaic(mosaic, 64, 48, tile, resolution, bgr, scratch).ok());
  ASSERT_EQ(bgr.type(), CV_8UC3);
  ASSERT_EQ(bgr.size(), debayered_size(64, 48, resolution));
  // Away from the border (OpenCV's bilinear demosaic extrapolates there).
  for (int y = 2; y < bgr.rows - 2; ++y) {
    for (int x = 2; x < bgr.cols - 2; ++x) {
      const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
      for (int c = 0; c < 3; ++c)
        ASSERT_NEAR(p[c], colour[c], 1) << "pixel " << x << "," << y << " channel " << c;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(AllTiles, DebayerColours,
                         ::testing::Combine(::testing::Values(BayerTile::kGBRG, BayerTile::kGRBG,
                                                              BayerTile::kRGGB, BayerTile::kBGGR),
                                            ::testing::Values(DebayerResolution::kFull,
                                                              DebayerResolution::kHalfSuperpixel,
                                                              DebayerResolution::kHalfArea)));

TEST(Debayer, HalfResolutionOfAnXb3FrameIs640x480) {
  EXPECT_EQ(debayered_size(1280, 960, DebayerResolution::kHalfSuperpixel), cv::Size(640, 480));
  EXPECT_EQ(debayered_size(1280, 960, DebayerResolution::kHalfArea), cv::Size(640, 480));
  EXPECT_EQ(debayered_size(1280, 960, DebayerResolution::kFull), cv::Size(1280, 960));
}

TEST(Debayer, ReusesTheCallersBuffer) {
  const auto mosaic = uniform_mosaic(32, 16, BayerTile::kGBRG, {1, 2, 3});
  cv::Mat bgr, scratch;
  ASSERT_TRUE(
      debayer_mosaic(mosaic, 32, 16, BayerTile::kGBRG, DebayerResolution::kHalfArea, bgr, scratch).ok());
  const uchar* data = bgr.data;
  const uchar* scratch_data = scratch.data;
  ASSERT_TRUE(
      debayer_mosaic(mosaic, 32, 16, BayerTile::kGBRG, DebayerResolution::kHalfArea, bgr, scratch).ok());
  EXPECT_EQ(bgr.data, data);
  EXPECT_EQ(scratch.data, scratch_data);
}

TEST(Debayer, RejectsShortPlanesAndOddSizesAtHalfResolution) {
  std::vector<uint8_t> small(10);
  cv::Mat bgr, scratch;
  auto s = debayer_mosaic(small, 4, 4, BayerTile::kGBRG, DebayerResolution::kFull, bgr, scratch);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("needs 16"), std::string::npos) << s.error().message;
  std::vector<uint8_t> odd(5 * 4);
  EXPECT_FALSE(
      debayer_mosaic(odd, 5, 4, BayerTile::kGBRG, DebayerResolution::kHalfSuperpixel, bgr, scratch).ok());
  EXPECT_TRUE(debayer_mosaic(odd, 5, 4, BayerTile::kGBRG, DebayerResolution::kFull, bgr, scratch).ok());
}

TEST(Debayer, SensorMissingFromTheFrameIsAnError) {
  BayerPlanes planes;
  planes.width = 4;
  planes.height = 4;
  planes.count = 2;
  planes.sensor = {Sensor::kRight, Sensor::kLeft, Sensor::kMiddle};
  planes.plane[0].assign(16, 0);
  planes.plane[1].assign(16, 0);
  cv::Mat bgr, scratch;
  EXPECT_TRUE(
      debayer_sensor(planes, Sensor::kLeft, BayerTile::kGBRG, DebayerResolution::kFull, bgr, scratch).ok());
  auto s = debayer_sensor(planes, Sensor::kMiddle, BayerTile::kGBRG, DebayerResolution::kFull, bgr, scratch);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("middle"), std::string::npos) << s.error().message;
}

}  // namespace
}  // namespace lineloc
