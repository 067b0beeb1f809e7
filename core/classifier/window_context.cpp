#include "core/classifier/window_context.hpp"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "core/classifier/window_descriptors.hpp"

namespace lineloc {
namespace {

// A neighbourhood: rows top..bottom and columns left..right relative to the window (inclusive).
struct Neighbourhood {
  const char* name;
  int top, bottom, left, right;
  std::vector<int> descriptors;
};

// Colour, its spread, and the texture cues that separate regular facades from foliage, around the window
// (3x3 and 9x9) and in the strips above and below it (what a tree crown or a facade continues into).
const std::vector<Neighbourhood>& neighbourhoods() {
  static const std::vector<int> kAround = {
      kLabL,
      kLabA,
      kLabB,
      kLabLStd,
      kGradientMean,
      kEdgeDensity,
      kHoughPeak,
      kEdgeDirVariance,
      kOrientation0,      // horizontal edges (gradient near 0 deg)...
      kOrientation0 + 4,  // ...and vertical ones: facades are full of both
      kLbp0 + 9,          // non-uniform LBP: noise-like texture
      kLbp0 + 8,          // all neighbours brighter: dark spots (gaps between leaves, window panes)
      kHoughFraction,
      kCoherence,
      kCoarseGradient};
  static const std::vector<int> kStrip = {kLabL,         kLabA,     kLabB,     kLabLStd,
                                          kGradientMean, kLbp0 + 9, kCoherence};
  static const std::vector<Neighbourhood> kAll = {
      {"ctx3", -1, 1, -1, 1, kAround},
      {"ctx9", -4, 4, -4, 4, kAround},
      {"above", -3, -1, -1, 1, kStrip},
      {"below", 1, 3, -1, 1, kStrip},
  };
  return kAll;
}

}  // namespace

int context_feature_count() {
  int n = 0;
  for (const Neighbourhood& h : neighbourhoods()) n += static_cast<int>(h.descriptors.size());
  return n;
}

std::vector<std::string> context_feature_names() {
  const std::vector<std::string> base = descriptor_names();
  std::vector<std::string> names;
  for (const Neighbourhood& h : neighbourhoods()) {
    for (int d : h.descriptors) names.push_back(base[static_cast<std::size_t>(d)] + "_" + h.name);
  }
  return names;
}

void add_context_features(const cv::Mat& descriptors, cv::Size grid, cv::Mat out) {
  // One summed-area table per descriptor over the window grid; a neighbourhood is clipped to the grid,
  // and one that lies wholly outside (the strip above the top row) repeats the window itself.
  std::vector<cv::Mat> sums(static_cast<std::size_t>(descriptors.cols));
  cv::Mat plane(grid, CV_32F);
  int column = 0;
  for (const Neighbourhood& h : neighbourhoods()) {
    for (int d : h.descriptors) {
      cv::Mat& table = sums[static_cast<std::size_t>(d)];
      if (table.empty()) {
        for (int i = 0; i < grid.area(); ++i)
          plane.at<float>(i / grid.width, i % grid.width) = descriptors.at<float>(i, d);
        cv::integral(plane, table, CV_64F);
      }
      for (int gy = 0; gy < grid.height; ++gy) {
        int y0 = std::max(0, gy + h.top), y1 = std::min(grid.height, gy + h.bottom + 1);
        if (y0 >= y1) y0 = gy, y1 = gy + 1;
        for (int gx = 0; gx < grid.width; ++gx) {
          const int x0 = std::max(0, gx + h.left), x1 = std::min(grid.width, gx + h.right + 1);
          const double s = table.at<double>(y1, x1) - table.at<double>(y0, x1) - table.at<double>(y1, x0) +
                           table.at<double>(y0, x0);
          out.at<float>(gy * grid.width + gx, column) = static_cast<float>(s / ((y1 - y0) * (x1 - x0)));
        }
      }
      ++column;
    }
  }
}

}  // namespace lineloc
