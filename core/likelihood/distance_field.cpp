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
  f.cells_.assign(static_cast<size_t>(f.width_ * f.height_) + kCellPadding, 0);
  const cv::Rect whole(0, 0, static_cast<int>(f.width_), static_cast<int>(f.height_));
  f.rasterize(map, walls, whole, whole);
  return f;
}

void DistanceField::rasterize(const LineMap& map, const std::vector<Segment>& walls, const cv::Rect& window,
                              const cv::Rect& written) {
  const int w = window.width, h = window.height;
  // Pixel coordinates are the whole field's, shifted by the window's corner, so that a window rasterizes
  // every wall and polygon onto exactly the pixels the whole field does.
  const cv::Point corner = window.tl();
  auto pixel = [&](const Vec2& p) { return to_pixel(p, origin_, inv_resolution_) - corner; };
  cv::Mat inside(h, w, CV_8U, cv::Scalar(0));
  std::vector<cv::Point> ring;
  // Outer rings first, then inner rings (courtyards, ids ".../inner/N" from the importer) cleared again.
  for (const bool inner_pass : {false, true}) {
    for (const MapPolygon& poly : map.polygons) {
      if (is_inner_ring(poly) != inner_pass) continue;
      ring.clear();
      for (const Vec2& p : poly.points) ring.push_back(pixel(p));
      if (ring.size() >= 3) {
        cv::fillPoly(inside, std::vector<std::vector<cv::Point>>{ring}, cv::Scalar(inner_pass ? 0 : 1));
      }
    }
  }
  // Walls are zero pixels; distanceTransform measures every pixel's distance to the nearest one.
  cv::Mat free_space(h, w, CV_8U, cv::Scalar(255));
  // Each wall is traced over the whole field's pixels, as cv::line traces it there, and kept where it
  // crosses the window: cv::line on the window would clip the wall first and could step a pixel aside.
  const cv::Size whole(static_cast<int>(width_), static_cast<int>(height_));
  for (const Segment& s : walls) {
    cv::LineIterator it(whole, to_pixel(s.a, origin_, inv_resolution_),
                        to_pixel(s.b, origin_, inv_resolution_), 8, true);
    for (int k = 0; k < it.count; ++k, ++it) {
      const cv::Point p = it.pos();
      if (window.contains(p)) free_space.at<uint8_t>(p - corner) = 0;
    }
  }
  if (options_.hide_interior_walls) {
    // A wall pixel stays only when open ground lies within interior_wall_reach of it: the erosion of the
    // inside mask is where it does not.
    const int reach =
        std::max(1, static_cast<int>(std::lround(options_.interior_wall_reach * inv_resolution_)));
    cv::Mat enclosed;
    cv::erode(inside, enclosed,
              cv::getStructuringElement(cv::MORPH_RECT, cv::Size(2 * reach + 1, 2 * reach + 1)));
    free_space.setTo(255, enclosed);
  }
  cv::Mat dist;
  cv::distanceTransform(free_space, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  free_space.release();
  const float to_steps = static_cast<float>(options_.resolution / options_.distance_step);
  const float inside_px = static_cast<float>(options_.inside_margin * inv_resolution_);
  for (int y = written.y - corner.y; y < written.y + written.height - corner.y; ++y) {
    const float* row = dist.ptr<float>(y);
    const uint8_t* in = inside.ptr<uint8_t>(y);
    uint8_t* out = cells_.data() + static_cast<size_t>(corner.y + y) * static_cast<size_t>(width_) + corner.x;
    for (int x = written.x - corner.x; x < written.x + written.width - corner.x; ++x) {
      const auto q =
          static_cast<uint8_t>(std::min(static_cast<float>(kDistanceMask), std::round(row[x] * to_steps)));
      out[x] = (in[x] != 0 && row[x] > inside_px) ? static_cast<uint8_t>(q | kInsideBit) : q;
    }
  }
}

void DistanceField::rebuild_region(const LineMap& map, const Box2& region) {
  if (region.empty() || cells_.empty()) return;
  const auto cell_of = [&](double v, double o) {
    return static_cast<long>(std::floor((v - o) * inv_resolution_));
  };
  const cv::Rect field(0, 0, static_cast<int>(width_), static_cast<int>(height_));
  const cv::Rect written = cv::Rect(cv::Point(static_cast<int>(cell_of(region.min.x(), origin_.x())),
                                              static_cast<int>(cell_of(region.min.y(), origin_.y()))),
                                    cv::Point(static_cast<int>(cell_of(region.max.x(), origin_.x())) + 1,
                                              static_cast<int>(cell_of(region.max.y(), origin_.y())) + 1)) &
                           field;
  if (written.empty()) return;
  // Around the cells written, a pad wide enough that every wall that can reach them (the saturation
  // distance) or hide a wall that does (the interior reach) is rasterized too...
  const int pad = static_cast<int>(std::ceil((saturation_distance() + 2 * options_.interior_wall_reach) *
                                             inv_resolution_)) +
                  4;
  const cv::Rect padded(written.x - pad, written.y - pad, written.width + 2 * pad, written.height + 2 * pad);
  // ...and a window that holds every polygon reaching into the pad whole: cv::fillPoly clipped at a
  // window's edge can step an edge a pixel aside, and a polygon not cut by the window fills exactly the
  // pixels it fills in the whole field. Polygons cut by the window lie beyond the pad, too far to matter.
  auto pixel_box = [&](const std::vector<Vec2>& points) {
    cv::Rect r;
    for (const Vec2& p : points) {
      const cv::Point q = to_pixel(p, origin_, inv_resolution_);
      r = r.empty() ? cv::Rect(q, cv::Size(1, 1)) : (r | cv::Rect(q, cv::Size(1, 1)));
    }
    return r;
  };
  cv::Rect window = padded;
  LineMap near;
  std::vector<cv::Rect> boxes;
  boxes.reserve(map.polygons.size());
  for (const MapPolygon& poly : map.polygons) {
    boxes.push_back(pixel_box(poly.points));
    if (!(boxes.back() & padded).empty()) window |= boxes.back();
  }
  window.x -= 1, window.y -= 1, window.width += 2, window.height += 2;
  for (std::size_t k = 0; k < map.polygons.size(); ++k) {
    if (!(boxes[k] & window).empty()) near.polygons.push_back(map.polygons[k]);
  }
  for (const Segment& s : map.segments) {
    if (!(pixel_box({s.a, s.b}) & window).empty()) near.segments.push_back(s);
  }
  rasterize(near, near.walls(), window, written);
}

}  // namespace lineloc
