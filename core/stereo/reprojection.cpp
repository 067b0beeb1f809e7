#include "core/stereo/reprojection.hpp"

#include <cmath>
#include <string>

namespace lineloc {

Status validate(const ReprojectionOptions& o) {
  if (!(o.min_range > 0)) return Error{"min_range: must be > 0"};
  if (!(o.max_range > o.min_range) || !std::isfinite(o.max_range)) {
    return Error{"max_range: must be finite and greater than min_range"};
  }
  if (!(o.sigma_disparity_px > 0) || !std::isfinite(o.sigma_disparity_px)) {
    return Error{"sigma_disparity_px: must be finite and > 0"};
  }
  if (o.stride < 1 || o.stride > 64) return Error{"stride: must be in 1..64"};
  return ok_status();
}

Status reproject_disparity(const cv::Mat& measured, const RectifiedGeometry& g, const ReprojectionOptions& o,
                           std::vector<StereoPoint>& points, const cv::Mat* sigma_factor) {
  if (Status s = validate(o); !s.ok()) return Error{"reprojection options: " + s.error().message};
  if (measured.type() != CV_32FC1 || measured.size() != g.size) {
    return Error{"reprojection: disparity must be CV_32FC1 of " + std::to_string(g.size.width) + "x" +
                 std::to_string(g.size.height) + " (the rectified size)"};
  }
  if (sigma_factor && (sigma_factor->type() != CV_32FC1 || sigma_factor->size() != measured.size()))
    return Error{"reprojection: sigma factors must be CV_32FC1 of the disparity's size"};
  if (g.size.width > 65535 || g.size.height > 65535)
    return Error{"reprojection: image too large for u16 pixels"};
  points.clear();
  const double fb = g.f * g.baseline;
  // A disparity range instead of a depth range per pixel: d in [fB/max, fB/min] <=> Z in [min, max].
  const float d_min = static_cast<float>(fb / o.max_range);
  const float d_max = static_cast<float>(fb / o.min_range);
  const cv::Matx33f back = cv::Matx33f(g.R1.t());  // rectified -> camera 1
  const float inv_f = static_cast<float>(1.0 / g.f);
  const float cx = static_cast<float>(g.cx), cy = static_cast<float>(g.cy);
  const float sigma_scale = static_cast<float>(o.sigma_disparity_px / fb);
  for (int v = 0; v < measured.rows; v += o.stride) {
    const float* row = measured.ptr<float>(v);
    const float* factor = sigma_factor ? sigma_factor->ptr<float>(v) : nullptr;
    for (int u = 0; u < measured.cols; u += o.stride) {
      const float d = row[u];
      if (!(d >= d_min && d <= d_max)) continue;  // also drops inf and NaN
      const float z = static_cast<float>(fb) / d;
      const cv::Vec3f rectified((static_cast<float>(u) - cx) * z * inv_f,
                                (static_cast<float>(v) - cy) * z * inv_f, z);
      const float sigma = z * z * sigma_scale * (factor ? factor[u] : 1.0f);
      points.push_back({back * rectified, sigma, static_cast<uint16_t>(u), static_cast<uint16_t>(v)});
    }
  }
  return ok_status();
}

}  // namespace lineloc
