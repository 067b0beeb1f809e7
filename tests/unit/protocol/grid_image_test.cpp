// grid_image: the LocalGrid as a map-oriented image (columns +x, rows -y), at most 256 pixels a side, with
// the geometry GRID describes, and a PNG that decodes to the same pixels.
#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include <cmath>

#include "core/common/base64.hpp"
#include "core/protocol/grid_image.hpp"

namespace lineloc::protocol {
namespace {

LocalGrid grid_with_votes(const std::vector<std::pair<float, float>>& points) {
  OmniScan scan;
  for (const auto& [x, y] : points) scan.points.push_back({x, y, 2.0f, 1.0f, 0.0f});
  return LocalGrid::build(scan, LocalGridOptions{});  // 0.1 m cells, +-40 m: 801 cells a side
}

// The brightest pixel, and the robot-frame point its centre covers.
struct Brightest {
  cv::Point pixel;
  double x = 0, y = 0;
};
Brightest brightest(const GridImage& image) {
  Brightest b;
  cv::minMaxLoc(image.pixels, nullptr, nullptr, nullptr, &b.pixel);
  b.x = image.origin_x + (b.pixel.x + 0.5) * image.cell;
  b.y = image.origin_y - (b.pixel.y + 0.5) * image.cell;
  return b;
}

TEST(GridImage, DownsampledToAtMost256WithTheGridsExtent) {
  auto image = grid_image(grid_with_votes({{5, 0}}));
  ASSERT_TRUE(image.ok()) << image.error().message;
  EXPECT_EQ(image->pixels.cols, 201);  // 801 cells, max-pooled by 4
  EXPECT_EQ(image->pixels.rows, 201);
  EXPECT_EQ(image->pixels.type(), CV_8U);
  EXPECT_NEAR(image->cell, 0.4, 1e-6);
  EXPECT_NEAR(image->origin_x, -40.05, 1e-4);
  EXPECT_NEAR(image->origin_y, 40.05, 1e-4);
}

TEST(GridImage, AVoteAheadLandsRightOfCentre) {
  auto image = grid_image(grid_with_votes({{5, 0}}));
  ASSERT_TRUE(image.ok());
  const Brightest b = brightest(*image);
  EXPECT_EQ(image->pixels.at<uint8_t>(b.pixel), 255);
  EXPECT_GT(b.pixel.x, 100 + 10);          // right of the centre column
  EXPECT_NEAR(b.pixel.y, 100, 1);          // on the centre row
  EXPECT_NEAR(b.x, 5, 1.5 * image->cell);  // and the geometry puts it back where it was
  EXPECT_NEAR(b.y, 0, 1.5 * image->cell);
}

TEST(GridImage, AVoteToTheLeftLandsAboveCentre) {
  auto image = grid_with_votes({{0, 5}});
  auto g = grid_image(image);
  ASSERT_TRUE(g.ok());
  const Brightest b = brightest(*g);
  EXPECT_LT(b.pixel.y, 100 - 10);  // above the centre row: rows go -y
  EXPECT_NEAR(b.pixel.x, 100, 1);
  EXPECT_NEAR(b.x, 0, 1.5 * g->cell);
  EXPECT_NEAR(b.y, 5, 1.5 * g->cell);
}

TEST(GridImage, PngDecodesToThePixels) {
  auto image = grid_image(grid_with_votes({{5, 0}, {-12, 7.5}}));
  ASSERT_TRUE(image.ok());
  auto png = base64_decode(image->png_base64);
  ASSERT_TRUE(png.ok()) << png.error().message;
  const cv::Mat decoded = cv::imdecode(*png, cv::IMREAD_UNCHANGED);
  ASSERT_EQ(decoded.type(), CV_8U);
  EXPECT_EQ(cv::countNonZero(decoded != image->pixels), 0);
}

TEST(GridImage, SmallGridsAreNotPooledAndEmptyOnesAreBlack) {
  LocalGridOptions options;
  options.half_extent = 10;  // 201 cells
  const LocalGrid empty = LocalGrid::build(OmniScan{}, options);
  auto image = grid_image(empty);
  ASSERT_TRUE(image.ok());
  EXPECT_EQ(image->pixels.cols, 201);
  EXPECT_NEAR(image->cell, 0.1, 1e-6);
  EXPECT_EQ(cv::countNonZero(image->pixels), 0);
  EXPECT_FALSE(grid_image(empty, 0).ok());
}

}  // namespace
}  // namespace lineloc::protocol
