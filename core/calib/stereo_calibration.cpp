#include "core/calib/stereo_calibration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/calib3d.hpp>

namespace lineloc::calib {
namespace {

std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f px", v);
  return buf;
}

std::string format_g(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

// One calibration of the views in `used` (indices into the input).
struct Fit {
  cv::Mat K1, D1, K2, D2, R, T;
  double left_rms = 0, right_rms = 0, stereo_rms = 0, alternative_rms = 0;
  std::vector<double> left_px, right_px;  // per used view
};

int stereo_flags(const CalibrationOptions& o, bool refine) {
  // Refining starts from the per-camera solutions and keeps the camera model's own restrictions.
  return refine ? (o.camera_flags | cv::CALIB_USE_INTRINSIC_GUESS) : cv::CALIB_FIX_INTRINSIC;
}

Result<Fit> fit(const std::vector<CalibrationView>& views, const std::vector<std::size_t>& used,
                cv::Size image_size, const CalibrationOptions& o) {
  const std::vector<cv::Point3f> board = chessboard_object_points(o);
  std::vector<std::vector<cv::Point3f>> object(used.size(), board);
  std::vector<std::vector<cv::Point2f>> left, right;
  for (std::size_t i : used) {
    left.push_back(views[i].left);
    right.push_back(views[i].right);
  }
  const cv::TermCriteria criteria(cv::TermCriteria::COUNT + cv::TermCriteria::EPS, 100, 1e-7);
  Fit f;
  try {
    std::vector<cv::Mat> rvecs, tvecs;
    f.left_rms =
        cv::calibrateCamera(object, left, image_size, f.K1, f.D1, rvecs, tvecs, o.camera_flags, criteria);
    f.right_rms =
        cv::calibrateCamera(object, right, image_size, f.K2, f.D2, rvecs, tvecs, o.camera_flags, criteria);
    // The other mode first, on copies, so the chosen one below is what is returned.
    cv::Mat k1 = f.K1.clone(), d1 = f.D1.clone(), k2 = f.K2.clone(), d2 = f.D2.clone(), r, t, e, fm;
    f.alternative_rms = cv::stereoCalibrate(object, left, right, k1, d1, k2, d2, image_size, r, t, e, fm,
                                            stereo_flags(o, !o.refine_intrinsics), criteria);
    cv::Mat per_view;
    f.stereo_rms = cv::stereoCalibrate(object, left, right, f.K1, f.D1, f.K2, f.D2, image_size, f.R, f.T, e,
                                       fm, per_view, stereo_flags(o, o.refine_intrinsics), criteria);
    per_view.convertTo(per_view, CV_64F);
    for (int v = 0; v < per_view.rows; ++v) {
      f.left_px.push_back(per_view.at<double>(v, 0));
      f.right_px.push_back(per_view.at<double>(v, 1));
    }
  } catch (const cv::Exception& e) {
    return Error{"calibration failed: " + e.err};
  }
  const bool finite = cv::checkRange(f.K1) && cv::checkRange(f.K2) && cv::checkRange(f.D1) &&
                      cv::checkRange(f.D2) && cv::checkRange(f.R) && cv::checkRange(f.T) &&
                      std::isfinite(f.stereo_rms);
  if (!finite) return Error{"calibration failed: the solution is not finite (degenerate views?)"};
  if (f.left_px.size() != used.size()) return Error{"calibration failed: OpenCV returned no per-view errors"};
  return f;
}

double median(std::vector<double> v) {
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  if (v.size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(v.begin(), mid));
}

CameraDescription describe_calibration(const Fit& f, cv::Size image_size) {
  CameraDescription c;
  c.image_size = image_size;
  c.K1 = cv::Matx33d(f.K1);
  c.K2 = cv::Matx33d(f.K2);
  c.D1 = f.D1.reshape(1, 1).clone();
  c.D2 = f.D2.reshape(1, 1).clone();
  c.R = cv::Matx33d(f.R);
  c.T = cv::Vec3d(f.T.reshape(1, 3));
  c.rms = f.stereo_rms;
  return c;
}

}  // namespace

Result<StereoCalibration> calibrate_stereo(const std::vector<CalibrationView>& views, cv::Size image_size,
                                           const CalibrationOptions& options) {
  if (Status s = check_calibration_options(options); !s) return s.error();
  if (image_size.width <= 0 || image_size.height <= 0) return Error{"calibration: empty image size"};
  const auto corners = static_cast<std::size_t>(options.board_size.area());
  for (const CalibrationView& v : views) {
    if (v.left.size() != corners || v.right.size() != corners) {
      return Error{v.name + ": " + std::to_string(v.left.size()) + " left and " +
                   std::to_string(v.right.size()) + " right corners, the board has " +
                   std::to_string(corners)};
    }
  }
  if (views.size() < static_cast<std::size_t>(options.min_views)) {
    return Error{"too few usable views: " + std::to_string(views.size()) + " (at least " +
                 std::to_string(options.min_views) + " needed)"};
  }

  StereoCalibration out;
  out.views.resize(views.size());
  std::vector<std::size_t> used(views.size());
  for (std::size_t i = 0; i < views.size(); ++i) {
    used[i] = i;
    out.views[i].name = views[i].name;
  }
  for (int round = 0;; ++round) {
    Result<Fit> f = fit(views, used, image_size, options);
    if (!f) return f.error();
    ++out.rounds;
    std::vector<double> errors(used.size());
    for (std::size_t k = 0; k < used.size(); ++k) {
      ViewReport& r = out.views[used[k]];
      r.left_px = f->left_px[k];
      r.right_px = f->right_px[k];
      r.rms_px = std::sqrt(0.5 * (r.left_px * r.left_px + r.right_px * r.right_px));
      errors[k] = r.rms_px;
    }
    const double med = median(errors);
    const double limit = std::max(options.outlier_factor * med, options.outlier_floor_px);
    std::vector<std::size_t> keep;
    for (std::size_t i : used) {
      if (out.views[i].rms_px <= limit) keep.push_back(i);
    }
    // Stop when nothing is an outlier, rounds are spent, or dropping them would leave too few views
    // (then the outliers stay in and their errors show in the report).
    const bool done = keep.size() == used.size() || round >= options.max_rejection_rounds ||
                      keep.size() < static_cast<std::size_t>(options.min_views);
    if (done) {
      out.camera = describe_calibration(*f, image_size);
      out.rms = f->stereo_rms;
      out.left_rms = f->left_rms;
      out.right_rms = f->right_rms;
      out.alternative_rms = f->alternative_rms;
      out.used_views = static_cast<int>(used.size());
      break;
    }
    for (std::size_t i : used) {
      ViewReport& r = out.views[i];
      if (r.rms_px <= limit) continue;
      r.used = false;
      const bool floor = limit > options.outlier_factor * med;
      r.rejection = "reprojection error " + px(r.rms_px) + " above " + format_g(options.outlier_factor) +
                    " x the median " + px(med) +
                    (floor ? " and the floor " + px(options.outlier_floor_px) : "") + " (round " +
                    std::to_string(round + 1) + ")";
    }
    used = std::move(keep);
  }
  if (Status s = validate_camera_description(out.camera, "calibration"); !s) return s.error();
  return out;
}

}  // namespace lineloc::calib
