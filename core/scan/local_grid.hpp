// The paper's robot-centred local grid: building points vote (with their building probability) into 0.1 m
// cells after a height band removes the ground, then the grid is Gaussian-smoothed and scaled to [0, 1].
#pragma once

#include <opencv2/core.hpp>

#include "core/common/result.hpp"
#include "core/scan/omni_scan.hpp"

namespace lineloc {

struct LocalGridOptions {
  double cell = 0.1;             // metres
  double half_extent = 40.0;     // metres: the grid covers [-half_extent, half_extent]^2 around the robot
  double smoothing_sigma = 0.3;  // metres, Gaussian smoothing
  double min_height = 0.5;       // metres: the height band that removes the ground
  double max_height = 40.0;
  bool use_building = true;  // false: every point votes 1 (no classifier)
};

Status validate(const LocalGridOptions& options);

class LocalGrid {
 public:
  static LocalGrid build(const OmniScan& scan, const LocalGridOptions& options);

  // Bilinear value at robot-frame (x, y); 0 outside the grid.
  float value(float x, float y) const {
    const float gx = x * inv_cell_ + centre_, gy = y * inv_cell_ + centre_;
    return bilinear(gx, gy);
  }
  // Bilinear value at grid coordinates (cell units, origin at the grid corner).
  float bilinear(float gx, float gy) const {
    const int ix = static_cast<int>(gx), iy = static_cast<int>(gy);
    if (gx < 0 || gy < 0 || ix >= size_ - 1 || iy >= size_ - 1) return 0.0f;
    const float fx = gx - ix, fy = gy - iy;
    const float* r0 = data_ + static_cast<long>(iy) * size_ + ix;
    const float* r1 = r0 + size_;
    return (r0[0] * (1 - fx) + r0[1] * fx) * (1 - fy) + (r1[0] * (1 - fx) + r1[1] * fx) * fy;
  }
  float inv_cell() const { return inv_cell_; }
  float centre() const { return centre_; }
  int size() const { return size_; }
  const cv::Mat& image() const { return grid_; }  // CV_32F, row = y index (robot y grows with row)
  long votes() const { return votes_; }

 private:
  cv::Mat grid_;
  const float* data_ = nullptr;
  int size_ = 0;
  float inv_cell_ = 10.0f;
  float centre_ = 0;
  long votes_ = 0;
};

}  // namespace lineloc
