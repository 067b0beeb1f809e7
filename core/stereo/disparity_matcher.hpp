// Disparity of a rectified pair with OpenCV's semi-global matcher, kept as two separate outputs:
// - measured: only the pixels that passed the matcher's checks (uniqueness, left-right, speckle; with WLS,
//   the filter's confidence). This is what becomes 3D points.
// - filled (optional): measured plus guesses in the holes, for dense evaluation and for pictures.
// Both are CV_32F disparities in pixels of the left view; invalid = +inf.
#pragma once

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/ximgproc/disparity_filter.hpp>

#include "core/common/result.hpp"
#include "core/stereo/disparity_options.hpp"

namespace lineloc {

// Thread context: one matcher per thread (it keeps OpenCV matcher state and scratch images); the SGBM_3WAY
// mode parallelizes inside through cv::parallel_for_.
class DisparityMatcher {
 public:
  static Result<DisparityMatcher> create(const DisparityOptions& options);

  // left/right: rectified views of equal size and type, CV_8UC1 or CV_8UC3. `measured` and `*filled` are
  // allocated only when their size or type differ. Fails on mismatched or unsupported inputs and on views
  // narrower than the disparity range.
  Status compute(const cv::Mat& left, const cv::Mat& right, cv::Mat& measured, cv::Mat* filled = nullptr);

  const DisparityOptions& options() const { return options_; }

 private:
  DisparityMatcher() = default;

  DisparityOptions options_;
  cv::Ptr<cv::StereoSGBM> left_matcher_;
  cv::Ptr<cv::StereoMatcher> right_matcher_;  // WLS only
  cv::Ptr<cv::ximgproc::DisparityWLSFilter> wls_;
  cv::Mat raw_left_, raw_right_, wls_out_;  // CV_16S, disparity * 16
  cv::Mat fill_scratch_;                    // CV_32F, the scanline fill before its median
  cv::Mat texture_;                         // CV_32F, the texture check's window means
};

// DisparityOptions::texture_threshold: sets `disparity` (CV_32F, of left's size) to +inf wherever the mean
// |horizontal gradient| of left (grey levels per pixel) over a block_size window is below `threshold`.
void invalidate_untextured(const cv::Mat& left, int block_size, double threshold, cv::Mat& disparity,
                           cv::Mat& scratch);

// SGBM's fixed-point output (CV_16S, disparity * 16; anything below min_disparity * 16 is invalid) as
// float pixels with invalid = +inf.
void fixed_point_to_disparity(const cv::Mat& fixed16, int min_disparity, cv::Mat& disparity);

// The dense guess of the `filled` output: every hole takes the smaller of the valid disparities at its two
// ends along the row (a hole is mostly occlusion, and occluded pixels belong to the background), a row's
// open ends take their one neighbour; then a median of `median_size` (0 = none, 3 or 5). Rows without any
// valid pixel stay +inf. `filled` and `scratch` are allocated only when their size or type differ.
void fill_holes(const cv::Mat& measured, int median_size, cv::Mat& filled, cv::Mat& scratch);

// The fraction of finite pixels of a CV_32F disparity.
double disparity_density(const cv::Mat& disparity);

}  // namespace lineloc
