#include "daemon/sim_world.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <system_error>

#include "core/camera/camera_description.hpp"
#include "drivers/common/health.hpp"
#include "drivers/sim/rendered_camera_source.hpp"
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
  w->faults_ = sc.faults;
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
  camera_ = camera->get();
  if (!faults_.empty() && !faults_thread_.joinable()) faults_thread_ = std::thread([this] { run_faults(); });
  return std::unique_ptr<drivers::CameraSource>(std::move(*camera));
}

void SimWorld::run_faults() {
  std::vector<SimFault> due = faults_;
  std::sort(due.begin(), due.end(), [](const SimFault& a, const SimFault& b) { return a.at < b.at; });
  const int64_t epoch = robot_->epoch_ns();
  for (const SimFault& f : due) {
    const int64_t at = epoch + static_cast<int64_t>(f.at * 1e9);
    while (!stop_faults_.load(std::memory_order_acquire) && drivers::monotonic_ns() < at) {
      drivers::sleep_for_s(std::min(0.05, 1e-9 * static_cast<double>(at - drivers::monotonic_ns())));
    }
    if (stop_faults_.load(std::memory_order_acquire)) return;
    switch (f.kind) {
      case SimFault::Kind::kPanTiltHangUp:
        spdlog::warn("sim fault: the pan-tilt's serial line hangs up for {:.1f} s", f.value);
        robot_->biclops().hang_up_for(f.value);
        break;
      case SimFault::Kind::kCanSilence:
        spdlog::warn("sim fault: the CAN bus goes silent for {:.1f} s", f.value);
        robot_->can_bus().silence(f.value);
        break;
      case SimFault::Kind::kCameraDrop:
        spdlog::warn("sim fault: the camera drops its next {:.0f} frames", f.value);
        if (camera_ != nullptr) camera_->drop_next(static_cast<uint32_t>(f.value));
        break;
    }
  }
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
  stop_faults_.store(true, std::memory_order_release);
  if (faults_thread_.joinable()) faults_thread_.join();
  if (robot_) robot_->stop();
}

}  // namespace lineloc::daemon
