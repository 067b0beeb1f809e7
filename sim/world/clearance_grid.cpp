#include "sim/world/clearance_grid.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lineloc::sim {
namespace {

// OpenCV draws with fixed-point coordinates: this many fractional bits keep sub-cell precision.
constexpr int kShift = 4;
constexpr double kScale = 1 << kShift;

cv::Point to_pixel(const Box2& extent, double resolution, const Vec2& p) {
  // Pixel (col, row) covers [col, col+1) cells from the extent's corner; OpenCV puts pixel centres at
  // integer coordinates, hence the half-cell shift.
  const double u = (p.x() - extent.min.x()) / resolution - 0.5;
  const double v = (p.y() - extent.min.y()) / resolution - 0.5;
  return {static_cast<int>(std::lround(u * kScale)), static_cast<int>(std::lround(v * kScale))};
}

}  // namespace

double choose_grid_resolution(const Box2& extent, double preferred, double max_cells) {
  const double area = std::max(extent.size().x(), 1.0) * std::max(extent.size().y(), 1.0);
  return std::max(preferred, std::sqrt(area / max_cells));
}

ClearanceGrid::ClearanceGrid(const Box2& extent, double resolution, const Obstacles& obstacles,
                             bool border_is_obstacle)
    : extent_(extent), resolution_(resolution) {
  const int cols = std::max(3, static_cast<int>(std::ceil(extent.size().x() / resolution)));
  const int rows = std::max(3, static_cast<int>(std::ceil(extent.size().y() / resolution)));
  cv::Mat1b free_space(rows, cols, uchar{255});
  if (border_is_obstacle) cv::rectangle(free_space, cv::Rect(0, 0, cols, rows), cv::Scalar(0), 1);
  for (const std::vector<Vec2>& ring : obstacles.filled_polygons) {
    if (ring.size() < 3) continue;
    std::vector<cv::Point> pts;
    pts.reserve(ring.size());
    for (const Vec2& p : ring) pts.push_back(to_pixel(extent, resolution, p));
    cv::fillPoly(free_space, std::vector<std::vector<cv::Point>>{pts}, cv::Scalar(0), cv::LINE_8, kShift);
    cv::polylines(free_space, std::vector<std::vector<cv::Point>>{pts}, true, cv::Scalar(0), 1, cv::LINE_8,
                  kShift);
  }
  for (const Segment& s : obstacles.lines) {
    cv::line(free_space, to_pixel(extent, resolution, s.a), to_pixel(extent, resolution, s.b), cv::Scalar(0),
             1, cv::LINE_8, kShift);
  }
  for (const Disc& d : obstacles.discs) {
    const int radius = std::max(0, static_cast<int>(std::lround(d.radius / resolution * kScale)));
    cv::circle(free_space, to_pixel(extent, resolution, d.centre), radius, cv::Scalar(0), cv::FILLED,
               cv::LINE_8, kShift);
  }
  cv::distanceTransform(free_space, clearance_, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  clearance_ *= resolution;
}

std::optional<GridCell> ClearanceGrid::cell_of(const Vec2& p) const {
  const double u = std::floor((p.x() - extent_.min.x()) / resolution_);
  const double v = std::floor((p.y() - extent_.min.y()) / resolution_);
  if (!(u >= 0 && v >= 0 && u < cols() && v < rows())) return std::nullopt;
  return GridCell{static_cast<int>(u), static_cast<int>(v)};
}

Vec2 ClearanceGrid::centre_of(const GridCell& c) const {
  return {extent_.min.x() + (c.col + 0.5) * resolution_, extent_.min.y() + (c.row + 0.5) * resolution_};
}

double ClearanceGrid::clearance_at(const Vec2& p) const {
  const auto c = cell_of(p);
  return c ? clearance(*c) : 0.0;
}

bool ClearanceGrid::line_clear(const Vec2& a, const Vec2& b, double min_clearance) const {
  // Samples at a quarter cell: fine enough not to step over a one-cell wall.
  const double length = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(length / (0.25 * resolution_))));
  for (int i = 0; i <= steps; ++i) {
    if (clearance_at(a + (b - a) * (static_cast<double>(i) / steps)) < min_clearance) return false;
  }
  return true;
}

ClearanceGrid::Regions ClearanceGrid::regions(double min_clearance) const {
  Regions out;
  cv::Mat1b passable = clearance_ >= static_cast<float>(min_clearance);
  cv::Mat stats, centroids;
  const int n = cv::connectedComponentsWithStats(passable, out.labels, stats, centroids, 8, CV_32S);
  int best_area = 0;
  for (int label = 1; label < n; ++label) {
    const int area = stats.at<int>(label, cv::CC_STAT_AREA);
    if (area > best_area) {
      best_area = area;
      out.largest = label;
    }
  }
  return out;
}

}  // namespace lineloc::sim
