// Rectification of a calibrated stereo pair (camera.yaml, DESIGN.md §5), built once and applied to every
// view. The maps may be built for half-resolution input (the pipeline's 640x480 views of 1280x960 frames):
// the intrinsics are scaled to the smaller pixels before cv::stereoRectify.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "core/camera/camera_description.hpp"
#include "core/common/result.hpp"

namespace lineloc {

// The geometry of the rectified pair: both views share f, cx, cy (CALIB_ZERO_DISPARITY), camera 2 sits
// `baseline` metres along the rectified x axis, and a rectified-frame point X maps back into camera 1's
// optical frame as R1^T X (what base_from_camera expects).
struct RectifiedGeometry {
  cv::Size size;                        // of each rectified view
  double f = 0;                         // pixels
  double cx = 0;                        // pixels
  double cy = 0;                        // pixels
  double baseline = 0;                  // metres
  cv::Matx33d R1 = cv::Matx33d::eye();  // camera-1 optical frame -> rectified frame
};

class StereoRectifier {
 public:
  // `scale` is the input resolution relative to camera.image_size: 1.0 or 0.5. The rectified views keep
  // the input size; alpha = 0 crops them so that every rectified pixel comes from inside both images (no
  // black borders for the matcher to see as structure). Fails on an invalid description, a pair that is not
  // side by side with camera 2 on the right (T must point along -x mostly), or a degenerate result.
  static Result<StereoRectifier> create(const CameraDescription& camera, double scale);

  // Rectifies one pair into caller-owned images (allocated only when their size or type differ). The
  // inputs must have input_size() and the same type; anything else is an error naming both sizes.
  Status rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out, cv::Mat& right_out) const;
  // The left half of rectify(), bit-identical to its left output: for tools that need only what the
  // classifier sees (training views).
  Status rectify_left(const cv::Mat& left, cv::Mat& left_out) const;
  // Carries a per-pixel label image of camera 1 at the calibrated image_size (full resolution, CV_8UC1)
  // into the rectified left view: one nearest-neighbour lookup through the same maps (composed with the
  // downscale when scale is 0.5), so a label lands where its pixel's colour lands in rectify_left().
  // Rectified pixels whose source lies outside the image get `outside`.
  Status rectify_left_labels(const cv::Mat& labels, uint8_t outside, cv::Mat& labels_out) const;

  const RectifiedGeometry& geometry() const { return geometry_; }
  cv::Size input_size() const { return input_size_; }
  // Projection matrices and the disparity-to-depth matrix as cv::stereoRectify returns them.
  const cv::Matx34d& P1() const { return P1_; }
  const cv::Matx34d& P2() const { return P2_; }
  const cv::Matx44d& Q() const { return Q_; }
  const cv::Matx33d& R2() const { return R2_; }

 private:
  StereoRectifier() = default;

  cv::Size input_size_;
  cv::Size full_size_;  // camera.image_size
  double scale_ = 1.0;
  RectifiedGeometry geometry_;
  cv::Matx33d R2_;
  cv::Matx34d P1_, P2_;
  cv::Matx44d Q_;
  cv::Mat map1_left_, map2_left_, map1_right_, map2_right_;  // CV_16SC2 + CV_16UC1 (fixed-point remap)
};

}  // namespace lineloc
