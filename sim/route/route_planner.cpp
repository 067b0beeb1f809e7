#include "sim/route/route_planner.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sim/route/path_smoothing.hpp"

namespace lineloc::sim {
namespace {

constexpr int kAttempts = 200;

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

Obstacles world_obstacles(const World& world, bool with_trees) {
  Obstacles o;
  for (const Building& b : world.buildings) o.filled_polygons.push_back(b.ring);
  for (const FreeWall& w : world.free_walls) o.lines.push_back(w.segment);
  if (with_trees) {
    for (const Tree& t : world.trees) o.discs.push_back({t.position, t.trunk_radius});
  }
  return o;
}

}  // namespace

Status check_route_options(const RouteOptions& o) {
  if (!(o.grid_resolution > 0 && o.grid_resolution <= 2))
    return Error{"route: grid resolution must be in (0, 2] m"};
  if (!(o.min_goal_distance > 0 && o.max_goal_distance > o.min_goal_distance)) {
    return Error{"route: goal distances need 0 < min < max"};
  }
  if (!(o.min_kidnap_distance > 0 && o.max_kidnap_distance > o.min_kidnap_distance)) {
    return Error{"route: kidnap distances need 0 < min < max"};
  }
  if (!(o.cost.min_clearance > 0 && o.endpoint_clearance >= o.cost.min_clearance &&
        o.endpoint_reach > o.endpoint_clearance)) {
    return Error{"route: clearances need 0 < min clearance <= endpoint clearance < endpoint reach"};
  }
  return ok_status();
}

Result<RoutePlanner> RoutePlanner::create(const World& world, const RouteOptions& options) {
  if (Status s = check_route_options(options); !s) return s.error();
  const double resolution = choose_grid_resolution(world.extent, options.grid_resolution, 2e7);
  // Passability counts trunks; "in the streets" (endpoint reach) counts walls only, else every open field
  // with a few trees would pass for a street.
  ClearanceGrid grid(world.extent, resolution, world_obstacles(world, true));
  // The extent's edge is no wall: a spot near the edge of the map but far from any building is no street.
  const ClearanceGrid walls(world.extent, resolution, world_obstacles(world, false), false);
  const ClearanceGrid::Regions regions = grid.regions(options.cost.min_clearance);
  cv::Mat1b eligible(grid.rows(), grid.cols(), uchar{0});
  std::vector<GridCell> endpoints;
  if (regions.largest != 0) {
    for (int row = 0; row < grid.rows(); ++row) {
      for (int col = 0; col < grid.cols(); ++col) {
        if (regions.labels(row, col) == regions.largest &&
            grid.clearance({col, row}) >= options.endpoint_clearance &&
            walls.clearance({col, row}) <= options.endpoint_reach) {
          eligible(row, col) = 1;
          endpoints.push_back({col, row});
        }
      }
    }
  }
  if (endpoints.empty()) {
    return Error{"route: the map has no street with " + fixed(options.endpoint_clearance) +
                 " m clearance within " + fixed(options.endpoint_reach) + " m of a wall inside its extent"};
  }
  return RoutePlanner(std::move(grid), std::move(eligible), std::move(endpoints), options);
}

RoutePlanner::RoutePlanner(ClearanceGrid grid, cv::Mat1b eligible, std::vector<GridCell> endpoints,
                           const RouteOptions& options)
    : grid_(std::move(grid)),
      eligible_(std::move(eligible)),
      endpoints_(std::move(endpoints)),
      options_(options) {}

bool RoutePlanner::is_endpoint(const Vec2& p) const {
  const auto c = grid_.cell_of(p);
  return c && eligible_(c->row, c->col) != 0;
}

Vec2 RoutePlanner::jittered_centre(const GridCell& cell, Rng& rng) const {
  // Anywhere in the cell: spots on the raster's lattice would tell a localizer where the raster was.
  const double h = 0.45 * grid_.resolution();
  return grid_.centre_of(cell) + Vec2(uniform(rng, -h, h), uniform(rng, -h, h));
}

Pose2 RoutePlanner::random_start(Rng& rng) const {
  const auto i = std::uniform_int_distribution<std::size_t>(0, endpoints_.size() - 1)(rng);
  const Vec2 p = jittered_centre(endpoints_[i], rng);
  return {p.x(), p.y(), uniform(rng, -std::numbers::pi, std::numbers::pi)};
}

std::optional<Vec2> RoutePlanner::random_endpoint_between(const Vec2& from, double min_d, double max_d,
                                                          Rng& rng) const {
  for (int attempt = 0; attempt < kAttempts; ++attempt) {
    // Uniform over the annulus's area.
    const double r = std::sqrt(uniform(rng, min_d * min_d, max_d * max_d));
    const double a = uniform(rng, -std::numbers::pi, std::numbers::pi);
    const Vec2 p = from + r * Vec2(std::cos(a), std::sin(a));
    const auto cell = grid_.cell_of(p);
    if (!cell || eligible_(cell->row, cell->col) == 0) continue;
    return jittered_centre(*cell, rng);
  }
  return std::nullopt;
}

std::optional<std::vector<Vec2>> RoutePlanner::next_leg(const Vec2& from, Rng& rng) const {
  const auto start = grid_.cell_of(from);
  if (!start) return std::nullopt;
  for (int attempt = 0; attempt < kAttempts / 10; ++attempt) {
    const auto goal =
        random_endpoint_between(from, options_.min_goal_distance, options_.max_goal_distance, rng);
    if (!goal) continue;
    const auto cells = plan_grid_path(grid_, *start, *grid_.cell_of(*goal), options_.cost);
    if (!cells) continue;
    return smooth_path(grid_, *cells, from, options_.shortcut_clearance);
  }
  return std::nullopt;
}

std::optional<Pose2> RoutePlanner::kidnap_spot(const Vec2& from, Rng& rng) const {
  const auto p =
      random_endpoint_between(from, options_.min_kidnap_distance, options_.max_kidnap_distance, rng);
  if (!p) return std::nullopt;
  return Pose2{p->x(), p->y(), uniform(rng, -std::numbers::pi, std::numbers::pi)};
}

}  // namespace lineloc::sim
