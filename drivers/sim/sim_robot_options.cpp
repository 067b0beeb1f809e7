#include "drivers/sim/sim_robot_options.hpp"

#include <sys/un.h>

#include <string>

namespace lineloc::drivers::sim {
namespace {

const std::string kWhere = "simulated robot: ";

// The folder a device path goes into must exist: the simulators create the path, not its parents.
Status check_device_path(const std::string& path, const std::string& what) {
  if (path.empty()) return Error{kWhere + what + ": no path given"};
  const std::filesystem::path parent = std::filesystem::absolute(path).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec)) {
    return Error{kWhere + what + " '" + path + "': folder " + parent.string() + " does not exist"};
  }
  return ok_status();
}

}  // namespace

Status check_sim_robot_options(const SimRobotOptions& o) {
  if (o.map_file.has_value() == o.map.has_value()) {
    return Error{kWhere + "give exactly one of map_file and map (" +
                 (o.map_file ? std::string("both are set") : std::string("neither is set")) + ")"};
  }
  if (o.map_file && o.map_file->empty()) return Error{kWhere + "map_file: empty path"};
  if (o.scans < 1) return Error{kWhere + "scans: must be >= 1, got " + std::to_string(o.scans)};
  if (!(o.scan_spacing > 0)) return Error{kWhere + "scan_spacing: must be > 0 metres"};
  if (!(o.stand_time >= 0)) return Error{kWhere + "stand_time: must be >= 0 seconds"};
  if (!(o.initial_sigma >= 0)) return Error{kWhere + "initial_sigma: must be >= 0 metres"};
  if (o.map_errors) {
    if (Status s = lineloc::sim::check_map_error_options(o.map_error_options); !s) {
      return Error{kWhere + "map_error_options: " + s.error().message};
    }
  }
  CanOdometryConfig odometry = o.odometry;
  odometry.interface = "unix:" + o.can_socket_path;  // the one the robot will hand out
  if (Status s = check_config(odometry); !s) return Error{kWhere + s.error().message};
  if (o.camera) {
    if (Status s = lineloc::sim::check_renderable(*o.camera, kWhere + "camera"); !s) return s;
    if (Status s = lineloc::sim::check_render_options(o.render); !s) return Error{kWhere + s.error().message};
  }
  if (Status s = check_device_path(o.biclops.path, "biclops.path (the pan-tilt pty)"); !s) return s;
  if (Status s = check_device_path(o.can_socket_path, "can_socket_path"); !s) return s;
  if (o.can_socket_path.size() >= sizeof(sockaddr_un::sun_path)) {
    return Error{kWhere + "can_socket_path '" + o.can_socket_path +
                 "': longer than a unix socket path may be (" +
                 std::to_string(sizeof(sockaddr_un::sun_path) - 1) + " bytes)"};
  }
  if (o.biclops.path == o.can_socket_path) {
    return Error{kWhere + "biclops.path and can_socket_path are the same path '" + o.can_socket_path + "'"};
  }
  if (!(o.can_drop_probability >= 0 && o.can_drop_probability <= 1)) {
    return Error{kWhere + "can_drop_probability: must be in [0, 1]"};
  }
  return ok_status();
}

}  // namespace lineloc::drivers::sim
