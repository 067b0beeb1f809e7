#include "daemon/sim_world.hpp"

#include <spdlog/spdlog.h>

#include <system_error>

#include "core/camera/camera_description.hpp"
#include "drivers/sim/sim_robot.hpp"

namespace lineloc::daemon {

namespace fs = std::filesystem;

SimWorld::~SimWorld() { stop(); }

Result<std::unique_ptr<SimWorld>> SimWorld::start(const DaemonConfig& config) {
  const SimConfig& sc = *config.sim;
  // The simulated devices' endpoints live in the state directory: per run, writable, no root needed.
  const fs::path dir = config.state.dir / "sim";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) return Error{dir.string() + ": cannot create it: " + ec.message()};
  drivers::sim::SimRobotOptions o;
  o.map_file = sc.world;
  o.seed = sc.seed;
  o.trees = sc.trees;
  o.map_errors = sc.map_errors;
  o.scans = sc.scans;
  o.scan_spacing = sc.spacing;
  o.stand_time = sc.stand_time;
  o.initial_sigma = sc.start_sigma;
  o.odometry = config.odometry;
  auto camera = read_camera_description(config.camera.description);
  if (!camera.ok()) return camera.error();
  o.camera = *camera;
  o.biclops.path = (dir / "biclops").string();
  o.biclops.seed = sc.seed;
  o.can_socket_path = (dir / "can.sock").string();
  auto robot = drivers::sim::SimRobot::start(o);
  if (!robot.ok()) return robot.error();
  std::unique_ptr<SimWorld> w(new SimWorld());
  w->robot_ = std::move(*robot);
  w->rough_start_ = w->robot_->initial_pose();
  w->ground_truth_ = sc.ground_truth.empty() ? config.state.dir / "groundtruth.tum" : sc.ground_truth;
  // The whole route is planned now, so its truth is written now: a run that is killed still has it.
  if (Status s = w->robot_->write_ground_truth(w->ground_truth_); !s.ok()) return s.error();
  spdlog::info("sim: {} stops, {:.0f} m route, ground truth in {}", w->robot_->stops().size(),
               w->robot_->run().route_length, w->ground_truth_.string());
  return w;
}

Result<std::unique_ptr<drivers::CameraSource>> SimWorld::make_camera() {
  auto camera = robot_->make_camera();
  if (!camera.ok()) return camera.error();
  return std::unique_ptr<drivers::CameraSource>(std::move(*camera));
}

std::string SimWorld::pantilt_path() const { return robot_->pty_path(); }

std::string SimWorld::can_socket_path() const {
  const std::string iface = robot_->odometry_config().interface;
  return iface.rfind("unix:", 0) == 0 ? iface.substr(5) : iface;
}

const LineMap& SimWorld::localizer_map() const { return robot_->localizer_map(); }

void SimWorld::stop() {
  if (stopped_) return;
  stopped_ = true;
  if (robot_) robot_->stop();
}

}  // namespace lineloc::daemon
