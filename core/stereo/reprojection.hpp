// Measured disparity -> 3D points in camera 1's optical frame (z forward, x right, y down), the frame
// base_from_camera() places in the robot base frame with the view's pan and tilt.
#pragma once

#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

#include "core/common/result.hpp"
#include "core/stereo/stereo_rectifier.hpp"

namespace lineloc {

struct ReprojectionOptions {
  // Depth Z along the rectified optical axis, metres: nearer points fall outside the disparity range
  // anyway, farther ones carry metres of error (sigma grows with Z^2).
  double min_range = 2.0;
  double max_range = 40.0;
  // Matching noise, for the per-point range sigma. Measured on the rendered campus sessions at 640x480
  // (SGBM_3WAY, block 5): the image path's building points against the true walls spread like 0.2-0.22 px
  // between 10 and 30 m (`lineloc replay --write-scans`); 0.25 px, as the point simulator assumes.
  double sigma_disparity_px = 0.25;
  // Every stride-th pixel in u and v: 2 keeps a point per 2x2 pixels, at 20 m still 4 cm apart, far below
  // the 0.1 m grid the localizer votes into, and a quarter of the points to move and score.
  int stride = 2;
};

Status validate(const ReprojectionOptions& options);

struct StereoPoint {
  cv::Vec3f xyz;      // camera-1 optical frame, metres
  float range_sigma;  // Z^2 sigma_d / (f B), metres
  uint16_t u, v;      // rectified pixel the point came from (to look up the classifier window)
};

// Every finite disparity d > 0 on the stride grid gives Z = f B / d and the rectified-frame point
// ((u - cx) Z / f, (v - cy) Z / f, Z), rotated back into camera 1 by R1^T; points with Z outside
// [min_range, max_range] are dropped. `points` is cleared and refilled: it allocates only when its capacity
// is short. Fails on a disparity that is not CV_32FC1 of geometry.size, or on invalid options.
// `sigma_factor`, when given (CV_32FC1 of the same size, e.g. from fit_disparity_columns), scales each
// point's range sigma.
Status reproject_disparity(const cv::Mat& measured, const RectifiedGeometry& geometry,
                           const ReprojectionOptions& options, std::vector<StereoPoint>& points,
                           const cv::Mat* sigma_factor = nullptr);

}  // namespace lineloc
