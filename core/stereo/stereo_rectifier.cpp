#include "core/stereo/stereo_rectifier.hpp"
#include "core/common/size_text.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <string>

namespace lineloc {

namespace {

// Intrinsics for images `scale` times the calibrated size. Pixel centres sit at integer coordinates, so a
// half-size pixel i covers full-size pixels 2i and 2i+1 with its centre at 2i + 0.5: c' = (c + 0.5) s - 0.5.
cv::Matx33d scaled(const cv::Matx33d& K, double scale) {
  cv::Matx33d k = K;
  k(0, 0) *= scale;
  k(1, 1) *= scale;
  k(0, 1) *= scale;
  k(0, 2) = (K(0, 2) + 0.5) * scale - 0.5;
  k(1, 2) = (K(1, 2) + 0.5) * scale - 0.5;
  return k;
}

bool finite_matrix(const cv::Mat& m) { return cv::checkRange(m, true, nullptr, -1e12, 1e12); }

}  // namespace

Result<StereoRectifier> StereoRectifier::create(const CameraDescription& camera, double scale) {
  if (scale != 1.0 && scale != 0.5) {
    return Error{"stereo rectifier: scale " + std::to_string(scale) + " is not supported (1.0 or 0.5)"};
  }
  if (Status s = validate_camera_description(camera, "stereo rectifier: camera description"); !s.ok()) {
    return s.error();
  }
  const double b = cv::norm(camera.T);
  if (!(b > 1e-3)) {
    return Error{"stereo rectifier: baseline |T| = " + std::to_string(b) +
                 " m is degenerate (at least 1 mm)"};
  }
  // X2 = R X1 + T: camera 2 to the right of camera 1 puts it at +x in camera 1's frame, so T = -R C2 has
  // x < 0. A vertical or swapped pair would rectify into something the horizontal matcher cannot use.
  if (!(-camera.T[0] > 0.7 * b)) {
    return Error{"stereo rectifier: T = [" + std::to_string(camera.T[0]) + ", " +
                 std::to_string(camera.T[1]) + ", " + std::to_string(camera.T[2]) +
                 "] is not a side-by-side pair with camera 2 on the right (expected T mostly along -x; are "
                 "the cameras swapped?)"};
  }
  const cv::Size full = camera.image_size;
  const cv::Size input(static_cast<int>(std::lround(full.width * scale)),
                       static_cast<int>(std::lround(full.height * scale)));
  if (std::abs(input.width - full.width * scale) > 1e-9 ||
      std::abs(input.height - full.height * scale) > 1e-9) {
    return Error{"stereo rectifier: image_size " + size_text(full) + " does not halve into whole pixels"};
  }
  StereoRectifier r;
  r.input_size_ = input;
  r.full_size_ = full;
  r.scale_ = scale;
  const cv::Mat K1(scaled(camera.K1, scale)), K2(scaled(camera.K2, scale));
  cv::Mat R1, R2, P1, P2, Q;
  try {
    cv::stereoRectify(K1, camera.D1, K2, camera.D2, input, cv::Mat(camera.R), cv::Mat(camera.T), R1, R2, P1,
                      P2, Q, cv::CALIB_ZERO_DISPARITY, 0.0, input);
    if (!finite_matrix(R1) || !finite_matrix(R2) || !finite_matrix(P1) || !finite_matrix(P2) ||
        P1.at<double>(0, 0) <= 0) {
      return Error{
          "stereo rectifier: cv::stereoRectify returned a degenerate rectification (check K, D, R, T)"};
    }
    cv::initUndistortRectifyMap(K1, camera.D1, R1, P1, input, CV_16SC2, r.map1_left_, r.map2_left_);
    cv::initUndistortRectifyMap(K2, camera.D2, R2, P2, input, CV_16SC2, r.map1_right_, r.map2_right_);
  } catch (const cv::Exception& e) {
    return Error{std::string("stereo rectifier: OpenCV rejected the calibration: ") + e.what()};
  }
  r.R2_ = cv::Matx33d(R2);
  r.P1_ = cv::Matx34d(P1);
  r.P2_ = cv::Matx34d(P2);
  r.Q_ = cv::Matx44d(Q);
  RectifiedGeometry& g = r.geometry_;
  g.size = input;
  g.f = r.P1_(0, 0);
  g.cx = r.P1_(0, 2);
  g.cy = r.P1_(1, 2);
  g.baseline = -r.P2_(0, 3) / r.P2_(0, 0);  // P2 = [f 0 cx -f B; ...]
  g.R1 = cv::Matx33d(R1);
  if (!(g.baseline > 0) || !(g.f > 0)) {
    return Error{"stereo rectifier: rectified baseline " + std::to_string(g.baseline) + " m, f " +
                 std::to_string(g.f) + " px: degenerate"};
  }
  return r;
}

Status StereoRectifier::rectify(const cv::Mat& left, const cv::Mat& right, cv::Mat& left_out,
                                cv::Mat& right_out) const {
  if (left.size() != input_size_ || right.size() != input_size_) {
    return Error{"stereo rectifier: images are " + size_text(left.size()) + " and " +
                 size_text(right.size()) + ", the rectification maps are for " + size_text(input_size_)};
  }
  if (left.type() != right.type()) return Error{"stereo rectifier: left and right images differ in type"};
  cv::remap(left, left_out, map1_left_, map2_left_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(right, right_out, map1_right_, map2_right_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  return ok_status();
}

Status StereoRectifier::rectify_left(const cv::Mat& left, cv::Mat& left_out) const {
  if (left.size() != input_size_) {
    return Error{"stereo rectifier: the image is " + size_text(left.size()) +
                 ", the rectification maps are for " + size_text(input_size_)};
  }
  cv::remap(left, left_out, map1_left_, map2_left_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  return ok_status();
}

Status StereoRectifier::rectify_left_labels(const cv::Mat& labels, uint8_t outside,
                                            cv::Mat& labels_out) const {
  if (labels.size() != full_size_ || labels.type() != CV_8UC1) {
    return Error{"stereo rectifier: the label image is " + size_text(labels.size()) + " with " +
                 std::to_string(labels.channels()) + " channel(s), expected 8-bit single-channel " +
                 size_text(full_size_) + " (the calibrated image size)"};
  }
  // The fixed-point maps in exact input-pixel coordinates (1/32 px), then moved to full-resolution pixels:
  // input pixel x covers full pixels around (x + 0.5) / scale - 0.5 (the centre convention of scaled()).
  cv::Mat map_x, map_y;
  cv::convertMaps(map1_left_, map2_left_, map_x, map_y, CV_32FC1);
  if (scale_ != 1.0) {
    const double k = 1.0 / scale_, offset = 0.5 / scale_ - 0.5;
    map_x.convertTo(map_x, CV_32F, k, offset);
    map_y.convertTo(map_y, CV_32F, k, offset);
  }
  cv::remap(labels, labels_out, map_x, map_y, cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(outside));
  return ok_status();
}

}  // namespace lineloc
