// A raster of the free space over a map's extent with, per cell, the distance to the nearest obstacle
// (building interior, wall, tree trunk, or the extent's border). Used to place trees and to plan routes
// that keep away from walls. Distances are between cell centres: accurate to about one cell.
#pragma once

#include <opencv2/core.hpp>
#include <optional>
#include <vector>

#include "core/geometry/types.hpp"

namespace lineloc::sim {

struct Disc {
  Vec2 centre;
  double radius = 0;
};

struct GridCell {
  int col = 0;
  int row = 0;
  bool operator==(const GridCell&) const = default;
};

struct Obstacles {
  std::vector<std::vector<Vec2>> filled_polygons;  // interiors and outlines
  std::vector<Segment> lines;
  std::vector<Disc> discs;
};

// The coarsest of `preferred` and what keeps the grid under `max_cells` cells over `extent`.
double choose_grid_resolution(const Box2& extent, double preferred, double max_cells);

class ClearanceGrid {
 public:
  // With border_is_obstacle the grid's edge counts as an obstacle (a robot that is to stay inside the
  // extent); without it only the obstacles do (distances to walls, where the edge is no wall).
  ClearanceGrid(const Box2& extent, double resolution, const Obstacles& obstacles,
                bool border_is_obstacle = true);

  double resolution() const { return resolution_; }
  int cols() const { return clearance_.cols; }
  int rows() const { return clearance_.rows; }
  const Box2& extent() const { return extent_; }

  bool inside(const GridCell& c) const {
    return c.col >= 0 && c.row >= 0 && c.col < cols() && c.row < rows();
  }
  std::optional<GridCell> cell_of(const Vec2& p) const;
  Vec2 centre_of(const GridCell& c) const;

  // Metres from the cell centre to the nearest obstacle cell; 0 on obstacles and outside the grid.
  double clearance(const GridCell& c) const { return inside(c) ? clearance_(c.row, c.col) : 0.0; }
  double clearance_at(const Vec2& p) const;

  // Whether every cell along the straight line a-b has at least `min_clearance`.
  bool line_clear(const Vec2& a, const Vec2& b, double min_clearance) const;

  // Labels (1..n, 0 = not part of any) of the 8-connected regions whose cells have at least
  // `min_clearance`, and the label of the largest one (0 when there is none).
  struct Regions {
    cv::Mat1i labels;
    int largest = 0;
  };
  Regions regions(double min_clearance) const;

 private:
  Box2 extent_;
  double resolution_;
  cv::Mat1f clearance_;  // metres; row = y index from extent.min.y, col = x index from extent.min.x
};

}  // namespace lineloc::sim
