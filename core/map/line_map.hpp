// The line-drawing building map (map v1, DESIGN.md §5): free segments and closed building outlines in a
// local metric frame (x east, y north, metres).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc {

struct GeoOrigin {
  double lat = 0;  // WGS84 degrees of the map's (0,0)
  double lon = 0;
};

struct MapPolygon {
  std::vector<Vec2> points;      // ring, closed implicitly (last point != first point)
  std::optional<double> height;  // metres; only the simulator uses it
  std::string id;                // e.g. "way/123"; may be empty
};

struct LineMap {
  std::optional<GeoOrigin> origin;
  std::vector<Segment> segments;
  std::vector<MapPolygon> polygons;

  // Every wall of the map: the free segments followed by each polygon's edges (ring closed).
  std::vector<Segment> walls() const;
  Box2 extent() const;
};

}  // namespace lineloc
