#include "drivers/sim/sim_robot_options.hpp"

#include <sys/un.h>

#include <string>

namespace lineloc::drivers::sim {
namespace {

const std::string kSimRobotWhere = "simulated robot: ";

// The folder a device path goes into must exist: the simulators create the path, not its parents.
Status check_device_path(const std::string& path, const std::string& what) {
  if (path.empty()) return Error{kSimRobotWhere + what + ": no path given"};
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec)) {
    return Error{kSimRobotWhere + what + " '" + path + "': folder " + parent.string() + " does not exist"};
  }
  return ok_status();
}

}  // namespace

Status check_sim_robot_options(const SimRobotOptions& o) {
  if (o.map_file.has_value() == o.map.has_value()) {
    return Error{kSimRobotWhere + "give exactly one of map_file and map (" +
                 (o.map_file ? std::string("both are set") : std::string("neither is set")) + ")"};
  }
  if (o.map_file && o.map_file->empty()) return Error{kSimRobotWhere + "map_file: empty path"};
  if (o.scans < 1) return Error{kSimRobotWhere + "scans: must be >= 1, got " + std::to_string(o.scans)};
  if (!(o.scan_spacing > 0)) return Error{kSimRobotWhere + "scan_spacing: must be > 0 metres"};
  if (!(o.stand_time >= 0)) return Error{kSimRobotWhere + "stand_time: must be >= 0 seconds"};
  if (!(o.initial_sigma >= 0)) return Error{kSimRobotWhere + "initial_sigma: must be >= 0 metres"};
  if (o.map_errors) {
    if (Status s = lineloc::sim::check_map_error_options(o.map_error_options); !s) {
      return Error{kSimRobotWhere + "map_error_options: " + s.error().message};
    }
  }
  CanOdometryConfig odometry = o.odometry;
  odometry.interface = "unix:" + o.can_socket_path;  // the one the robot will hand out
  if (Status s = check_config(odometry); !s) return Error{kSimRobotWhere + s.error().message};
  if (o.camera) {
    if (Status s = lineloc::sim::check_renderable(*o.camera, kSimRobotWhere + "camera"); !s) return s;
    if (Status s = lineloc::sim::check_render_options(o.render); !s)
      return Error{kSimRobotWhere + s.error().message};
  }
  if (Status s = check_device_path(o.biclops.path, "biclops.path (the pan-tilt pty)"); !s) return s;
  if (Status s = check_device_path(o.can_socket_path, "can_socket_path"); !s) return s;
  if (o.can_socket_path.size() >= sizeof(sockaddr_un::sun_path)) {
    return Error{kSimRobotWhere + "can_socket_path '" + o.can_socket_path +
                 "': longer than a unix socket path may be (" +
                 std::to_string(sizeof(sockaddr_un::sun_path) - 1) + " bytes)"};
  }
  if (o.biclops.path == o.can_socket_path) {
    return Error{kSimRobotWhere + "biclops.path and can_socket_path are the same path '" + o.can_socket_path +
                 "'"};
  }
  if (!(o.can_drop_probability >= 0 && o.can_drop_probability <= 1)) {
    return Error{kSimRobotWhere + "can_drop_probability: must be in [0, 1]"};
  }
  return ok_status();
}

}  // namespace lineloc::drivers::sim
