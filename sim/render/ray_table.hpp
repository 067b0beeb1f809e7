// The viewing ray of every pixel of one camera, built once: K^-1 (u, v, 1), and cv::undistortPoints first
// when the camera has distortion, so the rendered image shows the distortion the description declares.
#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>
#include <vector>

#include "core/common/result.hpp"

namespace lineloc::sim {

struct RayTable {
  int width = 0;
  int height = 0;
  float angular_footprint = 0;  // radians per pixel at the image centre (1 / fx): the pixel's footprint
                                // on a fronto-parallel surface is range * angular_footprint
  std::vector<Eigen::Vector3f> directions;  // unit vectors in the optical frame, row-major

  const Eigen::Vector3f& at(int x, int y) const {
    return directions[static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                      static_cast<std::size_t>(x)];
  }
};

// Pixel (x, y) is the ray through the pixel centre at (x, y) in OpenCV's convention. Fails on a
// non-positive size or a singular K.
Result<RayTable> build_ray_table(cv::Size size, const cv::Matx33d& K, const cv::Mat& D);

}  // namespace lineloc::sim
