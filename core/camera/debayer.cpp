#include "core/camera/debayer.hpp"

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace lineloc {

namespace {

// Where red and blue sit in the 2x2 tile (index = 2 * row + column); the greens fill the other two.
struct TileLayout {
  int red;
  int blue;
};

TileLayout layout_of(BayerTile tile) {
  switch (tile) {
    case BayerTile::kGBRG:
      return {2, 1};
    case BayerTile::kGRBG:
      return {1, 2};
    case BayerTile::kRGGB:
      return {0, 3};
    case BayerTile::kBGGR:
      return {3, 0};
  }
  return {2, 1};
}

// One BGR pixel per tile: no interpolation at all, every colour sample is used once. The two greens are
// averaged, so green has less noise than red and blue, as in the full demosaic.
void superpixel(const cv::Mat& mosaic, BayerTile tile, cv::Mat& bgr) {
  const TileLayout t = layout_of(tile);
  int greens[2];  // the two indices red and blue leave free
  int n = 0;
  for (int i = 0; i < 4; ++i) {
    if (i != t.red && i != t.blue) greens[n++] = i;
  }
  cv::parallel_for_(cv::Range(0, bgr.rows), [&](const cv::Range& rows) {
    for (int y = rows.start; y < rows.end; ++y) {
      const uint8_t* tile_rows[2] = {mosaic.ptr<uint8_t>(2 * y), mosaic.ptr<uint8_t>(2 * y + 1)};
      auto sample = [&](int index, int x) { return tile_rows[index / 2][2 * x + index % 2]; };
      cv::Vec3b* out = bgr.ptr<cv::Vec3b>(y);
      for (int x = 0; x < bgr.cols; ++x) {
        const int g = sample(greens[0], x) + sample(greens[1], x);
        out[x] = cv::Vec3b(sample(t.blue, x), static_cast<uint8_t>((g + 1) >> 1), sample(t.red, x));
      }
    }
  });
}

}  // namespace

const char* to_string(DebayerResolution resolution) {
  switch (resolution) {
    case DebayerResolution::kFull:
      return "full";
    case DebayerResolution::kHalfSuperpixel:
      return "half_superpixel";
    case DebayerResolution::kHalfArea:
      return "half_area";
  }
  return "?";
}

cv::Size debayered_size(int width, int height, DebayerResolution resolution) {
  if (resolution == DebayerResolution::kFull) return {width, height};
  return {width / 2, height / 2};
}

Status debayer_mosaic(std::span<const uint8_t> mosaic, int width, int height, BayerTile tile,
                      DebayerResolution resolution, cv::Mat& bgr, cv::Mat& scratch) {
  if (width < 2 || height < 2) {
    return Error{"debayer: a " + std::to_string(width) + "x" + std::to_string(height) +
                 " mosaic is too small (at least one 2x2 tile)"};
  }
  if (mosaic.size() < static_cast<size_t>(width) * static_cast<size_t>(height)) {
    return Error{"debayer: plane holds " + std::to_string(mosaic.size()) + " bytes, a " + std::to_string(width) +
                 "x" + std::to_string(height) + " mosaic needs " + std::to_string(width * height)};
  }
  if (resolution != DebayerResolution::kFull && (width % 2 != 0 || height % 2 != 0)) {
    return Error{"debayer: half resolution needs even sides, the mosaic is " + std::to_string(width) + "x" +
                 std::to_string(height)};
  }
  // A header over the caller's bytes: OpenCV only reads it.
  const cv::Mat in(height, width, CV_8UC1, const_cast<uint8_t*>(mosaic.data()));
  const cv::Size out_size = debayered_size(width, height, resolution);
  bgr.create(out_size, CV_8UC3);
  switch (resolution) {
    case DebayerResolution::kFull:
      cv::cvtColor(in, bgr, opencv_bayer_to_bgr(tile));
      break;
    case DebayerResolution::kHalfSuperpixel:
      superpixel(in, tile, bgr);
      break;
    case DebayerResolution::kHalfArea:
      scratch.create(height, width, CV_8UC3);
      cv::cvtColor(in, scratch, opencv_bayer_to_bgr(tile));
      cv::resize(scratch, bgr, out_size, 0, 0, cv::INTER_AREA);
      break;
  }
  return ok_status();
}

Status debayer_sensor(const BayerPlanes& planes, Sensor sensor, BayerTile tile, DebayerResolution resolution,
                      cv::Mat& bgr, cv::Mat& scratch) {
  const std::span<const uint8_t> plane = planes.of(sensor);
  if (plane.empty()) return Error{std::string("debayer: the frame carries no ") + to_string(sensor) + " sensor"};
  return debayer_mosaic(plane, planes.width, planes.height, tile, resolution, bgr, scratch);
}

}  // namespace lineloc
