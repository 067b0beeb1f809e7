#include "core/calib/calibration_options.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace lineloc::calib {
namespace {

bool parse_int(std::string_view text, int& out) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

Result<cv::Size> parse_board_size(std::string_view text) {
  const std::string quoted = "'" + std::string(text) + "'";
  const auto x = text.find_first_of("xX");
  int w = 0, h = 0;
  if (x == std::string_view::npos || !parse_int(text.substr(0, x), w) || !parse_int(text.substr(x + 1), h)) {
    return Error{"board " + quoted + ": expected WIDTHxHEIGHT inner corners, e.g. 9x6"};
  }
  if (w < 2 || h < 2) return Error{"board " + quoted + ": each side needs at least 2 inner corners"};
  if (w > 200 || h > 200) return Error{"board " + quoted + ": more than 200 inner corners on a side"};
  return cv::Size(w, h);
}

Status check_calibration_options(const CalibrationOptions& o) {
  if (o.board_size.width < 2 || o.board_size.height < 2)
    return Error{"board_size: each side needs at least 2 inner corners"};
  if (!std::isfinite(o.square_size) || o.square_size <= 0)
    return Error{"square_size: must be a positive number of metres"};
  if (o.subpix_half_window < 1) return Error{"subpix_half_window: must be at least 1 pixel"};
  if (!std::isfinite(o.outlier_factor) || o.outlier_factor <= 1)
    return Error{"outlier_factor: must be greater than 1 (a view is an outlier above factor x median)"};
  if (!std::isfinite(o.outlier_floor_px) || o.outlier_floor_px < 0)
    return Error{"outlier_floor_px: must be a non-negative number of pixels"};
  if (o.max_rejection_rounds < 0) return Error{"max_rejection_rounds: must not be negative"};
  if (o.min_views < 3) return Error{"min_views: calibration needs at least 3 views"};
  if (o.camera_flags & cv::CALIB_USE_INTRINSIC_GUESS)
    return Error{"camera_flags: CALIB_USE_INTRINSIC_GUESS needs a guess; calibration starts from none"};
  return ok_status();
}

std::vector<cv::Point3f> chessboard_object_points(const CalibrationOptions& o) {
  std::vector<cv::Point3f> points;
  points.reserve(static_cast<std::size_t>(o.board_size.area()));
  const auto s = static_cast<float>(o.square_size);
  for (int r = 0; r < o.board_size.height; ++r)
    for (int c = 0; c < o.board_size.width; ++c) points.emplace_back(s * c, s * r, 0.0f);
  return points;
}

}  // namespace lineloc::calib
