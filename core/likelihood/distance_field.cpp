#include "core/likelihood/distance_field.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace lineloc {

namespace {

cv::Point to_pixel(const Vec2& p, const Vec2& origin, double inv_res) {
  return {static_cast<int>(std::floor((p.x() - origin.x()) * inv_res)),
          static_cast<int>(std::floor((p.y() - origin.y()) * inv_res))};
}

bool is_inner_ring(const MapPolygon& poly) { return poly.id.find("/inner/") != std::string::npos; }

}  // namespace

Result<DistanceField> DistanceField::build(const LineMap& map, const DistanceFieldOptions& options) {
  if (!(options.resolution > 0) || !(options.distance_step > 0)) {
    return Error{"distance field: resolution and distance_step must be positive"};
  }
  const std::vector<Segment> walls = map.walls();
  if (walls.empty()) return Error{"distance field: the map has no walls"};
  DistanceField f;
  f.options_ = options;
  f.map_extent_ = map.extent();
  const Box2 box = f.map_extent_.inflated(options.margin);
  f.origin_ = box.min;
  f.inv_resolution_ = 1.0 / options.resolution;
  f.width_ = static_cast<long>(std::ceil(box.size().x() * f.inv_resolution_)) + 1;
  f.height_ = static_cast<long>(std::ceil(box.size().y() * f.inv_resolution_)) + 1;
  if (f.width_ * f.height_ > options.max_cells || f.width_ > 1'000'000 || f.height_ > 1'000'000) {
    return Error{"distance field: map extent " + std::to_string(box.size().x()) + " x " +
                 std::to_string(box.size().y()) +
                 " m needs more than max_cells=" + std::to_string(options.max_cells) +
                 " cells at resolution " + std::to_string(options.resolution) + " m"};
  }
  const int w = static_cast<int>(f.width_), h = static_cast<int>(f.height_);
  cv::Mat inside(h, w, CV_8U, cv::Scalar(0));
  std::vector<cv::Point> ring;
  // Outer rings first, then inner rings (courtyards, ids ".../inner/N" from the importer) cleared again.
  for (const bool inner_pass : {false, true}) {
    for (const MapPolygon& poly : map.polygons) {
      if (is_inner_ring(poly) != inner_pass) continue;
      ring.clear();
      for (const Vec2& p : poly.points) ring.push_back(to_pixel(p, f.origin_, f.inv_resolution_));
      if (ring.size() >= 3) {
        cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{ring}, cv::Scalar(inner_pass ? 0 : 1));
      }
    }
  }
  // Walls are zero pixels; distanceTransform measures every pixel's distance to the nearest one.
  cv::Mat free_space(h, w, CV_8U, cv::Scalar(255));
  for (const Segment& s : walls) {
    cv::line(free_space, to_pixel(s.a, f.origin_, f.inv_resolution_),
             to_pixel(s.b, f.origin_, f.inv_resolution_), cv::Scalar(0), 1, cv::LINE_8);
  }
  if (options.hide_interior_walls) {
    // A wall pixel stays only when open ground lies within interior_wall_reach of it: the erosion of the
    // inside mask is where it does not.
    const int reach =
        std::max(1, static_cast<int>(std::lround(options.interior_wall_reach * f.inv_resolution_)));
    cv::Mat enclosed;
    cv::erode(inside, enclosed,
              cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * reach + 1, 2 * reach + 1)));
    free_space.setTo(255, enclosed);
  }
  cv::Mat dist;
  cv::distanceTransform(free_space, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  free_space.release();
  const float to_steps = static_cast<float>(options.resolution / options.distance_step);
  const float inside_px = static_cast<float>(options.inside_margin * f.inv_resolution_);
  // kCellPadding bytes past the last cell: the vector kernels read each cell as a 4-byte word.
  f.cells_.assign(static_cast<size_t>(f.width_ * f.height_) + kCellPadding, 0);
  for (int y = 0; y < h; ++y) {
    const float* row = dist.ptr<float>(y);
    const uint8_t* in = inside.ptr<uint8_t>(y);
    uint8_t* out = f.cells_.data() + static_cast<size_t>(y) * w;
    for (int x = 0; x < w; ++x) {
      const auto q =
          static_cast<uint8_t>(std::min(static_cast<float>(kDistanceMask), std::round(row[x] * to_steps)));
      out[x] = (in[x] != 0 && row[x] > inside_px) ? static_cast<uint8_t>(q | kInsideBit) : q;
    }
  }
  return f;
}

}  // namespace lineloc
