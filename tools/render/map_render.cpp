#include "tools/render/map_render.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace lineloc::tools {
namespace {

double ring_area(const std::vector<Vec2>& ring) {
  double twice = 0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const Vec2& p = ring[i];
    const Vec2& q = ring[(i + 1) % ring.size()];
    twice += p.x() * q.y() - q.x() * p.y();
  }
  return std::abs(0.5 * twice);
}

bool is_inner_ring(const MapPolygon& polygon) { return polygon.id.find("/inner/") != std::string::npos; }

}  // namespace

void draw_line_map(Canvas& canvas, const LineMap& map, const MapStyle& style) {
  if (style.building_fill) {
    std::vector<std::size_t> order(map.polygons.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::vector<double> area(map.polygons.size());
    for (std::size_t i = 0; i < area.size(); ++i) area[i] = ring_area(map.polygons[i].points);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return area[a] > area[b]; });
    const Colour background = canvas.background();
    for (const std::size_t i : order) {
      const MapPolygon& polygon = map.polygons[i];
      canvas.draw_polygon(polygon.points, is_inner_ring(polygon) ? background : *style.building_fill,
                          std::nullopt);
    }
  }
  for (const MapPolygon& polygon : map.polygons) canvas.draw_polyline(polygon.points, style.outline, true);
  canvas.draw_segments(map.segments, style.segment);
}

bool map_from_openstreetmap(const LineMap& map) {
  return std::any_of(map.polygons.begin(), map.polygons.end(), [](const MapPolygon& p) {
    return p.id.rfind("way/", 0) == 0 || p.id.rfind("relation/", 0) == 0;
  });
}

}  // namespace lineloc::tools
