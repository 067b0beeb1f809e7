#include "daemon/devices.hpp"

#include "daemon/sim_world.hpp"
#include "drivers/sim/camera_sources.hpp"

namespace lineloc::daemon {

DaemonDevices::~DaemonDevices() { stop_sim(); }

Result<std::unique_ptr<DaemonDevices>> DaemonDevices::create(const DaemonConfig& config) {
  std::unique_ptr<DaemonDevices> d(new DaemonDevices());
  d->pantilt_options_ = config.pantilt.options;
  d->odometry_config_ = config.odometry;
  if (config.profile == "sim") {
    auto sim = SimWorld::start(config);
    if (!sim.ok()) return Error{"sim: " + sim.error().message};
    d->sim_ = std::move(*sim);
    auto camera = d->sim_->make_camera();
    if (!camera.ok()) return Error{"sim: " + camera.error().message};
    d->camera_ = std::move(*camera);
    // The real drivers talk to the simulated devices exactly as to hardware: a tty path and a CAN interface.
    if (config.pantilt.port == "sim") d->pantilt_options_.link.port = d->sim_->pantilt_path();
    if (config.odometry.interface == "sim")
      d->odometry_config_.interface = "unix:" + d->sim_->can_socket_path();
  } else {
    auto camera = drivers::make_camera_source(config.camera.source);
    if (!camera.ok()) return Error{"camera.source: " + camera.error().message};
    d->camera_ = std::move(*camera);
  }
  return d;
}

std::optional<InitialPose> DaemonDevices::profile_start() const {
  if (!sim_) return std::nullopt;
  return sim_->rough_start();
}

void DaemonDevices::stop_sim() {
  if (sim_) sim_->stop();
}

}  // namespace lineloc::daemon
