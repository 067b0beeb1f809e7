// Routes through the streets of the simulated world: a start, then legs to random goals 30-80 m away,
// planned with A* on a clearance raster of buildings, walls and tree trunks, inside the largest connected
// free region of the map's extent. Also picks the spot a kidnapped robot is carried to.
#pragma once

#include <vector>

#include "core/common/result.hpp"
#include "sim/common/random_streams.hpp"
#include "sim/route/grid_astar.hpp"
#include "sim/world/clearance_grid.hpp"
#include "sim/world/world.hpp"

namespace lineloc::sim {

struct RouteOptions {
  double grid_resolution = 0.5;     // metres (coarser on very large maps, to bound memory)
  double endpoint_clearance = 3.0;  // start, goals and kidnap spots are at least this far from obstacles...
  double endpoint_reach = 20.0;     // ...and at most this far: in the streets, not amid open fields
  double min_goal_distance = 30.0;
  double max_goal_distance = 80.0;
  double min_kidnap_distance = 40.0;
  double max_kidnap_distance = 60.0;
  double shortcut_clearance = 2.5;  // shortcuts keep this much clearance (or what the A* path had)
  PathCost cost;
};

Status check_route_options(const RouteOptions& options);

class RoutePlanner {
 public:
  // Errors when the world has no free region with enough clearance for a start.
  static Result<RoutePlanner> create(const World& world, const RouteOptions& options);

  // A random spot of the largest region with endpoint clearance, and a random heading.
  Pose2 random_start(Rng& rng) const;
  // A smoothed path from `from` to a random goal min..max_goal_distance away (first point = `from`);
  // nullopt after many failed attempts (e.g. `from` is boxed in).
  std::optional<std::vector<Vec2>> next_leg(const Vec2& from, Rng& rng) const;
  // Where a kidnapped robot at `from` is put down: min..max_kidnap_distance away, random heading.
  // nullopt when there is no such spot.
  std::optional<Pose2> kidnap_spot(const Vec2& from, Rng& rng) const;

  const ClearanceGrid& grid() const { return grid_; }
  // Whether p may be a start, goal or kidnap spot: in the largest free region, with endpoint clearance,
  // within endpoint reach of a wall.
  bool is_endpoint(const Vec2& p) const;

 private:
  RoutePlanner(ClearanceGrid grid, cv::Mat1b eligible, std::vector<GridCell> endpoints,
               const RouteOptions& options);
  Vec2 jittered_centre(const GridCell& cell, Rng& rng) const;
  std::optional<Vec2> random_endpoint_between(const Vec2& from, double min_d, double max_d, Rng& rng) const;

  ClearanceGrid grid_;
  cv::Mat1b eligible_;               // 1 where is_endpoint
  std::vector<GridCell> endpoints_;  // the cells where eligible_ is 1, for uniform draws
  RouteOptions options_;
};

}  // namespace lineloc::sim
