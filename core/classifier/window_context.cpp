#include "core/classifier/window_context.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>

#include "core/classifier/window_descriptors.hpp"

namespace lineloc {
namespace {

// The descriptors whose neighbourhood means are features: colour, its spread, and the texture cues that
// separate regular facades from foliage.
constexpr std::array<int, 12> kContextDescriptors = {
    kLabL, kLabA, kLabB, kLabLStd, kGradientMean, kEdgeDensity, kHoughPeak, kEdgeDirVariance,
    kOrientation0,      // horizontal edges (gradient near 0 deg)...
    kOrientation0 + 4,  // ...and vertical ones: facades are full of both
    kLbp0 + 9,          // non-uniform LBP: noise-like texture
    kLbp0 + 8,          // all neighbours brighter: dark spots (gaps between leaves, window panes)
};
// Half-widths in windows: the 3x3 and the 9x9 neighbourhoods.
constexpr std::array<int, 2> kRadii = {1, 4};

}  // namespace

int context_feature_count() { return static_cast<int>(kContextDescriptors.size() * kRadii.size()); }

std::vector<std::string> context_feature_names() {
  const std::vector<std::string> base = descriptor_names();
  std::vector<std::string> names;
  for (int radius : kRadii) {
    for (int d : kContextDescriptors) names.push_back(base[d] + "_ctx" + std::to_string(2 * radius + 1));
  }
  return names;
}

void add_context_features(const cv::Mat& descriptors, cv::Size grid, cv::Mat out) {
  // One summed-area table per descriptor over the window grid.
  cv::Mat plane(grid, CV_32F), sums;
  int column = 0;
  for (std::size_t r = 0; r < kRadii.size(); ++r) {
    for (int d : kContextDescriptors) {
      for (int i = 0; i < grid.area(); ++i) plane.at<float>(i / grid.width, i % grid.width) = descriptors.at<float>(i, d);
      cv::integral(plane, sums, CV_64F);
      const int radius = kRadii[r];
      for (int gy = 0; gy < grid.height; ++gy) {
        const int y0 = std::max(0, gy - radius), y1 = std::min(grid.height, gy + radius + 1);
        for (int gx = 0; gx < grid.width; ++gx) {
          const int x0 = std::max(0, gx - radius), x1 = std::min(grid.width, gx + radius + 1);
          const double s = sums.at<double>(y1, x1) - sums.at<double>(y0, x1) - sums.at<double>(y1, x0) +
                           sums.at<double>(y0, x0);
          out.at<float>(gy * grid.width + gx, column) = static_cast<float>(s / ((y1 - y0) * (x1 - x0)));
        }
      }
      ++column;
    }
  }
}

}  // namespace lineloc
