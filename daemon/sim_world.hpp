// The sim profile's simulated robot: wraps drivers/sim's SimRobot (the world with trees, the route, the pty
// Biclops, the unix-socket CAN bus and the rendered camera on one shared truth) with what the daemon needs:
// the device paths, a rough start for the localizer and the ground truth written at the end.
//
// Thread context: main thread (start, stop); make_camera's source is then driven by the camera thread.
#pragma once

#include <atomic>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "core/session/session.hpp"
#include "daemon/config/daemon_config.hpp"
#include "drivers/xb3/camera_source.hpp"

namespace lineloc::drivers::sim {
class SimRobot;
class RenderedCameraSource;
}  // namespace lineloc::drivers::sim

namespace lineloc::daemon {

class SimWorld {
 public:
  static Result<std::unique_ptr<SimWorld>> start(const DaemonConfig& config);
  ~SimWorld();

  Result<std::unique_ptr<drivers::CameraSource>> make_camera();
  std::string pantilt_path() const;
  std::string can_socket_path() const;
  const std::filesystem::path& ground_truth_path() const { return ground_truth_; }
  std::optional<InitialPose> rough_start() const { return rough_start_; }
  drivers::sim::SimRobot& robot() { return *robot_; }
  // The map the localizer gets: the world's map drawn with errors (sim.map_errors) or the map itself.
  const LineMap& localizer_map() const;
  // Stops the fault schedule and the devices; idempotent.
  void stop();

 private:
  SimWorld() = default;
  // The fault schedule (sim.faults), applied on its own thread at its times after the devices started.
  void run_faults();

  std::unique_ptr<drivers::sim::SimRobot> robot_;
  std::vector<SimFault> faults_;
  drivers::sim::RenderedCameraSource* camera_ =
      nullptr;  // owned by the daemon's devices; set before faults run
  std::thread faults_thread_;
  std::atomic<bool> stop_faults_{false};
  std::optional<InitialPose> rough_start_;
  std::filesystem::path ground_truth_;
  bool stopped_ = false;
};

}  // namespace lineloc::daemon
