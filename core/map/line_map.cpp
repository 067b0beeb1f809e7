#include "core/map/line_map.hpp"

namespace lineloc {

std::vector<Segment> LineMap::walls() const {
  std::size_t count = segments.size();
  for (const MapPolygon& polygon : polygons) count += polygon.points.size();
  std::vector<Segment> out;
  out.reserve(count);
  out.insert(out.end(), segments.begin(), segments.end());
  for (const MapPolygon& polygon : polygons) {
    const std::vector<Vec2>& p = polygon.points;
    if (p.size() < 2) continue;
    for (std::size_t i = 0; i + 1 < p.size(); ++i) out.push_back({p[i], p[i + 1]});
    // A two-point "ring" is a single wall: closing it would only add the same wall reversed.
    if (p.size() > 2) out.push_back({p.back(), p.front()});
  }
  return out;
}

std::vector<std::uint32_t> LineMap::wall_polygons() const {
  std::vector<std::uint32_t> out(segments.size(), kFreeWall);
  for (std::size_t k = 0; k < polygons.size(); ++k) {
    const std::size_t n = polygons[k].points.size();
    const std::size_t walls = n < 2 ? 0 : (n == 2 ? 1 : n);  // as walls() closes the ring
    out.insert(out.end(), walls, static_cast<std::uint32_t>(k));
  }
  return out;
}

Box2 MapPolygon::bounds() const {
  Box2 box;
  for (const Vec2& p : points) box.extend(p);
  return box;
}

Box2 LineMap::extent() const {
  Box2 box;
  for (const Segment& s : segments) {
    box.extend(s.a);
    box.extend(s.b);
  }
  for (const MapPolygon& polygon : polygons)
    for (const Vec2& p : polygon.points) box.extend(p);
  return box;
}

}  // namespace lineloc
