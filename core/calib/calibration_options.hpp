// Options of the chessboard stereo calibration (core/calib/stereo_calibration.hpp): the board, how corners
// are found, the camera model and how views are rejected. Built inline by tests, from the command line by
// `lineloc calibrate`, and checked by one function before use.
#pragma once

#include <opencv2/calib3d.hpp>
#include <string_view>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc::calib {

// The default is the sector-based finder: on OpenCV's sample pairs it gives the lower stereo RMS (0.28 px
// against 0.32 px, BENCHMARKS.md) and it found every rendered test view, while the classic finder spent
// minutes on one small, steeply tilted board at 1280x960 without finding it. The classic one is ~8x faster
// where it works.
enum class CornerFinder {
  kClassic,      // cv::findChessboardCorners + cv::cornerSubPix (what OpenCV's stereo_calib sample does)
  kSectorBased,  // cv::findChessboardCornersSB (sub-pixel by itself, more robust to blur and noise)
};

struct CalibrationOptions {
  cv::Size board_size{9, 6};   // inner corners per row (width) and per column (height)
  double square_size = 0.025;  // metres: the baseline and T scale with it
  CornerFinder corner_finder = CornerFinder::kSectorBased;
  // cornerSubPix half window (the sample's 11 gives a 23x23 window), capped per image at half the smallest
  // corner spacing found so that the window never reaches a neighbouring corner on a small or far board.
  int subpix_half_window = 11;
  // Per-camera model for cv::calibrateCamera (5 coefficients k1 k2 p1 p2 k3 by default).
  int camera_flags = 0;
  // Joint refinement is the default: it minimizes the same reprojection error over both cameras with more
  // freedom, so its RMS is never above the fixed-intrinsics one (0.279 vs 0.281 px on the OpenCV pairs);
  // the per-camera solutions it starts from keep it from wandering. Both figures are reported.
  // true: cv::stereoCalibrate refines both cameras' intrinsics with the extrinsics
  // (CALIB_USE_INTRINSIC_GUESS), false: it keeps the per-camera intrinsics fixed (CALIB_FIX_INTRINSIC) and
  // only solves R, T.
  bool refine_intrinsics = true;
  // A view is rejected when its stereo RMS error exceeds outlier_factor x the median of the used views AND
  // outlier_floor_px (so near-perfect data does not reject views over hundredths of a pixel); the rest is
  // recalibrated, up to max_rejection_rounds times.
  double outlier_factor = 3.0;
  double outlier_floor_px = 0.5;
  int max_rejection_rounds = 3;
  int min_views = 3;  // fewer usable views than this is an error
};

// Parses "9x6" (inner corners, width x height, each >= 2).
Result<cv::Size> parse_board_size(std::string_view text);

// Every field in range; the message names the field and the reason.
Status check_calibration_options(const CalibrationOptions& options);

// The board's inner corners in the board frame (z = 0), row by row, in metres: the order the finders return.
std::vector<cv::Point3f> chessboard_object_points(const CalibrationOptions& options);

}  // namespace lineloc::calib
