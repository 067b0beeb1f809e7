// The line-drawing building map (map v1, DESIGN.md §5): free segments and closed building outlines in a
// local metric frame (x east, y north, metres).
#pragma once

#include <cstdint>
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

  Box2 bounds() const;
};

struct LineMap {
  std::optional<GeoOrigin> origin;
  std::vector<Segment> segments;
  std::vector<MapPolygon> polygons;

  // Every wall of the map: the free segments followed by each polygon's edges (ring closed).
  std::vector<Segment> walls() const;
  // Per wall of walls(), in its order: the index of the polygon it belongs to, or kFreeWall for the free
  // segments. What needs a wall's building (per-building weighting, per-building offsets) reads it here.
  static constexpr std::uint32_t kFreeWall = UINT32_MAX;
  std::vector<std::uint32_t> wall_polygons() const;
  Box2 extent() const;
};

}  // namespace lineloc
