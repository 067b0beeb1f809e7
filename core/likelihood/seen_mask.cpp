#include "core/likelihood/seen_mask.hpp"

#include <algorithm>
#include <cmath>

namespace lineloc {

SeenMask::SeenMask(const ScanSamples& samples, double half_extent, double cell, double radius)
    : size_(static_cast<int>(std::ceil(2 * half_extent / cell)) + 1),
      inv_cell_(static_cast<float>(1.0 / cell)),
      centre_(static_cast<float>(half_extent / cell)) {
  bits_.assign(static_cast<size_t>(size_) * static_cast<size_t>(size_), 0);
  const int r = static_cast<int>(std::ceil(radius / cell));
  const double r2 = (radius / cell) * (radius / cell);
  for (const ScanSample& s : samples.samples) {
    const int cx = static_cast<int>(std::lround(s.x * inv_cell_ + centre_));
    const int cy = static_cast<int>(std::lround(s.y * inv_cell_ + centre_));
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        if (dx * dx + dy * dy > r2) continue;
        const int x = cx + dx, y = cy + dy;
        if (x < 0 || y < 0 || x >= size_ || y >= size_) continue;
        bits_[static_cast<size_t>(y) * static_cast<size_t>(size_) + static_cast<size_t>(x)] = 1;
      }
    }
  }
}

double SeenMask::share_seen(const std::vector<float>& xs, const std::vector<float>& ys,
                            const Pose2& pose) const {
  const size_t n = xs.size();
  if (n == 0 || size_ == 0) return 0.0;
  // Robot frame r = R^T (q - t), in cell units, rounded to the nearest cell (+ 0.5, then truncation: the
  // range test before it keeps the value non-negative, and lround's call cost dominated the loop).
  const float c = static_cast<float>(std::cos(pose.theta)), sn = static_cast<float>(std::sin(pose.theta));
  const float tx = static_cast<float>(pose.x), ty = static_cast<float>(pose.y);
  const float off = centre_ + 0.5f, limit = static_cast<float>(size_);
  int seen = 0;
  for (size_t i = 0; i < n; ++i) {
    const float dx = xs[i] - tx, dy = ys[i] - ty;
    const float gx = (c * dx + sn * dy) * inv_cell_ + off;
    const float gy = (-sn * dx + c * dy) * inv_cell_ + off;
    if (!(gx >= 0 && gy >= 0 && gx < limit && gy < limit)) continue;
    seen += bits_[static_cast<size_t>(gy) * static_cast<size_t>(size_) + static_cast<size_t>(gx)];
  }
  return static_cast<double>(seen) / static_cast<double>(n);
}

}  // namespace lineloc
