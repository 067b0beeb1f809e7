// The sim profile's simulated robot: wraps drivers/sim's SimRobot (the world with trees, the route, the pty
// Biclops, the unix-socket CAN bus and the rendered camera on one shared truth) with what the daemon needs:
// the device paths, a rough start for the localizer and the ground truth written at the end.
//
// Thread context: main thread (start, stop); make_camera's source is then driven by the camera thread.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/common/result.hpp"
#include "core/map/line_map.hpp"
#include "core/session/session.hpp"
#include "daemon/config/daemon_config.hpp"
#include "drivers/xb3/camera_source.hpp"

namespace lineloc::drivers::sim {
class SimRobot;
}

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
  // Writes the route's ground truth (TUM) and stops the devices; idempotent.
  void stop();

 private:
  SimWorld() = default;
  std::unique_ptr<drivers::sim::SimRobot> robot_;
  std::optional<InitialPose> rough_start_;
  std::filesystem::path ground_truth_;
  bool stopped_ = false;
};

}  // namespace lineloc::daemon
