// GRID content (protocol v1.1): a LocalGrid (robot frame, row = +y) as a small map-oriented 8-bit image.
// The grid is max-pooled by the smallest integer factor that brings both sides to at most `max_side` (so a
// one-cell wall survives), flipped so that rows go -y, scaled so that the largest value is 255, and encoded
// as PNG then base64.
#pragma once

#include <opencv2/core.hpp>

#include <string>

#include "core/common/result.hpp"
#include "core/scan/local_grid.hpp"

namespace lineloc::protocol {

struct GridImage {
  double cell = 0;                    // metres per pixel
  double origin_x = 0, origin_y = 0;  // robot-frame (x, y) of the top-left corner of pixel (0, 0)
  cv::Mat pixels;                     // CV_8U; pixel (col, row) covers (origin_x + (col + 0.5) * cell,
                                      //                                  origin_y - (row + 0.5) * cell)
  std::string png_base64;
};

// An error only when PNG encoding fails or max_side < 1.
Result<GridImage> grid_image(const LocalGrid& grid, int max_side = 256);

}  // namespace lineloc::protocol
