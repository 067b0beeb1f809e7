// Everything drivers/sim/sim_robot.hpp builds the simulated robot from, validated in one place: the map the
// world is extruded from, the seed, trees and map errors on or off, the route, the wheel-tick frame layout
// of the odometry configuration, the camera, and where the simulated devices appear.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "core/camera/camera_description.hpp"
#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "drivers/can_odometry/can_odometry_config.hpp"
#include "drivers/sim/biclops_sim.hpp"
#include "sim/map_errors/map_errors.hpp"
#include "sim/render/world_renderer.hpp"

namespace lineloc::drivers::sim {

struct SimRobotOptions {
  // The world's source: exactly one of a map v1 file and a map in memory.
  std::optional<std::filesystem::path> map_file;
  std::optional<LineMap> map;
  uint64_t seed = 1;  // world (heights, trees, looks), route, odometry errors, map errors, initial pose
  bool trees = true;
  bool map_errors = true;  // false: the localizer gets the source map itself
  lineloc::sim::MapErrorOptions map_error_options;
  // The route: `scans` stops `scan_spacing` metres apart, standing `stand_time` seconds at each (the first
  // stop is the start).
  int scans = 30;
  double scan_spacing = 5.0;
  double stand_time = 6.0;
  double initial_sigma = 5.0;  // metres: initial_pose() is the true start plus N(0, sigma) per axis
  // The wheel-tick frame layout and ticks per metre the bus encodes with (the odometry section the daemon
  // reads; its interface is ignored: odometry_config() points it at the simulated bus).
  CanOdometryConfig odometry;
  // Needed by make_camera() only (e.g. config/cameras/xb3_sim.yaml).
  std::optional<CameraDescription> camera;
  lineloc::sim::RenderOptions render;
  // The simulated head. biclops.path is where the pty symlink goes (its folder must exist); its seed picks
  // the power-on pose and the byte faults.
  BiclopsSimOptions biclops;
  std::string can_socket_path;      // the bus's SOCK_SEQPACKET socket (its folder must exist)
  double can_drop_probability = 0;  // random frame losses on the bus, seeded by `seed`
};

// Every error names the option and the reason; nothing is built from options that fail.
Status check_sim_robot_options(const SimRobotOptions& options);

}  // namespace lineloc::drivers::sim
