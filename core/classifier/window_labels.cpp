#include "core/classifier/window_labels.hpp"

#include <algorithm>
#include <array>

#include "core/classifier/window_features.hpp"

namespace lineloc {

Result<std::vector<int>> window_majority_labels(const cv::Mat& labels, int window, int ignore_class) {
  if (labels.empty()) return Error{"empty label image"};
  if (labels.type() != CV_8UC1) return Error{"expected an 8-bit single-channel label image"};
  if (window < 1) return Error{"window must be positive"};
  const cv::Size grid = window_grid(labels.size(), window);
  std::vector<int> out(static_cast<std::size_t>(grid.area()), -1);
  std::array<int, 256> counts{};
  for (int gr = 0; gr < grid.height; ++gr) {
    for (int gc = 0; gc < grid.width; ++gc) {
      counts.fill(0);
      const int y1 = std::min(labels.rows, (gr + 1) * window), x1 = std::min(labels.cols, (gc + 1) * window);
      for (int y = gr * window; y < y1; ++y) {
        const uchar* row = labels.ptr<uchar>(y);
        for (int x = gc * window; x < x1; ++x) ++counts[row[x]];
      }
      const int majority = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
      out[static_cast<std::size_t>(gr * grid.width + gc)] = majority == ignore_class ? -1 : majority;
    }
  }
  return out;
}

}  // namespace lineloc
