// The devices of a profile: the real drivers, pointed at real hardware (hardware profile) or at simulated
// devices the profile starts itself (sim profile: the rendered camera, the pty Biclops, the unix-socket CAN
// bus). The drivers are the same code either way (ros2_control style: one line of configuration swaps them).
//
// Thread context: created and destroyed on the main thread; each driver is then driven by its own thread
// (see linelocd.hpp); the health getters may be read from any thread.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "core/common/result.hpp"
#include "core/session/session.hpp"
#include "daemon/config/daemon_config.hpp"
#include "drivers/biclops/biclops_driver.hpp"
#include "drivers/can_odometry/can_odometry_driver.hpp"
#include "drivers/xb3/camera_source.hpp"

namespace lineloc::daemon {

class SimWorld;  // daemon/sim_world.hpp: the sim profile's simulated robot

class DaemonDevices {
 public:
  // Starts the simulated devices when the profile asks for them; opens no real device yet (the driver
  // threads do, so a missing device degrades instead of failing the start).
  static Result<std::unique_ptr<DaemonDevices>> create(const DaemonConfig& config);
  ~DaemonDevices();

  drivers::CameraSource& camera() { return *camera_; }
  const drivers::CameraSource& camera() const { return *camera_; }
  drivers::biclops::BiclopsDriver& pantilt() { return pantilt_; }
  const drivers::biclops::BiclopsDriver& pantilt() const { return pantilt_; }
  drivers::CanOdometryDriver& odometry() { return odometry_; }
  const drivers::CanOdometryDriver& odometry() const { return odometry_; }
  const drivers::biclops::BiclopsOptions& pantilt_options() const { return pantilt_options_; }
  const drivers::CanOdometryConfig& odometry_config() const { return odometry_config_; }

  // Sim profile only (else null): the simulated robot, for its rough start and the ground truth.
  SimWorld* sim() { return sim_.get(); }
  // The rough start the profile knows (sim: the true start plus noise), if any.
  std::optional<InitialPose> profile_start() const;
  // Stops the simulated devices (after the driver threads have stopped).
  void stop_sim();

 private:
  DaemonDevices() = default;

  std::unique_ptr<SimWorld> sim_;
  std::unique_ptr<drivers::CameraSource> camera_;
  drivers::biclops::BiclopsDriver pantilt_;
  drivers::CanOdometryDriver odometry_;
  drivers::biclops::BiclopsOptions pantilt_options_;
  drivers::CanOdometryConfig odometry_config_;
};

}  // namespace lineloc::daemon
