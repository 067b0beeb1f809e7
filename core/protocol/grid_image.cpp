#include "core/protocol/grid_image.hpp"

#include <opencv2/imgcodecs.hpp>

#include <algorithm>
#include <vector>

#include "core/common/base64.hpp"

namespace lineloc::protocol {

Result<GridImage> grid_image(const LocalGrid& grid, int max_side) {
  if (max_side < 1) return Error{"grid image: max_side must be >= 1, got " + std::to_string(max_side)};
  const int size = grid.size();
  const int factor = std::max(1, (size + max_side - 1) / max_side);
  const int side = size > 0 ? (size + factor - 1) / factor : 0;
  const double grid_cell = 1.0 / static_cast<double>(grid.inv_cell());
  GridImage out;
  out.cell = grid_cell * factor;
  // Grid cell (ix, iy) is centred on robot ((ix - centre) * cell, (iy - centre) * cell).
  const double left = (-static_cast<double>(grid.centre()) - 0.5) * grid_cell;
  out.origin_x = left;
  out.origin_y = left + static_cast<double>(size) * grid_cell;  // the top edge: the grid's largest y
  cv::Mat pooled = cv::Mat::zeros(side, side, CV_32F);
  const cv::Mat& values = grid.image();
  for (int iy = 0; iy < size; ++iy) {
    const float* row = values.ptr<float>(iy);
    float* out_row = pooled.ptr<float>((size - 1 - iy) / factor);  // rows go -y
    for (int ix = 0; ix < size; ++ix) {
      float& cell = out_row[ix / factor];
      cell = std::max(cell, row[ix]);
    }
  }
  double max_value = 0;
  if (side > 0) cv::minMaxLoc(pooled, nullptr, &max_value);
  pooled.convertTo(out.pixels, CV_8U, max_value > 0 ? 255.0 / max_value : 0.0);
  std::vector<uint8_t> png;
  if (side > 0 && !cv::imencode(".png", out.pixels, png)) return Error{"grid image: PNG encoding failed"};
  out.png_base64 = base64_encode(png);
  return out;
}

}  // namespace lineloc::protocol
