// The simulated true world (2.5D): building outlines extruded to their height, free-standing walls, trees
// and a flat ground plane at z = 0. Built from a line map; the localizer never sees it (it gets a map with
// errors, see sim/map_errors).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/common/result.hpp"
#include "core/geometry/types.hpp"
#include "core/map/line_map.hpp"

namespace lineloc::sim {

struct Building {
  std::vector<Vec2> ring;  // closed implicitly
  double height = 10.0;    // metres
  std::string id;
};

struct FreeWall {
  Segment segment;
  double height = 4.0;
};

// A trunk cylinder from the ground to trunk_height, topped by an ellipsoidal crown centred above the trunk.
struct Tree {
  Vec2 position;
  double trunk_radius = 0.2;
  double trunk_height = 3.0;
  double crown_radius = 2.5;       // horizontal semi-axis
  double crown_half_height = 2.5;  // vertical semi-axis
  double crown_centre_z = 5.0;
};

// One vertical wall face of the world: a building edge or a free wall, with its top height.
struct WorldWall {
  Segment segment;
  double height = 0;
  int building = -1;  // index into World::buildings, -1 for a free wall
};

struct World {
  std::optional<GeoOrigin> origin;  // the source map's, kept for world.yaml
  Box2 extent;                      // the source map's extent: the robot stays inside it
  std::vector<Building> buildings;
  std::vector<FreeWall> free_walls;
  std::vector<Tree> trees;

  std::vector<WorldWall> walls() const;
};

struct TreeOptions {
  bool enabled = true;
  double density = 1.0;          // scales the keep probabilities below (0 = no trees)
  double wall_clearance = 1.5;   // metres from the trunk surface to the nearest wall, at least
  double street_band = 4.5;      // street trees stand at most this far from a wall (sidewalks)...
  double street_spacing = 6.0;   // ...at least this far apart...
  double street_keep = 0.6;      // ...and each candidate spot is planted with this probability
  double open_clearance = 12.0;  // spots this far from any wall are open ground (plazas, parks)...
  double open_spacing = 10.0;
  double open_keep = 0.3;
};

struct WorldOptions {
  double free_wall_height = 4.0;
  // Heights of polygons that have none in the map: uniform in [min, max] per building (seeded).
  double min_building_height = 6.0;
  double max_building_height = 25.0;
  double grid_resolution = 0.5;  // metres, for tree placement (clearance from walls)
  TreeOptions trees;
};

// Buildings from the map's polygons (map height, else a seeded random one), free walls from its segments,
// trees placed along the streets. Errors on an empty map or invalid options.
Result<World> build_world(const LineMap& map, const WorldOptions& options, std::uint64_t seed);

// The true world as a map v1 (buildings with their heights, free walls as segments), for world.yaml.
LineMap world_as_map(const World& world);

}  // namespace lineloc::sim
