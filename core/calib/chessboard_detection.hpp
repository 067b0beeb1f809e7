// Chessboard corners in one image and in a stereo pair: the first half of the calibration, kept apart so
// the command can show progress per pair and tests can feed the calibration synthetic corners directly.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "core/calib/calibration_options.hpp"

namespace lineloc::calib {

// The board's inner corners, row by row as chessboard_object_points orders them, to sub-pixel accuracy;
// nullopt when the whole board is not found. `image` is 8-bit grey or BGR.
std::optional<std::vector<cv::Point2f>> find_chessboard(const cv::Mat& image,
                                                        const CalibrationOptions& options);

// One stereo pair as the calibration sees it.
struct CalibrationView {
  std::string name;                // for reports, e.g. "left01.jpg + right01.jpg"
  std::vector<cv::Point2f> left;   // corners in the left image (camera 1)
  std::vector<cv::Point2f> right;  // the same corners, same order, in the right image
};

// Detection outcome of one pair: a view, or the reason the pair cannot be one.
struct PairDetection {
  std::string name;
  std::optional<CalibrationView> view;
  std::optional<std::vector<cv::Point2f>> left_corners, right_corners;  // for pictures, even when rejected
  std::string rejection;                                                // empty when `view` is set
};

// Finds the board in both images of a pair. Rejected (with the reason) when the two images differ in size,
// when either differs from `expected_size` (the calibration's image size), or the board is not found in one
// or both images.
PairDetection detect_pair(const std::string& name, const cv::Mat& left, const cv::Mat& right,
                          cv::Size expected_size, const CalibrationOptions& options);

// A picture a person can judge: the pair side by side with the detected corners drawn in OpenCV's
// row colours (a board found upside down shows as the colours in reverse), and a caption line.
cv::Mat draw_pair_corners(const cv::Mat& left, const cv::Mat& right, const PairDetection& detection,
                          cv::Size board, const std::string& caption);

}  // namespace lineloc::calib
