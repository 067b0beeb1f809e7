#include "core/calib/chessboard_detection.hpp"
#include "core/common/size_text.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace lineloc::calib {
namespace {

cv::Mat to_grey(const cv::Mat& image) {
  if (image.channels() == 1) return image;
  cv::Mat grey;
  cv::cvtColor(image, grey, image.channels() == 4 ? cv::COLOR_BGRA2GRAY : cv::COLOR_BGR2GRAY);
  return grey;
}

// The smallest distance between horizontally or vertically adjacent corners: the board's square size in
// pixels where it appears smallest.
double smallest_spacing(const std::vector<cv::Point2f>& corners, cv::Size board) {
  double best = std::numeric_limits<double>::infinity();
  for (int r = 0; r < board.height; ++r) {
    for (int c = 0; c < board.width; ++c) {
      const cv::Point2f& p = corners[static_cast<std::size_t>(r * board.width + c)];
      if (c + 1 < board.width)
        best = std::min(best, cv::norm(p - corners[static_cast<std::size_t>(r * board.width + c + 1)]));
      if (r + 1 < board.height)
        best = std::min(best, cv::norm(p - corners[static_cast<std::size_t>((r + 1) * board.width + c)]));
    }
  }
  return best;
}

cv::Mat to_bgr(const cv::Mat& image) {
  cv::Mat bgr;
  if (image.channels() == 1)
    cv::cvtColor(image, bgr, cv::COLOR_GRAY2BGR);
  else
    bgr = image.clone();
  return bgr;
}

}  // namespace

std::optional<std::vector<cv::Point2f>> find_chessboard(const cv::Mat& image, const CalibrationOptions& o) {
  if (image.empty() || image.depth() != CV_8U) return std::nullopt;
  const cv::Mat grey = to_grey(image);
  std::vector<cv::Point2f> corners;
  if (o.corner_finder == CornerFinder::kSectorBased) {
    if (!cv::findChessboardCornersSB(grey, o.board_size, corners, cv::CALIB_CB_NORMALIZE_IMAGE))
      return std::nullopt;
    return corners;
  }
  const int flags = cv::CALIB_CB_ADAPTIVE_THRESH | cv::CALIB_CB_NORMALIZE_IMAGE;
  if (!cv::findChessboardCorners(grey, o.board_size, corners, flags)) return std::nullopt;
  // Half the spacing keeps the search window off the neighbouring corners (cornerSubPix would slide there).
  const int cap = static_cast<int>(std::floor(smallest_spacing(corners, o.board_size) / 2)) - 1;
  const int half = std::clamp(cap, 1, o.subpix_half_window);
  cv::cornerSubPix(grey, corners, cv::Size(half, half), cv::Size(-1, -1),
                   cv::TermCriteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 30, 0.01));
  return corners;
}

PairDetection detect_pair(const std::string& name, const cv::Mat& left, const cv::Mat& right,
                          cv::Size expected_size, const CalibrationOptions& options) {
  PairDetection d;
  d.name = name;
  if (left.size() != right.size()) {
    d.rejection = "size mismatch: left " + size_text(left.size()) + ", right " + size_text(right.size());
    return d;
  }
  if (left.size() != expected_size) {
    d.rejection = "image size " + size_text(left.size()) + " differs from the calibration's " +
                  size_text(expected_size);
    return d;
  }
  d.left_corners = find_chessboard(left, options);
  d.right_corners = find_chessboard(right, options);
  if (!d.left_corners || !d.right_corners) {
    const char* where = !d.left_corners && !d.right_corners ? "either image"
                        : !d.left_corners                   ? "the left image"
                                                            : "the right image";
    d.rejection = std::string("board ") + size_text(options.board_size) + " not found in " + where;
    return d;
  }
  d.view = CalibrationView{name, *d.left_corners, *d.right_corners};
  return d;
}

cv::Mat draw_pair_corners(const cv::Mat& left, const cv::Mat& right, const PairDetection& detection,
                          cv::Size board, const std::string& caption) {
  cv::Mat l = to_bgr(left), r = to_bgr(right);
  // drawChessboardCorners colours the rows when told the board was found (the order shows), else red dots.
  if (detection.left_corners) cv::drawChessboardCorners(l, board, *detection.left_corners, true);
  if (detection.right_corners) cv::drawChessboardCorners(r, board, *detection.right_corners, true);
  if (r.rows != l.rows && r.rows > 0) {
    cv::resize(r, r, cv::Size(std::max(1, r.cols * l.rows / r.rows), l.rows), 0, 0, cv::INTER_AREA);
  }
  const double scale = std::max(0.5, l.cols / 800.0);
  const int strip = static_cast<int>(std::lround(30 * scale));
  cv::Mat picture(l.rows + strip, l.cols + r.cols, CV_8UC3, cv::Scalar(0, 0, 0));
  l.copyTo(picture(cv::Rect(0, strip, l.cols, l.rows)));
  r.copyTo(picture(cv::Rect(l.cols, strip, r.cols, r.rows)));
  const cv::Scalar colour = detection.view ? cv::Scalar(255, 255, 255) : cv::Scalar(80, 80, 255);
  cv::putText(picture, caption, cv::Point(static_cast<int>(8 * scale), static_cast<int>(21 * scale)),
              cv::FONT_HERSHEY_SIMPLEX, 0.6 * scale, colour, std::max(1, static_cast<int>(scale)),
              cv::LINE_AA);
  return picture;
}

}  // namespace lineloc::calib
