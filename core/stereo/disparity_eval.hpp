// Scores a disparity map against ground truth the way OpenCV's ximgproc disparity_filtering sample does
// (its ROI, cv::ximgproc::computeBadPixelPercent with holes counted as bad), and beside that the density
// and the error among the valid pixels: a hole-free guess and a sparse measurement score alike on bad-2.0
// alone (DESIGN.md §4).
#pragma once

#include <opencv2/core.hpp>

#include "core/common/result.hpp"

namespace lineloc {

// The sample's computeROI(): the part of the left view every disparity of the range can be matched in.
cv::Rect matcher_roi(cv::Size size, int min_disparity, int num_disparities, int block_size);

struct DisparityScore {
  double bad_percent = 0;        // |d - gt| >= threshold or d invalid, % of the known ground truth in the ROI
  double density = 0;            // valid d among the known ground truth in the ROI, fraction
  double valid_mean_abs = 0;     // mean |d - gt| over the valid ones, pixels
  double valid_bad_percent = 0;  // bad among the valid ones, %
  size_t known = 0;              // ground-truth pixels in the ROI
};

// `ground_truth`: CV_16S disparity * 16 with 16320 = unknown (what cv::ximgproc::readGT returns);
// `disparity`: CV_32F pixels, invalid = +inf. Fails on mismatched sizes or an ROI outside the image.
Result<DisparityScore> score_disparity(const cv::Mat& ground_truth, const cv::Mat& disparity, cv::Rect roi,
                                       double threshold_px);

// A float disparity as SGBM's fixed point (CV_16S, * 16, invalid = (min_disparity - 1) * 16), the input
// cv::ximgproc's quality functions take.
void disparity_to_fixed_point(const cv::Mat& disparity, int min_disparity, cv::Mat& fixed16);

}  // namespace lineloc
