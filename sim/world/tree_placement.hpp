// Trees for the simulated world: rows of street trees on the sidewalks a few metres from the facades, and
// sparser ones on open ground. They are the clutter the localizer must not mistake for buildings: their
// crowns occlude walls and return points the classifier sometimes calls "building".
#pragma once

#include <vector>

#include "sim/common/random_streams.hpp"
#include "sim/world/clearance_grid.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim {

// `walls_only` has the buildings and walls as obstacles (no trees yet). Trunks keep
// options.wall_clearance from every wall and crowns are kept out of the facades.
std::vector<Tree> place_trees(const ClearanceGrid& walls_only, const TreeOptions& options, Rng& rng);

}  // namespace lineloc::sim
