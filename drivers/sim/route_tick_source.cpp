#include "drivers/sim/route_tick_source.hpp"

#include <cmath>

#include "sim/common/random_streams.hpp"
#include "sim/route/route_planner.hpp"
#include "sim/world/world.hpp"

namespace lineloc::drivers::sim {

Result<lineloc::sim::DrivenRun> drive_route(const LineMap& map, int scans, double spacing, double stand_time,
                                            uint64_t seed) {
  lineloc::sim::WorldOptions world_options;
  world_options.trees.enabled = false;
  auto world = lineloc::sim::build_world(map, world_options, seed);
  if (!world) return world.error();
  auto planner = lineloc::sim::RoutePlanner::create(*world, lineloc::sim::RouteOptions{});
  if (!planner) return planner.error();
  lineloc::sim::DriveOptions drive;
  drive.scans = scans;
  drive.scan_spacing = spacing;
  drive.stand_time = stand_time;
  return lineloc::sim::drive_run(*planner, drive, seed);
}

LineMap block_town() {
  LineMap map;
  for (int iy = 0; iy < 3; ++iy) {
    for (int ix = 0; ix < 3; ++ix) {
      const double x0 = 15 + ix * 45, y0 = 15 + iy * 35, x1 = x0 + 30, y1 = y0 + 20;
      map.polygons.push_back({{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, 10.0, ""});
    }
  }
  return map;
}

RouteTickSource::RouteTickSource(const lineloc::sim::DrivenRun& run, const CanOdometryConfig& config,
                                 int64_t start_left, int64_t start_right)
    : steps_(run.wheel_steps),
      layout_(config.layout),
      tpm_left_(config.ticks_per_metre_left),
      tpm_right_(config.ticks_per_metre_right),
      start_left_(start_left),
      start_right_(start_right) {}

bool RouteTickSource::next(can_frame& frame) {
  if (index_ > steps_.size()) return false;
  if (index_ > 0) {
    left_ += steps_[index_ - 1].left;
    right_ += steps_[index_ - 1].right;
  }
  ++index_;
  frame = encode_ticks(layout_, start_left_ + std::llround(left_ * tpm_left_),
                       start_right_ + std::llround(right_ * tpm_right_));
  return true;
}

}  // namespace lineloc::drivers::sim
