#include "sim/world/block_map.hpp"

#include <string>

namespace lineloc::sim {

LineMap make_block_map(const BlockMapSpec& spec) {
  LineMap map;
  const double pitch_x = spec.block_width + spec.street_width;
  const double pitch_y = spec.block_depth + spec.street_width;
  for (int iy = 0; iy < spec.blocks_y; ++iy) {
    for (int ix = 0; ix < spec.blocks_x; ++ix) {
      const double x0 = spec.street_width + ix * pitch_x, y0 = spec.street_width + iy * pitch_y;
      const double x1 = x0 + spec.block_width, y1 = y0 + spec.block_depth;
      MapPolygon p;
      p.points = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      if (spec.height > 0) p.height = spec.height;
      p.id = "block/" + std::to_string(ix) + "," + std::to_string(iy);
      map.polygons.push_back(std::move(p));
    }
  }
  // A boundary wall (like a campus fence) around the outer street.
  const double w = spec.street_width + spec.blocks_x * pitch_x,
               h = spec.street_width + spec.blocks_y * pitch_y;
  const Vec2 c[4] = {{0, 0}, {w, 0}, {w, h}, {0, h}};
  for (int i = 0; i < 4; ++i) map.segments.push_back({c[i], c[(i + 1) % 4]});
  return map;
}

}  // namespace lineloc::sim
