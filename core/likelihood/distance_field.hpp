// A precomputed distance-to-nearest-wall field over the map, the lookup table behind the point-based
// likelihood field and the global search. Each cell is one byte, so that the whole campus fits in a few tens
// of MB and a lookup is one byte load: the low 7 bits are the quantized distance to the nearest wall, the
// high bit says "deep inside a building" (a stereo point cannot lie there: the camera does not see through
// walls, which is the likelihood's negative evidence; and the robot cannot stand there).
#pragma once

#include <cstdint>
#include <opencv2/core/types.hpp>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/map/line_map.hpp"

namespace lineloc {

struct DistanceFieldOptions {
  double resolution = 0.2;       // metres per cell
  double distance_step = 0.1;    // metres per quantization step; 127 steps = the saturation distance
  double margin = 45.0;          // metres of field around the map's extent (points seen beyond the map)
  double inside_margin = 1.0;    // a cell is "deep inside" a building when inside and this far from walls
  long max_cells = 400'000'000;  // refuse maps whose field would exceed this many cells
  // A wall between two buildings that touch (the party walls of a row of houses, a building's parts drawn
  // as separate outlines) cannot be seen from the street, yet a point-to-nearest-wall field counts it like
  // a facade: a block of many small outlines is then a dense mesh of walls that any scan fits well, and
  // recovery picked such blocks over the true place. true: walls with no open ground (outside every
  // building) within interior_wall_reach are left out of the field; their cells become "inside".
  bool hide_interior_walls = true;
  double interior_wall_reach = 0.4;  // metres
};

class DistanceField {
 public:
  static Result<DistanceField> build(const LineMap& map, const DistanceFieldOptions& options);

  // Recomputes the cells of `region` (world box, clipped to the field) from `map`, leaving the others as
  // they are: when a few buildings of the map move, rebuilding the boxes they cover before and after,
  // each inflated by the saturation distance, gives the field a full build of the moved map would.
  void rebuild_region(const LineMap& map, const Box2& region);
  // Metres beyond which every cell reads the same distance (kDistanceMask steps).
  double saturation_distance() const { return kDistanceMask * options_.distance_step; }

  static constexpr uint8_t kDistanceMask = 0x7F;           // quantized distance, saturating at 127 steps
  static constexpr uint8_t kInsideBit = 0x80;              // deep inside a building
  static constexpr uint8_t kOutsideField = kDistanceMask;  // what a point beyond the field reads
  // cells() holds this many readable bytes past the last cell (for gathers of 4-byte words).
  static constexpr int kCellPadding = 4;

  // The cell byte at world point p (kOutsideField beyond the field).
  uint8_t quantized_at(double x, double y) const {
    const long ix = static_cast<long>((x - origin_.x()) * inv_resolution_);
    const long iy = static_cast<long>((y - origin_.y()) * inv_resolution_);
    if (x < origin_.x() || y < origin_.y() || ix >= width_ || iy >= height_) return kOutsideField;
    return cells_[static_cast<size_t>(iy * width_ + ix)];
  }
  double distance_at(double x, double y) const {
    return (quantized_at(x, y) & kDistanceMask) * options_.distance_step;
  }
  // True when p lies inside a building polygon and farther than inside_margin from its walls.
  bool deep_inside(double x, double y) const { return (quantized_at(x, y) & kInsideBit) != 0; }

  const uint8_t* cells() const { return cells_.data(); }
  long width() const { return width_; }
  long height() const { return height_; }
  const Vec2& origin() const { return origin_; }
  double resolution() const { return options_.resolution; }
  double inv_resolution() const { return inv_resolution_; }
  double distance_step() const { return options_.distance_step; }
  const Box2& map_extent() const { return map_extent_; }

 private:
  // Rasterizes `map` (and `walls`, its walls) over `window` (field cells; it may run past the field's
  // edges) and writes the cells of `written`, which lies inside it and inside the field.
  void rasterize(const LineMap& map, const std::vector<Segment>& walls, const cv::Rect& window,
                 const cv::Rect& written);

  DistanceFieldOptions options_;
  Vec2 origin_ = Vec2::Zero();
  double inv_resolution_ = 5.0;
  long width_ = 0;
  long height_ = 0;
  Box2 map_extent_;
  std::vector<uint8_t> cells_;
};

}  // namespace lineloc
