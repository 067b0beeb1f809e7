#include "core/likelihood/seen_mask.hpp"

#include <algorithm>
#include <cmath>

#include "core/likelihood/lookup_kernels.hpp"

namespace lineloc {

SeenMask::SeenMask(const ScanSamples& samples, double half_extent, double cell, double radius)
    : size_(static_cast<int>(std::ceil(2 * half_extent / cell)) + 1),
      inv_cell_(static_cast<float>(1.0 / cell)),
      centre_(static_cast<float>(half_extent / cell)) {
  // Bytes past the last cell: the vector kernel reads each cell as a 4-byte word.
  bits_.assign(static_cast<size_t>(size_) * static_cast<size_t>(size_) + 4, 0);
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
  lookup::MaskCount a{};
  a.xs = xs.data();
  a.ys = ys.data();
  a.n = static_cast<int>(n);
  a.c = static_cast<float>(std::cos(pose.theta));
  a.s = static_cast<float>(std::sin(pose.theta));
  a.tx = static_cast<float>(pose.x);
  a.ty = static_cast<float>(pose.y);
  a.inv_cell = inv_cell_;
  a.offset = centre_ + 0.5f;
  a.bits = bits_.data();
  a.size = size_;
  return static_cast<double>(lookup::mask_count(a)) / static_cast<double>(n);
}

}  // namespace lineloc
