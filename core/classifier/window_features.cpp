#include "core/classifier/window_features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "core/classifier/window_context.hpp"
#include "core/classifier/window_descriptors.hpp"

namespace lineloc {

const char* feature_set_name(FeatureSet set) { return set == FeatureSet::kPaper ? "paper" : "extended"; }

Result<FeatureSet> parse_feature_set(const std::string& name) {
  if (name == "paper") return FeatureSet::kPaper;
  if (name == "extended") return FeatureSet::kExtended;
  return Error{"unknown feature set '" + name + "' (expected paper or extended)"};
}

Status validate(const FeatureOptions& o) {
  if (o.window < 4 || o.window > 128) return Error{"window must be between 4 and 128 pixels"};
  if (!(o.canny_low > 0 && o.canny_high >= o.canny_low)) return Error{"canny thresholds must be 0 < low <= high"};
  if (o.hough_angles < 2 || o.hough_angles > 180) return Error{"hough_angles must be between 2 and 180"};
  if (o.lbp_threshold < 0 || o.lbp_threshold > 64) return Error{"lbp_threshold must be between 0 and 64"};
  return ok_status();
}

int feature_count(FeatureSet set) {
  if (set == FeatureSet::kPaper) return kPaperDescriptorCount;
  return kDescriptorCount + 1 + context_feature_count();
}

std::vector<std::string> feature_names(FeatureSet set) {
  std::vector<std::string> names = descriptor_names();
  if (set == FeatureSet::kPaper) {
    names.resize(kPaperDescriptorCount);
    return names;
  }
  names.push_back("row");
  for (const std::string& n : context_feature_names()) names.push_back(n);
  return names;
}

cv::Size window_grid(cv::Size image, int window) {
  return {(image.width + window - 1) / window, (image.height + window - 1) / window};
}

Status compute_window_features(const cv::Mat& bgr, const FeatureOptions& options, FeatureWorkspace& ws,
                               cv::Mat& features) {
  if (Status s = validate(options); !s) return s;
  if (bgr.empty()) return Error{"empty image"};
  if (bgr.type() != CV_8UC3) return Error{"expected an 8-bit 3-channel BGR image"};
  const cv::Size grid = window_grid(bgr.size(), options.window);
  const bool extended = options.set == FeatureSet::kExtended;

  // Whole-image planes, once. Canny reuses the Sobel derivatives the texture descriptors read.
  cv::cvtColor(bgr, ws.grey, cv::COLOR_BGR2GRAY);
  cv::Sobel(ws.grey, ws.dx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(ws.grey, ws.dy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Canny(ws.dx, ws.dy, ws.edges, options.canny_low, options.canny_high);
  if (extended) cv::cvtColor(bgr, ws.lab, cv::COLOR_BGR2Lab);
  const ImagePlanes planes{bgr, ws.grey, ws.dx, ws.dy, ws.edges, extended ? ws.lab : cv::Mat()};

  ws.base.create(grid.area(), kDescriptorCount, CV_32F);
  compute_descriptors(planes, options, ws.base);

  if (!extended) {
    ws.base.colRange(0, kPaperDescriptorCount).copyTo(features);
    return ok_status();
  }
  features.create(grid.area(), feature_count(options.set), CV_32F);
  ws.base.copyTo(features.colRange(0, kDescriptorCount));
  for (int r = 0; r < grid.height; ++r) {
    // The centre of the window's rows, as a fraction of the image height (0 top, 1 bottom).
    const int y0 = r * options.window;
    const int y1 = std::min(bgr.rows, y0 + options.window);
    const float row = static_cast<float>(0.5 * (y0 + y1) / bgr.rows);
    for (int c = 0; c < grid.width; ++c) features.at<float>(r * grid.width + c, kDescriptorCount) = row;
  }
  add_context_features(ws.base, grid, features.colRange(kDescriptorCount + 1, features.cols));
  return ok_status();
}

}  // namespace lineloc
