#include "core/stereo/disparity_eval.hpp"

#include <cmath>
#include <opencv2/ximgproc/disparity_filter.hpp>
#include <string>

namespace lineloc {

namespace {
// cv::ximgproc::readGT's marker for unknown ground truth (UNKNOWN_DISPARITY in its source: 1020 px * 16).
constexpr int16_t kUnknown = 16320;
}  // namespace

cv::Rect matcher_roi(cv::Size size, int min_disparity, int num_disparities, int block_size) {
  const int half_block = block_size / 2;
  const int max_d = min_disparity + num_disparities - 1;
  const int xmin = max_d + half_block;
  const int xmax = size.width + min_disparity - half_block;
  const int ymin = half_block;
  const int ymax = size.height - half_block;
  return {xmin, ymin, xmax - xmin, ymax - ymin};
}

void disparity_to_fixed_point(const cv::Mat& disparity, int min_disparity, cv::Mat& fixed16) {
  fixed16.create(disparity.size(), CV_16SC1);
  const int16_t invalid = static_cast<int16_t>((min_disparity - 1) * 16);
  for (int y = 0; y < disparity.rows; ++y) {
    const float* d = disparity.ptr<float>(y);
    int16_t* out = fixed16.ptr<int16_t>(y);
    for (int x = 0; x < disparity.cols; ++x) {
      out[x] = std::isfinite(d[x]) ? cv::saturate_cast<int16_t>(std::lround(d[x] * 16.0f)) : invalid;
    }
  }
}

Result<DisparityScore> score_disparity(const cv::Mat& ground_truth, const cv::Mat& disparity, cv::Rect roi,
                                       double threshold_px) {
  if (ground_truth.type() != CV_16SC1 || disparity.type() != CV_32FC1 || ground_truth.size() != disparity.size()) {
    return Error{"disparity score: ground truth (CV_16S) and disparity (CV_32F) must be of one size"};
  }
  if (roi.area() <= 0 || (roi & cv::Rect(cv::Point(), disparity.size())) != roi) {
    return Error{"disparity score: the ROI lies outside the image (is the disparity range wider than it?)"};
  }
  DisparityScore score;
  cv::Mat fixed;
  disparity_to_fixed_point(disparity, 0, fixed);
  // The metric exactly as the ximgproc sample reports it; the threshold is in 1/16 pixels there.
  score.bad_percent =
      cv::ximgproc::computeBadPixelPercent(ground_truth, fixed, roi, static_cast<int>(std::lround(threshold_px * 16)));
  size_t valid = 0, valid_bad = 0;
  double abs_sum = 0;
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const int16_t* gt = ground_truth.ptr<int16_t>(y);
    const float* d = disparity.ptr<float>(y);
    for (int x = roi.x; x < roi.x + roi.width; ++x) {
      if (gt[x] == kUnknown) continue;
      ++score.known;
      if (!std::isfinite(d[x])) continue;
      ++valid;
      const double err = std::abs(d[x] - gt[x] / 16.0);
      abs_sum += err;
      valid_bad += err >= threshold_px ? 1 : 0;  // as computeBadPixelPercent: error >= threshold
    }
  }
  if (score.known == 0) return Error{"disparity score: no known ground truth inside the ROI"};
  score.density = static_cast<double>(valid) / static_cast<double>(score.known);
  score.valid_mean_abs = valid > 0 ? abs_sum / static_cast<double>(valid) : 0;
  score.valid_bad_percent = valid > 0 ? 100.0 * static_cast<double>(valid_bad) / static_cast<double>(valid) : 0;
  return score;
}

}  // namespace lineloc
