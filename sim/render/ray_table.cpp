#include "sim/render/ray_table.hpp"

#include <cmath>
#include <opencv2/calib3d.hpp>

namespace lineloc::sim {

Result<RayTable> build_ray_table(cv::Size size, const cv::Matx33d& K, const cv::Mat& D) {
  if (size.width <= 0 || size.height <= 0) return Error{"ray table: the image size must be positive"};
  if (!(std::abs(cv::determinant(K)) > 1e-12) || !(K(0, 0) > 0)) {
    return Error{"ray table: the camera matrix is singular"};
  }
  RayTable table;
  table.width = size.width;
  table.height = size.height;
  table.angular_footprint = static_cast<float>(1.0 / K(0, 0));
  const std::size_t n = static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
  table.directions.resize(n);

  const bool distorted = !D.empty() && cv::countNonZero(D.reshape(1) != 0) > 0;
  if (!distorted) {
    const cv::Matx33d inv = K.inv();
    for (int y = 0; y < size.height; ++y) {
      for (int x = 0; x < size.width; ++x) {
        const cv::Vec3d r = inv * cv::Vec3d(x, y, 1);
        table.directions[static_cast<std::size_t>(y) * size.width + x] =
            Eigen::Vector3f(static_cast<float>(r[0]), static_cast<float>(r[1]), static_cast<float>(r[2]))
                .normalized();
      }
    }
    return table;
  }
  // With distortion: undistortPoints maps each distorted pixel to normalised image coordinates.
  std::vector<cv::Point2f> pixels(n), normalised;
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      pixels[static_cast<std::size_t>(y) * size.width + x] =
          cv::Point2f(static_cast<float>(x), static_cast<float>(y));
    }
  }
  cv::undistortPoints(pixels, normalised, cv::Mat(K), D);
  for (std::size_t i = 0; i < n; ++i) {
    table.directions[i] = Eigen::Vector3f(normalised[i].x, normalised[i].y, 1.0f).normalized();
  }
  return table;
}

}  // namespace lineloc::sim
