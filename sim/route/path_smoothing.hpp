// Turns a staircase of grid cells into a path a robot would drive: straight shortcuts wherever the line keeps
// its clearance. The corners left are rounded by the path follower (sim/motion), not here.
#pragma once

#include <vector>

#include "sim/world/clearance_grid.hpp"

namespace lineloc::sim {

// `start` replaces the first cell's centre (the robot's exact position). A shortcut is taken only when
// every point of it keeps min(clearance_cap, the least clearance of the stretch it replaces).
std::vector<Vec2> smooth_path(const ClearanceGrid& grid, const std::vector<GridCell>& cells,
                              const Vec2& start, double clearance_cap);

}  // namespace lineloc::sim
