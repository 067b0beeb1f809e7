// A* on the clearance grid, 8-connected, with a cost that prefers the middle of the street: each step costs
// its length times 1 + weight * (shortfall of clearance below `preferred_clearance`) / preferred_clearance.
// The search is confined to a window around start and goal, so planning a 50 m leg on a
// kilometre-wide map touches only the cells it needs.
#pragma once

#include <optional>
#include <vector>

#include "sim/world/clearance_grid.hpp"

namespace lineloc::sim {

struct PathCost {
  double min_clearance = 1.0;        // cells closer than this to an obstacle are impassable
  double preferred_clearance = 4.0;  // no penalty beyond this
  double clearance_weight = 3.0;
  double window_margin = 40.0;  // metres around the start-goal box that the search may use
};

// Cells from start to goal (both included), or nullopt when the goal cannot be reached inside the window.
// The start cell itself may be below min_clearance (the robot may have drifted close to a wall).
std::optional<std::vector<GridCell>> plan_grid_path(const ClearanceGrid& grid, const GridCell& start,
                                                    const GridCell& goal, const PathCost& cost);

}  // namespace lineloc::sim
