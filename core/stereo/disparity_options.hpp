// Parameters of the disparity matcher: OpenCV's semi-global matcher, an optional WLS filter (ximgproc) and
// an optional hole fill. Defaults are for the XB3 wide pair at 640x480 outdoors (f ~ 491 px, B = 0.24 m):
// 64 disparities reach down to fB/63 ~ 1.9 m.
#pragma once

#include <optional>
#include <string_view>

#include "core/common/result.hpp"

namespace lineloc {

enum class SgbmMode { kSgbm, kSgbm3Way, kHH, kHH4 };
const char* to_string(SgbmMode mode);
std::optional<SgbmMode> parse_sgbm_mode(std::string_view text);  // "sgbm", "sgbm_3way", "hh", "hh4"

struct DisparityOptions {
  SgbmMode mode = SgbmMode::kSgbm3Way;  // 3WAY: the fastest mode and parallel (cv::parallel_for_)
  int min_disparity = 0;
  int num_disparities = 64;  // a multiple of 16
  int block_size = 5;        // odd
  // P1 = p1_factor * channels * block_size^2, P2 likewise (OpenCV's sample uses 8 and 32).
  int p1_factor = 8;
  int p2_factor = 32;
  int uniqueness_ratio = 10;  // percent the best cost must beat the second best by
  int speckle_window = 100;   // pixels; 0 disables speckle removal
  int speckle_range = 2;      // disparity units (OpenCV multiplies by 16)
  int disp12_max_diff = 1;    // left-right check tolerance from SGBM's one cost volume; < 0 disables
  int pre_filter_cap = 63;
  // Texture check (as StereoBM's textureThreshold, which SGBM lacks): a pixel whose block_size window of
  // the left view has a mean horizontal gradient below this (grey levels per pixel, Sobel x / 8) is
  // invalid. On a blank stretch of facade the match cost is flat along the row, and the semi-global
  // smoothing carries in whatever disparity the surrounding edges had (a window frame, a tree in front):
  // points a metre or two in front of the wall that the column fit then makes confident, and that pull
  // the pose. Measured (BENCHMARKS.md, session 24): rendered campus sessions 1-20 from 14 to 17 of 20
  // with ATE <= 0.5 m (filter seed 2: 13 to 17), while Aloe's dense bad-2.0 goes from 6.7% to 7.7%
  // (1.5 would break its 10%). 0 disables.
  double texture_threshold = 1.0;

  // WLS (cv::ximgproc::createDisparityWLSFilter with a right matcher): about twice the matching cost.
  bool wls = false;
  double wls_lambda = 8000.0;
  double wls_sigma = 1.5;
  // With WLS, a filtered pixel counts as measured only where the filter's confidence (0..255) reaches this.
  double wls_min_confidence = 200.0;

  // The filled output (dense evaluation, inspection only; never 3D points): holes get the smaller of their
  // two valid scanline neighbours (occlusions are background), then a median of this size (0, 3 or 5).
  int fill_median = 5;
};

// Checks ranges and the OpenCV constraints; the message names the field.
Status validate(const DisparityOptions& options);

}  // namespace lineloc
