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
