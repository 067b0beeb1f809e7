// Chessboard stereo calibration: cv::calibrateCamera per camera, then cv::stereoCalibrate, with per-view
// reprojection errors and rejection of outlier views (recalibrating without them). Returns the camera
// description of DESIGN.md §5 (camera 1 = the left images) with rms set. Pure and deterministic: the same
// corners give the same result.
#pragma once

#include <string>
#include <vector>

#include "core/calib/calibration_options.hpp"
#include "core/calib/chessboard_detection.hpp"
#include "core/camera/camera_description.hpp"
#include "core/common/result.hpp"

namespace lineloc::calib {

// One input view after calibration: its errors under the last model it took part in.
struct ViewReport {
  std::string name;
  bool used = true;
  std::string rejection;  // why it was dropped (empty when used)
  double left_px = 0;     // RMS reprojection error in the left image, pixels
  double right_px = 0;    // ... in the right image
  double rms_px = 0;      // both images together: sqrt((left^2 + right^2) / 2)
};

struct StereoCalibration {
  CameraDescription camera;  // image_size, K1 D1 K2 D2 R T and rms; pair, bayer, sensor_bytes at defaults
  double rms = 0;            // stereo RMS reprojection error over the used views, pixels (= *camera.rms)
  double left_rms = 0;       // cv::calibrateCamera RMS of each camera alone, same views
  double right_rms = 0;
  // The stereo RMS the other stereoCalibrate mode gives on the same views (intrinsics fixed when
  // options.refine_intrinsics, refined otherwise), so a report can say what the choice bought.
  double alternative_rms = 0;
  std::vector<ViewReport> views;  // every input view, in input order
  int used_views = 0;
  int rounds = 0;  // calibrations run (1 = no view was rejected)
};

// Calibrates from views whose corners were found in both images (detect_pair). Errors: fewer than
// options.min_views views, corner counts that do not match the board, or OpenCV failing to converge.
Result<StereoCalibration> calibrate_stereo(const std::vector<CalibrationView>& views, cv::Size image_size,
                                           const CalibrationOptions& options);

}  // namespace lineloc::calib
