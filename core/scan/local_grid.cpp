#include "core/scan/local_grid.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lineloc {

Status validate(const LocalGridOptions& o) {
  if (!(o.cell > 0)) return Error{"local_grid.cell must be positive"};
  if (!(o.half_extent > o.cell && o.half_extent / o.cell <= 5000)) {
    return Error{"local_grid.half_extent must exceed one cell and span at most 5000 cells"};
  }
  if (!(o.smoothing_sigma >= 0)) return Error{"local_grid.smoothing_sigma must be >= 0"};
  if (!(o.min_height < o.max_height)) return Error{"local_grid.min_height must be below max_height"};
  return ok_status();
}

LocalGrid LocalGrid::build(const OmniScan& scan, const LocalGridOptions& o) {
  LocalGrid g;
  g.inv_cell_ = static_cast<float>(1.0 / o.cell);
  g.size_ = static_cast<int>(std::ceil(2 * o.half_extent / o.cell)) + 1;
  g.centre_ = static_cast<float>(o.half_extent / o.cell);
  g.grid_ = cv::Mat::zeros(g.size_, g.size_, CV_32F);
  for (const ScanPoint& p : scan.points) {
    if (!(p.z >= o.min_height && p.z <= o.max_height)) continue;
    const int ix = static_cast<int>(std::lround(p.x * g.inv_cell_ + g.centre_));
    const int iy = static_cast<int>(std::lround(p.y * g.inv_cell_ + g.centre_));
    if (ix < 0 || iy < 0 || ix >= g.size_ || iy >= g.size_) continue;
    g.grid_.at<float>(iy, ix) += o.use_building ? std::clamp(p.building, 0.0f, 1.0f) : 1.0f;
    ++g.votes_;
  }
  if (o.smoothing_sigma > 0) {
    const double s = o.smoothing_sigma / o.cell;
    cv::GaussianBlur(g.grid_, g.grid_, cv::Size(0, 0), s, s, cv::BORDER_CONSTANT);
  }
  // Scale so that a well-supported wall cell reads ~1: the 99th percentile of the non-zero cells, so one
  // dense blob (a wall column right beside the robot) does not flatten everything else.
  std::vector<float> nz;
  for (int y = 0; y < g.size_; ++y) {
    const float* row = g.grid_.ptr<float>(y);
    for (int x = 0; x < g.size_; ++x) {
      if (row[x] > 1e-6f) nz.push_back(row[x]);
    }
  }
  if (!nz.empty()) {
    const size_t k = std::min(nz.size() - 1, static_cast<size_t>(0.99 * static_cast<double>(nz.size())));
    std::nth_element(nz.begin(), nz.begin() + static_cast<long>(k), nz.end());
    const float scale = nz[k] > 0 ? 1.0f / nz[k] : 1.0f;
    g.grid_ *= scale;
    cv::min(g.grid_, 1.0, g.grid_);
  }
  g.data_ = g.grid_.ptr<float>(0);
  return g;
}

}  // namespace lineloc
