#include "sim/world/world.hpp"

#include <cmath>
#include <string>

#include "sim/common/random_streams.hpp"
#include "sim/world/clearance_grid.hpp"
#include "sim/world/tree_placement.hpp"

namespace lineloc::sim {
namespace {

Status check_world_options(const WorldOptions& o) {
  if (!(o.free_wall_height > 0)) return Error{"world: free wall height must be > 0"};
  if (!(o.min_building_height > 0 && o.max_building_height >= o.min_building_height)) {
    return Error{"world: building heights need 0 < min <= max"};
  }
  if (!(o.grid_resolution > 0)) return Error{"world: grid resolution must be > 0"};
  if (!(o.trees.density >= 0)) return Error{"world: tree density must be >= 0"};
  return ok_status();
}

}  // namespace

std::vector<WorldWall> World::walls() const {
  std::vector<WorldWall> out;
  for (const FreeWall& w : free_walls) out.push_back({w.segment, w.height, -1});
  for (std::size_t b = 0; b < buildings.size(); ++b) {
    const std::vector<Vec2>& r = buildings[b].ring;
    for (std::size_t i = 0; i < r.size(); ++i) {
      out.push_back({{r[i], r[(i + 1) % r.size()]}, buildings[b].height, static_cast<int>(b)});
    }
  }
  return out;
}

Result<World> build_world(const LineMap& map, const WorldOptions& options, std::uint64_t seed) {
  if (Status s = check_world_options(options); !s) return s.error();
  World world;
  world.origin = map.origin;
  world.extent = map.extent();
  if (world.extent.empty() || world.extent.size().minCoeff() <= 0) {
    return Error{"world: the map has no extent (no walls, or all on one line)"};
  }
  Rng heights = make_stream(seed, "world/heights");
  for (std::size_t i = 0; i < map.polygons.size(); ++i) {
    const MapPolygon& p = map.polygons[i];
    if (p.points.size() < 3) {
      return Error{"world: polygon " + std::to_string(i) + " (" + p.id + ") has fewer than 3 points"};
    }
    // Always draw, so a height given in the map does not shift the heights of the buildings after it.
    const double drawn = uniform(heights, options.min_building_height, options.max_building_height);
    world.buildings.push_back({p.points, p.height.value_or(drawn), p.id});
  }
  for (const Segment& s : map.segments) world.free_walls.push_back({s, options.free_wall_height});

  if (options.trees.enabled && options.trees.density > 0) {
    Obstacles obstacles;
    for (const Building& b : world.buildings) obstacles.filled_polygons.push_back(b.ring);
    for (const FreeWall& w : world.free_walls) obstacles.lines.push_back(w.segment);
    const double resolution = choose_grid_resolution(world.extent, options.grid_resolution, 2e7);
    const ClearanceGrid grid(world.extent, resolution, obstacles);
    Rng rng = make_stream(seed, "world/trees");
    world.trees = place_trees(grid, options.trees, rng);
  }
  return world;
}

LineMap world_as_map(const World& world) {
  LineMap map;
  map.origin = world.origin;
  for (const FreeWall& w : world.free_walls) map.segments.push_back(w.segment);
  for (const Building& b : world.buildings) map.polygons.push_back({b.ring, b.height, b.id});
  return map;
}

}  // namespace lineloc::sim
